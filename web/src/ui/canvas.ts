// Canvases: the core's images put on a canvas pixel for pixel, and drawing canvases sized for
// the screen's pixel density so that lines stay sharp at any zoom.

import type { Image } from '../engine/protocol';

/** Puts one of the core's images on `canvas`, resizing the canvas to the image. */
export function putImage(canvas: HTMLCanvasElement, img: Image) {
  if (canvas.width !== img.width) canvas.width = img.width;
  if (canvas.height !== img.height) canvas.height = img.height;
  canvas.getContext('2d')!.putImageData(new ImageData(img.pixels, img.width, img.height), 0, 0);
}

/** Sizes `canvas` to its CSS box at the device pixel ratio and returns a context that draws in
 * CSS pixels, with the box's size. */
export function hiDpi(canvas: HTMLCanvasElement, fallback = { width: 300, height: 150 }) {
  const dpr = Math.min(window.devicePixelRatio || 1, 3);
  const width = canvas.clientWidth || fallback.width;
  const height = canvas.clientHeight || fallback.height;
  const w = Math.round(width * dpr), h = Math.round(height * dpr);
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  const g = canvas.getContext('2d')!;
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, width, height);
  return { g, width, height };
}

/** The pointer's position over `el` as fractions of its box (0..1 each, y down). */
export function pointerFraction(el: Element, ev: { clientX: number; clientY: number }): { fx: number; fy: number } {
  const r = el.getBoundingClientRect();
  return { fx: (ev.clientX - r.left) / r.width, fy: (ev.clientY - r.top) / r.height };
}

/** The pointer's position over `el` in the element's own CSS pixels (y down). The deck may
 * scale a slide with CSS zoom, so client coordinates are divided by that scale. */
export function pointerLocal(el: HTMLElement, ev: { clientX: number; clientY: number }): { x: number; y: number } {
  const r = el.getBoundingClientRect();
  const sx = el.offsetWidth > 0 && r.width > 0 ? el.offsetWidth / r.width : 1;
  const sy = el.offsetHeight > 0 && r.height > 0 ? el.offsetHeight / r.height : 1;
  return { x: (ev.clientX - r.left) * sx, y: (ev.clientY - r.top) * sy };
}

/** Calls `onDrag` while the pointer is pressed on `el` and moves, and `onEnd` on release;
 * returns the detacher. Pointer events, so mouse, pen and touch all drag. */
export function onDrag(el: HTMLElement, onDrag: (ev: PointerEvent) => void, onEnd: () => void = () => {}): () => void {
  let active = false;
  const down = (ev: PointerEvent) => {
    active = true;
    el.setPointerCapture(ev.pointerId);
    onDrag(ev);
  };
  const move = (ev: PointerEvent) => active && onDrag(ev);
  const up = () => {
    if (!active) return;
    active = false;
    onEnd();
  };
  el.addEventListener('pointerdown', down);
  el.addEventListener('pointermove', move);
  el.addEventListener('pointerup', up);
  el.addEventListener('pointercancel', up);
  return () => {
    el.removeEventListener('pointerdown', down);
    el.removeEventListener('pointermove', move);
    el.removeEventListener('pointerup', up);
    el.removeEventListener('pointercancel', up);
  };
}
