// The sphere images the illumination widgets show in rows and tables (each sphere one image of
// the core's sphere scenes), their captions, and dragging on them: the core's `sphere-light`
// query answers with the light that makes the point under the pointer brightest (L = N) or puts
// the highlight there (L = 2(N·V)N − V); the pointer only names the pixel.

import type { Aim, BallStats, LightAnswer } from '../engine/generated/core';
import type { Image } from '../engine/protocol';
import { arrowKeys, onDrag, pointerLocal, putImage } from './canvas';
import type { Kit } from './kit';

/** The pointer as a fraction of the canvas's size, from its position in the canvas's own CSS
 * pixels (the deck's zoom divided out). */
export function localFraction(el: HTMLElement, ev: PointerEvent): { fx: number; fy: number } {
  const p = pointerLocal(el, ev);
  return { fx: p.x / Math.max(el.offsetWidth, 1), fy: p.y / Math.max(el.offsetHeight, 1) };
}

export type Direction = [number, number, number];

/** Fills `box` with `count` figures (canvas over caption) in `columns` columns; returns the
 * canvases. Each figure carries `data-index`. */
export function sphereFigures(box: HTMLElement, count: number, columns: number, side: number, label: (k: number) => string): HTMLCanvasElement[] {
  box.classList.add('spheres');
  box.style.setProperty('--cols', String(columns));
  box.innerHTML = Array.from(
    { length: count },
    (_, k) => `<figure class="spheres-fig" data-index="${k}">
      <canvas data-role="sphere" data-index="${k}" width="${side}" height="${side}" aria-label="${label(k)}"></canvas>
      <figcaption data-role="caption" data-index="${k}">${label(k)}</figcaption></figure>`,
  ).join('');
  return [...box.querySelectorAll<HTMLCanvasElement>('canvas[data-role=sphere]')];
}

/** Puts the spheres' images on their canvases and `caption(stats)` under each. */
export function showSpheres(box: HTMLElement, images: Image[], stats: BallStats[], caption: (s: BallStats, k: number) => string) {
  images.forEach((img, k) => {
    const c = box.querySelector<HTMLCanvasElement>(`canvas[data-index="${k}"]`);
    if (c) putImage(c, img);
    const cap = box.querySelector<HTMLElement>(`[data-role=caption][data-index="${k}"]`);
    if (cap && stats[k]) {
      cap.innerHTML = caption(stats[k], k);
      cap.dataset.peak = String(stats[k].peak);
      cap.dataset.mean = String(stats[k].mean);
      cap.dataset.highlight = String(stats[k].highlight_pixels);
    }
  });
}

/** The light a sphere widget moves: read it, or set a new one (and render). */
export interface LightHandle {
  get(): Direction;
  set(l: Direction): void;
}

/** Dragging on any of `canvases` (sphere images `side` × `side`) asks the core for the light
 * aimed at the pointer and hands each answer to `light.set`; the arrow keys turn it too
 * ([`keyTurnLight`]). Returns the detacher. */
export function dragSphereLight(kit: Kit, canvases: HTMLCanvasElement[], side: number, aim: Aim, light: LightHandle, onEnd: () => void = () => {}): () => void {
  const channel = `${kit.root.dataset.widget}:light`;
  const offs = canvases.map((c) =>
    onDrag(
      c,
      async (ev) => {
        const { fx, fy } = localFraction(c, ev);
        const a = await kit.call(kit.ctx.engine.trace<LightAnswer>(channel, 'sphere-light', { width: side, height: side, x: fx * side, y: fy * side, aim }));
        if (a?.light) light.set(a.light);
      },
      onEnd,
    ),
  );
  const keys = keyTurnLight(canvases, light, onEnd);
  return () => {
    offs.forEach((off) => off());
    keys();
  };
}

/** The keyboard's way to move a light: a focused canvas's arrow keys turn L by 5° (15° with
 * shift) about the y axis (left, right) or the x axis (up, down); for the sphere scenes these
 * are the view's vertical and horizontal axes. Returns the detacher. */
export function keyTurnLight(canvases: HTMLCanvasElement[], light: LightHandle, onEnd: () => void = () => {}): () => void {
  return arrowKeys(canvases, 'focus and turn the light with the arrow keys (shift: larger steps)', (dx, dy, big) => {
    light.set(turned(light.get(), dx, dy, big ? 15 : 5));
    onEnd();
  });
}

/** `l` turned by `deg` for an arrow key's step (right and left about the vertical axis, down
 * and up about the horizontal one), normalised. */
export function turned([x, y, z]: Direction, dx: number, dy: number, deg: number): Direction {
  const a = (deg * (dx !== 0 ? dx : -dy) * Math.PI) / 180;
  const c = Math.cos(a), s = Math.sin(a);
  const l: Direction = dx !== 0 ? [x * c + z * s, y, z * c - x * s] : [x, y * c + z * s, z * c - y * s];
  const n = Math.hypot(...l) || 1;
  return l.map((v) => Number((v / n).toFixed(6))) as Direction;
}
