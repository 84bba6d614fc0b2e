// gouraud-highlight's view: the two methods' images with their peaks, the exact surface's peak,
// the play button, and the peaks of the last frames as plot series.

import type { CompareStats, Shading } from '../engine/generated/core';
import type { Image } from '../engine/protocol';
import { putImage } from '../ui/canvas';
import type { Series } from '../ui/plot';

export type Shown = 'gouraud' | 'phong';
export const METHODS: Shown[] = ['gouraud', 'phong'];
const LABEL = { gouraud: 'Gouraud', phong: 'Phong', exact: 'exact' } as const;
const COLOUR = { gouraud: '#e0a526', phong: '#7bd88f', exact: '#9aa0ab' } as const;

export type Peaks = Record<Shown | 'exact', number>;

export function layout(side: number, playing: boolean): string {
  return `<div class="gh">
    <div class="gh-pair">
      ${METHODS.map(
        (m) => `<figure class="gh-fig" data-method="${m}">
        <canvas data-role="image" data-method="${m}" width="${side}" height="${side}"
          aria-label="${LABEL[m]} shading; drag to move the highlight"></canvas>
        <figcaption><b style="--c:${COLOUR[m]}">${LABEL[m]}</b>
          <span data-role="peak" data-method="${m}">peak …</span>
          <span data-role="ms" data-method="${m}"></span></figcaption></figure>`,
      ).join('')}
    </div>
    <div class="gh-row">
      <button type="button" class="gh-play" data-param="playing" aria-pressed="${playing}"></button>
      <span class="gh-exact" data-role="exact-peak">exact surface: peak …</span>
    </div>
    <div class="gh-history" data-role="history" aria-label="peak intensity of each method over the last frames"></div>
    <div data-role="chrome"></div>
    <div class="widget-controls" data-role="controls"></div></div>`;
}

/** Shows the play button's state. */
export function showPlaying(button: HTMLButtonElement, on: boolean) {
  button.setAttribute('aria-pressed', String(on));
  button.textContent = on ? '❚❚ pause' : '▶ play';
  button.setAttribute('aria-label', on ? 'pause the light' : 'move the light');
}

/** Puts a frame of the core on screen (its methods' images are 0, 2, …; the differences between
 * are not shown) and returns the peaks. */
export function showFrame(root: HTMLElement, st: CompareStats, images: Image[]): Peaks {
  const peaks: Peaks = { gouraud: 0, phong: 0, exact: st.reference_peak };
  const at = (role: string, m: Shading) => root.querySelector<HTMLElement>(`[data-role=${role}][data-method=${m}]`);
  st.methods.forEach((m, k) => {
    const canvas = at('image', m.shading) as HTMLCanvasElement | null;
    if (!canvas || (m.shading !== 'gouraud' && m.shading !== 'phong')) return;
    putImage(canvas, images[2 * k]);
    peaks[m.shading] = m.peak;
    const peak = at('peak', m.shading)!;
    peak.textContent = `peak ${m.peak.toFixed(3)}`;
    peak.dataset.value = String(m.peak);
    at('ms', m.shading)!.textContent = `${m.ms.toFixed(2)} ms`;
  });
  const exact = root.querySelector<HTMLElement>('[data-role=exact-peak]')!;
  exact.textContent = `exact surface: peak ${st.reference_peak.toFixed(3)}`;
  exact.dataset.value = String(st.reference_peak);
  return peaks;
}

/** The peaks of the last frames (oldest first) as series ending at frame `length` − 1. */
export function historySeries(history: Peaks[], length: number): Series[] {
  const x = history.map((_, i) => length - history.length + i);
  return (['exact', 'phong', 'gouraud'] as const).map((k) => ({ label: LABEL[k], colour: COLOUR[k], x, y: history.map((p) => p[k]), points: false }));
}
