// radiosity-scene: the Cornell box (or the furnace) solved by the core's radiosity solvers and
// rendered by its polygon renderer — vertex radiosities Gouraud-interpolated or one value per
// patch, the patch mesh on request. The solve runs in steps in one worker, with a progress bar,
// and stays in that worker's session: turning the camera or changing the display renders again
// without solving. Subdivision, solver, form factors and bounces make a new solve.

import type { RadiositySceneStats, RadiosityView, SolveSummary } from '../engine/generated/core';
import { putImage } from '../ui/canvas';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { dragOrbit, PROBLEM_DEFAULTS, render, SCENE, solve, summaryText, VIEW_DEFAULTS } from '../ui/radiosity';
import type { MountFn } from '../ui/registry';
import { presetControl, presetOf, withPreset } from '../ui/radiosity-presets';
import { PRESETS } from './radiosity-scene-presets';
import { buildControls, DIRECT_MAX, LAYOUT, SUBDIVIDE, type State } from './radiosity-scene-view';
import './radiosity.css';

const SIDE = 384;

const DEFAULTS: State = {
  scene: PROBLEM_DEFAULTS.scene,
  blocks: PROBLEM_DEFAULTS.blocks,
  subdivide: PROBLEM_DEFAULTS.subdivide,
  solver: PROBLEM_DEFAULTS.solver,
  form_factors: PROBLEM_DEFAULTS.form_factors,
  bounces: PROBLEM_DEFAULTS.bounces,
  light: PROBLEM_DEFAULTS.light,
  rho: PROBLEM_DEFAULTS.rho,
  interpolation: VIEW_DEFAULTS.interpolation,
  mesh: VIEW_DEFAULTS.mesh,
  exposure: VIEW_DEFAULTS.exposure,
  ...VIEW_DEFAULTS.view,
};

const viewOf = (s: State): RadiosityView => ({
  ...VIEW_DEFAULTS,
  solve: { ...PROBLEM_DEFAULTS, scene: s.scene, blocks: s.blocks, subdivide: s.subdivide, solver: s.solver, form_factors: s.form_factors, bounces: s.bounces, light: s.light, rho: s.rho },
  view: { yaw: s.yaw, pitch: s.pitch, zoom: s.zoom },
  interpolation: s.interpolation,
  mesh: s.mesh,
  exposure: s.exposure,
});

const CORE: CoreParams<State> = {
  entry: SCENE.name,
  params: viewOf,
  fields: {
    'solve.scene': 'scene',
    'solve.blocks': 'blocks',
    'solve.subdivide': 'subdivide',
    'solve.solver': 'solver',
    'solve.form_factors': 'form_factors',
    'solve.bounces': 'bounces',
    'solve.light': 'light',
    'solve.rho': 'rho',
    interpolation: 'interpolation',
    mesh: 'mesh',
    exposure: 'exposure',
    'view.yaw': 'yaw',
    'view.pitch': 'pitch',
    'view.zoom': 'zoom',
  },
};

/** The widget offers fewer subdivisions than the core accepts; everything else the core checks. */
function read(link: LinkState, s: State) {
  link.integer('subdivide', SUBDIVIDE.min, SUBDIVIDE.max, (v) => (s.subdivide = v));
  for (const k of ['scene', 'blocks', 'solver', 'form_factors', 'bounces', 'light', 'rho', 'interpolation', 'mesh', 'exposure', 'yaw', 'pitch', 'zoom'] as const) {
    link.raw(k, (v) => ((s as unknown as Record<string, unknown>)[k] = v));
  }
  if (s.solver === 'direct' && s.subdivide > DIRECT_MAX) {
    link.note(`subdivide must be at most ${DIRECT_MAX} for the direct solver (kept ${DIRECT_MAX})`);
    s.subdivide = DIRECT_MAX;
  }
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT(SIDE));
  const canvas = kit.q<HTMLCanvasElement>('image');
  // The slide's own setting is where the widget starts (a link changes it field by field).
  const start = withPreset(DEFAULTS, presetOf(PRESETS, root));
  let state = structuredClone(start);
  const snapshot = (): State => structuredClone(state);
  let summary: SolveSummary | null = null;
  let solving = 0;
  let solvedKey = '';
  let shown = false;

  async function frame() {
    const t0 = performance.now();
    const view = viewOf(state);
    const r = await render(kit, 'radiosity-scene', shown || solving === 0 ? view : { ...view, show: 'reflectance' }, SIDE);
    if (!r) return;
    putImage(canvas, r.images[0]);
    const st = r.stats as unknown as RadiositySceneStats;
    if (st.summary) summary = st.summary;
    const ms = performance.now() - t0;
    const bounces = state.bounces === null ? '' : ` · after ${state.bounces} bounce${state.bounces === 1 ? '' : 's'}`;
    if (st.show !== 'reflectance') {
      shown = true;
      const largest = st.max.map((b) => b.toPrecision(3)).join(', ');
      kit.status(`${summary ? summaryText(summary) : ''}${bounces} · largest B (${largest}) · frame ${ms.toFixed(1)} ms`);
    }
    root.dataset.summary = JSON.stringify(summary);
    if (st.show !== 'reflectance') root.dataset.max = JSON.stringify(st.max);
    root.dataset.cache = JSON.stringify(r.stats.cache);
    root.dataset.shown = st.show;
    // The reflectances only hold the place while the first solve runs: not yet a frame.
    if (st.show !== 'reflectance') kit.frame(ms, snapshot());
  }

  /** Renders the new state, solving first when what is solved changed. */
  async function changed(problem: boolean, report = true) {
    if (report) kit.report(snapshot());
    const key = JSON.stringify(viewOf(state).solve);
    if (!problem || key === solvedKey) {
      // During a solve the picture waits for it (a render would have to finish the solve).
      if (solving === 0) await frame();
      return;
    }
    solving++;
    if (!shown) void frame();
    const s = await solve(kit, 'radiosity-scene:solve', viewOf(state).solve);
    solving--;
    if (!s || key !== JSON.stringify(viewOf(state).solve)) return;
    solvedKey = key;
    summary = s;
    await frame();
  }

  let sync = () => {};
  function build() {
    const box = kit.q('controls');
    box.replaceChildren();
    const presets = presetControl(root, PRESETS, DEFAULTS, (p) => {
      state = withPreset(DEFAULTS, p);
      build();
      void changed(true);
    }, ['yaw', 'pitch', 'zoom', 'exposure']);
    box.append(presets.el);
    const controls = buildControls(box, state, {
      changed: (problem) => {
        presets.sync(state);
        void changed(problem);
      },
      resetView: () => {
        Object.assign(state, VIEW_DEFAULTS.view);
        presets.sync(state);
        void changed(false);
      },
    });
    sync = () => {
      controls();
      presets.sync(state);
    };
    presets.sync(state);
  }

  kit.onDestroy(
    dragOrbit(
      canvas,
      () => ({ yaw: state.yaw, pitch: state.pitch, zoom: state.zoom }),
      (o) => {
        Object.assign(state, o);
        void changed(false);
      },
    ),
  );

  startFromLink(kit, start, read, CORE, (restored) => {
    state = restored;
    build();
    sync();
    void changed(true, false);
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
