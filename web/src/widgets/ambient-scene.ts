// ambient-scene: a teapot and a cone under ambient light only, I = k_a·I_a — every point of an
// object gets the same intensity, so each becomes a flat silhouette; beside it the same scene with
// one light source added, which brings the shape back. Sliders for I_a and each object's k_a (the
// slide's k_d), their ranges from the catalog; the intensities are the core's.

import * as catalog from '../engine/catalog';
import type { AmbientScene, AmbientStats } from '../engine/generated/core';
import { putImage } from '../ui/canvas';
import { Kit } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { clippedNote, toneToggle } from '../ui/tone';
import { frames, numberSlider, skippedText, startWith, timing } from './illumination-common';
import './illumination.css';

const ENTRY = catalog.scene('ambient-scene');
const [W, H] = [320, 240];

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="il">
      <div class="il-row" style="--cols:2">
        <figure><canvas data-role="image" width="${W}" height="${H}" style="aspect-ratio:${W}/${H}"
          aria-label="teapot and cone under ambient light only"></canvas>
          <figcaption>ambient light only: I = k<sub>a</sub>·I<sub>a</sub></figcaption></figure>
        <figure><canvas data-role="lit" width="${W}" height="${H}" style="aspect-ratio:${W}/${H}"
          aria-label="the same scene with one light source"></canvas>
          <figcaption>+ one light source (diffuse and specular)</figcaption></figure>
      </div>
      <div class="il-note" data-role="levels"></div>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
    </div>`,
  );
  let state: AmbientScene = catalog.defaults(ENTRY);
  const loop = frames(kit, ENTRY.name, () => [W, H], () => state, (r, ms) => {
    putImage(kit.q<HTMLCanvasElement>('image'), r.images[0]);
    putImage(kit.q<HTMLCanvasElement>('lit'), r.images[1]);
    const st = r.stats as unknown as AmbientStats;
    const levels = kit.q('levels');
    levels.innerHTML = st.objects.map((o) => `${o.name}: k<sub>a</sub>·I<sub>a</sub> = ${o.ka.toFixed(2)} · ${state.ia.toFixed(2)} = <b>${o.ambient.toFixed(3)}</b>`).join(' · ') + ' — the same at every point of the object';
    levels.dataset.levels = JSON.stringify(st.objects.map((o) => o.ambient));
    kit.status(`${st.triangles.toLocaleString('en')} triangles · ${clippedNote(st.tone, st.work.clipped_pixels)} · ${timing(ms, r)} · left: ${skippedText(st.skipped)}`);
  });

  function build() {
    const controls = kit.q('controls');
    for (const [key, label] of [['ia', 'I<sub>a</sub>'], ['teapot_ka', 'k<sub>a</sub> teapot'], ['cone_ka', 'k<sub>a</sub> cone']] as const) {
      controls.append(
        numberSlider(ENTRY, key, label, state[key], (v) => {
          state[key] = v;
          void loop.changed();
        }),
      );
    }
    controls.append(
      toneToggle(state.tone, (t) => {
        state.tone = t;
        void loop.changed();
      }).el,
    );
  }

  startWith<AmbientScene>(kit, ENTRY.name, [], (params) => {
    state = params;
    build();
    void loop.changed(false);
  });

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
