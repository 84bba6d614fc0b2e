// The inside-outside test of slide 60 as the core ran it: the concave polygon, the tested point
// and its test ray to +x, and the core's record of the even-odd (crossing) test one edge at a
// time — the edge's endpoints, whether it straddles the ray's line (one endpoint strictly above
// the point, the other at or below), on which side of the point it crosses, and the running
// count — in a table and on a stepper. The widget draws the record; it never counts itself.

import * as catalog from '../engine/catalog';
import type { InsideOutside, InsideOutsideRequest, PolygonStep } from '../engine/generated/core';
import { hiDpi } from '../ui/canvas';
import { select, slider } from '../ui/controls';
import type { Kit } from '../ui/kit';
import type { WidgetContext } from '../ui/registry';
import { Stepper } from '../ui/stepper';
import type { Shared } from './intersect-extras';
import { STEP } from './intersect-presets';

type Edge = Extract<PolygonStep, { kind: 'edge' }>;
type Verdict = Extract<PolygonStep, { kind: 'verdict' }>;

const pt = (p: [number, number]) => `(${p[0].toFixed(2)}, ${p[1].toFixed(2)})`;

/** Why edge `e` does or does not count, short enough for a table cell. */
export function edgeReason(e: Edge): string {
  if (!e.straddles) return 'no straddle';
  if (e.on_edge) return 'the point is on it';
  const x = e.crossing_x === null ? '' : ` at x = ${num(e.crossing_x)}`;
  return e.crosses ? `crosses right${x}: +1` : `crosses left${x}: not hit`;
}

/** A coordinate without trailing zeros (−2, 0.5, 2.95). */
const num = (v: number) => String(Number(v.toFixed(2)));
const short = (p: [number, number]) => `(${num(p[0])}, ${num(p[1])})`;

