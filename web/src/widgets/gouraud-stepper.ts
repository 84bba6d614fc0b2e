// gouraud-stepper: one triangle on a coarse pixel grid, Gouraud-shaded step by step as slides
// 25–27 compute it. The core rasterizes the triangle and records every term (I4, I5 per scanline,
// I_p per pixel, direct and incremental, the largest deviation so far); this widget only replays
// that record with the stepper transport: it highlights the current scanline, edge points and
// pixel, and fills the slide's formulas in with the recorded numbers. Dragging a vertex or
// changing an intensity asks the core for a new record.

import * as catalog from '../engine/catalog';
import type { Evaluation, Gouraud, GouraudRequest, GouraudVertex } from '../engine/generated/core';
import { onDrag, pointerFraction } from '../ui/canvas';
import { slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import type { MountFn } from '../ui/registry';
import { Stepper } from '../ui/stepper';
import { stepText } from './gouraud-stepper-formulas';
import { CELL, drawGrid, num, stepsOf, type Step } from './gouraud-stepper-view';
import './gouraud-stepper.css';

const TRACE = catalog.trace('gouraud');
const BASE = catalog.defaults<GouraudRequest>(TRACE);
const EVALUATIONS = catalog.options(TRACE, 'evaluation') as Evaluation[];
/** The grid: the pixels of the trace's screen. */
const W = BASE.width;
const H = BASE.height;
/** Vertices snap to quarter pixels, so their coordinates stay short numbers. */
const SNAP = 0.25;

interface State {
  tri: GouraudRequest['tri'];
  evaluation: Evaluation;
  step: number;
}

const DEFAULTS: State = { tri: BASE.tri, evaluation: BASE.evaluation, step: 0 };
const CORE: CoreParams<State> = {
  entry: TRACE.name,
  params: (s): GouraudRequest => ({ ...BASE, tri: s.tri, evaluation: s.evaluation }),
  fields: { tri: 'tri', evaluation: 'evaluation' },
};

/** The widget offers vertices on its grid and intensities its sliders reach; the step is its own. */
function read(link: LinkState, s: State) {
  const inRange = (v: unknown, lo: number, hi: number) => typeof v === 'number' && Number.isFinite(v) && v >= lo && v <= hi;
  const isTri = (t: unknown): t is GouraudVertex[] =>
    Array.isArray(t) && t.length === 3 && t.every((v) => typeof v === 'object' && v !== null && inRange(v.x, 0, W) && inRange(v.y, 0, H) && inRange(v.i, 0, 1));
  const rule = `three vertices {x, y, i} with x in [0, ${W}], y in [0, ${H}], i in [0, 1]`;
  link.read('tri', isTri, (t) => (s.tri = t.map((v) => ({ x: v.x, y: v.y, i: v.i })) as State['tri']), rule);
  link.oneOf('evaluation', EVALUATIONS, (v) => (s.evaluation = v));
  link.integer('step', 0, 10_000, (v) => (s.step = v));
}

const LAYOUT = `<div class="widget-gouraud">
    <div class="gs-figure">
      <canvas class="gs-grid" width="${W * CELL}" height="${H * CELL}" data-role="image" tabindex="0"
        aria-label="pixel grid with the triangle; drag a vertex to move it; when focused, ← → step, ↑ ↓ change scanline, space plays"></canvas>
      <div data-role="transport"></div>
    </div>
    <div class="gs-side">
      <div class="widget-controls" data-role="controls"></div>
      <label class="gs-toggle"><input type="checkbox" data-param="incremental" aria-label="incremental evaluation">
        incremental evaluation</label>
      <div class="gs-hint">I′ = I + ΔI per scanline and per pixel (slide 27) instead of the fractions of slide 26</div>
      <div class="gs-vertices" data-role="vertices"></div>
      <div data-role="chrome"></div>
    </div>
    <div class="gs-math" data-role="math" aria-live="polite"></div>
    <div class="gs-difference" data-role="difference"></div>
  </div>`;

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT);
  const canvas = kit.q<HTMLCanvasElement>('image');
  const incremental = root.querySelector<HTMLInputElement>('input[data-param=incremental]')!;
  let state = structuredClone(DEFAULTS);
  const copy = (): State => structuredClone(state);
  let trace: Gouraud | null = null;
  let steps: Step[] = stepsOf(null);
  let lastTraceMs = 0;

  const stepper = new Stepper({
    onStep: (k) => {
      if (k !== state.step) {
        state.step = k;
        kit.report(copy());
      }
      draw();
    },
    onPlaying: (on) => (root.dataset.playing = String(on)),
  });
  kit.onDestroy(() => stepper.destroy());
  root.dataset.playing = 'false';
  /** The first step of the scanline `d` lines away from the current one (d = ±1). */
  function goLine(d: number) {
    const cur = steps[state.step];
    const lines = trace?.trace?.scanlines.length ?? 0;
    const first = (s: number) => steps.findIndex((x) => x.s === s);
    if (cur.s < 0) return stepper.go(d < 0 && lines ? first(lines - 1) : state.step, true);
    const s = cur.s + d;
    stepper.go(s < 0 ? 0 : s >= lines ? steps.length - 1 : first(s), true);
  }
  const button = (role: string, label: string, text: string, d: number) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'stepper-btn';
    Object.assign(b.dataset, { role });
    b.title = b.ariaLabel = label;
    b.textContent = text;
    b.addEventListener('click', () => goLine(d));
    return b;
  };
  stepper.el.querySelector('[data-role=back]')!.before(button('prev-line', 'previous scanline', '⇡', -1));
  stepper.el.querySelector('[data-role=forward]')!.after(button('next-line', 'next scanline', '⇣', 1));
  kit.q('transport').replaceWith(stepper.el);

  function draw() {
    const t0 = performance.now();
    const cur = steps[Math.min(state.step, steps.length - 1)];
    drawGrid(canvas, W, H, state.tri, trace?.trace ?? null, steps, state.step);
    const sl = cur.s < 0 ? null : trace?.trace?.scanlines[cur.s];
    root.dataset.step = String(state.step);
    root.dataset.steps = String(steps.length);
    root.dataset.scanline = sl ? String(sl.row) : '';
    root.dataset.pixel = sl && cur.p >= 0 ? String(sl.pixels[cur.p].x) : '';
    if (!trace) return;
    const text = stepText(trace, cur, state.evaluation === 'incremental');
    kit.q('math').innerHTML = text.math;
    kit.q('difference').innerHTML = text.difference;
    root.dataset.difference = String(text.worst);
    root.dataset.bound = String(text.bound);
    kit.frame(performance.now() - t0 + lastTraceMs, state);
  }

  /** Asks the core for the record of the current triangle; `report`: the state changed by hand
   * (a restored state is not written back into the URL). */
  async function request(report = true) {
    if (report) kit.report(copy());
    draw();
    const t0 = performance.now();
    const r = await kit.call(ctx.engine.trace<Gouraud>('gouraud-stepper', TRACE.name, CORE.params(state)));
    if (!r) return;
    trace = r;
    lastTraceMs = performance.now() - t0;
    steps = stepsOf(r.trace);
    stepper.setCount(steps.length, state.step);
  }

  // The vertices as number fields: what a drag does, for the keyboard (arrows step a quarter pixel).
  const fields = state.tri.map((_, j) =>
    (['x', 'y'] as const).map((axis) => {
      const input = document.createElement('input');
      Object.assign(input, { type: 'number', min: '0', max: String(axis === 'x' ? W : H), step: String(SNAP) });
      input.dataset.param = `${axis}${j + 1}`;
      input.setAttribute('aria-label', `${axis} of vertex V${j + 1}`);
      input.addEventListener('input', () => {
        const v = Number(input.value);
        if (input.value === '' || !Number.isFinite(v)) return;
        const c = Math.min(Math.max(Math.round(v / SNAP) * SNAP, 0), axis === 'x' ? W : H);
        if (c === state.tri[j][axis]) return;
        state.tri[j][axis] = c;
        request();
      });
      return input;
    }),
  );
  kit.q('vertices').append(
    ...fields.map(([x, y], j) => {
      const span = document.createElement('span');
      span.innerHTML = `V<sub>${j + 1}</sub> `;
      span.append('(', x, ', ', y, ')');
      return span;
    }),
  );
  const showVertices = () =>
    fields.forEach(([x, y], j) => {
      if (document.activeElement !== x) x.value = num(state.tri[j].x);
      if (document.activeElement !== y) y.value = num(state.tri[j].y);
    });

  function buildControls() {
    const sliders = state.tri.map((v, k) =>
      slider({ key: `i${k + 1}`, label: `I<sub>${k + 1}</sub>`, min: 0, max: 1, step: 0.01, value: v.i }, (x) => {
        state.tri[k].i = x;
        request();
      }),
    );
    kit.q('controls').append(...sliders.map((s) => s.el));
    incremental.checked = state.evaluation === 'incremental';
    incremental.addEventListener('change', () => {
      state.evaluation = incremental.checked ? 'incremental' : 'direct';
      request();
    });
    showVertices();
  }

  // Keys belong to the grid only while it has focus; everywhere else they turn the slides.
  canvas.addEventListener('keydown', (ev) => {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const k = stepper.index;
    const keys: Record<string, () => void> = {
      ArrowRight: () => stepper.go(k + 1, true),
      ArrowLeft: () => stepper.go(k - 1, true),
      ArrowDown: () => goLine(1),
      ArrowUp: () => goLine(-1),
      Home: () => stepper.go(0, true),
      End: () => stepper.go(steps.length - 1, true),
      ' ': () => stepper.toggle(),
      Enter: () => stepper.toggle(),
    };
    if (!keys[ev.key]) return;
    ev.preventDefault();
    ev.stopPropagation();
    keys[ev.key]();
  });

  // A vertex under the pointer is dragged; a click on a covered pixel jumps to the step that
  // shades it.
  let dragging = -1;
  const toGrid = (ev: PointerEvent): [number, number] => {
    const { fx, fy } = pointerFraction(canvas, ev);
    return [fx * W, fy * H];
  };
  function press(gx: number, gy: number) {
    const d = state.tri.map((v) => Math.hypot(v.x - gx, v.y - gy));
    const nearest = d.indexOf(Math.min(...d));
    if (d[nearest] < 0.75) {
      dragging = nearest;
      canvas.classList.add('dragging');
      return;
    }
    const s = steps.findIndex((x) => x.p >= 0 && trace?.trace?.scanlines[x.s].row === Math.floor(gy) && trace.trace.scanlines[x.s].pixels[x.p].x === Math.floor(gx));
    if (s >= 0) stepper.go(s, true);
  }
  function move(gx: number, gy: number) {
    const snap = (v: number, hi: number) => Math.min(Math.max(Math.round(v / SNAP) * SNAP, 0), hi);
    const v = state.tri[dragging];
    const [x, y] = [snap(gx, W), snap(gy, H)];
    if (x === v.x && y === v.y) return;
    v.x = x;
    v.y = y;
    showVertices();
    request();
  }
  const release = () => {
    dragging = -1;
    canvas.classList.remove('dragging');
  };
  kit.onDestroy(onDrag(canvas, (ev) => (ev.type === 'pointerdown' ? press(...toGrid(ev)) : dragging >= 0 && move(...toGrid(ev))), release));
  const resize = new ResizeObserver(() => trace && draw());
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
