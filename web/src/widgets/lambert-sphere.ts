// lambert-sphere: I = k_a·I_a + k_d·I_l·(N·L) on a sphere rendered by the core. Sliders for the
// coefficients (their ranges from the core's catalog), drag on the image to move the light (the
// core maps the pointer to L = N under it), a samples-per-pixel control with its
// error-against-run-time curve, measured step by step in the worker.

import * as catalog from '../engine/catalog';
import type { Curve, LambertSphere, LambertStats, LightAnswer } from '../engine/generated/core';
import { onDrag, pointerFraction, putImage } from '../ui/canvas';
import { select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { MountFn } from '../ui/registry';

const ENTRY = catalog.scene('lambert-sphere');
const EXPERIMENT = catalog.experiment('lambert-supersampling');
/** n for n × n samples per pixel: the experiment's ladder of n² settings. */
const LADDER = EXPERIMENT.settings.map((spp) => Math.round(Math.sqrt(spp)));
const SIDE = 512;

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="widget-lambert">
      <div class="widget-figure">
        <canvas class="widget-canvas" width="${SIDE}" height="${SIDE}" data-role="image" tabindex="0"
          aria-label="sphere shaded with ambient plus diffuse reflection; drag to move the light, or focus and turn it with the arrow keys (shift: larger steps)"></canvas>
        <div data-role="chrome"></div>
      </div>
      <div class="widget-controls" data-role="controls"></div>
      <figure class="widget-plot">
        <div class="plot" data-role="plot"></div>
        <figcaption data-role="plot-caption">RMSE against run time, per samples-per-pixel setting</figcaption>
      </figure>
    </div>`,
  );
  const canvas = kit.q<HTMLCanvasElement>('image');
  const caption = kit.q('plot-caption');
  const plot = new Plot(kit.q('plot'), { x: { label: 'ms', log: true }, y: { label: 'RMSE', log: true } });
  kit.onDestroy(() => plot.destroy());
  let state: LambertSphere = catalog.defaults(ENTRY);
  let curve: Curve | null = null;
  const sliders: ReturnType<typeof slider>[] = [];

  function buildControls() {
    const controls = kit.q('controls');
    for (const [key, label] of [['ka', 'k<sub>a</sub>'], ['ia', 'I<sub>a</sub>'], ['kd', 'k<sub>d</sub>'], ['il', 'I<sub>l</sub>']] as const) {
      const { min, max } = catalog.range(ENTRY, key);
      const s = slider({ key, label, min, max, step: 0.01, value: state[key] }, (v) => {
        state[key] = v;
        changed(true);
      });
      sliders.push(s);
      controls.append(s.el);
    }
    const sel = select('samples', 'samples per pixel', LADDER.map((n) => ({ value: String(n), text: `${n}×${n} = ${n * n}` })), String(state.samples), (v) => {
      state.samples = Number(v);
      // The curve does not depend on the setting: only its ring moves.
      redrawPlot();
      changed(false, false);
    });
    controls.append(sel);
  }

  // Progressive refinement: while dragging, a 1-sample preview first; the chosen quality follows
  // as soon as the engine is idle (latest-wins drops it if the user moved on).
  let generation = 0;
  async function frame(samples: number, gen: number): Promise<boolean> {
    const t0 = performance.now();
    const r = await kit.call(
      ctx.engine.render('lambert-sphere', 'lambert-sphere', { ...state, samples }, SIDE, SIDE, { onProgress: (d, t) => kit.progress(d, t, 'lambert-sphere') }),
    );
    if (!r || gen !== generation) return false;
    putImage(canvas, r.images[0]);
    const ms = performance.now() - t0;
    const st = r.stats as unknown as LambertStats;
    const skipped = st.skipped.map((s) => `${s.pass} skipped (${s.reason})`).join(', ');
    kit.status(
      `${samples}×${samples} spp · frame ${ms.toFixed(1)} ms (core ${r.coreMs.toFixed(1)} ms, ${r.bands} band${r.bands > 1 ? 's' : ''}) · ` +
        `${st.work.shaded_samples.toLocaleString('en')} shaded samples${skipped ? ' · ' + skipped : ''}`,
    );
    root.dataset.samplesShown = String(samples);
    kit.frame(ms, state);
    return true;
  }

  /** Renders the new state; `remeasure` when the shading parameters (which the curve depends on)
   * changed. */
  async function changed(interactive: boolean, remeasure = true, report = true) {
    const gen = ++generation;
    if (report) kit.report({ ...state });
    if (interactive && state.samples > 1 && !(await frame(1, gen))) return;
    await frame(state.samples, gen);
    if (remeasure) scheduleExperiment();
  }

  function redrawPlot() {
    if (!curve) return;
    const spp = state.samples * state.samples;
    const mark = curve.points.findIndex((p) => p.setting === spp);
    plot.set([{ label: 'RMSE', colour: '#e0a526', x: curve.points.map((p) => p.seconds * 1e3), y: curve.points.map((p) => p.error), mark: mark < 0 ? undefined : mark }]);
    const cur = curve.points[mark];
    caption.textContent =
      `${curve.metric.toUpperCase()} against ms (${curve.reference})` +
      (cur ? ` · now ${state.samples}×${state.samples}: error ${cur.error.toExponential(2)} in ${(cur.seconds * 1e3).toFixed(3)} ms` : '');
    root.dataset.curvePoints = String(curve.points.length);
  }

  // The curve depends on the shading parameters: re-measure once the user pauses.
  let cancelTimer = () => {};
  function scheduleExperiment() {
    cancelTimer();
    cancelTimer = kit.later(async () => {
      const c = await kit.call(
        ctx.engine.experiment('lambert-sphere:experiment', EXPERIMENT.name, { ...state, samples: 1 }, (partial) => {
          curve = partial;
          redrawPlot();
          kit.progress(partial.points.length, EXPERIMENT.settings.length, 'lambert-sphere:experiment');
        }),
      );
      if (c) {
        curve = c;
        redrawPlot();
      }
    }, curve ? 500 : 50);
  }

  // Dragging on the image moves the light: the core answers with L = N under the pointer.
  kit.onDestroy(
    onDrag(canvas, async (ev) => {
      const { fx, fy } = pointerFraction(canvas, ev);
      const a = await kit.call(ctx.engine.trace<LightAnswer>('lambert-sphere:light', 'lambert-light', { width: SIDE, height: SIDE, x: fx * SIDE, y: fy * SIDE }));
      if (!a?.light) return;
      state.light = a.light;
      changed(true);
    }),
  );

  // The keyboard's way to move the light: arrows turn L about the view's vertical or horizontal
  // axis (x right, y up, z towards the viewer) by 5° (15° with shift).
  canvas.addEventListener('keydown', (ev) => {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const turn: Record<string, [number, number]> = { ArrowLeft: [0, -1], ArrowRight: [0, 1], ArrowUp: [1, 1], ArrowDown: [1, -1] };
    const t = turn[ev.key];
    if (!t) return;
    ev.preventDefault();
    ev.stopPropagation();
    const a = ((ev.shiftKey ? 15 : 5) * t[1] * Math.PI) / 180;
    const [x, y, z] = state.light;
    const c = Math.cos(a), s = Math.sin(a);
    const l: [number, number, number] = t[0] === 0 ? [x * c + z * s, y, z * c - x * s] : [x, y * c + z * s, z * c - y * s];
    const n = Math.hypot(...l) || 1;
    state.light = l.map((v) => Number((v / n).toFixed(6))) as [number, number, number];
    changed(true);
  });

  void (async () => {
    const restored = await kit.restore<LambertSphere>('lambert-sphere');
    if (kit.destroyed) return;
    state = restored.params;
    kit.showProblems(restored.problems);
    buildControls();
    // The first frame shows the state the link (or the defaults) gave: nothing new to report.
    changed(false, true, false);
  })();

  return {
    state: () => ({ ...state }),
    destroy: () => kit.destroy(),
  };
};
