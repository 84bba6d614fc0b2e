// grid-traversal's formulas: the slides' equations for the current cell, filled in with the
// numbers of the core's trace — the potential exit faces (u·N_k > 0), each s_k (slide 68), the
// smallest one, tMax/tDelta, and the trial exit plane's sector (slide 69).

import katex from 'katex';
import type { GridFace, GridStep, GridTraversal } from '../engine/generated/core';
import { num } from './grid-traversal-view';

const AXIS = ['x', 'y', 'z'];
const tex = (src: string, display = true) => katex.renderToString(src, { displayMode: display, throwOnError: false, output: 'html' });
const tnum = (v: number | null | undefined) => num(v).replace('∞', '\\infty');
const vec = (v: (number | null)[]) => `(${v.map(tnum).join(',\\ ')})`;
const normal = (f: GridFace) => vec(f.normal).replace(/(^|[(,\s])1(?=[,)])/g, '$1+1');

/** The s_k line of one potential face: the general formula, the slide-68 form, the value. */
function sLine(f: GridFace, s: GridStep, exit: boolean): string {
  const k = AXIS[f.axis];
  const xk = f.normal[f.axis] > 0 ? s.cell[f.axis] + 1 : s.cell[f.axis];
  const colour = exit ? '\\textcolor{#e0a526}' : '';
  return (
    `s_{${k}${f.normal[f.axis] > 0 ? '+' : '-'}} = \\frac{-D_k - N_k\\cdot P_{in}}{N_k\\cdot u}` +
    ` = \\frac{${num(-f.d)} - (${num(f.n_dot_p)})}{${num(f.u_dot_n)}}` +
    ` = \\frac{${k}_k - ${k}_0}{u_${k}} = \\frac{${num(xk)} - ${num(s.p_in[f.axis])}}{${num(f.u_dot_n * f.normal[f.axis])}}` +
    ` = ${colour}{${num(f.s)}}`
  );
}

export function stepHtml(t: GridTraversal, k: number): string {
  const s = t.steps[k];
  if (!s) {
    return `<p class="gt-note">The ray misses the grid: its slab test against the grid's box finds no interval with t > 0.</p>`;
  }
  const potential = s.faces.filter((f) => f.potential);
  const others = s.faces.filter((f) => !f.potential);
  const parts: string[] = [];
  parts.push(
    `<div class="gt-line">${tex(`\\text{cell } (${s.cell.join(', ')}),\\quad P_{in} = ${vec(s.p_in)},\\quad u = ${vec(t.direction)}`)}</div>`,
  );
  parts.push(
    `<div class="gt-faces"><span>potential exit faces, ${tex('u\\cdot N_k > 0', false)}:</span> ` +
      potential.map((f) => `<b style="color:var(--c${f.axis})">${tex(`N = ${normal(f)}`, false)}</b>`).join(' ') +
      ` <span class="gt-muted">· not: ${others.map((f) => tex(`${normal(f)}\\,(${num(f.u_dot_n)})`, false)).join(' ')}</span></div>`,
  );
  for (const f of potential) parts.push(`<div class="gt-line" data-role="s" data-axis="${f.axis}" data-upper="${f.normal[f.axis] > 0}" data-value="${f.s}">${tex(sLine(f, s, s.exit.includes(f.axis)))}</div>`);
  const exitText = s.exit.length > 1 ? `the ${s.exit.map((a) => AXIS[a]).join(' and ')} faces at once (an edge or corner: a diagonal step)` : `the ${AXIS[s.exit[0]]} face`;
  parts.push(
    `<div class="gt-line">${tex(`P_{out} = P_{in} + s_{\\min}\\,u = ${vec(s.p_out)}`)}</div>` +
      `<p class="gt-note" data-role="exit">Smallest s<sub>k</sub>: the ray leaves through ${exitText}${s.last ? ' — and leaves the grid' : ''}.</p>`,
  );
  parts.push(
    `<div class="gt-line">${tex(
      `t_{\\max} = ${vec(s.t_max)}\\ \\ t_\\Delta = ${vec(s.t_delta)}\\quad (t_{in} = ${tnum(s.t_in)},\\ s_k = t_{\\max,k} - t_{in})`,
    )}</div>`,
  );
  const tr = s.trial;
  if (tr) {
    const m = AXIS[tr.axis];
    let verdict = `sector ${tr.sector}: ${tr.verdict}`;
    if (tr.sector === 0) verdict += ` — it leaves through the ${m} face`;
    else if (tr.sector <= 4) verdict += ` — it left through the ${AXIS[tr.exit[0]]} side first`;
    else verdict += `: ${tr.extra.map((f) => `s<sub>${AXIS[f.axis]}</sub> = ${num(f.s)}`).join(' vs ')}, the smaller wins (${tr.exit.map((a) => AXIS[a]).join(' and ')})`;
    parts.push(
      `<div class="gt-trial" data-role="trial" data-sector="${tr.sector}"><b>Trial exit plane</b> ⟂ ${m} (largest |u<sub>${m}</sub>|): ` +
        `${tex(`s_${m} = ${num(tr.s)},\\ P = ${vec(tr.point)}`, false)} → ${verdict}.` +
        ` <span class="gt-muted">${t.extra_calculations} of ${t.steps.length} cells needed the extra calculation.</span></div>`,
    );
  }
  return parts.join('');
}
