// form-factor's view: the core's lines of the two patches, the hemisphere and the projections
// drawn on a canvas; the unit circle seen from above with the projected patch; the numbers of
// every method. Every coordinate and number comes from the core's `form-factor` trace.

import type { FormFactorAnswer, MethodResult, Polyline } from '../engine/generated/core';
import { hiDpi } from '../ui/canvas';
import { PLOT_LAYOUT } from './form-factor-plot';

export const LAYOUT = `<div class="ff">
  <div class="rad-pair">
    <figure><canvas class="ff-diagram" data-role="diagram" tabindex="0"
      aria-label="patch i with the hemisphere over its centre, patch j, and patch j projected onto the hemisphere and down onto its base; drag to turn the view"></canvas>
      <figcaption>patch <i>i</i> (blue), patch <i>j</i> (orange), <i>j</i> on the hemisphere and on its base · drag to turn</figcaption></figure>
    <figure><canvas class="ff-disc" data-role="disc" aria-label="the unit circle under the hemisphere with the projected patch"></canvas>
      <figcaption data-role="disc-caption">the base circle from above</figcaption></figure>
  </div>
  <table class="rad-numbers" data-role="numbers"></table>
  <div class="rad-note" data-role="geometry"></div>
  ${PLOT_LAYOUT}
  <div data-role="chrome"></div>
  <div class="widget-controls" data-role="controls"></div>
</div>`;

const STYLE: Record<string, { stroke: string; fill?: string; width: number; dash?: number[] }> = {
  source: { stroke: '#6fb6ff', fill: 'rgba(111, 182, 255, 0.28)', width: 1.6 },
  target: { stroke: '#ff9a3c', fill: 'rgba(255, 154, 60, 0.30)', width: 1.6 },
  hemisphere: { stroke: 'rgba(220, 225, 235, 0.45)', width: 1 },
  'on-hemisphere': { stroke: '#ffcf5c', fill: 'rgba(255, 207, 92, 0.25)', width: 1.4 },
  'on-disc': { stroke: '#ffe08a', fill: 'rgba(255, 224, 138, 0.55)', width: 1.2 },
  ray: { stroke: 'rgba(255, 154, 60, 0.7)', width: 1, dash: [4, 3] },
  drop: { stroke: 'rgba(255, 224, 138, 0.7)', width: 1, dash: [2, 3] },
  normal: { stroke: '#e8ecf4', width: 1.6 },
  centres: { stroke: 'rgba(232, 236, 244, 0.6)', width: 1, dash: [6, 4] },
};

function path(g: CanvasRenderingContext2D, pts: [number, number][], closed: boolean, sx: number, sy: number) {
  g.beginPath();
  pts.forEach(([x, y], k) => (k ? g.lineTo(x * sx, y * sy) : g.moveTo(x * sx, y * sy)));
  if (closed) g.closePath();
}

/** Draws the answer's lines (computed for a `width × height` picture) on `canvas`. */
export function drawDiagram(canvas: HTMLCanvasElement, a: FormFactorAnswer, width: number, height: number) {
  const { g, width: w, height: h } = hiDpi(canvas, { width, height });
  g.fillStyle = '#0d1018';
  g.fillRect(0, 0, w, h);
  const order = ['hemisphere', 'source', 'on-disc', 'drop', 'ray', 'on-hemisphere', 'target', 'centres', 'normal'];
  const lines = [...a.lines].sort((p: Polyline, q: Polyline) => order.indexOf(p.kind) - order.indexOf(q.kind));
  for (const l of lines) {
    const st = STYLE[l.kind] ?? STYLE.hemisphere;
    path(g, l.points as [number, number][], l.closed, w / width, h / height);
    if (st.fill && l.closed) {
      g.fillStyle = st.fill;
      g.fill();
    }
    g.setLineDash(st.dash ?? []);
    g.strokeStyle = st.stroke;
    g.lineWidth = st.width;
    g.stroke();
  }
  g.setLineDash([]);
}

/** The base circle from above with the projected outline filled: its share of the circle is the
 * point's form factor. */
