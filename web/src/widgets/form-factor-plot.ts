// form-factor's error-against-time plot: the core's experiments for the hemicube (over its
// resolution) and Monte Carlo (over its samples), each against a closed form, the current
// resolution and sample count ringed.

import * as catalog from '../engine/catalog';
import type { Curve } from '../engine/generated/core';
import type { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';

const RUNS = [
  { key: 'hemicube', name: 'radiosity-hemicube-resolution', label: 'hemicube (resolution)', colour: '#5ec8ff' },
  { key: 'montecarlo', name: 'radiosity-montecarlo-samples', label: 'Monte Carlo (samples)', colour: '#ffb45e' },
].map((r) => ({ ...r, info: catalog.experiment(r.name) }));

export const PLOT_LAYOUT = `<figure class="widget-plot ff-plot"><div data-role="plot"></div>
  <figcaption data-role="plot-caption">measuring error against time…</figcaption></figure>`;

/** Starts the measurements; `redraw(resolution, samples)` rings the current settings. */
export function errorPlot(kit: Kit): (resolution: number, samples: number) => void {
  const plot = new Plot(kit.q('plot'), { x: { label: 'ms', log: true }, y: { label: '|F − exact|', log: true }, height: 120 });
  kit.onDestroy(() => plot.destroy());
  const curves: Record<string, Curve> = {};
  let ring = { resolution: 0, samples: 0 };
  const redraw = (resolution: number, samples: number) => {
    ring = { resolution, samples };
    const series = RUNS.filter((r) => curves[r.key]).map((r) => {
      const c = curves[r.key];
      // Points of zero error have no place on a log axis.
      const pts = c.points.filter((p) => p.error > 0 && Number.isFinite(p.error));
      const at = r.key === 'hemicube' ? resolution : samples;
      const mark = pts.findIndex((p) => p.setting === at);
      return { label: r.label, colour: r.colour, x: pts.map((p) => p.seconds * 1e3), y: pts.map((p) => p.error), points: true, mark: mark < 0 ? undefined : mark };
    });
    if (series.length === 0) return;
    plot.set(series);
    const order = (k: string) => (curves[k]?.order == null ? '' : ` ∝ setting^${curves[k].order!.toFixed(2)}`);
    kit.q('plot-caption').textContent =
      `error against ms: hemicube${order('hemicube')} (${RUNS[0].info.reference}), Monte Carlo${order('montecarlo')} (${RUNS[1].info.reference}); ringed: the settings chosen`;
    kit.root.dataset.curves = JSON.stringify(Object.keys(curves));
  };
  void (async () => {
    for (const r of RUNS) {
      const c = await kit.call(kit.ctx.engine.experiment(`form-factor:${r.key}`, r.name, {}, (partial) => {
        curves[r.key] = partial;
        redraw(ring.resolution, ring.samples);
      }));
      if (!c) return;
      curves[r.key] = c;
      redraw(ring.resolution, ring.samples);
    }
  })();
  return redraw;
}
