// The numbers of one bump-probe answer, as the "Bump Mapping Calculation" slides write them:
// the surface frame P_u, P_v, N = P_u × P_v, n; the map's finite differences; the two terms
// b_v (P_u × n) and b_u (n × P_v); N' and its unit vector. Everything shown is replayed from the
// core's record of the renderer's own computation at that pixel.

import type { BumpAnswer, BumpStep } from '../engine/generated/core';

const f = (x: number) => (Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-3 && x !== 0) ? x.toExponential(2) : x.toFixed(4));
const v = (a: number[]) => `(${a.map(f).join(', ')})`;

type Of<K extends BumpStep['kind']> = Extract<BumpStep, { kind: K }>;

function step<K extends BumpStep['kind']>(a: BumpAnswer, kind: K): Of<K> | undefined {
  return a.steps.find((s): s is Of<K> => s.kind === kind);
}

/** The readout's HTML: `full` for the calculation slides, else n, N' and the tilt only. */
export function bumpNumbers(a: BumpAnswer | null, full: boolean): string {
  if (!a) return 'Click on the object to see the bump calculation at that point.';
  if (!a.hit) return 'That pixel shows no surface: click on the object.';
  const s = step(a, 'surface');
  const r = step(a, 'result');
  if (!s || !r || a.b_u === null || a.b_v === null) {
    return 'The surface here has no bump map (or no tangent frame): the interpolated normal is used as it is.';
  }
  const rows: [string, string, string][] = [];
  const uv = a.uv ? `(u, v) = ${v(a.uv)}` : '';
  if (full) {
    const d = step(a, 'differences');
    const t = step(a, 'terms');
    rows.push(['p_u', 'P<sub>u</sub>', v(s.p_u)], ['p_v', 'P<sub>v</sub>', v(s.p_v)], ['big_n', 'N = P<sub>u</sub> × P<sub>v</sub>', v(s.big_n)], ['n', 'n = N/|N|', v(s.n)]);
    if (d) {
      rows.push([
        'differences',
        'map differences (s, t)',
        `b(s±Δs) = ${f(d.b_u_plus)}, ${f(d.b_u_minus)} over ${f(d.span_u)}; b(t±Δt) = ${f(d.b_v_plus)}, ${f(d.b_v_minus)} over ${f(d.span_v)}`,
      ]);
    }
    rows.push(['b_u', 'b<sub>u</sub>, b<sub>v</sub> (per u, v)', `${f(a.b_u)}, ${f(a.b_v)}`]);
    if (t) rows.push(['terms', 'b<sub>v</sub>(P<sub>u</sub>×n), b<sub>u</sub>(n×P<sub>v</sub>)', `${v(t.b_v_pu_x_n)}, ${v(t.b_u_n_x_pv)}`]);
    rows.push(['n_prime', "N' = N + both terms", v(r.n_prime)]);
  } else {
    rows.push(['n', 'n (geometry)', v(s.n)]);
  }
  rows.push(['n_prime_unit', "N'/|N'| (shading)", v(r.n_prime_unit)]);
  rows.push(['tilt', "angle between n and N'", `${(a.tilt_deg ?? 0).toFixed(2)}°`]);
  return (
    `<div class="bn-where">${uv}</div><table class="bn-table"><tbody>` +
    rows.map(([k, label, value]) => `<tr data-value="${k}"><th scope="row">${label}</th><td>${value}</td></tr>`).join('') +
    '</tbody></table>'
  );
}
