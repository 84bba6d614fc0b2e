// grid-traversal's 3D view: the grid in a fixed oblique view, the cells visited so far, the
// current cell, the ray, and the trial exit plane of slide 69 around the current cell's trial
// face with its nine sectors (numbered as the core numbers them) and the trial exit point.

import type { GridStep, GridTraversal } from '../engine/generated/core';
import { hiDpi } from '../ui/canvas';
import { FACE_COLOUR } from './grid-traversal-view';

type V3 = [number, number, number];
const YAW = 0.62;
const PITCH = 0.42;

/** An orthographic view of the grid's box fitted into `width × height`. */
function camera(dims: number[], width: number, height: number) {
  const c = dims.map((d) => d / 2);
  const r = Math.hypot(dims[0], dims[1], dims[2]) / 2 + 0.4;
  const s = Math.min(width, height) / (2 * r);
  return (p: V3): [number, number] => {
    const [x, y, z] = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
    const x1 = x * Math.cos(YAW) - z * Math.sin(YAW);
    const z1 = x * Math.sin(YAW) + z * Math.cos(YAW);
    const y2 = y * Math.cos(PITCH) - z1 * Math.sin(PITCH);
    return [width / 2 + s * x1, height / 2 - s * y2];
  };
}

function box(g: CanvasRenderingContext2D, P: (p: V3) => [number, number], lo: V3, hi: V3) {
  const corner = (i: number): V3 => [i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]];
  g.beginPath();
  for (let i = 0; i < 8; i++) {
    for (const bit of [1, 2, 4]) {
      if (i & bit) continue;
      g.moveTo(...P(corner(i)));
      g.lineTo(...P(corner(i | bit)));
    }
  }
  g.stroke();
}

export function draw3d(canvas: HTMLCanvasElement, t: GridTraversal, k: number) {
  const { g, width, height } = hiDpi(canvas, { width: 360, height: 270 });
  const P = camera(t.dims, width, height);
  const dims = t.dims as V3;
  g.lineWidth = 1;
  g.strokeStyle = '#2f3646';
  box(g, P, [0, 0, 0], dims);
  // The floor's cells, faintly.
  g.beginPath();
  for (let i = 0; i <= dims[0]; i++) (g.moveTo(...P([i, 0, 0])), g.lineTo(...P([i, 0, dims[2]])));
  for (let j = 0; j <= dims[2]; j++) (g.moveTo(...P([0, 0, j])), g.lineTo(...P([dims[0], 0, j])));
  g.stroke();
  const step: GridStep | undefined = t.steps[Math.min(k, t.steps.length - 1)];
  g.strokeStyle = 'rgba(94,200,255,0.45)';
  for (const s of t.steps.slice(0, k)) box(g, P, s.cell as V3, s.cell.map((c) => c + 1) as V3);
  const [o, u] = [t.origin, t.direction];
  const far = t.leave ?? 10;
  g.strokeStyle = 'rgba(232,230,223,0.9)';
  g.lineWidth = 1.5;
  g.beginPath();
  g.moveTo(...P(o as V3));
  g.lineTo(...P([o[0] + far * u[0], o[1] + far * u[1], o[2] + far * u[2]]));
  g.stroke();
  if (!step) return;
  g.strokeStyle = '#e0a526';
  g.lineWidth = 2;
  box(g, P, step.cell as V3, step.cell.map((c) => c + 1) as V3);
  if (step.trial) drawTrial(g, P, t, step);
}

/** The trial exit plane: the face across u's largest axis m, its neighbourhood cut into nine
 * sectors by the lines of the face's edges, the sector of the trial point filled. */
function drawTrial(g: CanvasRenderingContext2D, P: (p: V3) => [number, number], t: GridTraversal, s: GridStep) {
  const tr = s.trial!;
  const [m, a, b] = [tr.axis, tr.axes[0], tr.axes[1]];
  const at = (pa: number, pb: number): V3 => {
    const p: V3 = [0, 0, 0];
    p[m] = tr.point[m];
    p[a] = pa;
    p[b] = pb;
    return p;
  };
  const [la, lb] = [s.cell[a], s.cell[b]];
  const edges = (lo: number) => [lo - 1, lo, lo + 1, lo + 2];
  const [ea, eb] = [edges(la), edges(lb)];
  for (let sb = 0; sb < 3; sb++) {
    for (let sa = 0; sa < 3; sa++) {
      const n = t.sectors[sb][sa];
      const quad = [at(ea[sa], eb[sb]), at(ea[sa + 1], eb[sb]), at(ea[sa + 1], eb[sb + 1]), at(ea[sa], eb[sb + 1])].map(P);
      g.beginPath();
      quad.forEach((q, i) => (i ? g.lineTo(...q) : g.moveTo(...q)));
      g.closePath();
      g.fillStyle = n === tr.sector ? 'rgba(255,95,162,0.35)' : n === 0 ? 'rgba(224,165,38,0.16)' : 'rgba(154,160,171,0.07)';
      g.fill();
      g.strokeStyle = 'rgba(154,160,171,0.55)';
      g.lineWidth = 1;
      g.stroke();
      const c = P(at((ea[sa] + ea[sa + 1]) / 2, (eb[sb] + eb[sb + 1]) / 2));
      g.font = `${n === tr.sector ? 700 : 500} 12px system-ui, sans-serif`;
      g.fillStyle = n === tr.sector ? '#ff5fa2' : '#9aa0ab';
      g.fillText(String(n), c[0] - 3, c[1] + 4);
    }
  }
  const q = P(tr.point as V3);
  g.fillStyle = '#ff5fa2';
  g.beginPath();
  g.arc(q[0], q[1], 4.5, 0, Math.PI * 2);
  g.fill();
  // The exit face(s) the trial plane decides on.
  g.font = '600 12px system-ui, sans-serif';
  g.fillStyle = FACE_COLOUR[m];
  g.fillText(`trial plane ⟂ ${'xyz'[m]} · sector ${tr.sector}: ${tr.verdict}`, 8, 16);
}
