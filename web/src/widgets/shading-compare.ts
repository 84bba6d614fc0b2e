// shading-compare: one mesh shaded flat, Gouraud and Phong side by side under the same light,
// each with its difference against the exact-normal reference, its RMSE and its render time — all
// from one `shading-compare` request to the core. Below, each method's RMSE against milliseconds
// over the tessellation ladder (the core's shading experiments, timed in the worker), with the
// current tessellation ringed. Drag on any image to put the highlight under the pointer (the
// core's highlight-light query).

import * as catalog from '../engine/catalog';
import { catalog as listing } from '../engine/client';
import type { CompareStats, Curve, MeshKind, Shading, ShadingCompare } from '../engine/generated/core';
import { offered, select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { Plot } from '../ui/plot';
import { dragHighlight, firstLight, polygonScene, type Direction } from '../ui/polygon';
import type { MountFn } from '../ui/registry';
import { buildColumns, buildToggles, curveSeries, layout, showFrame } from './shading-compare-view';
import './shading-compare.css';

const ENTRY = catalog.scene('shading-compare');
const BASE = catalog.defaults<ShadingCompare>(ENTRY);
const METHODS = catalog.options(ENTRY, 'methods') as Shading[];
const experimentName = (m: Shading, mesh: MeshKind) => `shading-${m}-${mesh}`;
/** The methods with an error curve on `mesh` (the reference has none). */
const measured = (mesh: MeshKind) => METHODS.filter((m) => listing.experiments.some((e) => e.name === experimentName(m, mesh)));
const MESH_TEXT: Partial<Record<MeshKind, string>> = { sphere: 'UV sphere', teapot: 'Utah teapot' };

/** The tessellations offered (the core accepts far more; these stay interactive) and the one each
 * mesh starts at: coarse enough for the methods to differ at a glance. */
const TESSELLATION: Partial<Record<MeshKind, { min: number; max: number; start: number }>> = {
  sphere: offered(ENTRY, 'scene.tessellation', { min: 3, max: 48, start: 10 }),
  teapot: offered(ENTRY, 'scene.tessellation', { min: 1, max: 16, start: 4 }),
};
/** The meshes offered: those with a tessellation range here and error curves in the core. */
const MESHES = (catalog.options(ENTRY, 'scene.mesh') as MeshKind[]).filter((mesh) => TESSELLATION[mesh] && measured(mesh).length > 0);
const tessellation = (mesh: MeshKind) => TESSELLATION[mesh]!;

interface State {
  mesh: MeshKind;
  tessellation: number;
  methods: Shading[];
  light: Direction;
}

const DEFAULTS: State = { mesh: 'sphere', tessellation: tessellation('sphere').start, methods: BASE.methods, light: firstLight(BASE.scene) };
/** Side of each image at full resolution, and while dragging when a full frame is too slow. */
const FULL = 256;
const PREVIEW = 128;
/** A full frame slower than this (core time) makes dragging use the preview resolution. */
const BUDGET_MS = 25;

const sceneOf = (s: State) => polygonScene(BASE.scene, { mesh: s.mesh, tessellation: s.tessellation, light: s.light });
const CORE: CoreParams<State> = {
  entry: ENTRY.name,
  params: (s): ShadingCompare => ({ ...BASE, scene: sceneOf(s), methods: s.methods }),
  fields: { 'scene.mesh': 'mesh', 'scene.tessellation': 'tessellation', 'scene.illumination': 'light', methods: 'methods' },
};

/** What the widget checks itself: the meshes and tessellations it offers; a list of known methods
 * is put in their usual order. The rest is the core's to check. */
function read(link: LinkState, s: State) {
  link.oneOf('mesh', MESHES, (v) => {
    s.mesh = v;
    s.tessellation = tessellation(v).start;
  });
  const t = tessellation(s.mesh);
  link.integer('tessellation', t.min, t.max, (v) => (s.tessellation = v), `for the ${s.mesh}`);
  link.raw('methods', (m) => {
    const known = Array.isArray(m) && m.every((x) => METHODS.includes(x));
    s.methods = known ? METHODS.filter((x) => m.includes(x)) : (m as Shading[]);
  });
  link.raw('light', (v) => (s.light = v as Direction));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, layout(BASE.gain, FULL));
  const grid = kit.q('grid');
  const controls = kit.q('controls');
  const caption = kit.q('plot-caption');
  const plot = new Plot(kit.q('plot'), { x: { label: 'ms', log: true }, y: { label: 'RMSE', log: true }, height: 132, legendRows: 2 });
  kit.onDestroy(() => plot.destroy());
  let state = structuredClone(DEFAULTS);
  const snapshot = (): State => structuredClone(state);

  // One column per method shown; dragging on any image moves the highlight.
  let detachDrag = () => {};
  kit.onDestroy(() => detachDrag());
  function columns() {
    detachDrag();
    const canvases = buildColumns(grid, state.methods);
    detachDrag = dragHighlight(
      kit,
      canvases,
      () => sceneOf(state),
      FULL,
      (light, held) => {
        state.light = light;
        dragging = held;
        changed();
      },
      () => {
        dragging = false;
        // The drag may have asked for previews: finish with a full frame; then measure the
        // curves. (Judged by the last frame asked for, not the last shown: a preview still on
        // its way when the drag ends would otherwise be the frame that stays.)
        if (askedSide !== FULL) changed();
        else scheduleExperiment();
      },
    );
  }

  let tessellationEl: HTMLElement | null = null;
  function tessellationSlider() {
    const t = tessellation(state.mesh);
    const unit = catalog.experiment(experimentName('flat', state.mesh)).knob.replace(/^tessellation \((.*)\)$/, '$1');
    const spec = { key: 'tessellation', label: `tessellation <small>(${unit})</small>`, min: t.min, max: t.max, step: 1, value: state.tessellation, digits: 0 };
    const s = slider(spec, (v) => {
      state.tessellation = v;
      changed();
    });
    if (tessellationEl) tessellationEl.replaceWith(s.el);
    else controls.append(s.el);
    tessellationEl = s.el;
  }

  function buildControls() {
    const syncToggles = buildToggles(kit.q('methods'), METHODS, (m) => {
      const on = state.methods.includes(m);
      if (on && state.methods.length === 1) return; // keep one
      state.methods = METHODS.filter((x) => (x === m ? !on : state.methods.includes(x)));
      syncToggles(state.methods);
      columns();
      changed();
    });
    syncToggles(state.methods);
    const meshes = MESHES.map((m) => ({ value: m, text: MESH_TEXT[m] ?? m }));
    controls.append(
      select('mesh', 'mesh', meshes, state.mesh, (v) => {
        state.mesh = v as MeshKind;
        state.tessellation = tessellation(state.mesh).start;
        curves = {};
        tessellationSlider();
        changed();
      }),
    );
    tessellationSlider();
  }

  // Frames: while dragging, if a full frame has proved too slow, previews at a quarter of the
  // pixels, and the full frame when the drag ends.
  let dragging = false;
  /** The side of the last frame asked for (a newer request drops the older ones' replies). */
  let askedSide = 0;
  let fullFrames = 0;
  let fullCoreMs = 0;
  async function frame(side: number) {
    const t0 = performance.now();
    const r = await kit.call(ctx.engine.render('shading-compare', ENTRY.name, CORE.params(state), side, side));
    if (!r) return;
    // The first frame pays for the engine's warm-up; it does not say how fast frames are.
    if (side === FULL && fullFrames++ > 0) fullCoreMs = r.coreMs;
    const st = r.stats as unknown as CompareStats;
    showFrame(grid, st, r.images);
    const ms = performance.now() - t0;
    kit.status(
      `${st.triangles.toLocaleString('en')} triangles · ${side}² px${side === FULL ? '' : ' preview'} · ` +
        `exact ${st.reference_ms.toFixed(1)} ms · frame ${ms.toFixed(1)} ms (core ${r.coreMs.toFixed(1)})`,
    );
    root.dataset.stats = JSON.stringify(st);
    root.dataset.side = String(side);
    kit.frame(ms, snapshot());
  }

  /** Renders the new state; `report`: a change worth sharing (not the state a link restored). */
  function changed(report = true) {
    if (report) kit.report(snapshot());
    askedSide = dragging && fullCoreMs > BUDGET_MS ? PREVIEW : FULL;
    void frame(askedSide);
    // Measuring occupies the engine for a while: not in the middle of a drag.
    if (dragging) cancelMeasure();
    else scheduleExperiment();
  }

  // The curves depend on the mesh, its tessellation (which joins the ladder) and the light:
  // re-measured once the user pauses, each method on its own channel.
  let curves: Partial<Record<Shading, Curve>> = {};
  let measuring = 0;
  let cancelMeasure = () => {};
  function redrawPlot() {
    if (kit.destroyed) return;
    const t = state.tessellation;
    const { series, counts, marked } = curveSeries(curves, METHODS, t);
    if (series.length) plot.set(series);
    root.dataset.curves = JSON.stringify(counts);
    root.dataset.curveMarked = JSON.stringify(marked);
    const first = METHODS.map((m) => curves[m]).find((c) => c !== undefined);
    caption.textContent = !first
      ? 'measuring RMSE against run time…'
      : `RMSE against ms over the ${first.knob.replace(/^tessellation \((.*)\)$/, '$1')} ladder; ` +
        `ringed: now ${t}${measuring ? ' · re-measuring…' : ''}`;
    caption.title = first?.reference ?? '';
  }
  function scheduleExperiment() {
    redrawPlot();
    cancelMeasure();
    cancelMeasure = kit.later(
      () => {
        const { mesh } = state;
        const scene = sceneOf(state);
        for (const m of measured(mesh)) {
          measuring++;
          void kit.call(ctx.engine.experiment(`shading-compare:${m}`, experimentName(m, mesh), scene)).then((c) => {
            measuring--;
            if (c && mesh === state.mesh) curves[m] = c;
            redrawPlot();
          });
        }
      },
      Object.keys(curves).length ? 600 : 50,
    );
  }

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    buildControls();
    columns();
    changed(false);
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