export function mountInsideOutside(kit: Kit, ctx: WidgetContext, root: HTMLElement, box: HTMLElement, shared: Shared) {
  const entry = catalog.trace('inside-outside');
  const base = catalog.defaults<InsideOutsideRequest>(entry);
  const req = (): InsideOutsideRequest => ({ ...base, point: shared.get().point as [number, number], rule: shared.get().rule as InsideOutsideRequest['rule'] });
  const wrap = document.createElement('div');
  wrap.className = 'is-io';
  wrap.innerHTML = `<canvas class="is-io-canvas" role="img" aria-label="the concave polygon, the tested point and its test ray"></canvas>
    <div class="is-io-side"><div class="widget-controls" data-io="controls"></div><p class="is-io-verdict" data-role="verdict" aria-live="polite"></p></div>
    <div class="is-io-steps"><div data-io="transport"></div>
      <div class="is-io-scroll" tabindex="0" role="region" aria-label="the steps of the inside-outside test"><table class="is-io-table" data-role="io-steps"><caption>edge by edge (straddle: one end strictly above the point, the other not)</caption>
      <thead><tr><th scope="col">edge</th><th scope="col">from → to</th><th scope="col">test</th><th scope="col">count</th></tr></thead><tbody></tbody></table></div></div>`;
  box.append(wrap);
  const canvas = wrap.querySelector<HTMLCanvasElement>('canvas')!;
  const body = wrap.querySelector('tbody')!;
  const scroll = wrap.querySelector<HTMLElement>('.is-io-scroll')!;
  const verdict = kit.q('verdict');
  const xs = base.polygon.map((p) => p[0]);
  const ys = base.polygon.map((p) => p[1]);
  const lo = [Math.min(...xs) - 0.5, Math.min(...ys) - 0.5];
  const hi = [Math.max(...xs) + 0.5, Math.max(...ys) + 0.5];
  let answer: InsideOutside | null = null;
  let edges: Edge[] = [];

  const draw = (a: InsideOutside, k: number) => {
    const { g, width: w, height: h } = hiDpi(canvas, { width: 240, height: 160 });
    const s = Math.min(w / (hi[0] - lo[0]), h / (hi[1] - lo[1]));
    const px = (p: [number, number]): [number, number] => [(p[0] - lo[0]) * s, h - (p[1] - lo[1]) * s];
    g.fillStyle = '#0b0d12';
    g.fillRect(0, 0, w, h);
    a.polygon.forEach((p, i) => {
      const e = edges[i];
      const done = e && i <= k;
      g.strokeStyle = i === k ? '#5ec8ff' : done && e.crosses ? '#f3e38a' : '#8a90a0';
      g.lineWidth = i === k || (done && e.crosses) ? 3 : 1.5;
      g.beginPath();
      g.moveTo(...px(p));
      g.lineTo(...px(a.polygon[(i + 1) % a.polygon.length]));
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
    const cur = edges[k];
    if (cur?.crossing_x !== null && cur?.crossing_x !== undefined) {
      const [cx] = px([cur.crossing_x, a.point[1]]);
      g.strokeStyle = cur.crosses ? '#f3e38a' : '#ff7a6b';
      g.strokeRect(cx - 4, y - 4, 8, 8);
    }
    g.fillStyle = a.inside ? '#6fdc8c' : '#ff7a6b';
    g.beginPath();
    g.arc(x, y, 5, 0, 2 * Math.PI);
    g.fill();
  };

  const show = (k: number) => {
    if (!answer) return;
    [...body.rows].forEach((r, i) => r.toggleAttribute('data-current', i === k));
    // The current row scrolled into its own box (never the page).
    const row = body.rows[k];
    if (row) {
      const r = row.getBoundingClientRect();
      const b = scroll.getBoundingClientRect();
      if (r.top < b.top) scroll.scrollTop -= b.top - r.top;
      else if (r.bottom > b.bottom) scroll.scrollTop += r.bottom - b.bottom;
    }
    if (shared.get()[STEP] !== k) shared.set(STEP, k, false);
    root.dataset.step = String(k);
    draw(answer, k);
  };
  const stepper = new Stepper({
    onStep: show,
    label: (k) => {
      const e = edges[k];
      return e ? `edge ${e.edge} of ${edges.length}: ${e.crosses ? 'crosses' : 'no crossing'}, count ${e.crossings}` : '';
    },
  });
  kit.onDestroy(() => stepper.destroy());
  wrap.querySelector('[data-io=transport]')!.replaceWith(stepper.el);

  const controls = wrap.querySelector<HTMLElement>('[data-io=controls]')!;
  const coord = (k: 0 | 1, label: string) =>
    slider({ key: `point-${label}`, label: `point ${label}`, min: lo[k], max: hi[k], step: 0.05, value: req().point[k], digits: 2 }, (v) => {
      const p = [...req().point] as [number, number];
      p[k] = v;
      shared.set('point', p, false);
      void run();
    });
  let sliders = [coord(0, 'x'), coord(1, 'y')];
  const rule = () =>
    select('rule', 'fill rule', catalog.options(entry, 'rule').map((o) => ({ value: o, text: o.replace('_', '-') })), req().rule, (v) => {
      shared.set('rule', v, false);
      void run();
    });

  const run = async () => {
    const r = req();
    const a = await kit.call(ctx.engine.trace<InsideOutside>('inside-outside', entry.name, r));
    if (!a) return;
    answer = a;
    edges = a.steps.filter((s): s is Edge => s.kind === 'edge');
    const v = a.steps.find((s): s is Verdict => s.kind === 'verdict');
    root.dataset.inside = String(a.inside);
    root.dataset.point = JSON.stringify(a.point);
    root.dataset.ioSteps = JSON.stringify(edges.map((e) => ({ edge: e.edge, from: e.from, to: e.to, straddles: e.straddles, crosses: e.crosses, crossings: e.crossings })));
    body.replaceChildren(
      ...edges.map((e) => {
        const tr = document.createElement('tr');
        tr.dataset.crosses = String(e.crosses);
        for (const text of [String(e.edge), `${short(e.from)}→${short(e.to)}`, edgeReason(e), String(r.rule === 'non_zero' ? e.winding : e.crossings)]) {
          const td = document.createElement('td');
          td.textContent = text;
          tr.append(td);
        }
        return tr;
      }),
    );
    const count = v ? `${v.crossings} crossings (${v.crossings % 2 ? 'odd' : 'even'}), winding number ${v.winding}, ` : '';
    verdict.textContent = `${pt(a.point)}: ${count}${a.inside ? 'inside' : 'outside'} by the ${r.rule.replace('_', '-')} rule — crossed edges in yellow, the current one in blue`;
    stepper.setCount(edges.length, Number(shared.get()[STEP] ?? 0));
  };

  return {
    run,
    /** Puts the controls back to the shared state (after a link or a preset). */
    sync() {
      sliders = [coord(0, 'x'), coord(1, 'y')];
      controls.replaceChildren(...sliders.map((s) => s.el), rule());
    },
  };
}
