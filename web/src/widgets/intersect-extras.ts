// The traces beside an intersection widget's picture, each drawn from what the core returns:
// the naive and stable f32 sphere errors against distance (log-log), the inside-outside test of
// a point against the catalog's concave polygon with its verdict, and the count of rays that
// leak through or hit twice at shared edges for Möller–Trumbore against the watertight test.

import * as catalog from '../engine/catalog';
import type { InsideOutside, InsideOutsideRequest, LeakParams, LeakView, PrecisionParams, PrecisionPoint } from '../engine/generated/core';
import { hiDpi } from '../ui/canvas';
import { select, slider } from '../ui/controls';
import type { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { WidgetContext } from '../ui/registry';
import type { Extra } from './intersect-presets';

export interface Extras {
  update(): Promise<void>;
}

export function mountExtras(kit: Kit, ctx: WidgetContext, root: HTMLElement, kinds: Extra[], scene: () => Record<string, unknown>): Extras {
  const box = kit.q('extras');
  const jobs: (() => Promise<void>)[] = [];

  if (kinds.includes('precision-curve')) {
    const fig = document.createElement('figure');
    fig.className = 'widget-plot';
    fig.innerHTML = '<div class="plot"></div><figcaption></figcaption>';
    box.append(fig);
    const plot = new Plot(fig.querySelector('.plot')!, { x: { label: 'distance D / r', log: true }, y: { label: 'RMS relative error of t', log: true } });
    kit.onDestroy(() => plot.destroy());
    const entry = catalog.trace('sphere-precision-curve');
    let measured = '';
    jobs.push(async () => {
      const p = catalog.defaults<PrecisionParams>(entry);
      const r = Number(scene().radius);
      if (Number.isFinite(r) && r > 0) p.radius = r;
      p.distances = p.distances.filter((d) => d >= 2 * p.radius);
      const key = JSON.stringify(p);
      if (key === measured) return;
      const pts = await kit.call(ctx.engine.trace<PrecisionPoint[]>('sphere-precision:curve', entry.name, p));
      if (!pts) return;
      measured = key;
      root.dataset.curve = JSON.stringify(pts);
      const x = pts.map((q) => q.distance / p.radius);
      plot.set([
        { label: 'naive', colour: '#e0a526', x, y: pts.map((q) => q.naive.rms_relative_error), points: true },
        { label: 'stable', colour: '#5ec8ff', x, y: pts.map((q) => q.stable.rms_relative_error), points: true },
      ]);
      const last = pts[pts.length - 1];
      fig.querySelector('figcaption')!.textContent =
        `${p.rays} rays per distance, f32 against f64 · at D = ${last.distance.toLocaleString('en')}: naive ${last.naive.rms_relative_error.toExponential(1)}` +
        ` (${last.naive.wrong_verdicts} wrong hit/miss), stable ${last.stable.rms_relative_error.toExponential(1)} (${last.stable.wrong_verdicts} wrong) · a zero error is left off the log axis`;
    });
  }

  if (kinds.includes('inside-outside')) {
    const entry = catalog.trace('inside-outside');
    const req = catalog.defaults<InsideOutsideRequest>(entry);
    const wrap = document.createElement('div');
    wrap.className = 'is-io';
    wrap.innerHTML = `<canvas class="is-io-canvas" role="img" aria-label="the concave polygon and the tested point"></canvas>
      <div class="is-io-side"><div class="widget-controls" data-io="controls"></div><p class="is-io-verdict" data-role="verdict" aria-live="polite"></p></div>`;
    box.append(wrap);
    const canvas = wrap.querySelector<HTMLCanvasElement>('canvas')!;
    const controls = wrap.querySelector<HTMLElement>('[data-io=controls]')!;
    const verdict = kit.q('verdict');
    const xs = req.polygon.map((p) => p[0]);
    const ys = req.polygon.map((p) => p[1]);
    const lo = [Math.min(...xs) - 0.5, Math.min(...ys) - 0.5];
    const hi = [Math.max(...xs) + 0.5, Math.max(...ys) + 0.5];
    const coord = (k: 0 | 1, label: string) =>
      slider({ key: `point-${label}`, label: `point ${label}`, min: lo[k], max: hi[k], step: 0.05, value: req.point[k], digits: 2 }, (v) => {
        req.point[k] = v;
        void run();
      }).el;
    controls.append(
      coord(0, 'x'),
      coord(1, 'y'),
      select('rule', 'fill rule', catalog.options(entry, 'rule').map((o) => ({ value: o, text: o.replace('_', '-') })), req.rule, (v) => {
        req.rule = v as InsideOutsideRequest['rule'];
        void run();
      }),
    );
    const draw = (a: InsideOutside) => {
      const { g, width: w, height: h } = hiDpi(canvas, { width: 240, height: 160 });
      const s = Math.min(w / (hi[0] - lo[0]), h / (hi[1] - lo[1]));
      const px = (p: [number, number]): [number, number] => [(p[0] - lo[0]) * s, h - (p[1] - lo[1]) * s];
      g.fillStyle = '#0b0d12';
      g.fillRect(0, 0, w, h);
      const crossed = new Set(a.steps.flatMap((st) => (st.kind === 'verdict' ? st.crossed : [])));
      a.polygon.forEach((p, k) => {
        const q = a.polygon[(k + 1) % a.polygon.length];
        g.strokeStyle = crossed.has(k) ? '#f3e38a' : '#8a90a0';
        g.lineWidth = crossed.has(k) ? 3 : 1.5;
        g.beginPath();
        g.moveTo(...px(p));
        g.lineTo(...px(q));
        g.stroke();
      });
      const [x, y] = px(a.point);
      g.strokeStyle = 'rgba(243,227,138,0.5)';
      g.setLineDash([4, 3]);
      g.beginPath();
      g.moveTo(x, y);
      g.lineTo(w, y);
      g.stroke();
      g.setLineDash([]);
      g.fillStyle = a.inside ? '#6fdc8c' : '#ff7a6b';
      g.beginPath();
      g.arc(x, y, 5, 0, 2 * Math.PI);
      g.fill();
    };
    const run = async () => {
      const a = await kit.call(ctx.engine.trace<InsideOutside>('inside-outside', entry.name, req));
      if (!a) return;
      root.dataset.inside = String(a.inside);
      root.dataset.point = JSON.stringify(a.point);
      draw(a);
      const v = a.steps.find((st) => st.kind === 'verdict');
      const count = v && v.kind === 'verdict' ? `${v.crossings} crossings, winding number ${v.winding}, ` : '';
      verdict.textContent = `(${a.point[0].toFixed(2)}, ${a.point[1].toFixed(2)}): ${count}${a.inside ? 'inside' : 'outside'} by the ${req.rule.replace('_', '-')} rule — crossed edges in yellow`;
    };
    jobs.push(run);
  }

  if (kinds.includes('leaks')) {
    const entry = catalog.trace('leaks');
    const p = catalog.defaults<LeakParams>(entry);
    const wrap = document.createElement('div');
    wrap.className = 'is-leaks';
    wrap.innerHTML = '<div class="widget-controls" data-leaks="controls"></div><p data-role="leaks" aria-live="polite"></p>';
    box.append(wrap);
    const out = kit.q('leaks');
    const run = async () => {
      const v = await kit.call(ctx.engine.trace<LeakView>('leaks', entry.name, p));
      if (!v) return;
      const r = v.report;
      root.dataset.leaks = JSON.stringify(r);
      out.textContent =
        `${r.rays.toLocaleString('en')} rays aimed at the shared edges of ${r.triangles} triangles (${p.precision}): ` +
        `Möller–Trumbore ${r.moller_trumbore.leaks} leaks, ${r.moller_trumbore.double_hits} double hits · watertight ${r.watertight.leaks} leaks, ${r.watertight.double_hits} double hits`;
    };
    const ctl = wrap.querySelector<HTMLElement>('[data-leaks=controls]')!;
    for (const key of ['mesh', 'precision'] as const)
      ctl.append(
        select(key, key === 'mesh' ? 'leak test mesh' : 'leak test precision', catalog.options(entry, key).map((o) => ({ value: o, text: o })), p[key], (v) => {
          (p as Record<string, unknown>)[key] = v;
          void run();
        }),
      );
    jobs.push(run);
  }

  return { update: async () => void (await Promise.all(jobs.map((j) => j()))) };
}
