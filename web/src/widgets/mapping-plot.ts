// The error-against-run-time curves of a mapping widget: the core's experiments, measured once
// after the first frame, with the current setting ringed — the point whose setting equals it,
// or, for a knob the view only implies (a minification that varies over the picture), the point
// nearest to it on a log scale.

import * as catalog from '../engine/catalog';
import type { Curve } from '../engine/generated/core';
import type { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { WidgetContext } from '../ui/registry';
import type { Config, Params } from './mapping';

/** The index of the point to ring on `settings` for `setting`. */
export function markedIndex(settings: number[], setting: number | undefined, nearest: boolean): number {
  if (setting === undefined || !Number.isFinite(setting)) return -1;
  if (!nearest) return settings.findIndex((s) => s === setting);
  let best = -1;
  for (let k = 0; k < settings.length; k++) {
    const d = Math.abs(Math.log(settings[k]) - Math.log(setting));
    if (settings[k] > 0 && setting > 0 && (best < 0 || d < Math.abs(Math.log(settings[best]) - Math.log(setting)))) best = k;
  }
  return best;
}

export function curvesPanel(kit: Kit, ctx: WidgetContext, root: HTMLElement, id: string, plotCfg: NonNullable<Config['plot']>) {
  const curves: Record<string, Curve> = {};
  // The legend holds about two entries a row: the x readout and a curve per experiment.
  const legendRows = Math.ceil((plotCfg.experiments.length + 1) / 2);
  const plot = new Plot(kit.q('plot'), { x: { label: plotCfg.x, log: true }, y: { label: plotCfg.y, log: true }, height: 120, legendRows });
  kit.onDestroy(() => plot.destroy());
  let last: { params: Params; stats: Params } = { params: null, stats: null };

  function redraw(params: Params = last.params, stats: Params = last.stats) {
    last = { params, stats };
    // Before the first frame there is no setting to ring.
    const setting = params === null ? undefined : plotCfg.mark?.(params, stats);
    let ringed: number | undefined;
    const series = plotCfg.experiments
      .filter((e) => curves[e.name])
      .map((e) => {
        const pts = curves[e.name].points.filter((p) => p.seconds > 0 && p.error > 0 && Number.isFinite(p.error));
        const mark = e.marked ? markedIndex(pts.map((p) => p.setting), setting, !!plotCfg.nearest) : -1;
        if (mark >= 0) ringed = pts[mark].setting;
        return { label: e.label, colour: e.colour, x: pts.map((p) => p.seconds * 1e3), y: pts.map((p) => p.error), mark: mark < 0 ? undefined : mark };
      });
    if (series.length) plot.set(series);
    root.dataset.curves = JSON.stringify(Object.fromEntries(Object.entries(curves).map(([k, c]) => [k, c.points.length])));
    root.dataset.ringed = ringed === undefined ? '' : String(ringed);
    const first = Object.values(curves)[0];
    const caption = kit.q('plot-caption');
    const now = setting === undefined ? '' : plotCfg.ringLabel ? plotCfg.ringLabel(setting, ringed) : `; ringed: now ${setting}`;
    if (first) caption.textContent = `${first.metric.toUpperCase()} against ms over each ladder${now}`;
    caption.title = Object.values(curves).map((c) => `${c.knob}: ${c.reference}`).join('\n');
  }

  async function measure() {
    for (const e of plotCfg.experiments) {
      const total = catalog.experiment(e.name).settings.length;
      const c = await kit.call(
        ctx.engine.experiment(`${id}:curve`, e.name, plotCfg.params, (partial) => {
          curves[e.name] = partial;
          kit.progress(partial.points.length, total, `${id}:curve`);
          redraw();
        }),
      );
      if (!c) return;
      curves[e.name] = c;
      redraw();
    }
  }

  return { redraw, measure };
}
