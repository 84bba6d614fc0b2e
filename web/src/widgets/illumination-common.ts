// What the illumination widgets share: a frame loop over one catalog scene (latest wins on the
// widget's channel; the state shown and its time marked for tests and the URL), toggle buttons,
// and the words for skipped passes.

import * as catalog from '../engine/catalog';
import type { EntryInfo, Skipped } from '../engine/generated/core';
import type { RenderResult } from '../engine/client';
import { slider } from '../ui/controls';
import type { Kit } from '../ui/kit';

export interface Frames {
  /** Renders the current state; `report`: a change worth sharing (not what a link restored). */
  changed(report?: boolean): Promise<void>;
}

/** Renders `scene` with `params()` at `width × height` on `kit`'s channel and hands each frame to
 * `show`; the kit marks it (time, state). `state()`: the widget's state, when it holds more than
 * the parameters. */
export function frames(
  kit: Kit,
  scene: string,
  size: () => [number, number],
  params: () => unknown,
  show: (r: RenderResult, ms: number) => void,
  state: () => unknown = params,
): Frames {
  const channel = `${kit.root.dataset.widget}:frame`;
  return {
    async changed(report = true) {
      const shown = structuredClone(state());
      if (report) kit.report(shown);
      const t0 = performance.now();
      const [w, h] = size();
      const r = await kit.call(kit.ctx.engine.render(channel, scene, structuredClone(params()), w, h, { onProgress: (d, t) => kit.progress(d, t, channel) }));
      if (!r) return;
      const ms = performance.now() - t0;
      show(r, ms);
      kit.root.dataset.stats = JSON.stringify(r.stats);
      kit.frame(ms, shown);
    },
  };
}

/** Toggle buttons in `box`, one per key; `onToggle(key)` on a click. Returns the updater of their
 * pressed state. */
export function toggleButtons<K extends string>(box: HTMLElement, items: { key: K; text: string }[], onToggle: (k: K) => void): (on: (k: K) => boolean) => void {
  for (const it of items) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'il-toggle';
    b.dataset.param = it.key;
    b.innerHTML = it.text;
    b.addEventListener('click', () => onToggle(it.key));
    box.append(b);
  }
  return (on) => box.querySelectorAll<HTMLButtonElement>('button').forEach((b) => b.setAttribute('aria-pressed', String(on(b.dataset.param as K))));
}

/** "specular skipped (k_s = 0 on every surface)", … */
export const skippedText = (s: Skipped[]) => s.map((x) => `${x.pass} skipped (${x.reason})`).join(' · ');

/** Milliseconds of a frame and of the core. */
export const timing = (ms: number, r: RenderResult) => `frame ${ms.toFixed(1)} ms (core ${r.coreMs.toFixed(1)})`;

/** A slider for the number at `path` of `entry`'s parameters, its range from the catalog. */
export function numberSlider(entry: EntryInfo, path: string, label: string, value: number, set: (v: number) => void, step = 0.01): HTMLElement {
  const key = path.split('.').pop()!;
  return slider({ key, label, ...catalog.range(entry, path), step, value }, set).el;
}

/** Restores the link's state of `entry` through the core (the fields in `own` belong to the
 * widget), then `start`s with it and the problems found (shown by the kit once `start` returns
 * the widget's own). */
export function startWith<P>(kit: Kit, entry: string, own: string[], start: (params: P, own: Record<string, unknown>) => string[] | void) {
  void (async () => {
    const restored = await kit.restore<P>(entry, own);
    if (kit.destroyed) return;
    const mine = start(restored.params, restored.own) ?? [];
    kit.showProblems([...restored.problems, ...mine]);
  })();
}
