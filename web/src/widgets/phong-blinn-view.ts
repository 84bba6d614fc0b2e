// phong-blinn's view: the three images (Phong, Blinn, their difference), the vector figure with
// its numbers, and the fit's line — every number from the core's stats.

import type { PhongBlinnStats, VectorStats } from '../engine/generated/core';

export function layout(side: number, figure: [number, number]): string {
  const fig = (role: string, caption: string, label: string) => `<figure><canvas data-role="${role}" width="${side}" height="${side}"
      aria-label="${label}"></canvas><figcaption data-role="${role}-caption">${caption}</figcaption></figure>`;
  return `<div class="il">
    <div class="il-row" style="--cols:3">
      ${fig('phong', 'Phong (V·R)<sup>n</sup>', 'Phong specular term; drag to read the vectors at a point')}
      ${fig('blinn', 'Blinn (N·H)<sup>n′</sup>', 'Blinn specular term; drag to read the vectors at a point')}
      ${fig('difference', 'Blinn − Phong', 'difference of the two; drag to move the highlight')}
    </div>
    <div class="il-note" data-role="fit"></div>
    <div class="il-main il-side">
      <canvas class="il-image" data-role="vectors" width="${figure[0]}" height="${figure[1]}" style="aspect-ratio:${figure[0]}/${figure[1]};max-width:34vh"
        aria-label="the vectors N, L, R, V and H at the chosen point"></canvas>
      <table class="il-numbers" data-role="numbers"></table>
    </div>
    <div data-role="chrome"></div>
    <div class="widget-controls" data-role="controls"></div></div>`;
}

const f = (v: number | null | undefined, d = 3) => (v === null || v === undefined ? '—' : v.toFixed(d));

/** The fit's line. */
export function fitText(st: PhongBlinnStats): string {
  const fit = st.fit;
  return (
    `n = ${st.phong_ns} → n′ = <b>${f(st.blinn_ns, 1)}</b> (${st.blinn}) · fitted n′ = ${f(fit.blinn_ns, 1)} = ${f(fit.factor, 2)}·n, RMSE ${fit.rmse.toExponential(2)}` +
    ` · classic 4n = ${f(fit.classic_ns, 0)}, RMSE ${fit.classic_rmse.toExponential(2)} · same n, RMSE ${fit.same_rmse.toExponential(2)} · image difference RMSE ${st.rmse.toExponential(2)}, max ${f(st.max_difference)}`
  );
}

/** The numbers at the probed point. */
export function numbers(v: VectorStats): string {
  if (!v.hit) return '<tr><td>the point is off the sphere</td></tr>';
  const row = (name: string, value: string) => `<tr><th>${name}</th><td>${value}</td></tr>`;
  return [
    row('N·L', f(v.n_dot_l)),
    row('V·R = cos φ', `${f(v.v_dot_r)} (φ = ${f(v.phi_deg, 1)}°)`),
    row('N·H', v.n_dot_h === null ? 'H undefined' : `${f(v.n_dot_h)} (∠NH = ${f(v.half_deg, 1)}°)`),
    row('k<sub>a</sub>I<sub>a</sub>', f(v.ambient)),
    row('k<sub>d</sub>I<sub>l</sub>(N·L)', f(v.diffuse)),
    row(`k<sub>s</sub>I<sub>l</sub>(V·R)<sup>${v.phong_ns}</sup>`, f(v.phong, 4)),
    row(`k<sub>s</sub>I<sub>l</sub>(N·H)<sup>${f(v.blinn_ns, 1)}</sup>`, f(v.blinn, 4)),
  ].join('');
}
