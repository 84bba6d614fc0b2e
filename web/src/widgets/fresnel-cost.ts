// The fresnel widget's cost plot: Schlick's approximation against the exact Fresnel equations
// (both in f32), each measured by the core's experiments `fresnel-glass` and `fresnel-gold` in
// this browser — the largest error against the f64 equations over 0°…90° against the time one
// sweep of those 91 angles takes, on log-log axes.

import * as catalog from '../engine/catalog';
import type { Curve } from '../engine/generated/core';
import type { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';

const EXPERIMENTS = ['fresnel-glass', 'fresnel-gold'].map((n) => catalog.experiment(n));
const COLOUR: Record<string, string> = { 'fresnel-glass': '#9ad1ff', 'fresnel-gold': '#ffcc4d' };
const METHOD: Record<number, string> = { 1: 'Schlick', 2: 'exact' };

/** Mounts the plot in `box` with `caption` under it; measures once, after the first frame. */
export function fresnelCost(kit: Kit, box: HTMLElement, caption: HTMLElement): void {
  const plot = new Plot(box, { x: { label: 'µs per sweep', log: true }, y: { label: 'max error', log: true }, height: 120, legend: false });
  kit.onDestroy(() => plot.destroy());
  const curves: Curve[] = [];

  function draw() {
    // An error of exactly 0 has no place on a log axis: it is left out of the plot and named in
    // the caption instead.
    const pos = (e: number) => (e > 0 && Number.isFinite(e) ? e : null);
    plot.set(
      curves.map((c) => ({
        label: c.name.replace('fresnel-', ''),
        colour: COLOUR[c.name] ?? '#ccc',
        x: c.points.map((p) => p.seconds * 1e6),
        y: c.points.map((p) => pos(p.error)),
        points: true,
        mark: 0,
      })),
    );
    caption.innerHTML =
      'Schlick (ringed) against exact, in f32, each against the f64 equations: ' +
      curves
        .map((c) => {
          const words = c.points.map((p) => `${METHOD[p.setting] ?? p.setting} ${p.error > 0 ? p.error.toExponential(1) : '0'} in ${(p.seconds * 1e6).toFixed(2)} µs`);
          return `<b style="color:${COLOUR[c.name] ?? '#ccc'}">${c.name.replace('fresnel-', '')}</b> ${words.join(', ')}`;
        })
        .join(' · ');
    kit.root.dataset.cost = JSON.stringify(curves.map((c) => ({ name: c.name, points: c.points })));
  }

  kit.later(async () => {
    for (const e of EXPERIMENTS) {
      const channel = `fresnel:${e.name}`;
      const c = await kit.call(kit.ctx.engine.experiment(channel, e.name, {}, (partial) => kit.progress(partial.points.length, e.settings.length, channel)));
      if (!c || kit.destroyed) return;
      curves.push(c);
      draw();
    }
  }, 50);
}
