// Fitting a slide to the screen: on a landscape screen (a projector, a laptop) the slide's text and
// its widgets each scale down (CSS zoom, which lays out smaller, so nothing scrolls) until they fit
// the height below the bar. Portrait screens (phones) scroll vertically instead, as reading does.

/** The smallest zoom used; below it the content would be too small to read, and it scrolls. */
const MIN_ZOOM = 0.55;

/** The largest zoom at which `el` fits `available`, by bisection: text reflows as the zoom
 * changes (a zoomed element has more room in its own units), so the height is not proportional
 * to the zoom, but it does not grow as the zoom falls. */
function fitOne(el: HTMLElement, available: number) {
  el.style.zoom = '';
  const fits = (z: number) => {
    el.style.zoom = z === 1 ? '' : z.toFixed(4);
    return el.getBoundingClientRect().height <= available + 0.5;
  };
  if (fits(1)) return;
  let lo = MIN_ZOOM;
  let hi = 1;
  if (!fits(lo)) return;
  for (let k = 0; k < 8; k++) {
    const mid = (lo + hi) / 2;
    if (fits(mid)) lo = mid;
    else hi = mid;
  }
  fits(lo);
}

/** Keeps `parts` (the slide's text and its widgets) within the height the stage leaves them;
 * returns the detacher. */
export function fitToScreen(stage: HTMLElement, parts: HTMLElement[]): () => void {
  let frame = 0;
  const fit = () => {
    frame = 0;
    const landscape = window.innerWidth > window.innerHeight && window.innerWidth > 900;
    const top = stage.getBoundingClientRect().top + window.scrollY;
    const style = getComputedStyle(stage);
    const padding = parseFloat(style.paddingTop) + parseFloat(style.paddingBottom);
    const available = window.innerHeight - top - padding - 2;
    for (const el of parts) {
      if (landscape) fitOne(el, available);
      else el.style.zoom = '';
    }
  };
  const schedule = () => {
    if (!frame) frame = requestAnimationFrame(fit);
  };
  const watch = new ResizeObserver(schedule);
  parts.forEach((p) => watch.observe(p));
  window.addEventListener('resize', schedule);
  schedule();
  return () => {
    cancelAnimationFrame(frame);
    watch.disconnect();
    window.removeEventListener('resize', schedule);
  };
}
