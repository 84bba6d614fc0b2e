// accel-compare's view: the scene beside one heat image per method (tests per pixel, the same
// log scale for all), each with its figures; the two log-log plots' series from the sweep.

import type { CompareFigures, Method, MethodFigures } from '../engine/generated/core';
import type { Image } from '../engine/protocol';
import { putImage } from '../ui/canvas';
import type { Series } from '../ui/plot';

export const LABEL: Record<Method, string> = {
  'brute-force': 'brute force',
  'bounding-volumes': 'bounding volumes',
  bvh: 'BVH',
  grid: 'grid',
  octree: 'octree',
};
export const COLOUR: Record<Method, string> = {
  'brute-force': '#ef8354',
  'bounding-volumes': '#e0a526',
  bvh: '#7bd88f',
  grid: '#5ec8ff',
  octree: '#c792ea',
};

export function layout(methods: Method[], side: number): string {
  const tile = (role: string, name: string, colour: string, label: string) => `<figure class="ac-tile" data-method="${role}">
      <figcaption class="ac-name" style="--c:${colour}">${name}</figcaption>
      <canvas data-role="${role === 'scene' ? 'image' : 'heat'}" data-method="${role}" width="${side}" height="${side}" aria-label="${label}"></canvas>
      <div class="ac-numbers" data-role="numbers" data-method="${role}">…</div></figure>`;
  return `<div class="ac">
    <div class="ac-tiles">
      ${tile('scene', 'scene', '#9aa0ab', 'the objects, ray cast')}
      ${methods.map((m) => tile(m, LABEL[m], COLOUR[m], `${LABEL[m]}: intersection tests per pixel`)).join('')}
    </div>
    <div class="ac-legend">tests per pixel, one log scale: <span class="ac-ramp"></span> 1 … <span data-role="heat-max">…</span></div>
    <div class="widget-controls" data-role="controls"></div>
    <div data-role="chrome"></div>
    <div class="ac-plots">
      <figure class="widget-plot"><div data-role="plot-tests"></div>
        <figcaption>tests per ray against objects (log-log)</figcaption></figure>
      <figure class="widget-plot"><div data-role="plot-time"></div>
        <figcaption data-role="plot-caption">µs per ray against objects (log-log) · measuring…</figcaption></figure>
    </div></div>`;
}

const fmt = (v: number) => (v >= 100 ? v.toFixed(0) : v >= 10 ? v.toFixed(1) : v.toFixed(2));

/** Shows a frame: the scene and the heat images, and each method's figures under its image. */
export function showFrame(root: HTMLElement, f: CompareFigures, images: Image[]) {
  const canvases = root.querySelectorAll<HTMLCanvasElement>('.ac-tile canvas');
  canvases.forEach((c, i) => images[i] && putImage(c, images[i]));
  root.querySelector('[data-role=heat-max]')!.textContent = fmt(f.heat_max);
  const scene = root.querySelector<HTMLElement>('[data-role=numbers][data-method=scene]')!;
  scene.textContent = `${f.objects.toLocaleString('en')} objects · ${f.triangles.toLocaleString('en')} triangles`;
  for (const m of f.methods) {
    const el = root.querySelector<HTMLElement>(`[data-role=numbers][data-method=${m.method}]`);
    if (!el) continue;
    const sampled = m.rays_cast < f.rays ? ` (${m.rays_cast} rays)` : '';
    el.innerHTML =
      `<span>${fmt(m.tests_per_ray)} tests/ray</span><span>${fmt(m.us_per_ray)} µs/ray${sampled}</span>` +
      (m.build_ms > 0 ? `<span>build ${fmt(m.build_ms)} ms</span>` : '') +
      (m.agree ? '' : '<span class="ac-bad">hits differ!</span>');
    el.dataset.tests = String(m.tests_per_ray);
    el.dataset.agree = String(m.agree);
  }
}

/** One point of the sweep per object count: the methods' figures there. */
export type Sweep = Map<number, MethodFigures[]>;

/** The plots' series: per method, tests per ray (or µs per ray) against objects. */
export function sweepSeries(sweep: Sweep, methods: Method[], y: 'tests_per_ray' | 'us_per_ray'): Series[] {
  const xs = [...sweep.keys()].sort((a, b) => a - b);
  return methods.map((m) => ({
    label: LABEL[m],
    colour: COLOUR[m],
    points: true,
    x: xs,
    y: xs.map((n) => sweep.get(n)?.find((f) => f.method === m)?.[y] ?? null),
  }));
}
