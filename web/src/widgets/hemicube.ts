// hemicube: the hemicube of a chosen patch of the Cornell box (Cohen and Greenberg): the core
// renders every other patch onto the five faces with a depth test (the item buffer, in the
// surfaces' colours), each pixel carries its delta form factor (a heat map), and the row F_ij is
// the sum of the delta form factors of the pixels that show patch j. Click a patch in the scene
// to move the hemicube there (the core's pick query); resolution and subdivision are controls.

import * as catalog from '../engine/catalog';
import type { HemicubeRequest, HemicubeStatsView, PickAnswer } from '../engine/generated/core';
import { arrowKeys, pointerFraction, putImage } from '../ui/canvas';
import { offered, select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { AFFINITY, PROBLEM_DEFAULTS, render, VIEW_DEFAULTS } from '../ui/radiosity';
import type { MountFn } from '../ui/registry';
import { LAYOUT, showRow } from './hemicube-view';
import './radiosity.css';

const ENTRY = catalog.scene('hemicube');
const BASE = catalog.defaults<HemicubeRequest>(ENTRY);
const SIDE = 256;
const RESOLUTIONS = [4, 8, 16, 32, 64, 128];
const SUBDIVIDE = offered(ENTRY, 'solve.subdivide', { min: 1, max: 6 });
/** Where a new subdivision looks for its patch when none was clicked: the floor, in front. */
const FLOOR: [number, number] = [0.5, 0.93];

interface State {
  subdivide: number;
  patch: number;
  resolution: number;
}

const DEFAULTS: State = { subdivide: BASE.solve.subdivide, patch: BASE.patch, resolution: BASE.resolution };
const requestOf = (s: State): HemicubeRequest => ({ ...BASE, solve: { ...BASE.solve, subdivide: s.subdivide }, patch: s.patch, resolution: s.resolution });
const CORE: CoreParams<State> = {
  entry: ENTRY.name,
  params: requestOf,
  fields: { 'solve.subdivide': 'subdivide', patch: 'patch', resolution: 'resolution' },
};

function read(link: LinkState, s: State) {
  link.integer('subdivide', SUBDIVIDE.min, SUBDIVIDE.max, (v) => (s.subdivide = v));
  link.oneOf('resolution', RESOLUTIONS, (v) => (s.resolution = v));
  link.raw('patch', (v) => (s.patch = v as number));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT(SIDE));
  const scene = kit.q<HTMLCanvasElement>('scene');
  let state = structuredClone(DEFAULTS);
  const snapshot = (): State => structuredClone(state);
  let at: [number, number] | null = null;
  let setPatchRange = (_max: number, _value: number) => {};

  async function frame(report = true) {
    if (report) kit.report(snapshot());
    const t0 = performance.now();
    const view = { ...VIEW_DEFAULTS, solve: { ...PROBLEM_DEFAULTS, subdivide: state.subdivide }, show: 'reflectance' as const, mesh: true, highlight: state.patch };
    const [pic, cube] = await Promise.all([
      render(kit, 'hemicube:scene', view, SIDE),
      kit.call(ctx.engine.render('hemicube', ENTRY.name, requestOf(state), SIDE, SIDE)),
    ]);
    if (!pic || !cube) return;
    putImage(scene, pic.images[0]);
    putImage(kit.q<HTMLCanvasElement>('items'), cube.images[0]);
    putImage(kit.q<HTMLCanvasElement>('deltas'), cube.images[1]);
    const st = cube.stats as unknown as HemicubeStatsView;
    showRow(kit.q('row'), kit.q('note'), st);
    setPatchRange(st.elements - 1, state.patch);
    root.dataset.rowSum = String(st.row_sum);
    root.dataset.elements = String(st.elements);
    const ms = performance.now() - t0;
    kit.status(`patch ${st.patch} (${st.surface}) · Σ_j F_ij = ${st.row_sum.toFixed(4)} · ${ms.toFixed(1)} ms`);
    kit.frame(ms, snapshot());
  }

  /** The patch under the picture point (fractions of its side), then the new frame. */
  async function pickAt(fx: number, fy: number) {
    const q = { solve: { ...PROBLEM_DEFAULTS, subdivide: state.subdivide }, view: VIEW_DEFAULTS.view, width: SIDE, height: SIDE, x: fx * SIDE, y: fy * SIDE };
    const a = await kit.call(ctx.engine.trace<PickAnswer>('hemicube:pick', 'radiosity-pick', q, AFFINITY));
    if (a?.element === null || a?.element === undefined) return;
    state.patch = a.element;
    await frame();
  }

  scene.addEventListener('click', (ev) => {
    const { fx, fy } = pointerFraction(scene, ev);
    at = [fx, fy];
    void pickAt(fx, fy);
  });
  // The keyboard's way to click: the arrow keys move the picked point by 1/32 of the picture
  // (1/8 with shift) and pick the patch under it.
  kit.onDestroy(
    arrowKeys([scene], 'focus and move the picked point with the arrow keys (shift: larger steps)', (dx, dy, big) => {
      const [fx, fy] = at ?? FLOOR;
      const d = big ? 1 / 8 : 1 / 32;
      const clamp = (v: number) => Math.min(0.999, Math.max(0.001, v));
      at = [clamp(fx + dx * d), clamp(fy + dy * d)];
      void pickAt(...at);
    }),
  );

  function build() {
    const box = kit.q('controls');
    const sub = slider({ key: 'subdivide', label: 'subdivision', ...SUBDIVIDE, step: 1, value: state.subdivide, digits: 0 }, (v) => {
      state.subdivide = v;
      void pickAt(...(at ?? FLOOR));
    });
    const res = select('resolution', 'hemicube', RESOLUTIONS.map((v) => ({ value: String(v), text: `${v} × ${v} top face` })), String(state.resolution), (v) => {
      state.resolution = Number(v);
      void frame();
    });
    const p = slider({ key: 'patch', label: 'patch', min: 0, max: Math.max(state.patch, 20), step: 1, value: state.patch, digits: 0 }, (v) => {
      state.patch = v;
      void frame();
    });
    const input = p.el.querySelector('input')!;
    setPatchRange = (max, value) => {
      input.max = String(max);
      p.set(value);
    };
    box.append(sub.el, res, p.el);
  }

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    build();
    void frame(false);
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
