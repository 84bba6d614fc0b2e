// grid-traversal (slides 66–69): a ray stepped cell by cell through a regular grid as the core's
// `grid-traversal` trace records it — per cell the potential exit faces, each s_k with its
// numbers, the smallest one, tMax/tDelta, and the trial exit plane with its nine sectors. A 2D
// grid (one layer, u_z = 0) or a 3D one; the edge cases the core offers; drag on the grid to
// move the ray (the dot is its origin, the arrow its direction). The stepper replays the cells.

import * as catalog from '../engine/catalog';
import type { GridCase, GridTraversal, GridTraversalRequest } from '../engine/generated/core';
import { onDrag, pointerLocal } from '../ui/canvas';
import { offered, select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import type { MountFn } from '../ui/registry';
import { Stepper } from '../ui/stepper';
import { draw3d } from './grid-traversal-3d';
import { stepHtml } from './grid-traversal-formulas';
import { draw2d, frameOf, handleTip } from './grid-traversal-view';
import './grid-traversal.css';

const TRACE = catalog.trace('grid-traversal');
const BASE = catalog.defaults<GridTraversalRequest>(TRACE);
const CASES = catalog.options(TRACE, 'case') as GridCase[];
const CASE_TEXT: Record<GridCase, string> = {
  custom: 'your ray (drag on the grid)',
  'zero-component': 'a zero direction component',
  'on-boundary': 'start on a cell boundary',
  outside: 'start outside the grid',
  corner: 'through the corners',
  'corner-sectors': 'trial plane: corner sectors (3D)',
};
/** The widget's two grids: the trace's default (one layer: the 2D grid of the slides) and a
 * small 3D one. */
const GRIDS = { '2d': BASE.dims, '3d': [6, 5, 4] as [number, number, number] };
type Mode = keyof typeof GRIDS;
const UZ = offered(TRACE, 'direction', { min: -1, max: 1 });

interface State {
  mode: Mode;
  case: GridCase;
  origin: [number, number, number];
  direction: [number, number, number];
  step: number;
}

const DEFAULTS: State = { mode: '2d', case: BASE.case, origin: BASE.origin, direction: BASE.direction, step: 0 };
const CORE: CoreParams<State> = {
  entry: TRACE.name,
  params: (s): GridTraversalRequest => ({ case: s.case, dims: GRIDS[s.mode], origin: s.origin, direction: s.direction }),
  fields: { case: 'case', origin: 'origin', direction: 'direction' },
};

function read(link: LinkState, s: State) {
  link.oneOf('mode', Object.keys(GRIDS) as Mode[], (v) => (s.mode = v));
  link.raw('case', (v) => (s.case = v as GridCase));
  link.raw('origin', (v) => (s.origin = v as State['origin']));
  link.raw('direction', (v) => (s.direction = v as State['direction']));
  link.integer('step', 0, 1000, (v) => (s.step = v));
}

const LAYOUT = `<div class="gt">
    <div class="gt-views">
      <canvas class="gt-grid" data-role="image" tabindex="0"
        aria-label="the grid seen along z with the ray; drag the dot to move the origin, elsewhere to aim; ← → step when focused"></canvas>
      <canvas class="gt-3d" data-role="view3d" aria-label="the grid in 3D with the current cell and the trial exit plane's sectors"></canvas>
    </div>
    <div data-role="transport"></div>
    <div class="widget-controls" data-role="controls"></div>
    <div data-role="chrome"></div>
    <div class="gt-math" data-role="math" aria-live="polite"></div>
  </div>`;

const round = (v: number, q: number) => Math.round(v / q) * q;

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT);
  const canvas = kit.q<HTMLCanvasElement>('image');
  const view3d = kit.q<HTMLCanvasElement>('view3d');
  let state = structuredClone(DEFAULTS);
  const copy = (): State => structuredClone(state);
  let trace: GridTraversal | null = null;
  let traceMs = 0;
  let uz: ReturnType<typeof slider> | null = null;

  const stepper = new Stepper({
    onStep: (k) => {
      if (k !== state.step) {
        state.step = k;
        kit.report(copy());
      }
      draw();
    },
    label: (k) => (trace?.steps[k] ? `cell (${trace.steps[k].cell.join(', ')}) · ${k + 1} / ${trace.steps.length}` : 'no cells'),
    playMs: 600,
  });
  kit.onDestroy(() => stepper.destroy());
  kit.q('transport').replaceWith(stepper.el);

  function draw() {
    if (!trace) return;
    const t0 = performance.now();
    const k = Math.min(state.step, Math.max(0, trace.steps.length - 1));
    draw2d(canvas, trace, k);
    draw3d(view3d, trace, k);
    kit.q('math').innerHTML = stepHtml(trace, k);
    const s = trace.steps[k];
    Object.assign(root.dataset, {
      step: String(k),
      steps: String(trace.steps.length),
      cell: s ? s.cell.join(',') : '',
      t: s ? `${s.t_in},${s.t_out}` : '',
      exit: s ? s.exit.join(',') : '',
      sector: s?.trial ? String(s.trial.sector) : '',
      agree: String(trace.agree),
      ray: JSON.stringify([trace.origin, trace.direction]),
    });
    kit.frame(performance.now() - t0 + traceMs, state);
  }

  async function request(report = true) {
    if (report) kit.report(copy());
    const t0 = performance.now();
    const r = await kit.call(ctx.engine.trace<GridTraversal>('grid-traversal', TRACE.name, CORE.params(state)));
    if (!r) return;
    trace = r;
    traceMs = performance.now() - t0;
    uz?.set(r.direction[2]); // a case's ray shows its own u_z
    kit.status(
      r.steps.length
        ? `${r.steps.length} cells from t = ${r.enter?.toFixed(3)} to ${r.leave?.toFixed(3)} · trial plane: ${r.extra_calculations} extra calculations` +
            `${r.agree ? ', same exits as the smallest s_k everywhere' : ' — differs from the smallest s_k!'}`
        : 'the ray misses the grid',
    );
    stepper.setCount(Math.max(1, r.steps.length), state.step);
  }

  /** From a case's ray to the user's own: the trace's ray becomes the custom one. */
  function customise() {
    if (state.case === 'custom' || !trace) return;
    state.case = 'custom';
    state.origin = [...trace.origin] as State['origin'];
    state.direction = [...trace.direction] as State['direction'];
    (kit.q('controls').querySelector('select[data-param=case]') as HTMLSelectElement).value = 'custom';
  }

  function buildControls() {
    const controls = kit.q('controls');
    const modeSel = select('mode', 'grid', [{ value: '2d', text: '2D (one layer, u_z = 0)' }, { value: '3d', text: '3D (6 × 5 × 4)' }], state.mode, (v) => {
      state.mode = v as Mode;
      state.case = v === '3d' ? 'corner-sectors' : BASE.case;
      [state.origin, state.direction] = [[...BASE.origin], [...BASE.direction]] as [State['origin'], State['direction']];
      (controls.querySelector('select[data-param=case]') as HTMLSelectElement).value = state.case;
      state.step = 0;
      showUz();
      void request();
    });
    const caseSel = select('case', 'case', CASES.map((c) => ({ value: c, text: CASE_TEXT[c] ?? c })), state.case, (v) => {
      state.case = v as GridCase;
      state.step = 0;
      void request();
    });
    uz = slider({ key: 'uz', label: 'u<sub>z</sub>', min: UZ.min, max: UZ.max, step: 0.05, value: state.direction[2] }, (v) => {
      customise();
      state.direction[2] = v;
      void request();
    });
    controls.append(modeSel, caseSel, uz.el);
    showUz();
  }
  const showUz = () => uz && (uz.el.hidden = state.mode !== '3d');

  // Dragging: near the origin dot moves the origin, anywhere else aims the ray there (x, y).
  let moving: 'origin' | 'aim' | null = null;
  const toGrid = (ev: PointerEvent) => {
    const { x, y } = pointerLocal(canvas, ev);
    return frameOf(canvas, GRIDS[state.mode]).toGrid(x, y);
  };
  kit.onDestroy(
    onDrag(
      canvas,
      (ev) => {
        if (!trace) return;
        const [x, y] = toGrid(ev);
        if (ev.type === 'pointerdown') {
          const [o, tip] = [trace.origin, handleTip(trace)];
          moving = Math.hypot(x - o[0], y - o[1]) < 0.45 && Math.hypot(x - tip[0], y - tip[1]) > 0.3 ? 'origin' : 'aim';
        }
        customise();
        if (moving === 'origin') state.origin = [round(x, 0.05), round(y, 0.05), state.origin[2]];
        else {
          const d: [number, number] = [round(x - state.origin[0], 0.01), round(y - state.origin[1], 0.01)];
          if (d[0] === 0 && d[1] === 0 && state.direction[2] === 0) return;
          state.direction = [d[0], d[1], state.direction[2]];
        }
        void request();
      },
      () => (moving = null),
    ),
  );
  canvas.addEventListener('keydown', (ev) => {
    const keys: Record<string, () => void> = {
      ArrowRight: () => stepper.go(stepper.index + 1, true),
      ArrowLeft: () => stepper.go(stepper.index - 1, true),
      Home: () => stepper.go(0, true),
      End: () => stepper.go(stepper.length - 1, true),
      ' ': () => stepper.toggle(),
    };
    if (ev.altKey || ev.ctrlKey || ev.metaKey || !keys[ev.key]) return;
    ev.preventDefault();
    ev.stopPropagation();
    keys[ev.key]();
  });
  const resize = new ResizeObserver(() => draw());
  resize.observe(canvas);
  kit.onDestroy(() => resize.disconnect());

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    buildControls();
    void request(false);
  });

  return {
    state: copy,
    destroy: () => kit.destroy(),
  };
};
