// accel-compare (slides 63–66): n small objects, ray cast by brute force, with bounding
// volumes, through a BVH, a regular grid and an octree — all in one request to the core, which
// returns for each its intersection tests per ray, its time and an image of the tests per pixel.
// Below, the log-log plots of tests and time per ray against the object count over the core's
// ladder (a sweep of small frames, measured in the worker), the current count marked.

import * as catalog from '../engine/catalog';
import type { AccelCompare, CompareFigures, Method, MethodFigures } from '../engine/generated/core';
import { slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { Plot } from '../ui/plot';
import type { MountFn } from '../ui/registry';
import { layout, showFrame, sweepSeries, type Sweep } from './accel-compare-view';
import './accel-compare.css';

const ENTRY = catalog.scene('accel-compare');
const BASE = catalog.defaults<AccelCompare>(ENTRY);
/** The methods, in the order of the entry's heat images (the first image is the scene). */
const METHODS = ENTRY.images.slice(1) as Method[];
const RANGE = catalog.range(ENTRY, 'objects');
const SEEDS = catalog.range(ENTRY, 'seed');
/** Side of the images shown, and of the sweep's frames (only their figures are used). */
const SIDE = 128;
const SWEEP_SIDE = 48;
/** The sweep's engine channel (its own, so a frame never drops it; the kit can cancel it). */
const SWEEP = 'accel-compare:sweep';

interface State {
  objects: number;
  seed: number;
}

const DEFAULTS: State = { objects: BASE.objects, seed: BASE.seed };
const CORE: CoreParams<State> = {
  entry: ENTRY.name,
  params: (s): AccelCompare => ({ objects: s.objects, seed: s.seed }),
  fields: { objects: 'objects', seed: 'seed' },
};

/** Both fields stand for the entry's own: the core checks them. */
function read(link: LinkState, s: State) {
  link.raw('objects', (v) => (s.objects = v as number));
  link.raw('seed', (v) => (s.seed = v as number));
}

const log = Math.log10;

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, layout(METHODS, SIDE));
  const tests = new Plot(kit.q('plot-tests'), { x: { label: 'objects', log: true }, y: { label: 'tests/ray', log: true }, height: 140 });
  const time = new Plot(kit.q('plot-time'), { x: { label: 'objects', log: true }, y: { label: 'µs/ray', log: true }, height: 140 });
  kit.onDestroy(() => (tests.destroy(), time.destroy()));
  let state = structuredClone(DEFAULTS);
  const snapshot = (): State => structuredClone(state);
  const sweep: Sweep = new Map();
  let sweepSeed = -1;

  function redrawPlots() {
    if (kit.destroyed || sweep.size === 0) return;
    const rules = [{ x: state.objects, colour: '#9aa0ab' }];
    tests.set(sweepSeries(sweep, METHODS, 'tests_per_ray'), rules);
    time.set(sweepSeries(sweep, METHODS, 'us_per_ray'), rules);
    root.dataset.sweep = String(sweep.size);
  }

  async function frame() {
    const t0 = performance.now();
    const r = await kit.call(ctx.engine.render('accel-compare', ENTRY.name, CORE.params(state), SIDE, SIDE));
    if (!r) return;
    const f = r.stats as unknown as CompareFigures;
    showFrame(root, f, r.images);
    const ms = performance.now() - t0;
    const plan = f.plan.structure === 'none' ? 'brute force' : f.plan.structure.toUpperCase();
    kit.status(
      `${f.rays.toLocaleString('en')} rays · the plan picks ${plan} (a structure pays off from ${f.plan.crossover} objects) · ` +
        `frame ${ms.toFixed(0)} ms (core ${r.coreMs.toFixed(0)})`,
    );
    root.dataset.stats = JSON.stringify(f);
    kit.frame(ms, snapshot());
    if (sweepSeed !== state.seed) void runSweep(f.ladder);
  }

  /** The ladder's points one request after another, on their own channel; a new seed restarts. */
  async function runSweep(ladder: number[]) {
    const seed = (sweepSeed = state.seed);
    sweep.clear();
    kit.progress(0, ladder.length, SWEEP);
    for (const n of ladder) {
      const r = await kit.call(ctx.engine.render(SWEEP, ENTRY.name, { objects: n, seed }, SWEEP_SIDE, SWEEP_SIDE));
      if (sweepSeed !== seed) return;
      // Cancelled (or failed): the next change measures the ladder anew.
      if (!r) return void (sweepSeed = -1);
      sweep.set(n, (r.stats as unknown as CompareFigures).methods as MethodFigures[]);
      kit.progress(sweep.size, ladder.length, SWEEP);
      redrawPlots();
      kit.q('plot-caption').textContent = `µs per ray against objects (log-log)${sweep.size < ladder.length ? ` · measuring ${sweep.size}/${ladder.length}…` : ''}`;
    }
  }

  /** Renders the new state; `report`: a change worth sharing (not the state a link restored). */
  function changed(report = true) {
    if (report) kit.report(snapshot());
    redrawPlots();
    void frame();
  }

  function buildControls() {
    const count = slider(
      {
        key: 'objects',
        label: 'objects <small>n</small>',
        min: log(RANGE.min),
        max: log(RANGE.max),
        step: 0.05,
        value: log(state.objects),
        format: (v) => Math.round(10 ** v).toLocaleString('en'),
      },
      (v) => {
        state.objects = Math.min(RANGE.max, Math.max(RANGE.min, Math.round(10 ** v)));
        changed();
      },
    );
    const reseed = document.createElement('button');
    reseed.type = 'button';
    reseed.className = 'ac-reseed';
    reseed.dataset.param = 'seed';
    reseed.textContent = 'scatter anew';
    reseed.addEventListener('click', () => {
      state.seed = state.seed >= SEEDS.max ? SEEDS.min : state.seed + 1;
      changed();
    });
    kit.q('controls').append(count.el, reseed);
  }

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    buildControls();
    changed(false);
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
