// displacement-mapping ("Displacement Mapping"): the same height field on a sphere bump-mapped
// and displaced by tessellation, seen from above, and the pixels where their outlines differ —
// drawn by the core. The subdivision level (sphere slices) is the knob: the core's experiment
// measures the outline's RMSE against the exact displaced outline and the time to tessellate,
// with the current level ringed; bump mapping's outline error, A/√2, stays whatever the level.

import * as catalog from '../engine/catalog';
import type { Curve, DisplacementCompare, DisplacementStats } from '../engine/generated/core';
import { putImage } from '../ui/canvas';
import { select } from '../ui/controls';
import { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { MountFn } from '../ui/registry';
import { attachSceneView } from './detail-view';
import './detail.css';

const ENTRY = catalog.scene('displacement');
const EXPERIMENT = catalog.experiment('displacement-tessellation');
const LADDER = EXPERIMENT.settings;
const SIDE = 224;

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="dv dv-wide">
      <div class="dv-figure">
        <div class="dv-row">
          ${ENTRY.images.map((name, k) => `<figure><canvas width="${SIDE}" height="${SIDE}" data-role="${k === 1 ? 'image' : `side-${k}`}" tabindex="${k === 1 ? 0 : -1}"
            aria-label="${name}${k === 1 ? '; drag to move the light, or use the arrow keys' : ''}"></canvas><figcaption>${name}</figcaption></figure>`).join('')}
        </div>
        <div data-role="chrome"></div>
      </div>
      <div class="dv-side">
        <div class="widget-controls dv-controls" data-role="controls"></div>
        <div class="dv-readout" data-role="numbers" aria-live="polite"></div>
        <figure class="widget-plot"><div class="plot" data-role="plot"></div>
          <figcaption data-role="plot-caption">outline RMSE against milliseconds, per subdivision level</figcaption></figure>
      </div>
    </div>`,
  );
  const canvases = [kit.q<HTMLCanvasElement>('side-0'), kit.q<HTMLCanvasElement>('image'), kit.q<HTMLCanvasElement>('side-2')];
  const numbers = kit.q('numbers');
  const caption = kit.q('plot-caption');
  const plot = new Plot(kit.q('plot'), { x: { label: 'ms', log: true }, y: { label: 'RMSE', log: true }, height: 140 });
  kit.onDestroy(() => plot.destroy());
  let state: DisplacementCompare = catalog.defaults(ENTRY);
  let curve: Curve | null = null;

  async function frame(report = true) {
    if (report) kit.report({ ...state });
    const t0 = performance.now();
    const r = await kit.call(ctx.engine.render('displacement', 'displacement', state, SIDE, SIDE));
    if (!r) return;
    r.images.forEach((img, k) => putImage(canvases[k], img));
    const ms = performance.now() - t0;
    const s = r.stats as unknown as DisplacementStats;
    root.dataset.stats = JSON.stringify(s);
    numbers.innerHTML =
      `<b>bump mapped</b>: ${s.bump.triangles.toLocaleString('en')} triangles, ${s.bump.ms.toFixed(1)} ms; outline RMSE <b>${s.bump_outline_rmse.toFixed(4)}</b> (its circle never moves)<br>` +
      `<b>displaced</b>, ${state.slices} slices: ${s.displaced.triangles.toLocaleString('en')} triangles, ${s.displaced.vertices.toLocaleString('en')} vertices, ${s.displaced.ms.toFixed(1)} ms; outline RMSE <b>${s.outline_rmse.toFixed(4)}</b><br>` +
      `${s.outline_pixels.toLocaleString('en')} pixels inside one outline only`;
    kit.status(`frame ${ms.toFixed(0)} ms`);
    kit.frame(ms, state);
    redrawPlot();
  }

  function redrawPlot() {
    if (!curve) return;
    const mark = curve.points.findIndex((p) => p.setting === state.slices);
    plot.set([{ label: 'displaced', colour: '#e0a526', x: curve.points.map((p) => p.seconds * 1e3), y: curve.points.map((p) => p.error), points: true, mark: mark < 0 ? undefined : mark }]);
    const cur = curve.points[mark];
    caption.textContent =
      `outline RMSE against ms (${curve.reference})` + (cur ? ` · now ${state.slices} slices: ${cur.error.toExponential(2)} in ${(cur.seconds * 1e3).toFixed(2)} ms` : '');
    root.dataset.curvePoints = String(curve.points.length);
    root.dataset.curve = JSON.stringify(curve.points);
  }

  async function measure() {
    const c = await kit.call(
      ctx.engine.experiment('displacement:experiment', EXPERIMENT.name, {}, (partial) => {
        curve = partial;
        redrawPlot();
        kit.progress(partial.points.length, LADDER.length, 'displacement:experiment');
      }),
    );
    if (c) {
      curve = c;
      redrawPlot();
    }
  }

  kit.onDestroy(
    attachSceneView(canvases[1], {
      light: () => state.light,
      onLight: (l) => {
        state.light = l;
        void frame();
      },
    }),
  );

  void (async () => {
    const restored = await kit.restore<DisplacementCompare>('displacement');
    if (kit.destroyed) return;
    state = restored.params;
    kit.showProblems(restored.problems);
    const options = [...new Set([...LADDER, state.slices])].sort((a, b) => a - b);
    kit.q('controls').append(
      select('slices', 'subdivision (slices)', options.map((n) => ({ value: String(n), text: `${n} slices` })), String(state.slices), (v) => {
        state.slices = Number(v);
        void frame();
      }),
    );
    await frame(false);
    await measure();
  })();

  return { state: () => ({ ...state }), destroy: () => kit.destroy() };
};
