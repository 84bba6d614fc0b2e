// Canvases: the core's images put on a canvas pixel for pixel, and drawing canvases sized for
// the screen's pixel density so that lines stay sharp at any zoom.

import type { Image } from '../engine/protocol';

/** Puts one of the core's images on `canvas`, resizing the canvas to the image. */
export function putImage(canvas: HTMLCanvasElement, img: Image) {
  if (canvas.width !== img.width) canvas.width = img.width;
  if (canvas.height !== img.height) canvas.height = img.height;
  canvas.getContext('2d')!.putImageData(new ImageData(img.pixels, img.width, img.height), 0, 0);
  crispWhenMagnified(canvas);
}

/** The screen's device pixels per CSS pixel, capped where more pixels stop being visible. */
export function pixelRatio(): number {
  return Math.min(window.devicePixelRatio || 1, 3);
}

/** A picture of the core's that the screen shows larger than its pixels (a high-density screen,
 * a zoomed page) keeps each pixel a sharp square instead of a bilinear blur: the pixels are what
 * the lecture's algorithms compute. At one image pixel per device pixel or more, the browser's
 * smooth scaling stays. An inline style only ever turns `pixelated` on, so a stylesheet's own
 * choice holds otherwise. */
export function crispWhenMagnified(canvas: HTMLCanvasElement) {
  const shown = canvas.getBoundingClientRect().width * pixelRatio();
  const magnified = canvas.width > 0 && shown > canvas.width * 1.02;
  const want = magnified ? 'pixelated' : '';
  if (canvas.style.imageRendering !== want) canvas.style.imageRendering = want;
  // The choice holds for the size the canvas is shown at now; a picture put while its figure
  // was still settling (a caption or a plot arriving, the slide's fit trying zooms) is shown
  // larger afterwards, so the choice is made again whenever the shown size changes.
  if (!watched.has(canvas)) {
    watched.add(canvas);
    // An observer that observes keeps itself and its target alive: it lets go of the canvas
    // once a widget that is gone has taken it out of the page (the size then drops to zero,
    // which is reported).
    const again = new ResizeObserver(() => {
      if (!canvas.isConnected) {
        again.disconnect();
        watched.delete(canvas);
        return;
      }
      crispWhenMagnified(canvas);
    });
    try {
      again.observe(canvas, { box: 'device-pixel-content-box' });
    } catch {
      again.observe(canvas);
    }
  }
}

const watched = new WeakSet<HTMLCanvasElement>();

/** A context for a canvas drawn in fixed logical units (`width × height`, the units its drawing
 * code and pointer mapping use): the backing store gets at least one pixel per device pixel of
 * the canvas's box, never fewer than the logical size, and the transform maps the logical units
 * onto it, so lines and text stay sharp at any zoom. The caller draws from the identity of this
 * transform; `scale` is backing pixels per logical unit. */
export function logicalCanvas(canvas: HTMLCanvasElement, width: number, height: number) {
  // The box's own width, not its zoomed one: the slide's fit tries smaller zooms on the way to
  // the one it keeps, and a drawing made during a trial must stay sharp at the final zoom.
  const shown = canvas.clientWidth || width;
  const scale = Math.max(1, Math.min(4, (shown * pixelRatio()) / width));
  const w = Math.round(width * scale), h = Math.round(height * scale);
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  const g = canvas.getContext('2d')!;
  g.setTransform(w / width, 0, 0, h / height, 0, 0);
  return { g, scale: w / width };
}

/** Sizes `canvas` to its CSS box at the device pixel ratio and returns a context that draws in
 * CSS pixels, with the box's size: a [`logicalCanvas`] whose logical units are the box's pixels. */
export function hiDpi(canvas: HTMLCanvasElement, fallback = { width: 300, height: 150 }) {
  const width = canvas.clientWidth || fallback.width;
  const height = canvas.clientHeight || fallback.height;
  const { g } = logicalCanvas(canvas, width, height);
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

/** The four arrow keys as steps right and down. */
const ARROWS: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

/** The keyboard's way to do what a drag does on `els`: each becomes focusable, its accessible
 * name ends with `keys` (what the arrow keys do), and an arrow key calls `onArrow(dx, dy, big)`
 * with a step of ±1 right and down (`big` with shift). The key goes no further, so it never turns
 * the slide. Returns the detacher. */
export function arrowKeys(els: HTMLElement[], keys: string, onArrow: (dx: number, dy: number, big: boolean) => void): () => void {
  const down = (ev: KeyboardEvent) => {
    const step = ARROWS[ev.key];
    if (!step || ev.altKey || ev.ctrlKey || ev.metaKey) return;
    ev.preventDefault();
    ev.stopPropagation();
    onArrow(step[0], step[1], ev.shiftKey);
  };
  for (const el of els) {
    el.tabIndex = 0;
    el.setAttribute('aria-label', `${el.getAttribute('aria-label') ?? 'image'}; ${keys}`);
    el.addEventListener('keydown', down);
  }
  return () => els.forEach((el) => el.removeEventListener('keydown', down));
}
