// The mapping widgets' view: the layout (a row of the core's pictures, the probe's numbers, the
// controls, an optional error plot), reading and writing a parameter at a dotted path, and the
// marks a probe puts on a picture (points and outlines, as fractions of the picture).

import type { Image } from '../engine/protocol';
import { putImage } from '../ui/canvas';

/** A mark on picture `on`: a point (one vertex) or a closed outline, in fractions (y down). */
export interface Mark {
  on: number;
  points: [number, number][];
  colour: string;
  label?: string;
}

export function layout(id: string, captions: string[], plot: boolean, columns: number, order?: number[]): string {
  const figures = captions
    .map(
      (c, k) => `<figure class="mp-fig" style="order:${order?.[k] ?? k}"><canvas data-role="${k === 0 ? 'image' : `image-${k}`}" data-index="${k}"
        aria-label="${c}"></canvas><figcaption>${c}</figcaption></figure>`,
    )
    .join('');
  // An order no picture takes stays an empty cell (to line a row up under the one above).
  const used = new Set(order ?? []);
  const gaps = order ? Array.from({ length: Math.max(...order) }, (_, k) => k).filter((k) => !used.has(k)) : [];
  const blanks = gaps.map((k) => `<div class="mp-gap" style="order:${k}"></div>`).join('');
  return `<div class="mp" data-mapping="${id}">
    <div class="mp-figs" style="--n:${columns}">${figures}${blanks}</div>
    <div data-role="chrome"></div>
    <div class="mp-bottom">
      <div class="widget-controls mp-controls" data-role="controls"></div>
      <div class="mp-side">
        <dl class="mp-probe" data-role="probe" aria-live="polite"></dl>
        ${plot ? `<figure class="widget-plot mp-plot"><div data-role="plot"></div><figcaption data-role="plot-caption">measuring error against run time…</figcaption></figure>` : ''}
      </div>
    </div></div>`;
}

/** The value at `path` (`material.environment.blur`) of `obj`, or undefined. */
export function getPath(obj: unknown, path: string): unknown {
  let v: unknown = obj;
  for (const k of path.split('.')) v = v !== null && typeof v === 'object' ? (v as Record<string, unknown>)[k] : undefined;
  return v;
}

/** Sets the value at `path` of `obj` (the path's objects must exist). */
export function setPath(obj: unknown, path: string, value: unknown) {
  const keys = path.split('.');
  let v = obj as Record<string, unknown>;
  for (const k of keys.slice(0, -1)) v = v[k] as Record<string, unknown>;
  v[keys[keys.length - 1]] = value;
}

/** Puts `img` on `canvas` and draws the marks meant for it over the pixels. */
export function paint(canvas: HTMLCanvasElement, img: Image, marks: Mark[]) {
  putImage(canvas, img);
  const g = canvas.getContext('2d')!;
  const w = canvas.width, h = canvas.height;
  const line = Math.max(1.5, w / 160);
  for (const m of marks) {
    g.strokeStyle = m.colour;
    g.fillStyle = m.colour;
    g.lineWidth = line;
    const pts = m.points.map(([x, y]) => [x * w, y * h] as const);
    if (pts.length === 1) {
      const [x, y] = pts[0];
      g.beginPath();
      g.arc(x, y, line * 2.5, 0, 2 * Math.PI);
      g.stroke();
      g.beginPath();
      g.moveTo(x - line * 5, y);
      g.lineTo(x + line * 5, y);
      g.moveTo(x, y - line * 5);
      g.lineTo(x, y + line * 5);
      g.stroke();
    } else if (pts.length > 1) {
      g.beginPath();
      pts.forEach(([x, y], i) => (i ? g.lineTo(x, y) : g.moveTo(x, y)));
      g.closePath();
      g.stroke();
    }
    if (m.label && pts.length) {
      g.font = `${Math.round(line * 7)}px sans-serif`;
      g.fillText(m.label, pts[0][0] + line * 4, pts[0][1] - line * 4);
    }
  }
}

/** Shows the probe's rows (label, value) in `box`; each value also in `data-value` of its row. */
export function showRows(box: HTMLElement, rows: [string, string, number?][]) {
  box.innerHTML = rows
    .map(([k, v, n], i) => `<div data-row="${i}" data-key="${k.replace(/"/g, '')}"${n === undefined ? '' : ` data-value="${n}"`}><dt>${k}</dt><dd>${v}</dd></div>`)
    .join('');
}

/** A number for the screen: finite, with `d` decimals, or an en dash. */
export function num(v: number | null | undefined, d = 3): string {
  return v === null || v === undefined || !Number.isFinite(v) ? '–' : v.toFixed(d);
}

export function vec(v: readonly number[] | null | undefined, d = 3): string {
  return v ? `(${v.map((x) => num(x, d)).join(', ')})` : '–';
}

/** Counts for the status line, with thousands separators. */
export const count = (n: number) => n.toLocaleString('en');
