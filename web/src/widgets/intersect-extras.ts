// The traces beside an intersection widget's picture, each drawn from what the core returns:
// the naive and stable f32 sphere errors against distance (log-log), the inside-outside test of
// a point against the catalog's concave polygon edge by edge (./intersect-inside-outside), and
// the count of rays that leak through or hit twice at shared edges for Möller–Trumbore against
// the watertight test. Their settings live in the widget's state (`Shared`), so links keep them.

import * as catalog from '../engine/catalog';
import type { LeakParams, LeakView, PrecisionParams, PrecisionPoint } from '../engine/generated/core';
import { select } from '../ui/controls';
import type { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { WidgetContext } from '../ui/registry';
import { mountInsideOutside } from './intersect-inside-outside';
import type { Extra, Params } from './intersect-presets';

export interface Extras {
  update(): Promise<void>;
  /** Puts the extras' controls back to the shared state (after a link or a preset). */
  sync(): void;
}

/** The widget's state as the extras see it: they read it and set their own fields in it. */
export interface Shared {
  get(): Params;
  /** Sets field `k` (reported as widget state); `redraw` reruns every extra. */
  set(k: string, v: unknown, redraw: boolean): void;
}

export function mountExtras(kit: Kit, ctx: WidgetContext, root: HTMLElement, kinds: Extra[], shared: Shared): Extras {
  const box = kit.q('extras');
  const jobs: (() => Promise<void>)[] = [];
  const syncs: (() => void)[] = [];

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
      const r = Number(shared.get().radius);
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
    const io = mountInsideOutside(kit, ctx, root, box, shared);
    jobs.push(io.run);
    syncs.push(io.sync);
  }

  if (kinds.includes('leaks')) {
    const entry = catalog.trace('leaks');
    const base = catalog.defaults<LeakParams>(entry);
    const params = (): LeakParams => ({ ...base, mesh: shared.get().leak_mesh as LeakParams['mesh'], precision: shared.get().leak_precision as LeakParams['precision'] });
    const wrap = document.createElement('div');
    wrap.className = 'is-leaks';
    wrap.innerHTML = '<div class="widget-controls" data-leaks="controls"></div><p data-role="leaks" aria-live="polite"></p>';
    box.append(wrap);
    const out = kit.q('leaks');
    const run = async () => {
      const p = params();
      const v = await kit.call(ctx.engine.trace<LeakView>('leaks', entry.name, p));
      if (!v) return;
      const r = v.report;
      root.dataset.leaks = JSON.stringify(r);
      out.textContent =
        `${r.rays.toLocaleString('en')} rays aimed at the shared edges of ${r.triangles} triangles (${p.precision}): ` +
        `Möller–Trumbore ${r.moller_trumbore.leaks} leaks, ${r.moller_trumbore.double_hits} double hits · watertight ${r.watertight.leaks} leaks, ${r.watertight.double_hits} double hits`;
    };
    const ctl = wrap.querySelector<HTMLElement>('[data-leaks=controls]')!;
    syncs.push(() =>
      ctl.replaceChildren(
        ...(['mesh', 'precision'] as const).map((key) =>
          select(key, key === 'mesh' ? 'leak test mesh' : 'leak test precision', catalog.options(entry, key).map((o) => ({ value: o, text: o })), params()[key], (v) => {
            shared.set(`leak_${key}`, v, false);
            void run();
          }),
        ),
      ),
    );
    jobs.push(run);
  }

  return { update: async () => void (await Promise.all(jobs.map((j) => j()))), sync: () => syncs.forEach((f) => f()) };
}
