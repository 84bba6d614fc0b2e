// A swipe on the slide's text turns the slide (touch and pen; a mouse selects text instead). A
// swipe must be mostly horizontal and long enough; a drag that starts inside a widget never turns
// the slide, because widgets sit outside the element this listens on.

const MIN_DISTANCE = 60;

export function onSwipe(el: HTMLElement, turn: (by: 1 | -1) => void): () => void {
  let start: { x: number; y: number; id: number } | null = null;
  const down = (ev: PointerEvent) => {
    if (ev.pointerType === 'mouse') return;
    start = { x: ev.clientX, y: ev.clientY, id: ev.pointerId };
  };
  const up = (ev: PointerEvent) => {
    if (!start || ev.pointerId !== start.id) return;
    const dx = ev.clientX - start.x, dy = ev.clientY - start.y;
    start = null;
    if (Math.abs(dx) >= MIN_DISTANCE && Math.abs(dx) > 2 * Math.abs(dy)) turn(dx < 0 ? 1 : -1);
  };
  const cancel = () => (start = null);
  el.addEventListener('pointerdown', down);
  el.addEventListener('pointerup', up);
  el.addEventListener('pointercancel', cancel);
  return () => {
    el.removeEventListener('pointerdown', down);
    el.removeEventListener('pointerup', up);
    el.removeEventListener('pointercancel', cancel);
  };
}
