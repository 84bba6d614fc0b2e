// gather-vs-shoot: gathering (one Gauss–Seidel or Jacobi sweep per step: every patch reads all
// others, one row of the matrix each) against shooting (progressive refinement, one shot per
// step: the patch with the most unshot power sends it to all others, one column), replayed with
// the stepper transport from the steps the core's solvers recorded. After each step the picture
// of B; for shooting the unshot ΔB beside it with the shooter outlined, for gathering the
// converged solution. Below, every solver's error against time on the same system, measured by
// the core, with the shown step ringed.

import * as catalog from '../engine/catalog';
import type { RadiosityProblem, RadiosityView, SolverKind, StepsTrace } from '../engine/generated/core';
import { putImage } from '../ui/canvas';
import { offered, select, slider, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { Plot } from '../ui/plot';
import { AFFINITY, PROBLEM_DEFAULTS, render, SCENE, VIEW_DEFAULTS } from '../ui/radiosity';
import type { MountFn } from '../ui/registry';
import { Stepper } from '../ui/stepper';
import { LAYOUT, METHOD_TEXT, plotSeries, stepText } from './gather-vs-shoot-view';
import { presetControl, presetOf, withPreset, type Preset } from '../ui/radiosity-presets';
import { STEP_PRESETS } from './radiosity-steps-presets';
import './radiosity.css';

const STEPS = catalog.trace('radiosity-steps');
const SIDE = 256;
const METHODS: SolverKind[] = ['gauss-seidel', 'progressive', 'jacobi'];
const SUBDIVIDE = offered(STEPS, 'subdivide', { min: 1, max: 4 });
const MAX_STEP = catalog.range(SCENE, 'step').max;
/** The plot's other runs: stochastic radiosity with fewer rays, the hemicube rows of shooting. */
const PLOT_RAYS = 8000;
const PLOT_RESOLUTION = 32;

interface State {
  method: SolverKind;
  subdivide: number;
  step: number;
  ambient: boolean;
  mesh: boolean;
  matrix: boolean;
}

const DEFAULTS: State = { method: 'progressive', subdivide: 2, step: 3, ambient: false, mesh: true, matrix: true };
const PRESETS = STEP_PRESETS as Preset<State>[];
const problemOf = (s: State, solver: SolverKind = s.method): RadiosityProblem => ({ ...PROBLEM_DEFAULTS, subdivide: s.subdivide, solver });
const viewOf = (s: State): RadiosityView => ({ ...VIEW_DEFAULTS, solve: problemOf(s), step: s.step, ambient: s.ambient, mesh: s.mesh });
const CORE: CoreParams<State> = { entry: SCENE.name, params: viewOf, fields: { 'solve.subdivide': 'subdivide', 'solve.solver': 'method', step: 'step', ambient: 'ambient', mesh: 'mesh' } };

function read(link: LinkState, s: State) {
  link.oneOf('method', METHODS, (v) => (s.method = v));
  link.integer('subdivide', SUBDIVIDE.min, SUBDIVIDE.max, (v) => (s.subdivide = v));
  link.integer('step', 0, MAX_STEP, (v) => (s.step = v));
  link.boolean('ambient', (v) => (s.ambient = v));
  link.boolean('mesh', (v) => (s.mesh = v));
  link.boolean('matrix', (v) => (s.matrix = v));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT(SIDE));
  const plot = new Plot(kit.q('plot'), { x: { label: 'ms', log: true }, y: { label: 'relative error', log: true }, height: 130, legendRows: 2 });
  kit.onDestroy(() => plot.destroy());
  // The slide's own setting is where the widget starts (a link changes it field by field).
  const start = withPreset(DEFAULTS, presetOf(PRESETS, root));
  let state = structuredClone(start);
  let presets: { sync(s: State): void } = { sync: () => {} };
  const snapshot = (): State => structuredClone(state);
  let trace: StepsTrace | null = null;
  let traces: Record<string, StepsTrace> = {};

  const stepper: Stepper = new Stepper({
    onStep: (k) => {
      if (k !== state.step) {
        state.step = k;
        kit.report(snapshot());
      }
      void draw();
    },
    label: (k): string => `${state.method === 'progressive' ? 'shot' : 'sweep'} ${k} / ${stepper.length - 1}`,
    playMs: 350,
  });
  kit.onDestroy(() => stepper.destroy());
  kit.q('transport').replaceWith(stepper.el);

  function redrawPlot() {
    if (kit.destroyed) return;
    presets.sync(state);
    const step = trace?.steps[state.step] ?? null;
    const { series, rules } = plotSeries(traces, trace, step, state.matrix);
    if (series.length) plot.set(series, rules);
    const d = traces.direct;
    const m = trace ? `${(trace.matrix_seconds * 1e3).toFixed(0)} ms for the form-factor matrix` : '';
    kit.q('plot-caption').textContent =
      `error against the direct solution vs. ms, ${state.matrix ? 'from the scene (the matrix included)' : 'after the matrix'}; ` +
      `${m}${d ? `, grey rule: Gaussian elimination` : ''}; white ring: the step shown`;
    root.dataset.curves = JSON.stringify(Object.keys(traces));
  }

  async function draw() {
    if (!trace) return;
    const t0 = performance.now();
    const k = Math.min(state.step, trace.steps.length - 1);
    const view = { ...viewOf(state), step: k };
    const shooting = state.method === 'progressive';
    const second: RadiosityView = shooting ? { ...view, show: 'unshot', ambient: false } : { ...view, step: null, solve: problemOf(state, 'gauss-seidel') };
    const [a, b] = await Promise.all([render(kit, 'gather-vs-shoot', view, SIDE), render(kit, 'gather-vs-shoot:second', second, SIDE)]);
    if (!a || !b) return;
    putImage(kit.q<HTMLCanvasElement>('image'), a.images[0]);
    putImage(kit.q<HTMLCanvasElement>('second'), b.images[0]);
    const s = trace.steps[k];
    kit.q('step').innerHTML = stepText(trace, s);
    kit.q('caption').textContent = `B after ${shooting ? 'shot' : 'sweep'} ${k}${state.ambient && shooting ? ' + ρ·ambient' : ''}`;
    kit.q('second-caption').textContent = shooting ? 'unshot ΔB (the shooter outlined)' : 'the converged solution';
    root.dataset.step = String(k);
    root.dataset.shooter = s.shooter === null ? '' : String(s.shooter);
    root.dataset.stepError = String(s.error);
    redrawPlot();
    const ms = performance.now() - t0;
    kit.status(`${METHOD_TEXT[state.method]} · ${trace.elements} patches · ${trace.iterations} ${shooting ? 'shots' : 'sweeps'} to converge · frame ${ms.toFixed(1)} ms`);
    kit.frame(ms, snapshot());
  }

  /** The trace of the shown method, then the pictures; then every solver for the plot. */
  async function load(report = true) {
    if (report) kit.report(snapshot());
    const t = await kit.call(ctx.engine.trace<StepsTrace>('gather-vs-shoot:steps', STEPS.name, problemOf(state), AFFINITY));
    if (!t) return;
    trace = t;
    stepper.setCount(t.steps.length, state.step);
    void measure();
  }

  let measured = '';
  async function measure() {
    const key = String(state.subdivide);
    if (measured === key) return redrawPlot();
    measured = key;
    traces = {};
    const runs: [string, RadiosityProblem][] = [
      ...(['jacobi', 'gauss-seidel', 'progressive', 'direct', 'hierarchical'] as SolverKind[]).map((s): [string, RadiosityProblem] => [s, problemOf(state, s)]),
      ['progressive-hemicube', { ...problemOf(state, 'progressive'), form_factors: 'hemicube', resolution: PLOT_RESOLUTION }],
      ['stochastic', { ...problemOf(state, 'stochastic'), rays: PLOT_RAYS }],
    ];
    for (const [k, [name, p]] of runs.entries()) {
      // The plot's runs go to another worker than the pictures, one after the other.
      const channel = `gather-vs-shoot:plot:${name}`;
      kit.progress(k, runs.length, channel);
      const t = await kit.call(ctx.engine.trace<StepsTrace>(channel, STEPS.name, p, `${AFFINITY}-plot`));
      if (measured !== key) return;
      // Cancelled or failed: the plot keeps what it has, and the next change measures again.
      if (!t) return void (measured = '');
      traces[name] = t;
      redrawPlot();
    }
    kit.progress(runs.length, runs.length);
  }

  function build() {
    const box = kit.q('controls');
    box.replaceChildren();
    const menu = presetControl(root, PRESETS, DEFAULTS, (p) => {
      state = withPreset(DEFAULTS, p);
      build();
      void load();
    }, ['step']);
    presets = menu;
    box.append(menu.el);
    const method = select('method', 'method', METHODS.map((m) => ({ value: m, text: METHOD_TEXT[m] })), state.method, (v) => {
      state.method = v as SolverKind;
      void load();
    });
    const sub = slider({ key: 'subdivide', label: 'subdivision', ...SUBDIVIDE, step: 1, value: state.subdivide, digits: 0 }, (v) => {
      state.subdivide = v;
      void load();
    });
    const flag = (key: 'ambient' | 'mesh' | 'matrix', label: string, then: () => void) =>
      toggle(key, label, state[key], (v) => {
        state[key] = v;
        kit.report(snapshot());
        then();
      }).el;
    box.append(
      method,
      sub.el,
      flag('ambient', 'shooting: show the unshot light as an ambient term', () => void draw()),
      flag('mesh', 'patch mesh', () => void draw()),
      flag('matrix', 'plot: count the form-factor matrix', redrawPlot),
    );
  }

  startFromLink(kit, start, read, CORE, (restored) => {
    state = restored;
    build();
    void load(false);
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
