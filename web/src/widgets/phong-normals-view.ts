// phong-normals' view: the screen with the traced pixels, the triangle and its vertex normals; the
// chosen scanline edge-on with the interpolated normals before and after renormalisation; the
// numbers of one pixel; and |N|, |N/|N|| and I_p along the row as plot series. Everything shown
// is the core's trace; the geometry here only places it on the canvases.

import type { NormalPixel, NormalScanline } from '../engine/generated/core';
import { hiDpi } from '../ui/canvas';
import type { Rule, Series } from '../ui/plot';

export type Vec3 = [number, number, number];
const ORANGE = '#ef8354';
const GREEN = '#7bd88f';
const INK = '#9aa0ab';

export const LAYOUT = `<div class="pn">
    <canvas class="pn-screen" data-role="image" aria-label="the triangle on the screen with its vertex normals; drag a tip to edit a normal, click a row to choose the scanline"></canvas>
    <canvas class="pn-scanline" data-role="scanline" aria-label="the chosen scanline edge-on: interpolated normals before and after renormalisation"></canvas>
    <div class="pn-plot" data-role="plot" aria-label="|N|, the length after renormalising, and the intensity along the scanline"></div>
    <div class="pn-readout" data-role="readout"></div>
    <div data-role="chrome"></div>
    <div class="widget-controls pn-controls" data-role="controls"></div></div>`;

/** The screen of `w × h` pixels (plus `margin` around it) fitted into a box: pixels per screen
 * pixel and the offset of the screen's corner. */
export function fit(box: { width: number; height: number }, w: number, h: number, margin: number) {
  const cell = Math.min(box.width / (w + 2 * margin), box.height / (h + 2 * margin));
  return { cell, ox: (box.width - cell * w) / 2, oy: (box.height - cell * h) / 2 };
}

function arrow(g: CanvasRenderingContext2D, x0: number, y0: number, x1: number, y1: number, colour: string, width = 1.6) {
  const a = Math.atan2(y1 - y0, x1 - x0), len = Math.hypot(x1 - x0, y1 - y0);
  const head = Math.min(7, len * 0.35);
  g.strokeStyle = colour;
  g.fillStyle = colour;
  g.lineWidth = width;
  g.beginPath();
  g.moveTo(x0, y0);
  g.lineTo(x1, y1);
  g.stroke();
  if (len < 1) return;
  g.beginPath();
  g.moveTo(x1, y1);
  g.lineTo(x1 - head * Math.cos(a - 0.45), y1 - head * Math.sin(a - 0.45));
  g.lineTo(x1 - head * Math.cos(a + 0.45), y1 - head * Math.sin(a + 0.45));
  g.closePath();
  g.fill();
}

export interface Screen {
  w: number;
  h: number;
  margin: number;
  /** Length, in screen pixels, of a unit normal's projection drawn at a vertex. */
  arrow: number;
  vertices: [number, number][];
}

/** The screen view: every traced pixel in its intensity, the chosen row with its crossings 4 and
 * 5, the vertex normals `normals` as arrows. Returns the arrow tips in CSS pixels. */
export function drawScreen(canvas: HTMLCanvasElement, s: Screen, rows: NormalScanline[], row: number, normals: Vec3[]): [number, number][] {
  const { g, width, height } = hiDpi(canvas, { width: 480, height: 360 });
  g.font = '11px system-ui, sans-serif';
  const { cell, ox, oy } = fit({ width, height }, s.w, s.h, s.margin);
  const X = (x: number) => ox + x * cell, Y = (y: number) => oy + y * cell;
  g.fillStyle = '#05070b';
  g.fillRect(X(0), Y(0), cell * s.w, cell * s.h);
  g.strokeStyle = 'rgba(255,255,255,0.06)';
  g.lineWidth = 1;
  g.beginPath();
  for (let x = 0; x <= s.w; x++) (g.moveTo(X(x), Y(0)), g.lineTo(X(x), Y(s.h)));
  for (let y = 0; y <= s.h; y++) (g.moveTo(X(0), Y(y)), g.lineTo(X(s.w), Y(y)));
  g.stroke();
  for (const r of rows)
    for (const p of r.pixels) {
      const v = Math.round(255 * Math.min(1, Math.max(0, p.i)));
      g.fillStyle = `rgb(${v},${v},${v})`;
      g.fillRect(X(p.x) + 0.5, Y(r.row) + 0.5, cell - 1, cell - 1);
    }
  g.strokeStyle = 'rgba(94,200,255,0.8)';
  g.lineWidth = 1.2;
  g.beginPath();
  s.vertices.forEach(([x, y], k) => (k ? g.lineTo(X(x), Y(y)) : g.moveTo(X(x), Y(y))));
  g.closePath();
  g.stroke();
  g.strokeStyle = '#e0a526';
  g.lineWidth = 2;
  g.strokeRect(X(0), Y(row), cell * s.w, cell);
  const r = rows.find((q) => q.row === row);
  if (r) {
    g.fillStyle = '#e0a526';
    for (const [x, label] of [[r.x4, '4'], [r.x5, '5']] as const) {
      g.beginPath();
      g.arc(X(x), Y(r.ys), 3.5, 0, Math.PI * 2);
      g.fill();
      g.fillText(label, X(x) + (label === '4' ? -11 : 5), Y(r.ys) - 4);
    }
  }
  return s.vertices.map(([x, y], k) => {
    const n = normals[k];
    const tx = X(x + s.arrow * n[0]), ty = Y(y + s.arrow * n[1]);
    arrow(g, X(x), Y(y), tx, ty, '#ff7a9a', 2);
    g.beginPath();
    g.arc(tx, ty, 5, 0, Math.PI * 2);
    g.strokeStyle = '#ff7a9a';
    g.lineWidth = 1.5;
    g.stroke();
    g.fillStyle = '#5ec8ff';
    g.beginPath();
    g.arc(X(x), Y(y), 3, 0, Math.PI * 2);
    g.fill();
    g.fillStyle = INK;
    g.fillText(`N${k + 1}`, X(x) + (k === 1 ? 6 : -20), Y(y) + (k === 2 ? 14 : -6));
    return [Math.round(tx), Math.round(ty)];
  });
}

