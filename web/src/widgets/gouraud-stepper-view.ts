// gouraud-stepper's grid: the pixels the core's trace shaded so far, the current scanline with
// its edge points 4 and 5, the current pixel, and the triangle with its vertices and intensities.

import type { GouraudTrace, GouraudVertex } from '../engine/generated/core';
import { logicalCanvas } from '../ui/canvas';

/** Canvas pixels per screen pixel. */
export const CELL = 40;

/** One step of the replay: a scanline's edge points (pixel −1), one of its pixels, or the end. */
export interface Step {
  s: number;
  p: number;
}

/** The steps of a trace: each scanline's edge points, then its pixels; last, the whole triangle. */
export function stepsOf(trace: GouraudTrace | null): Step[] {
  const steps: Step[] = [];
  trace?.scanlines.forEach((sl, s) => {
    steps.push({ s, p: -1 });
    sl.pixels.forEach((_, p) => steps.push({ s, p }));
  });
  steps.push({ s: -1, p: -1 });
  return steps;
}

/** A coordinate or input value as the slide would write it: at most 4 decimals, no trailing 0s. */
export function num(v: number): string {
  const t = v.toFixed(4).replace(/\.?0+$/, '');
  return t === '-0' ? '0' : t;
}
/** A computed value: always 4 decimals. */
export const val = (v: number) => v.toFixed(4);

const grey = (i: number) => {
  const g = Math.round(Math.min(Math.max(i, 0), 1) * 255);
  return `rgb(${g},${g},${g})`;
};

/** Draws the grid of `w × h` pixels after step `k` of `steps`. */
export function drawGrid(canvas: HTMLCanvasElement, w: number, h: number, tri: GouraudVertex[], trace: GouraudTrace | null, steps: Step[], k: number) {
  // Drawn in grid units (CELL per pixel) on a backing store as fine as the screen's pixels.
  const { g } = logicalCanvas(canvas, w * CELL, h * CELL);
  const cur = steps[Math.min(k, steps.length - 1)];
  const done = cur.s < 0;
  // Text and marks keep their on-screen size however large the canvas is shown.
  const u = (w * CELL) / (canvas.clientWidth || w * CELL);
  g.fillStyle = '#1b2030';
  g.fillRect(0, 0, w * CELL, h * CELL);
  const lines = trace?.scanlines ?? [];
  let j = 0;
  for (const sl of lines) {
    j += 1;
    for (const px of sl.pixels) {
      const x = px.x * CELL, y = sl.row * CELL;
      g.fillStyle = grey(px.i);
      if (done || j <= k) g.fillRect(x, y, CELL, CELL);
      else g.fillRect(x + CELL * 0.38, y + CELL * 0.38, CELL * 0.24, CELL * 0.24);
      j += 1;
    }
  }
  g.strokeStyle = '#2f3646';
  g.lineWidth = 1;
  g.beginPath();
  for (let x = 0; x <= w; x++) (g.moveTo(x * CELL + 0.5, 0), g.lineTo(x * CELL + 0.5, h * CELL));
  for (let y = 0; y <= h; y++) (g.moveTo(0, y * CELL + 0.5), g.lineTo(w * CELL, y * CELL + 0.5));
  g.stroke();
  const sl = done ? null : lines[cur.s];
  if (sl) {
    // The current scanline: its row and the line y = y_s through the pixel centres.
    g.fillStyle = 'rgba(94, 200, 255, 0.13)';
    g.fillRect(0, sl.row * CELL, w * CELL, CELL);
    g.strokeStyle = 'rgba(94, 200, 255, 0.8)';
    g.setLineDash([6, 5]);
    g.beginPath();
    g.moveTo(0, sl.ys * CELL);
    g.lineTo(w * CELL, sl.ys * CELL);
    g.stroke();
    g.setLineDash([]);
  }
  g.strokeStyle = '#e0a526';
  g.lineWidth = 1.6 * u;
  g.beginPath();
  tri.forEach((v, i) => (i ? g.lineTo(v.x * CELL, v.y * CELL) : g.moveTo(v.x * CELL, v.y * CELL)));
  g.closePath();
  g.stroke();
  g.font = `600 ${Math.round(12.5 * u)}px system-ui, sans-serif`;
  g.textBaseline = 'middle';
  const tag = (text: string, x: number, y: number, colour: string) => {
    const tw = g.measureText(text).width;
    const lx = Math.min(Math.max(x, 3 * u), w * CELL - tw - 3 * u);
    const ly = Math.min(Math.max(y, 9 * u), h * CELL - 9 * u);
    g.fillStyle = 'rgba(16, 19, 26, 0.85)';
    g.fillRect(lx - 3 * u, ly - 8 * u, tw + 6 * u, 16 * u);
    g.fillStyle = colour;
    g.fillText(text, lx, ly);
  };
  if (sl) {
    if (cur.p >= 0) {
      const px = sl.pixels[cur.p];
      g.strokeStyle = '#ff5fa2';
      g.lineWidth = 2.5 * u;
      g.strokeRect(px.x * CELL + 2 * u, sl.row * CELL + 2 * u, CELL - 4 * u, CELL - 4 * u);
      g.fillStyle = '#ff5fa2';
      g.beginPath();
      g.arc(px.xp * CELL, sl.ys * CELL, 3 * u, 0, Math.PI * 2);
      g.fill();
    }
    // Points 4 and 5 with their intensities, labelled outside the span.
    for (const [name, e, dx] of [['₄', sl.i4, -1], ['₅', sl.i5, 1]] as const) {
      const x = e.x * CELL, y = sl.ys * CELL;
      g.fillStyle = '#5ec8ff';
      g.beginPath();
      g.arc(x, y, 4.5 * u, 0, Math.PI * 2);
      g.fill();
      const label = `I${name} = ${val(e.i)}`;
      const tw = g.measureText(label).width;
      tag(label, dx < 0 ? x - 9 * u - tw : x + 9 * u, y, '#5ec8ff');
    }
  }
  // The vertices with their numbers and intensities, labelled away from the centroid.
  const cx = (tri[0].x + tri[1].x + tri[2].x) / 3;
  const cy = (tri[0].y + tri[1].y + tri[2].y) / 3;
  tri.forEach((v, i) => {
    const x = v.x * CELL, y = v.y * CELL;
    g.fillStyle = grey(v.i);
    g.strokeStyle = '#e0a526';
    g.lineWidth = 2 * u;
    g.beginPath();
    g.arc(x, y, 9 * u, 0, Math.PI * 2);
    g.fill();
    g.stroke();
    g.fillStyle = v.i > 0.55 ? '#10131a' : '#ffffff';
    g.textAlign = 'center';
    g.fillText(String(i + 1), x, y + u);
    g.textAlign = 'left';
    const label = `I${'₁₂₃'[i]} = ${num(v.i)}`;
    const tw = g.measureText(label).width;
    const away = Math.hypot(v.x - cx, v.y - cy) || 1;
    const [ux, uy] = [(v.x - cx) / away, (v.y - cy) / away];
    tag(label, x + ux * (13 * u + tw / 2) - tw / 2, y + uy * 20 * u, '#e0a526');
  });
}