export function drawDisc(canvas: HTMLCanvasElement, a: FormFactorAnswer) {
  const { g, width: w, height: h } = hiDpi(canvas, { width: 200, height: 200 });
  const r = 0.44 * Math.min(w, h);
  const [cx, cy] = [w / 2, h / 2];
  g.fillStyle = '#0d1018';
  g.fillRect(0, 0, w, h);
  g.beginPath();
  g.arc(cx, cy, r, 0, 2 * Math.PI);
  g.fillStyle = 'rgba(111, 182, 255, 0.16)';
  g.fill();
  g.strokeStyle = 'rgba(220, 225, 235, 0.7)';
  g.lineWidth = 1.2;
  g.stroke();
  const disc = a.nusselt.disc as [number, number][];
  if (disc.length >= 3) {
    // Seen from above: the frame's first tangent to the right, the second up.
    path(g, disc.map(([x, y]) => [cx + r * x, cy - r * y]), true, 1, 1);
    g.fillStyle = a.nusselt.faces_away ? 'rgba(160, 160, 160, 0.45)' : 'rgba(255, 207, 92, 0.75)';
    g.fill();
    g.strokeStyle = '#ffe08a';
    g.stroke();
  }
  g.fillStyle = '#e8ecf4';
  g.beginPath();
  g.arc(cx, cy, 2.5, 0, 2 * Math.PI);
  g.fill();
}

const f6 = (v: number) => v.toFixed(6);
const us = (s: number) => (s * 1e3 >= 1 ? `${(s * 1e3).toFixed(2)} ms` : `${(s * 1e6).toFixed(0)} µs`);

/** The numbers: each method's F_ij, its error against the analytic value, its time. */
export function showNumbers(table: HTMLElement, a: FormFactorAnswer, res: number, k: number, samples: number) {
  const row = (key: string, name: string, m: MethodResult, extra = '', time = true) =>
    `<tr data-method="${key}" data-value="${m.form_factor}"><td>${name}</td><td>${f6(m.form_factor)}${extra}</td><td>${key === 'analytic' ? '—' : m.error.toExponential(2)}</td><td>${time ? us(m.seconds) : '—'}</td></tr>`;
  const se = a.montecarlo.standard_error;
  table.innerHTML =
    `<tr><th>method</th><th>F<sub>ij</sub></th><th>|error|</th><th>time</th></tr>` +
    row('analytic', 'analytic (reference)', a.analytic) +
    row('hemicube', `hemicube ${res}², ${k}×${k}`, a.hemicube) +
    row('montecarlo', `Monte Carlo, ${samples.toLocaleString('en')} samples`, a.montecarlo, se === null ? '' : ` ± ${se.toExponential(1)}`) +
    row('small-patch', 'cos φ<sub>i</sub> cos φ<sub>j</sub> A<sub>j</sub> / (π r²)', a.small_patch, '', false) +
    `<tr data-method="nusselt" data-value="${a.nusselt.covered_fraction}"><td>covered share of the circle</td><td>${f6(a.nusselt.covered_fraction)}</td><td>point at the centre</td><td>—</td></tr>`;  // The Monte Carlo estimate's standard error, for a check against a closed form.
  table.querySelector<HTMLElement>('tr[data-method=montecarlo]')!.dataset.se = se === null ? '' : String(se);
}

export function showGeometry(el: HTMLElement, a: FormFactorAnswer) {
  const g = a.geometry;
  const away = a.nusselt.faces_away ? ' Patch j turns its back to the centre of i: it receives nothing (F = 0), though it still covers part of the circle.' : '';
  el.innerHTML =
    `r = ${g.r.toFixed(3)}, φ<sub>i</sub> = ${g.phi_i_deg.toFixed(1)}°, φ<sub>j</sub> = ${g.phi_j_deg.toFixed(1)}°, ` +
    `A<sub>i</sub> = ${g.area_i.toFixed(3)}, A<sub>j</sub> = ${g.area_j.toFixed(3)} · reciprocity: F<sub>ji</sub> = F<sub>ij</sub> A<sub>i</sub>/A<sub>j</sub> = ${f6(a.reciprocal)} · ` +
    `exact point form factor at the centre ${f6(a.nusselt.exact)}.${away}`;
}
