// radiosity-matrix's view: the layout, the selected row's equation filled in with the core's
// numbers, and the table of every patch's ρ, E, B with the selected row's and column's entries.

import type { MatrixStats } from '../engine/generated/core';

export const LAYOUT = (side: number, scene: number) => `<div class="rm">
  <div class="rad-pair">
    <figure><canvas data-role="matrix" width="${side}" height="${side}" tabindex="0"
      aria-label="the matrix I − ρF, one cell per pair of patches; click a cell to select its row and column"></canvas>
      <figcaption data-role="matrix-caption">I − ρF: click a cell</figcaption></figure>
    <figure><canvas data-role="scene" width="${scene}" height="${scene}"
      aria-label="the scene's patches with the selected row's patch outlined"></canvas>
      <figcaption>patch <i>i</i> of the selected row, outlined</figcaption></figure>
  </div>
  <div class="rad-note rm-equation" data-role="equation" aria-live="polite"></div>
  <div data-role="chrome"></div>
  <div class="widget-controls" data-role="controls"></div>
  <div class="rm-table" data-role="table" tabindex="0" role="region" aria-label="every patch: reflectance, emission, radiosity and the selected entries"></div>
</div>`;

const CHANNEL = ['red', 'green', 'blue'];
const n4 = (v: number) => (Math.abs(v) < 1e-4 && v !== 0 ? v.toExponential(2) : v.toFixed(4));

/** The selected row as the slide writes it, `B_i − ρ_i Σ_j F_ij B_j = E_i`, with its numbers; and
 * the selected cell's reciprocity. */
export function showEquation(el: HTMLElement, m: MatrixStats) {
  const i = m.row, j = m.column;
  el.innerHTML =
    `<div>Row ${i} (${m.names[i]}), ${CHANNEL[m.channel]} channel: ` +
    `B<sub>${i}</sub> − ρ<sub>${i}</sub> Σ<sub>j</sub> F<sub>${i}j</sub> B<sub>j</sub> = ` +
    `${n4(m.b[i])} − ${n4(m.rho[i])} × ${n4(m.gathered)} = <b data-role="lhs">${n4(m.lhs)}</b> = E<sub>${i}</sub> = ${n4(m.e[i])}</div>` +
    `<div>Cell (${i}, ${j}): −ρ<sub>${i}</sub>F<sub>${i}${j}</sub> = ${n4(m.matrix[i * m.n + j])} · ` +
    `F<sub>${i}${j}</sub> = ${n4(m.f_ij)}, F<sub>${j}${i}</sub> = ${n4(m.f_ji)}, ` +
    `A<sub>${i}</sub>F<sub>${i}${j}</sub> − A<sub>${j}</sub>F<sub>${j}${i}</sub> = ${m.reciprocity.toExponential(1)} · ` +
    `Σ<sub>j</sub> F<sub>${i}j</sub> = ${n4(m.row_sums[i])} · ${m.n}² = ${(m.n * m.n).toLocaleString('en')} entries</div>`;
}

/** One line per patch k: its surface, ρ_k, E_k, B_k, and the entries (i, k) of the selected row
 * and (k, j) of the selected column. */
export function showTable(el: HTMLElement, m: MatrixStats) {
  const i = m.row, j = m.column;
  const rows = m.names
    .map((name, k) => {
      const cls = k === i || k === j ? ' class="rm-selected"' : '';
      return `<tr${cls}><td>${k}</td><td>${name}</td><td>${n4(m.rho[k])}</td><td>${n4(m.e[k])}</td><td>${n4(m.b[k])}</td>` +
        `<td>${n4(m.matrix[i * m.n + k])}</td><td>${n4(m.matrix[k * m.n + j])}</td></tr>`;
    })
    .join('');
  el.innerHTML =
    `<table class="rad-numbers"><tr><th>k</th><th>surface</th><th>ρ<sub>k</sub></th><th>E<sub>k</sub></th><th>B<sub>k</sub></th>` +
    `<th>row ${i}: m<sub>${i}k</sub></th><th>column ${j}: m<sub>k${j}</sub></th></tr>${rows}</table>`;
}
