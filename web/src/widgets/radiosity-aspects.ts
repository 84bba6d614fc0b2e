// radiosity-aspects: two refinements of "Radiosity Aspects (2)". Hierarchical radiosity (the
// core's Hanrahan–Salzman–Aupperle links, refined by a form-factor oracle ε): its leaves as the
// mesh of the picture and one surface's links drawn over it. Stochastic radiosity (random rays,
// no form factors): the picture at a number of rays per iteration, a new set of rays on request,
// and its noise against run time over the core's experiment, measured in the worker.

import * as catalog from '../engine/catalog';
import type { Curve, LinksAnswer, LinksRequest, RadiosityView } from '../engine/generated/core';
import { putImage } from '../ui/canvas';
import { offered, select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { Plot } from '../ui/plot';
import { AFFINITY, button, PROBLEM_DEFAULTS, render, solve, summaryText, VIEW_DEFAULTS } from '../ui/radiosity';
import type { MountFn } from '../ui/registry';
import { drawLinks, LAYOUT, linksText } from './radiosity-aspects-view';
import './radiosity.css';

const LINKS = catalog.trace('radiosity-links');
const BASE = catalog.defaults<LinksRequest>(LINKS);
const NOISE = catalog.experiment('radiosity-stochastic-rays-cornell-s2');
const SIDE = 288;
const EPSILON = offered(LINKS, 'solve.epsilon', { min: 0.005, max: 0.2 });
/** The stochastic picture's subdivision (the curve is the experiment's, at 2 × 2). */
const STOCHASTIC_SUBDIVIDE = 4;

interface State {
  epsilon: number;
  receiver: string;
  rays: number;
  seed: number;
}

const DEFAULTS: State = { epsilon: BASE.solve.epsilon, receiver: BASE.receiver, rays: NOISE.settings[0], seed: BASE.solve.seed };
const linksOf = (s: State): LinksRequest => ({ ...BASE, solve: { ...BASE.solve, epsilon: s.epsilon }, receiver: s.receiver, width: SIDE, height: SIDE });
const hierarchical = (s: State): RadiosityView => ({ ...VIEW_DEFAULTS, solve: linksOf(s).solve, mesh: true });
const stochastic = (s: State): RadiosityView => ({
  ...VIEW_DEFAULTS,
  solve: { ...PROBLEM_DEFAULTS, solver: 'stochastic', subdivide: STOCHASTIC_SUBDIVIDE, rays: s.rays, seed: s.seed },
});
const CORE: CoreParams<State> = { entry: LINKS.name, params: linksOf, fields: { 'solve.epsilon': 'epsilon', receiver: 'receiver' } };

function read(link: LinkState, s: State) {
  link.number('epsilon', EPSILON.min, EPSILON.max, (v) => (s.epsilon = v));
  link.raw('receiver', (v) => (s.receiver = v as string));
  link.oneOf('rays', NOISE.settings, (v) => (s.rays = v));
  link.integer('seed', 0, 1_000_000, (v) => (s.seed = v));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT(SIDE));
  const plot = new Plot(kit.q('plot'), { x: { label: 'ms', log: true }, y: { label: 'relative error', log: true }, height: 140 });
  kit.onDestroy(() => plot.destroy());
  let state = structuredClone(DEFAULTS);
  const snapshot = (): State => structuredClone(state);
  let curve: Curve | null = null;
  let receiverSel: HTMLSelectElement | null = null;

  // Each picture marks a frame of its own once the widget is up; the first frame waits for both,
  // so that `data-ready` means every picture is on screen.
  async function showHierarchical(mark = true): Promise<boolean> {
    const t0 = performance.now();
    const s = await solve(kit, 'radiosity-aspects:hierarchical-solve', linksOf(state).solve);
    if (!s) return false;
    const [pic, l] = await Promise.all([
      render(kit, 'radiosity-aspects:hierarchical', hierarchical(state), SIDE),
      kit.call(ctx.engine.trace<LinksAnswer>('radiosity-aspects:links', LINKS.name, linksOf(state), AFFINITY)),
    ]);
    if (!pic || !l) return false;
    putImage(kit.q<HTMLCanvasElement>('image'), pic.images[0]);
    drawLinks(kit.q<HTMLCanvasElement>('links'), l, SIDE);
    if (receiverSel && receiverSel.options.length <= 1) {
      for (const name of l.surfaces) receiverSel.add(new Option(name, name));
      receiverSel.value = state.receiver;
    }
    kit.q('links-caption').textContent = `hierarchical radiosity, ε = ${state.epsilon}: its leaves and ${state.receiver || 'all'} links`;
    kit.q('note').textContent = `${linksText(l, state.receiver)} ${summaryText(s)}.`;
    root.dataset.links = String(l.lines.length);
    if (mark) kit.frame(performance.now() - t0, snapshot());
    return true;
  }

  async function showStochastic(mark = true): Promise<boolean> {
    const t0 = performance.now();
    const view = stochastic(state);
    const s = await solve(kit, 'radiosity-aspects:stochastic-solve', view.solve);
    if (!s) return false;
    const pic = await render(kit, 'radiosity-aspects:stochastic', view, SIDE);
    if (!pic) return false;
    putImage(kit.q<HTMLCanvasElement>('stochastic'), pic.images[0]);
    kit.q('stochastic-caption').textContent = `stochastic radiosity: ${state.rays.toLocaleString('en')} rays per iteration, seed ${state.seed}, ${s.iterations} iterations`;
    root.dataset.seed = String(state.seed);
    redrawPlot();
    if (mark) kit.frame(performance.now() - t0, snapshot());
    return true;
  }

  function redrawPlot() {
    // A measurement step may still arrive after the widget is gone: nothing to draw then.
    if (!curve || kit.destroyed) return;
    const mark = curve.points.findIndex((p) => p.setting === state.rays);
    plot.set([{ label: 'stochastic radiosity', colour: '#c792ea', x: curve.points.map((p) => p.seconds * 1e3), y: curve.points.map((p) => p.error), points: true, mark: mark < 0 ? undefined : mark }]);
    const order = curve.order === null ? '' : `, error ∝ rays^${curve.order.toFixed(2)}`;
    kit.q('plot-caption').textContent = `noise against ms over ${curve.knob} (${curve.reference})${order}; ringed: ${state.rays.toLocaleString('en')} rays`;
    root.dataset.curvePoints = String(curve.points.length);
  }

  function build() {
    const box = kit.q('controls');
    const eps = slider({ key: 'epsilon', label: 'oracle ε', ...EPSILON, step: 0.005, value: state.epsilon, digits: 3 }, (v) => {
      state.epsilon = v;
      kit.report(snapshot());
      void showHierarchical();
    });
    const rec = select('receiver', 'links of', [{ value: '', text: 'every surface' }], state.receiver, (v) => {
      state.receiver = v;
      kit.report(snapshot());
      void showHierarchical();
    });
    receiverSel = rec.querySelector('select');
    const rays = select('rays', 'rays / iteration', NOISE.settings.map((r) => ({ value: String(r), text: r.toLocaleString('en') })), String(state.rays), (v) => {
      state.rays = Number(v);
      kit.report(snapshot());
      void showStochastic();
    });
    const reroll = button('reroll', 'new rays', () => {
      state.seed = (state.seed + 1) % 1_000_000;
      kit.report(snapshot());
      void showStochastic();
    });
    box.append(eps.el, rec, rays, reroll);
  }

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    build();
    const t0 = performance.now();
    void (async () => {
      // Both are asked for even when a newer request replaced the first (that one marks its
      // own frame).
      const hierarchicalShown = await showHierarchical(false);
      if ((await showStochastic(false)) && hierarchicalShown) kit.frame(performance.now() - t0, snapshot());
    })();
    void kit.call(ctx.engine.experiment('radiosity-aspects:noise', NOISE.name, {}, (c) => ((curve = c), redrawPlot()))).then((c) => {
      if (c) curve = c;
      redrawPlot();
    });
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
