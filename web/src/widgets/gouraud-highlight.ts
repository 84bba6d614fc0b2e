// gouraud-highlight: a low-poly sphere or cylinder with a sharp highlight (high n_s) under a light
// that moves, Gouraud beside Phong. Gouraud can be no brighter than its brightest vertex, so the
// highlight vanishes while it crosses a polygon and blows up over all neighbours when it passes a
// vertex; Phong keeps it. The peak intensities (of each method and of the exact-normal surface)
// come from the core's `shading-compare` stats and are also plotted over time. The light is the
// core's answer to "put the highlight at this pixel" (highlight-light): the animation moves the
// pixel along a path across the image, dragging puts it under the pointer.

import * as catalog from '../engine/catalog';
import type { CompareStats, MeshKind, ShadingCompare } from '../engine/generated/core';
import { offered, select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { Plot } from '../ui/plot';
import { dragHighlight, firstLight, highlightAt, polygonScene, type Direction } from '../ui/polygon';
import type { MountFn } from '../ui/registry';
import { historySeries, layout, METHODS, showFrame, showPlaying, type Peaks } from './gouraud-highlight-view';
import './gouraud-highlight.css';

const ENTRY = catalog.scene('shading-compare');
const BASE = catalog.defaults<ShadingCompare>(ENTRY);
/** The meshes offered: the two whose highlight can fall between vertices. */
const MESHES = (catalog.options(ENTRY, 'scene.mesh') as MeshKind[]).filter((m) => m === 'sphere' || m === 'cylinder');
/** Ranges offered: low-poly meshes, exponents up to very sharp highlights. */
const TESSELLATION = offered(ENTRY, 'scene.tessellation', { min: 3, max: 24 });
const NS = offered(ENTRY, 'scene.illumination.material.ns', { min: 1, max: 1000 });
/** A dim diffuse term under a bright specular one, so that the highlight is what the eye sees. */
const MATERIAL = { kd: 0.45, ks: 0.5 };
const SIDE = 256;
/** Radians of the path per second, and frames of peak history plotted. */
const SPEED = 0.55;
const HISTORY = 240;

interface State {
  mesh: MeshKind;
  tessellation: number;
  ns: number;
  light: Direction;
  playing: boolean;
}

const DEFAULTS: State = { mesh: 'sphere', tessellation: 8, ns: 150, light: firstLight(BASE.scene), playing: true };

const sceneOf = (s: State) =>
  polygonScene(BASE.scene, { mesh: s.mesh, tessellation: s.tessellation, light: s.light, material: { ...MATERIAL, ns: s.ns } });
const CORE: CoreParams<State> = {
  entry: ENTRY.name,
  params: (s): ShadingCompare => ({ ...BASE, scene: sceneOf(s), methods: METHODS }),
  fields: { 'scene.mesh': 'mesh', 'scene.tessellation': 'tessellation', 'scene.illumination.material': 'ns', 'scene.illumination': 'light' },
};

function read(link: LinkState, s: State) {
  link.oneOf('mesh', MESHES, (v) => (s.mesh = v));
  link.integer('tessellation', TESSELLATION.min, TESSELLATION.max, (v) => (s.tessellation = v));
  link.integer('ns', NS.min, NS.max, (v) => (s.ns = v));
  link.raw('light', (v) => (s.light = v as Direction));
  link.boolean('playing', (v) => (s.playing = v));
}

/** Where the animated highlight is at `phase` (radians), in fractions of the image: it sweeps left
 * and right across the front, and drifts slowly up and down over the rings of vertices and the
 * bands between them — where Gouraud catches the highlight at each vertex it passes, and where it
 * loses it. (The cylinder's highlight is a vertical line: only the sweep matters.) */
const pathAt = (phase: number) => ({ fx: 0.5 + 0.26 * Math.sin(phase), fy: 0.5 + 0.12 * Math.cos(0.29 * phase) });

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, layout(SIDE, DEFAULTS.playing));
  const play = root.querySelector<HTMLButtonElement>('[data-param=playing]')!;
  const canvases = [...root.querySelectorAll<HTMLCanvasElement>('canvas[data-role=image]')];
  const plot = new Plot(kit.q('history'), {
    x: { label: 'frame', range: [0, HISTORY - 1] },
    y: { label: 'peak', range: (_, max) => [0, Math.max(1, max)] },
    height: 124,
  });
  kit.onDestroy(() => plot.destroy());
  let state = structuredClone(DEFAULTS);
  const snapshot = (): State => structuredClone(state);
  let ready = false;

  const setPlaying = (on: boolean) => {
    state.playing = on;
    showPlaying(play, on);
  };
  setPlaying(state.playing);
  play.addEventListener('click', () => {
    if (!ready) return;
    setPlaying(!state.playing);
    lastTick = performance.now();
    kit.report(snapshot());
    if (!state.playing) void request();
  });

  function buildControls() {
    const meshes = MESHES.map((m) => ({ value: m, text: m === 'sphere' ? 'UV sphere' : m }));
    const integer = (key: 'tessellation' | 'ns', label: string, r: { min: number; max: number }) =>
      slider({ key, label, ...r, step: 1, value: state[key], digits: 0 }, (v) => {
        state[key] = v;
        changed();
      }).el;
    kit.q('controls').append(
      select('mesh', 'mesh', meshes, state.mesh, (v) => {
        state.mesh = v as MeshKind;
        changed();
      }),
      integer('tessellation', 'tessellation', TESSELLATION),
      integer('ns', 'exponent n<sub>s</sub>', NS),
    );
  }

  // Peaks over the last frames: Gouraud jumps as the highlight meets and leaves vertices.
  const history: Peaks[] = [];
  async function frame() {
    const t0 = performance.now();
    const r = await kit.call(ctx.engine.render('gouraud-highlight', ENTRY.name, CORE.params(state), SIDE, SIDE));
    if (!r) return;
    const st = r.stats as unknown as CompareStats;
    const peaks = showFrame(root, st, r.images);
    history.push(peaks);
    if (history.length > HISTORY) history.shift();
    plot.set(historySeries(history, HISTORY));
    root.dataset.peaks = JSON.stringify(peaks);
    const ms = performance.now() - t0;
    kit.status(`${st.triangles} triangles · ${SIDE}×${SIDE} px · frame ${ms.toFixed(1)} ms (core ${r.coreMs.toFixed(1)} ms)`);
    kit.frame(ms, snapshot());
  }

  // One request in flight at a time: while playing, the next frame is asked for as soon as the
  // previous one has landed, with the highlight where the animation has got to by then.
  let inFlight = false;
  let again = false;
  async function request() {
    if (inFlight) {
      again = true;
      return;
    }
    inFlight = true;
    try {
      if (state.playing) {
        const { fx, fy } = pathAt(phase);
        const light = await highlightAt(kit, 'gouraud-highlight:path', sceneOf(state), SIDE, fx, fy);
        if (light && state.playing) state.light = light;
      }
      await frame();
    } finally {
      inFlight = false;
      if (again && !kit.destroyed) {
        again = false;
        void request();
      }
    }
  }

  function changed() {
    kit.report(snapshot());
    void request();
  }

  // The animation clock: advances the path while playing; frames follow as the engine keeps up.
  let phase = 0;
  let lastTick = performance.now();
  let raf = 0;
  const tick = (now: number) => {
    raf = requestAnimationFrame(tick);
    const dt = Math.min(0.1, Math.max(0, (now - lastTick) / 1000));
    lastTick = now;
    if (!ready || !state.playing) return;
    phase += dt * SPEED;
    if (!inFlight) void request();
  };
  raf = requestAnimationFrame(tick);
  kit.onDestroy(() => cancelAnimationFrame(raf));

  // Dragging places the highlight (and stops the animation there).
  kit.onDestroy(
    dragHighlight(kit, canvases, () => sceneOf(state), SIDE, (light) => {
      if (!ready) return;
      if (state.playing) setPlaying(false);
      state.light = light;
      changed();
    }),
  );

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    setPlaying(state.playing);
    buildControls();
    ready = true;
    void request();
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