/** The x range the edge-on view and the plot show for scanline `r`. */
export function span(r: NormalScanline): [number, number] {
  const xs = r.pixels.map((p) => p.xp);
  return [Math.min(r.x4, ...xs) - 0.5, Math.max(r.x5, ...xs) + 0.5];
}
const PAD = 30;
/** The pixel of `r` nearest to CSS x `cx` of the edge-on view `width` wide. */
export function pixelAt(r: NormalScanline, cx: number, width: number): NormalPixel {
  const [lo, hi] = span(r);
  const xp = lo + ((cx - PAD) / (width - PAD - 8)) * (hi - lo);
  return r.pixels.reduce((a, p) => (Math.abs(p.xp - xp) < Math.abs(a.xp - xp) ? p : a));
}

/** The scanline seen edge-on: for each pixel, the interpolated normal N (orange) and N/|N|
 * (green) with their true lengths (horizontal: N_x; vertical: the rest, √(N_y² + N_z²)); the
 * pixel `p` read out framed. */
export function drawEdgeOn(canvas: HTMLCanvasElement, r: NormalScanline | undefined, p: NormalPixel | undefined) {
  const { g, width: w, height: h } = hiDpi(canvas, { width: 480, height: 96 });
  g.font = '11px system-ui, sans-serif';
  g.fillStyle = INK;
  if (!r || !p) {
    g.fillText('this scanline crosses no pixel centre of the triangle', 8, h / 2);
    return;
  }
  const [lo, hi] = span(r);
  const X = (x: number) => PAD + ((x - lo) / (hi - lo)) * (w - PAD - 8);
  const base = h - 6;
  const unit = Math.min(h - 24, 64);
  g.globalAlpha = 0.35;
  g.fillRect(PAD, base, w - PAD - 8, 1);
  g.globalAlpha = 1;
  g.fillStyle = ORANGE;
  g.fillText('N interpolated', PAD, 12);
  g.fillStyle = GREEN;
  g.fillText('N/|N|', PAD + 86, 12);
  g.fillStyle = INK;
  g.fillText('(edge-on: true lengths)', PAD + 124, 12);
  const step = Math.max(1, Math.ceil(r.pixels.length / 18));
  r.pixels.forEach((q, k) => {
    if (k % step !== 0 && k !== r.pixels.length - 1) return;
    const x = X(q.xp);
    const draw = (v: Vec3, colour: string, width: number) => arrow(g, x, base, x + unit * v[0], base - unit * Math.hypot(v[1], v[2]), colour, width);
    draw(q.unit, GREEN, 1.4);
    draw(q.n, ORANGE, 2);
  });
  g.strokeStyle = '#5ec8ff';
  g.lineWidth = 1;
  g.strokeRect(X(p.xp) - 4, 2, 8, h - 4);
}

/** |N|, |N/|N|| and I_p along the row, with the crossings 4 and 5 as rules. */
export function lengthSeries(r: NormalScanline): { series: Series[]; rules: Rule[] } {
  const x = r.pixels.map((p) => p.xp);
  const line = (label: string, colour: string, y: number[]): Series => ({ label, colour, x, y, points: false });
  return {
    series: [line('|N|', ORANGE, r.pixels.map((p) => p.length)), line('|N/|N||', GREEN, r.pixels.map((p) => p.unit_length)), line('Iₚ', '#e8e6df', r.pixels.map((p) => p.i))],
    rules: [r.x4, r.x5].map((x) => ({ x, colour: 'rgba(224, 165, 38, 0.7)' })),
  };
}

const fmt = (v: number[], d = 2) => `(${v.map((c) => c.toFixed(d)).join(', ')})`;

/** The numbers of scanline `r` and of its pixel `p`. */
export function readout(r: NormalScanline, p: NormalPixel): string {
  const min = r.pixels.reduce((a, q) => (q.length < a.length ? q : a));
  return (
    `<div>y = ${r.ys.toFixed(1)}: N<sub>4</sub> = ${fmt(r.n4)} on edge ${r.edge4[0] + 1}–${r.edge4[1] + 1}, ` +
    `N<sub>5</sub> = ${fmt(r.n5)} on edge ${r.edge5[0] + 1}–${r.edge5[1] + 1}; shortest |N| = ` +
    `<b data-role="min-length">${min.length.toFixed(3)}</b> at x<sub>p</sub> = ${min.xp.toFixed(1)}</div>` +
    `<div data-role="pixel">x<sub>p</sub> = ${p.xp.toFixed(1)}: <span class="pn-n">N = ${fmt(p.n)}, ` +
    `|N| = <b data-role="length">${p.length.toFixed(3)}</b></span> → <span class="pn-u">N/|N| = ${fmt(p.unit)}, ` +
    `length <b data-role="unit-length">${p.unit_length.toFixed(3)}</b></span>; I<sub>p</sub> = <b data-role="intensity">${p.i.toFixed(3)}</b></div>`
  );
}
