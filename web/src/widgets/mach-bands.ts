// mach-bands: a Gouraud-shaded low-poly mesh with a scanline the user drags over it, and below the
// image, column for column, the intensity along that scanline and its derivative. The core renders
// the mesh and reads the profile off the frame (wasm/illum/src/raster/profile.rs): the intensity
// is continuous, but its slope jumps at every polygon edge — the jumps the eye turns into Mach
// bands. Optionally the Phong profile of the same mesh for comparison.

import * as catalog from '../engine/catalog';
import type { MeshKind, PolygonScene, Profile, ProfileRequest } from '../engine/generated/core';
import type { Image } from '../engine/protocol';
import { onDrag, pointerFraction } from '../ui/canvas';
import { offered, select, slider, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { Plot } from '../ui/plot';
import { polygonScene } from '../ui/polygon';
import type { MountFn } from '../ui/registry';
import { derivativeScale, drawImage, layout, plotOptions, profileSeries } from './mach-bands-view';
import './mach-bands.css';

const TRACE = catalog.trace('scanline-profile');
const BASE = catalog.defaults<ProfileRequest>(TRACE);
const MESHES = catalog.options(TRACE, 'scene.mesh') as MeshKind[];
const MESH_TEXT: Partial<Record<MeshKind, string>> = { teapot: 'Utah teapot' };
/** The image: 2:1, the mesh framed by the core to fill it. */
const W = 400;
const H = 200;
/** Tessellations offered and the one each mesh starts at: low-poly, where the bands are plain to
 * see. */
const TESSELLATION: Record<MeshKind, { min: number; max: number; start: number }> = {
  sphere: offered(TRACE, 'scene.tessellation', { min: 4, max: 48, start: 12 }),
  cylinder: offered(TRACE, 'scene.tessellation', { min: 3, max: 48, start: 10 }),
  teapot: offered(TRACE, 'scene.tessellation', { min: 1, max: 16, start: 3 }),
};
/** Light from the upper left and a mostly diffuse material: the gradient the bands sit on. */
const LIGHT: [number, number, number] = [-0.5, -1, 0.8];
const MATERIAL = { kd: 0.7, ns: 30 };
/** The catalog's specular coefficient, for the specular toggle. */
const KS = BASE.scene.illumination.material.ks;

interface State {
  mesh: MeshKind;
  tessellation: number;
  row: number;
  phong: boolean;
  specular: boolean;
}

const DEFAULTS: State = { mesh: 'sphere', tessellation: TESSELLATION.sphere.start, row: 96, phong: true, specular: false };

/** The scene with vertex normals averaged over the faces, as slide 24 makes them. */
const sceneOf = (s: State, shading: PolygonScene['shading']) =>
  polygonScene(BASE.scene, {
    mesh: s.mesh,
    tessellation: s.tessellation,
    light: LIGHT,
    material: { ...MATERIAL, ks: s.specular ? KS : 0 },
    shading,
    normals: 'averaged',
    framing: 'wide',
  });
const profileOf = (s: State, shading: PolygonScene['shading']): ProfileRequest => ({ ...BASE, scene: sceneOf(s, shading), width: W, height: H, row: s.row });
const CORE: CoreParams<State> = {
  entry: TRACE.name,
  params: (s) => profileOf(s, 'gouraud'),
  fields: { 'scene.mesh': 'mesh', 'scene.tessellation': 'tessellation', row: 'row' },
};

function read(link: LinkState, s: State) {
  link.oneOf('mesh', MESHES, (v) => {
    s.mesh = v;
    s.tessellation = TESSELLATION[v].start;
  });
  const t = TESSELLATION[s.mesh];
  link.integer('tessellation', t.min, t.max, (v) => (s.tessellation = v), `for the ${s.mesh}`);
  link.raw('row', (v) => (s.row = v as number));
  link.boolean('phong', (v) => (s.phong = v));
  link.boolean('specular', (v) => (s.specular = v));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, layout(W, H));
  const canvas = kit.q<HTMLCanvasElement>('image');
  let scale = 1;
  const [intensityOptions, derivativeOptions] = plotOptions(W, () => scale);
  const intensityPlot = new Plot(kit.q('plot'), intensityOptions);
  const derivativePlot = new Plot(kit.q('plot-derivative'), derivativeOptions);
  kit.onDestroy(() => (intensityPlot.destroy(), derivativePlot.destroy()));
  let state = structuredClone(DEFAULTS);
  let image: Image | null = null;
  let imageKey = '';
  let gouraud: Profile | null = null;

  function buildControls() {
    const controls = kit.q('controls');
    const tessellation = document.createElement('div');
    const tessellationSlider = () => {
      const spec = { key: 'tessellation', label: 'tessellation', ...TESSELLATION[state.mesh], step: 1, value: state.tessellation, digits: 0 };
      tessellation.replaceChildren(
        slider(spec, (v) => {
          state.tessellation = v;
          changed();
        }).el,
      );
    };
    tessellationSlider();
    const meshes = MESHES.map((m) => ({ value: m, text: MESH_TEXT[m] ?? m }));
    const checks = document.createElement('div');
    checks.className = 'mb-checks';
    for (const [key, text] of [['phong', 'Phong profile for comparison'], ['specular', `specular highlight (k<sub>s</sub> = ${KS})`]] as const) {
      checks.append(
        toggle(key, text, state[key], (v) => {
          state[key] = v;
          changed();
        }).el,
      );
    }
    controls.append(
      select('mesh', 'mesh', meshes, state.mesh, (v) => {
        state.mesh = v as MeshKind;
        state.tessellation = TESSELLATION[state.mesh].start;
        tessellationSlider();
        changed();
      }),
      tessellation,
      checks,
    );
  }

  // The image is rendered again only when the scene changed; the profiles whenever the row did.
  async function frame() {
    const t0 = performance.now();
    const key = JSON.stringify(sceneOf(state, 'gouraud'));
    const trace = (shading: PolygonScene['shading']) => ctx.engine.trace<Profile>(`mach-bands:${shading}`, TRACE.name, profileOf(state, shading));
    const r = await kit.call(
      Promise.all([
        key === imageKey ? null : ctx.engine.render('mach-bands:image', 'polygon-scene', sceneOf(state, 'gouraud'), W, H),
        trace('gouraud'),
        state.phong ? trace('phong') : null,
      ]),
    );
    if (!r) return;
    const [img, gp, pp] = r;
    if (img) {
      image = img.images[0];
      imageKey = key;
    }
    gouraud = gp;
    scale = derivativeScale(pp ? [gp, pp] : [gp]);
    const { intensity, derivative, rules } = profileSeries(gp, pp);
    intensityPlot.set(intensity, rules);
    derivativePlot.set(derivative, rules);
    drawImage(canvas, image, state.row, gp.kinks);
    const ms = performance.now() - t0;
    const jumps = gp.kinks.map((k) => Math.abs(k.jump)).sort((a, b) => a - b);
    const median = jumps.length ? jumps[Math.floor(jumps.length / 2)] : 0;
    kit.status(
      `row ${gp.row} · ${gp.kinks.length} slope jumps along the scanline` +
        (jumps.length ? `, typically ${median.toFixed(4)} per pixel (median)` : '') +
        ` · frame ${ms.toFixed(1)} ms`,
    );
    root.dataset.medianJump = String(median);
    root.dataset.row = String(gp.row);
    root.dataset.kinks = String(gp.kinks.length);
    kit.frame(ms, { ...state });
  }

  /** Re-renders; `report`: the state changed by hand (a restored state is not written back). */
  function changed(report = true) {
    if (report) kit.report({ ...state });
    drawImage(canvas, image, state.row, gouraud?.row === state.row ? gouraud.kinks : []);
    void frame();
  }

  // Dragging on the image moves the scanline; so do ↑/↓ while it has focus (Shift: 10 rows).
  function setRow(row: number) {
    const r = Math.max(0, Math.min(H - 1, Math.round(row)));
    if (r === state.row) return;
    state.row = r;
    changed();
  }
  kit.onDestroy(onDrag(canvas, (ev) => setRow(pointerFraction(canvas, ev).fy * H - 0.5)));
  canvas.addEventListener('keydown', (ev) => {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const d = ev.key === 'ArrowUp' ? -1 : ev.key === 'ArrowDown' ? 1 : 0;
    if (!d) return;
    ev.preventDefault();
    ev.stopPropagation();
    setRow(state.row + d * (ev.shiftKey ? 10 : 1));
  });

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    buildControls();
    changed(false);
  });

  return {
    state: () => ({ ...state }),
    destroy: () => kit.destroy(),
  };
};
