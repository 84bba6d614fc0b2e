// hemicube's view: the layout, and the row of form factors the core computed — per surface with
// its item-buffer colour, and the largest single targets.

import type { HemicubeStatsView } from '../engine/generated/core';

export const LAYOUT = (side: number) => `<div class="hc">
  <div class="rad-pair">
    <figure><canvas data-role="scene" width="${side}" height="${side}" tabindex="0"
      aria-label="the Cornell box's patches; click one to put the hemicube on it"></canvas>
      <figcaption>click a patch to put the hemicube on it</figcaption></figure>
    <figure><canvas data-role="items" width="${side}" height="${side}"
      aria-label="the hemicube's five faces unfolded: the patch each pixel sees"></canvas>
      <figcaption>item buffer: the nearest patch in each pixel</figcaption></figure>
    <figure><canvas data-role="deltas" width="${side}" height="${side}"
      aria-label="the delta form factor of each hemicube pixel"></canvas>
      <figcaption>delta form factors ΔF (√ scale)</figcaption></figure>
    <div class="hc-row" data-role="row"></div>
  </div>
  <div class="rad-note" data-role="note"></div>
  <div data-role="chrome"></div>
  <div class="widget-controls" data-role="controls"></div>
</div>`;

const rgb = (c: number[]) => `rgb(${c.map((x) => Math.round(255 * Math.min(1, Math.max(0, x)))).join(',')})`;

/** The row F_ij per surface (bars) and its largest targets. */
export function showRow(box: HTMLElement, note: HTMLElement, st: HemicubeStatsView) {
  const largest = Math.max(1e-12, ...st.per_surface.map((s) => s.form_factor));
  box.innerHTML =
    `<table class="rad-numbers"><tr><th>seen surface</th><th>Σ F<sub>ij</sub></th></tr>` +
    st.per_surface
      .map(
        (s, k) =>
          `<tr data-surface="${s.surface}" data-value="${s.form_factor}"><td><span class="rad-swatch" style="background:${rgb(st.palette[k] ?? [1, 1, 1])}"></span>${s.surface}</td>` +
          `<td><span class="rad-bar" style="width:${(2.6 * s.form_factor) / largest}rem"></span> ${s.form_factor.toFixed(4)}</td></tr>`,
      )
      .join('') +
    `<tr><td>row sum Σ<sub>j</sub> F<sub>ij</sub></td><td data-role="row-sum">${st.row_sum.toFixed(4)}</td></tr></table>`;
  const top = st.top
    .slice(0, 4)
    .map((t) => `${t.surface} #${t.element}: ${t.form_factor.toFixed(4)}`)
    .join(', ');
  note.innerHTML =
    `Patch ${st.patch} (${st.surface}, area ${st.area.toFixed(0)}) of ${st.elements}; hemicube ${st.resolution}² on top, four half faces. ` +
    `Largest F<sub>ij</sub>: ${top}. ${st.back_facing} patches seen from behind hide what lies beyond but receive nothing; ` +
    `the rest of the sum to 1 leaves through the open front of the box. ${st.work.fragments.toLocaleString('en')} pixels drawn, ${st.work.depth_rejected.toLocaleString('en')} lost the depth test.`;
}
