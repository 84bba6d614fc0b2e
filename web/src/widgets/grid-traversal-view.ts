// grid-traversal's 2D view: the grid seen along z (the layer of the current cell), the ray with
// its handles, the cells visited so far, the current cell with its potential exit faces labelled
// with their s_k (the chosen one bold), P_in and P_out. Everything drawn comes from the core's
// trace; the view only maps grid units to the canvas.

import type { GridStep, GridTraversal } from '../engine/generated/core';
import { hiDpi } from '../ui/canvas';

/** Grid units shown beyond the grid: room below and left for rays from outside (the core's
 * "outside" case starts at (−2, −1.2)). */
const LO = [-2.4, -1.7];
const HI = 0.5;
const AXIS = ['x', 'y', 'z'];
export const FACE_COLOUR = ['#ef8354', '#7bd88f', '#5ec8ff'];

/** Canvas pixels per grid unit and the mapping of a grid point to the canvas (y up). */
export function frameOf(canvas: HTMLCanvasElement, dims: number[]) {
  const w = canvas.clientWidth || 480;
  const [gw, gh] = [dims[0] + HI - LO[0], dims[1] + HI - LO[1]];
  const unit = w / gw;
  const height = gh * unit;
  const toCanvas = (x: number, y: number): [number, number] => [(x - LO[0]) * unit, height - (y - LO[1]) * unit];
  const toGrid = (px: number, py: number): [number, number] => [px / unit + LO[0], (height - py) / unit + LO[1]];
  return { unit, width: w, height, toCanvas, toGrid };
}

/** A number as the widget writes it: at most `d` decimals; `∞` for none or a non-finite one. */
export const num = (v: number | null | undefined, d = 3) =>
  v === null || v === undefined || !Number.isFinite(v) ? '∞' : Math.abs(v) < 5e-13 ? '0' : Number(v.toFixed(d)).toString();

/** Draws the trace after step `k`. */
export function draw2d(canvas: HTMLCanvasElement, t: GridTraversal, k: number) {
  const dims = t.dims;
  const f = frameOf(canvas, dims);
  canvas.style.height = `${f.height}px`;
  const { g } = hiDpi(canvas, { width: f.width, height: f.height });
  const P = f.toCanvas;
  const step: GridStep | undefined = t.steps[Math.min(k, t.steps.length - 1)];
  const layer = step?.cell[2] ?? 0;
  // Cells visited so far (the current layer strong, others faint), then the grid lines.
  t.steps.slice(0, k + 1).forEach((s, i) => {
    const [x, y] = P(s.cell[0], s.cell[1] + 1);
    g.fillStyle = s.cell[2] === layer ? (i === k ? 'rgba(224,165,38,0.34)' : 'rgba(94,200,255,0.2)') : 'rgba(94,200,255,0.07)';
    g.fillRect(x, y, f.unit, f.unit);
  });
  g.strokeStyle = '#2f3646';
  g.lineWidth = 1;
  g.beginPath();
  for (let i = 0; i <= dims[0]; i++) (g.moveTo(...P(i, 0)), g.lineTo(...P(i, dims[1])));
  for (let j = 0; j <= dims[1]; j++) (g.moveTo(...P(0, j)), g.lineTo(...P(dims[0], j)));
  g.stroke();
  g.font = '600 11px system-ui, sans-serif';
  g.fillStyle = '#6c7383';
  for (let i = 0; i <= dims[0]; i++) g.fillText(String(i), P(i, 0)[0] - 3, P(i, 0)[1] + 13);
  for (let j = 0; j <= dims[1]; j++) g.fillText(String(j), P(0, j)[0] - 14, P(0, j)[1] + 4);
  // The ray: from its origin to where it leaves the grid (or a while, when it misses).
  const [o, u] = [t.origin, t.direction];
  const far = t.leave ?? 2 * (dims[0] + dims[1]) / Math.max(1e-9, Math.hypot(u[0], u[1]));
  g.strokeStyle = 'rgba(232,230,223,0.85)';
  g.lineWidth = 1.5;
  g.beginPath();
  g.moveTo(...P(o[0], o[1]));
  g.lineTo(...P(o[0] + far * u[0], o[1] + far * u[1]));
  g.stroke();
  if (step) drawStep(g, f.unit, P, step);
  // Handles: the origin, and the direction's tip one unit along u (in the view's plane).
  const len = Math.hypot(u[0], u[1]) || 1;
  const tip = handleTip(t);
  g.strokeStyle = '#e0a526';
  g.fillStyle = '#e0a526';
  g.lineWidth = 2;
  g.beginPath();
  g.moveTo(...P(o[0], o[1]));
  g.lineTo(...P(tip[0], tip[1]));
  g.stroke();
  const [tx, ty] = P(tip[0], tip[1]);
  const ang = Math.atan2(-u[1] / len, u[0] / len);
  g.beginPath();
  g.moveTo(tx + 9 * Math.cos(ang), ty + 9 * Math.sin(ang));
  g.lineTo(tx + 7 * Math.cos(ang + 2.3), ty + 7 * Math.sin(ang + 2.3));
  g.lineTo(tx + 7 * Math.cos(ang - 2.3), ty + 7 * Math.sin(ang - 2.3));
  g.fill();
  g.beginPath();
  g.arc(...P(o[0], o[1]), 6, 0, Math.PI * 2);
  g.fill();
}

