// The error-against-run-time plot of an intersection widget whose scene approximates: the path
// tracer's paths per pixel (slide 54) and the patch root finder's tolerance (the teapot of slides
// 55, 56 and 62). The core runs the experiment step by step in a worker, timed there, with the
// widget's own scene; the plot rings the current setting and the caption gives its numbers.

import type { Curve } from '../engine/generated/core';
import type { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { WidgetContext } from '../ui/registry';
import type { CurveSpec, Params } from './intersect-presets';

export interface Curves {
  update(state: Params): Promise<void>;
}

export function mountCurves(kit: Kit, ctx: WidgetContext, root: HTMLElement, box: HTMLElement, channel: string, spec: CurveSpec | undefined): Curves {
  if (!spec) return { update: async () => {} };
  box.innerHTML = `<figure class="widget-plot is-curve" data-role="curve-box" hidden>
      <div class="plot" data-role="curve-plot"></div>
      <figcaption data-role="curve-caption"></figcaption>
    </figure>`;
  const fig = box.querySelector<HTMLElement>('[data-role=curve-box]')!;
  const caption = box.querySelector<HTMLElement>('[data-role=curve-caption]')!;
  const plot = new Plot(box.querySelector<HTMLElement>('[data-role=curve-plot]')!, { x: { label: 'ms', log: true }, y: { label: 'RMSE', log: true }, height: 120 });
  kit.onDestroy(() => plot.destroy());
  let curve: Curve | null = null;
  let measured = '';
  let setting: number | null = null;

  function draw() {
    if (!curve) return;
    const c = curve;
    const mark = c.points.findIndex((p) => p.setting === setting);
    plot.set([{ label: c.name, colour: '#e0a526', x: c.points.map((p) => p.seconds * 1e3), y: c.points.map((p) => p.error), mark: mark < 0 ? undefined : mark }]);
    const now = mark < 0 ? null : c.points[mark];
    caption.textContent =
      `${c.metric.toUpperCase()} against ms, ${spec!.knob} (${c.reference})` +
      (now ? ` · now ${now.setting}: error ${now.error.toExponential(2)} in ${(now.seconds * 1e3).toFixed(2)} ms` : '');
    root.dataset.curve = JSON.stringify({ name: c.name, marked: mark, points: c.points.map((p) => [p.setting, p.error, p.seconds]) });
  }

  return {
    async update(state: Params) {
      const ask = spec.ask(state);
      fig.hidden = ask === null;
      if (!ask) return;
      setting = ask.setting;
      const key = JSON.stringify(ask.params);
      if (key === measured) return draw();
      measured = key;
      curve = null;
      const c = await kit.call(
        ctx.engine.experiment(`${channel}:curve`, spec.name, ask.params, (partial) => {
          if (measured !== key) return;
          curve = partial;
          draw();
        }),
      );
      if (measured !== key) return;
      if (!c) {
        // Dropped or failed: the next change measures again.
        measured = '';
        return;
      }
      curve = c;
      draw();
    },
  };
}
