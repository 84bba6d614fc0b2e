// Transitional: the frame marking of the widgets not yet on the kit (see ui/kit.ts).
export type { MountFn } from '../ui/registry';

/** Marks the root with the attributes tests and the URL rely on. */
export function markFrame(root: HTMLElement, ms: number, state: unknown) {
  if (root.dataset.ready !== 'true') root.dataset.firstReadyMs = performance.now().toFixed(1);
  root.dataset.frameMs = ms.toFixed(2);
  root.dataset.state = JSON.stringify(state);
  root.dataset.ready = 'true';
}