/** Where the direction handle is drawn: 1.5 units from the origin along u (in x, y). */
export function handleTip(t: GridTraversal): [number, number] {
  const [o, u] = [t.origin, t.direction];
  const len = Math.hypot(u[0], u[1]) || 1;
  return [o[0] + (1.5 * u[0]) / len, o[1] + (1.5 * u[1]) / len];
}

function drawStep(g: CanvasRenderingContext2D, unit: number, P: (x: number, y: number) => [number, number], s: GridStep) {
  const [i, j] = s.cell;
  g.strokeStyle = '#e0a526';
  g.lineWidth = 2;
  g.strokeRect(...P(i, j + 1), unit, unit);
  // The potential exit faces in this view (x and y), the exit bold.
  for (const face of s.faces) {
    if (!face.potential || face.axis > 1) continue;
    const upper = face.normal[face.axis] > 0;
    const x = face.axis === 0 ? i + (upper ? 1 : 0) : null;
    const y = face.axis === 1 ? j + (upper ? 1 : 0) : null;
    const [a, b] = x !== null ? [P(x, j), P(x, j + 1)] : [P(i, y!), P(i + 1, y!)];
    const exit = s.exit.includes(face.axis);
    g.strokeStyle = FACE_COLOUR[face.axis];
    g.lineWidth = exit ? 5 : 2.5;
    g.setLineDash(exit ? [] : [5, 4]);
    g.beginPath();
    g.moveTo(...a);
    g.lineTo(...b);
    g.stroke();
    g.setLineDash([]);
    const label = `s${AXIS[face.axis]} = ${num(face.s, 2)}`;
    const [mx, my] = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    g.font = `${exit ? 700 : 500} 12px system-ui, sans-serif`;
    const tw = g.measureText(label).width;
    const [lx, ly] = face.axis === 0 ? [mx + 6, my] : [mx - tw / 2, my - 8];
    g.fillStyle = 'rgba(16,19,26,0.85)';
    g.fillRect(lx - 3, ly - 11, tw + 6, 15);
    g.fillStyle = FACE_COLOUR[face.axis];
    g.fillText(label, lx, ly);
  }
  const dot = (p: number[], colour: string, label: string) => {
    const [x, y] = P(p[0], p[1]);
    g.fillStyle = colour;
    g.beginPath();
    g.arc(x, y, 4.5, 0, Math.PI * 2);
    g.fill();
    g.font = '600 12px system-ui, sans-serif';
    g.fillText(label, x + 6, y + 14);
  };
  dot(s.p_in, '#5ec8ff', 'P_in');
  dot(s.p_out, '#ff5fa2', 'P_out');
}
