// radiosity-matrix: the radiosity equation of a small scene as the matrix of the slides,
// (I − ρF) B = E, for one colour channel: the core draws the matrix (ones on the diagonal,
// −ρ_i F_ij off it, the selected row and column lighter), solves it, and reports ρ, E, B and the
// entries; the selected row's equation is filled in with those numbers and its patch outlined in
// the scene. Click a cell, or use the sliders, to select a row and a column.

import * as catalog from '../engine/catalog';
import type { MatrixRequest, MatrixStats, RadiosityScene } from '../engine/generated/core';
import { arrowKeys, pointerFraction, putImage } from '../ui/canvas';
import { select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { PROBLEM_DEFAULTS, render, VIEW_DEFAULTS } from '../ui/radiosity';
import type { MountFn } from '../ui/registry';
import { LAYOUT, showEquation, showTable } from './radiosity-matrix-view';
import { presetControl, presetOf, withPreset, type Preset } from '../ui/radiosity-presets';
import { MATRIX_PRESETS } from './radiosity-steps-presets';
import './radiosity.css';

const ENTRY = catalog.scene('radiosity-matrix');
const BASE = catalog.defaults<MatrixRequest>(ENTRY);
const SIDE = 336;
const SCENE_SIDE = 224;
/** The small scenes offered, as (scene, blocks, subdivision). */
const SCENES: { key: string; text: string; scene: RadiosityScene; blocks: boolean; subdivide: number }[] = [
  { key: 'cornell', text: 'Cornell box, 21 patches', scene: 'cornell', blocks: true, subdivide: 1 },
  { key: 'empty', text: 'Cornell box without blocks, 11 patches', scene: 'cornell', blocks: false, subdivide: 1 },
  { key: 'furnace', text: 'furnace, 6 patches', scene: 'furnace', blocks: true, subdivide: 1 },
  { key: 'cornell-2', text: 'Cornell box 2×2, 84 patches', scene: 'cornell', blocks: true, subdivide: 2 },
];
const CHANNELS = ['red', 'green', 'blue'];

interface State {
  scene: string;
  channel: number;
  row: number;
  column: number;
}

const DEFAULTS: State = { scene: 'cornell', channel: BASE.channel, row: BASE.row, column: BASE.column };
const PRESETS = MATRIX_PRESETS as Preset<State>[];
const sceneOf = (s: State) => SCENES.find((x) => x.key === s.scene) ?? SCENES[0];
const problemOf = (s: State) => {
  const c = sceneOf(s);
  return { ...BASE.solve, scene: c.scene, blocks: c.blocks, subdivide: c.subdivide };
};
const requestOf = (s: State): MatrixRequest => ({ ...BASE, solve: problemOf(s), channel: s.channel, row: s.row, column: s.column });
const CORE: CoreParams<State> = { entry: ENTRY.name, params: requestOf, fields: { row: 'row', column: 'column', channel: 'channel' } };

function read(link: LinkState, s: State) {
  link.oneOf(
    'scene',
    SCENES.map((x) => x.key),
    (v) => (s.scene = v),
  );
  for (const k of ['channel', 'row', 'column'] as const) link.raw(k, (v) => (s[k] = v as number));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT(SIDE, SCENE_SIDE));
  const matrix = kit.q<HTMLCanvasElement>('matrix');
  // The slide's own setting is where the widget starts (a link changes it field by field).
  const start = withPreset(DEFAULTS, presetOf(PRESETS, root));
  let state = structuredClone(start);
  let presets: { sync(s: State): void } = { sync: () => {} };
  const snapshot = (): State => structuredClone(state);
  let n = 0;
  const sliders: Record<'row' | 'column', { input: HTMLInputElement; set(v: number): void }> = {} as never;

  async function frame(report = true) {
    if (report) kit.report(snapshot());
    presets.sync(state);
    const t0 = performance.now();
    const view = { ...VIEW_DEFAULTS, solve: { ...PROBLEM_DEFAULTS, ...problemOf(state) }, show: 'reflectance' as const, mesh: true, highlight: state.row };
    const [r, pic] = await Promise.all([kit.call(ctx.engine.render('radiosity-matrix', ENTRY.name, requestOf(state), SIDE, SIDE)), render(kit, 'radiosity-matrix:scene', view, SCENE_SIDE)]);
    if (!r || !pic) return;
    putImage(matrix, r.images[0]);
    putImage(kit.q<HTMLCanvasElement>('scene'), pic.images[0]);
    const m = r.stats as unknown as MatrixStats;
    n = m.n;
    for (const k of ['row', 'column'] as const) {
      sliders[k].input.max = String(n - 1);
      sliders[k].set(state[k]);
    }
    showEquation(kit.q('equation'), m);
    showTable(kit.q('table'), m);
    kit.q('matrix-caption').textContent = `I − ρF, ${m.n} × ${m.n}, ${CHANNELS[m.channel]} channel: click a cell`;
    root.dataset.n = String(m.n);
    root.dataset.lhs = String(m.lhs);
    root.dataset.e = String(m.e[m.row]);
    const ms = performance.now() - t0;
    kit.status(`${m.n} patches · row ${m.row} (${m.names[m.row]}), column ${m.column} (${m.names[m.column]}) · ${ms.toFixed(1)} ms`);
    kit.frame(ms, snapshot());
  }

  matrix.addEventListener('click', (ev) => {
    if (!n) return;
    const { fx, fy } = pointerFraction(matrix, ev);
    // The picture's cells are equal: the pointer names a cell, row from y, column from x.
    state.row = Math.min(n - 1, Math.max(0, Math.floor(fy * n)));
    state.column = Math.min(n - 1, Math.max(0, Math.floor(fx * n)));
    void frame();
  });
  // The keyboard's way to click: the arrow keys move the picked cell (4 cells with shift).
  kit.onDestroy(
    arrowKeys([matrix], 'focus and move the picked cell with the arrow keys (shift: larger steps)', (dx, dy, big) => {
      if (!n) return;
      const d = big ? 4 : 1;
      state.row = Math.min(n - 1, Math.max(0, state.row + dy * d));
      state.column = Math.min(n - 1, Math.max(0, state.column + dx * d));
      void frame();
    }),
  );

  function build() {
    const box = kit.q('controls');
    box.replaceChildren();
    const menu = presetControl(root, PRESETS, DEFAULTS, (p) => {
      state = withPreset(DEFAULTS, p);
      build();
      void frame();
    }, ['row', 'column']);
    presets = menu;
    box.append(menu.el);
    const sceneSel = select('scene', 'scene', SCENES.map((x) => ({ value: x.key, text: x.text })), state.scene, (v) => {
      state.scene = v;
      // A smaller scene may not have the selected patches.
      state.row = Math.min(state.row, 5);
      state.column = Math.min(state.column, 5);
      void frame();
    });
    const channel = select('channel', 'channel', CHANNELS.map((c, k) => ({ value: String(k), text: c })), String(state.channel), (v) => {
      state.channel = Number(v);
      void frame();
    });
    box.append(sceneSel, channel);
    for (const k of ['row', 'column'] as const) {
      const s = slider({ key: k, label: k === 'row' ? 'row i' : 'column j', min: 0, max: Math.max(20, state[k]), step: 1, value: state[k], digits: 0 }, (v) => {
        state[k] = v;
        void frame();
      });
      sliders[k] = { input: s.el.querySelector('input')!, set: s.set };
      box.append(s.el);
    }
  }

  startFromLink(kit, start, read, CORE, (restored) => {
    state = restored;
    build();
    void frame(false);
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
