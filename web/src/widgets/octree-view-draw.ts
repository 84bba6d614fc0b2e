// octree-view's picture: the scene's objects, the octree's cells of one level (and the leaves
// above it), the ray, the leaves it visited up to the current step with the objects tested in
// the current one, and the hit. An orthographic view turned by the widget's yaw and pitch; all
// geometry comes from the core's trace.

import type { OctNode, OctreeView } from '../engine/generated/core';
import { hiDpi } from '../ui/canvas';

type V3 = [number, number, number];

export interface ViewAngles {
  yaw: number;
  pitch: number;
}

/** The scene spans [−1, 1]³; the view fits a sphere of radius 2.2 around it. */
function camera(a: ViewAngles, width: number, height: number) {
  const s = Math.min(width, height) / 4.4;
  const [cy, sy, cp, sp] = [Math.cos(a.yaw), Math.sin(a.yaw), Math.cos(a.pitch), Math.sin(a.pitch)];
  return (p: V3): [number, number] => {
    const x1 = p[0] * cy - p[1] * sy;
    const y1 = p[0] * sy + p[1] * cy;
    const up = p[2] * cp - y1 * sp;
    return [width / 2 + s * x1, height / 2 - s * up];
  };
}

function cube(g: CanvasRenderingContext2D, P: (p: V3) => [number, number], n: OctNode) {
  const lo = n.min;
  const corner = (i: number): V3 => [lo[0] + (i & 1 ? n.size : 0), lo[1] + (i & 2 ? n.size : 0), lo[2] + (i & 4 ? n.size : 0)];
  for (let i = 0; i < 8; i++) {
    for (const bit of [1, 2, 4]) {
      if (i & bit) continue;
      g.moveTo(...P(corner(i)));
      g.lineTo(...P(corner(i | bit)));
    }
  }
}

/** Draws the trace at `level` after visit `k` (−1: before the first). */
export function drawOctree(canvas: HTMLCanvasElement, v: OctreeView, angles: ViewAngles, level: number, k: number) {
  const { g, width, height } = hiDpi(canvas, { width: 480, height: 360 });
  const P = camera(angles, width, height);
  // The cells of this level, and the leaves that end above it.
  g.lineWidth = 1;
  g.strokeStyle = 'rgba(154,160,171,0.28)';
  g.beginPath();
  for (const n of v.nodes) if (n.depth === level || (n.depth < level && n.first === 0)) cube(g, P, n);
  g.stroke();
  const visits = v.visits.slice(0, k + 1);
  const current = visits[visits.length - 1];
  g.strokeStyle = 'rgba(94,200,255,0.75)';
  g.beginPath();
  for (const x of visits.slice(0, -1)) cube(g, P, v.nodes[x.node]);
  g.stroke();
  const tested = new Set(current?.tested ?? []);
  // Objects: a disc per bounding sphere, tested ones in the current leaf highlighted.
  v.objects.forEach((o, i) => {
    const [x, y] = P(o.center as V3);
    const r = Math.max(1.5, (o.radius * Math.min(width, height)) / 4.4);
    g.beginPath();
    g.arc(x, y, r, 0, Math.PI * 2);
    g.fillStyle = v.hit?.object === i && k >= v.visits.length - 1 ? '#ff5fa2' : tested.has(i) ? '#e0a526' : 'rgba(232,230,223,0.5)';
    g.fill();
  });
  if (current) {
    g.strokeStyle = '#e0a526';
    g.lineWidth = 2;
    g.beginPath();
    cube(g, P, v.nodes[current.node]);
    g.stroke();
  }
  // The ray, through the scene and a little beyond.
  const [o, d] = [v.origin as V3, v.direction as V3];
  const end = v.hit && k >= v.visits.length - 1 ? v.hit.t : 8 / Math.hypot(...d);
  g.strokeStyle = '#e8e6df';
  g.lineWidth = 1.5;
  g.beginPath();
  g.moveTo(...P(o));
  g.lineTo(...P([o[0] + end * d[0], o[1] + end * d[1], o[2] + end * d[2]]));
  g.stroke();
  g.fillStyle = '#e8e6df';
  g.beginPath();
  g.arc(...P(o), 4, 0, Math.PI * 2);
  g.fill();
  if (v.hit && k >= v.visits.length - 1) {
    g.fillStyle = '#ff5fa2';
    g.beginPath();
    g.arc(...P(v.hit.point as V3), 5, 0, Math.PI * 2);
    g.fill();
  }
}
