// gouraud-stepper's formulas: the slide's equations for the current step, filled in with the
// numbers the core recorded (slide 26 direct, slide 27 incremental), and the difference line.

import katex from 'katex';
import type { EdgeTerms, Gouraud, ScanlineTerms } from '../engine/generated/core';
import { num, val, type Step } from './gouraud-stepper-view';

/** A signed term after a `+`: negative numbers in parentheses. */
const signed = (t: string) => (t.startsWith('-') ? `(${t})` : t);
/** A tiny difference in scientific notation (0 stays 0). */
function sci(v: number): string {
  if (v === 0) return '0';
  const [m, e] = v.toExponential(1).split('e');
  return `${m}·10<sup>${Number(e)}</sup>`;
}
const tex = (src: string) => katex.renderToString(src, { displayMode: true, throwOnError: false, output: 'html' });
const formula = (role: string, value: number, src: string) => `<div class="gs-formula" data-role="${role}" data-value="${value}">${tex(src)}</div>`;

/** I4 or I5 with the recorded terms; `prev` is the value of the scanline above (incremental). */
function edgeTex(name: '4' | '5', e: EdgeTerms, ys: number, prev: EdgeTerms | null): string {
  const [a, b] = [e.edge[0] + 1, e.edge[1] + 1];
  const I = `I_${name}`;
  if (e.stepped && prev) {
    return (
      `\\begin{aligned}${I}' &= ${I} + \\Delta I, \\quad \\Delta I = \\frac{I_${a} - I_${b}}{y_${a} - y_${b}}` +
      ` = \\frac{${num(e.i1)} - ${num(e.i2)}}{${num(e.y1)} - ${num(e.y2)}} = ${val(e.delta_i)}\\\\` +
      `&= ${val(prev.i)} + ${signed(val(e.delta_i))} = \\textcolor{#5ec8ff}{${val(e.i)}}\\end{aligned}`
    );
  }
  return (
    `\\begin{aligned}${I} &= \\frac{y_${name} - y_${b}}{y_${a} - y_${b}}\\, I_${a} + \\frac{y_${a} - y_${name}}{y_${a} - y_${b}}\\, I_${b}\\\\` +
    `&= \\underbrace{\\frac{${num(ys)} - ${num(e.y2)}}{${num(e.y1)} - ${num(e.y2)}}}_{${val(e.w1)}} \\cdot ${num(e.i1)}` +
    ` + \\underbrace{\\frac{${num(e.y1)} - ${num(ys)}}{${num(e.y1)} - ${num(e.y2)}}}_{${val(e.w2)}} \\cdot ${num(e.i2)}` +
    ` = \\textcolor{#5ec8ff}{${val(e.i)}}\\end{aligned}`
  );
}

function pixelTex(sl: ScanlineTerms, p: number, incremental: boolean): string {
  const px = sl.pixels[p];
  const [x4, x5, i4, i5] = [sl.i4.x, sl.i5.x, sl.i4.i, sl.i5.i];
  if (incremental && p > 0) {
    const prev = sl.pixels[p - 1];
    return (
      `\\begin{aligned}I_p' &= I_p + \\Delta I_p, \\quad \\Delta I_p = \\frac{I_5 - I_4}{x_5 - x_4}` +
      ` = \\frac{${val(i5)} - ${val(i4)}}{${val(x5)} - ${val(x4)}} = ${val(sl.delta_ip)}\\\\` +
      `&= ${val(prev.i)} + ${signed(val(sl.delta_ip))} = \\textcolor{#ff5fa2}{${val(px.i)}}\\end{aligned}`
    );
  }
  return (
    `\\begin{aligned}I_p &= \\frac{x_5 - x_p}{x_5 - x_4}\\, I_4 + \\frac{x_p - x_4}{x_5 - x_4}\\, I_5\\\\` +
    `&= \\underbrace{\\frac{${val(x5)} - ${num(px.xp)}}{${val(x5)} - ${val(x4)}}}_{${val(px.w4)}} \\cdot ${val(i4)}` +
    ` + \\underbrace{\\frac{${num(px.xp)} - ${val(x4)}}{${val(x5)} - ${val(x4)}}}_{${val(px.w5)}} \\cdot ${val(i5)}` +
    ` = \\textcolor{#ff5fa2}{${val(px.i)}}\\end{aligned}`
  );
}

/** The edge terms of the scanline above on the same edge, for the incremental form. */
const above = (lines: ScanlineTerms[], s: number, side: 'i4' | 'i5') =>
  s > 0 && lines[s - 1][side].edge.join() === lines[s][side].edge.join() ? lines[s - 1][side] : null;

/** The caption and formulas of step `cur`, the largest |incremental − direct| so far (recorded by
 * the core, `worst_so_far`) and the difference line. */
export function stepText(g: Gouraud | null, cur: Step, incremental: boolean) {
  const lines = g?.trace?.scanlines ?? [];
  const last = lines[lines.length - 1];
  let math: string;
  let worst: number;
  let here: number | null = null;
  if (cur.s < 0) {
    const nPixels = lines.reduce((n, sl) => n + sl.pixels.length, 0);
    worst = last ? (last.pixels[last.pixels.length - 1]?.worst_so_far ?? last.worst_so_far) : 0;
    math = lines.length
      ? `<p class="gs-caption">All ${lines.length} scanlines done: ${nPixels} pixel centres covered, each shaded with the
         I<sub>p</sub> the core recorded. Step back, or go to the first step to replay.</p>`
      : `<p class="gs-caption">The triangle covers no pixel centre (it is too thin or has zero area), so nothing is shaded.
         Drag a vertex to open it up.</p>`;
  } else {
    const sl = lines[cur.s];
    const px = cur.p >= 0 ? sl.pixels[cur.p] : null;
    math = `<p class="gs-caption">Scanline ${cur.s + 1} of ${lines.length}: row ${sl.row}, y<sub>4</sub> = y<sub>5</sub> = y<sub>s</sub> = ${num(sl.ys)};
        x<sub>4</sub> = ${val(sl.i4.x)}, x<sub>5</sub> = ${val(sl.i5.x)}${
          px ? `; pixel ${cur.p + 1} of ${sl.pixels.length}: column ${px.x}, x<sub>p</sub> = ${num(px.xp)}` : sl.pixels.length ? '' : ' — no pixel centre lies between them'
        }</p>`;
    if (px) {
      math += formula('formula-ip', px.i, pixelTex(sl, cur.p, incremental));
      worst = px.worst_so_far;
      here = Math.abs(px.i - px.i_direct);
    } else {
      math +=
        formula('formula-i4', sl.i4.i, edgeTex('4', sl.i4, sl.ys, above(lines, cur.s, 'i4'))) +
        formula('formula-i5', sl.i5.i, edgeTex('5', sl.i5, sl.ys, above(lines, cur.s, 'i5')));
      worst = sl.worst_so_far;
      here = Math.max(Math.abs(sl.i4.i - sl.i4.i_direct), Math.abs(sl.i5.i - sl.i5.i_direct));
    }
  }
  const bound = g?.bound ?? 0;
  const difference = incremental
    ? `incremental − direct: ${here === null ? '' : `here ${sci(here)} · `}largest so far ${sci(worst)} · bound ${sci(bound)}
         <span class="gs-hint">(f64; far below 1/255, the step of an 8-bit pixel)</span>`
    : `direct evaluation: every value from the slide-26 fractions. Tick <em>incremental</em> to step with I′ = I + ΔI and see the difference.`;
  return { math, difference, worst, bound };
}
