// shading-compare's view: one column per method (its image over its difference from the
// exact-normal reference, its RMSE and time), the method toggles, the error curves' series.

import type { CompareStats, Curve, Shading } from '../engine/generated/core';
import type { Image } from '../engine/protocol';
import { putImage } from '../ui/canvas';
import type { Series } from '../ui/plot';

export const LABEL: Record<Shading, string> = { flat: 'Flat', gouraud: 'Gouraud', phong: 'Phong', exact: 'Exact' };
const COLOUR: Record<Shading, string> = { flat: '#ef8354', gouraud: '#e0a526', phong: '#7bd88f', exact: '#9aa0ab' };

export function layout(gain: number, side: number): string {
  return `<div class="sc">
    <div class="sc-grid" data-role="grid" data-side="${side}"></div>
    <div class="sc-legend">below: − exact normals, ×${gain} (<span class="sc-red">brighter</span> /
      <span class="sc-blue">darker</span>) · drag on an image to move the highlight</div>
    <div data-role="chrome"></div>
    <div class="sc-bottom">
      <div class="widget-controls" data-role="controls">
        <div class="sc-toggles" role="group" aria-label="methods shown" data-role="methods"></div>
      </div>
      <figure class="widget-plot">
        <div class="sc-plot" data-role="plot"></div>
        <figcaption data-role="plot-caption">measuring RMSE against run time…</figcaption>
      </figure>
    </div></div>`;
}

/** Fills `grid` with a column per method; returns its canvases (to drag the highlight on). */
export function buildColumns(grid: HTMLElement, methods: Shading[]): HTMLCanvasElement[] {
  const side = grid.dataset.side;
  grid.style.setProperty('--cols', String(methods.length));
  grid.innerHTML = methods
    .map(
      (m) => `<figure class="sc-col" data-method="${m}">
        <figcaption class="sc-name" style="--c:${COLOUR[m]}">${LABEL[m]}</figcaption>
        <canvas data-role="image" data-method="${m}" width="${side}" height="${side}"
          aria-label="${LABEL[m]} shading; drag to move the highlight"></canvas>
        <canvas data-role="difference" data-method="${m}" width="${side}" height="${side}"
          aria-label="${LABEL[m]} minus the exact-normal reference"></canvas>
        <div class="sc-numbers"><span data-role="rmse" data-method="${m}">RMSE …</span>
          · <span data-role="ms" data-method="${m}">… ms</span></div></figure>`,
    )
    .join('');
  return [...grid.querySelectorAll<HTMLCanvasElement>('canvas')];
}

/** Shows a frame of the core: each method's image and difference image (images 2k, 2k + 1) and
 * its numbers, in the column of that method (a column may be gone: the methods changed). */
export function showFrame(grid: HTMLElement, stats: CompareStats, images: Image[]) {
  stats.methods.forEach((m, k) => {
    const col = grid.querySelector<HTMLElement>(`.sc-col[data-method=${m.shading}]`);
    if (!col) return;
    putImage(col.querySelector<HTMLCanvasElement>('[data-role=image]')!, images[2 * k]);
    putImage(col.querySelector<HTMLCanvasElement>('[data-role=difference]')!, images[2 * k + 1]);
    const rmse = col.querySelector<HTMLElement>('[data-role=rmse]')!;
    rmse.textContent = `RMSE ${m.rmse.toFixed(4)}`;
    rmse.dataset.value = String(m.rmse);
    const ms = col.querySelector<HTMLElement>('[data-role=ms]')!;
    ms.textContent = `${m.ms.toFixed(2)} ms`;
    ms.dataset.value = String(m.ms);
  });
}

/** A toggle button per method; `onToggle(m)` on a click. Returns the updater of their state. */
export function buildToggles(box: HTMLElement, methods: Shading[], onToggle: (m: Shading) => void): (shown: Shading[]) => void {
  for (const m of methods) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'sc-toggle';
    b.dataset.param = 'method';
    b.dataset.method = m;
    b.textContent = LABEL[m];
    b.style.setProperty('--c', COLOUR[m]);
    b.addEventListener('click', () => onToggle(m));
    box.append(b);
  }
  return (shown) =>
    box.querySelectorAll<HTMLButtonElement>('button').forEach((b) => b.setAttribute('aria-pressed', String(shown.includes(b.dataset.method as Shading))));
}

const finite = (c: Curve) => c.points.filter((p) => p.seconds > 0 && p.error > 0 && Number.isFinite(p.error));

/** The error curves of `methods` as plot series (milliseconds), each with the point at `setting`
 * ringed; and for tests, the finite points per method and which have `setting` on their curve. */
export function curveSeries(curves: Partial<Record<Shading, Curve>>, methods: Shading[], setting: number) {
  const series: Series[] = [];
  const counts: Record<string, number> = {};
  const marked: string[] = [];
  for (const m of methods) {
    const c = curves[m];
    if (!c) continue;
    const mark = c.points.findIndex((p) => p.setting === setting);
    series.push({ label: LABEL[m], colour: COLOUR[m], x: c.points.map((p) => p.seconds * 1e3), y: c.points.map((p) => p.error), mark: mark < 0 ? undefined : mark });
    counts[m] = finite(c).length;
    if (mark >= 0) marked.push(m);
  }
  return { series, counts, marked };
}
