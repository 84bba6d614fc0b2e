// illumination-teapot: the lecture's table of contents as one picture — the teapot under several
// lights with the ambient, diffuse and specular terms switchable, and flat, Gouraud or Phong
// shading. Drag on the image to put the key light's highlight under the pointer (the core's
// highlight-light query). Intensities above 1 are clamped or tone-mapped, the clipped pixels
// counted by the core.

import * as catalog from '../engine/catalog';
import type { PolygonScene, Shading, TeapotTerms, TermsStats } from '../engine/generated/core';
import { putImage } from '../ui/canvas';
import { select } from '../ui/controls';
import { Kit } from '../ui/kit';
import { dragHighlight, type Direction } from '../ui/polygon';
import { keyTurnLight } from '../ui/spheres';
import type { MountFn } from '../ui/registry';
import { clippedNote, toneToggle } from '../ui/tone';
import { frames, skippedText, startWith, timing, toggleButtons } from './illumination-common';
import './illumination.css';

const ENTRY = catalog.scene('illumination-teapot');
/** The lecture's three methods (the exact-normal reference belongs to the comparison slides). */
const METHODS = (catalog.options(ENTRY, 'scene.shading') as Shading[]).filter((m) => m !== 'exact');
const TERMS = [
  { key: 'ambient', text: 'ambient k<sub>a</sub>I<sub>a</sub>' },
  { key: 'diffuse', text: '+ diffuse k<sub>d</sub>(N·L)' },
  { key: 'specular', text: '+ specular k<sub>s</sub>(N·H)<sup>n</sup>' },
] as const;
const SIDE = 384;

/** The key light's direction (the first light, when it is directional). */
function keyLight(scene: PolygonScene): Direction {
  const l = scene.illumination.lights[0];
  return l?.type === 'directional' ? [...l.direction] : [0, 0, 1];
}

/** The scene with the key light (the first) turned towards `light`. */
export function withKeyLight(scene: PolygonScene, light: Direction): PolygonScene {
  const lights = scene.illumination.lights.map((l, k) => (k === 0 && l.type === 'directional' ? { ...l, direction: light } : l));
  return { ...scene, illumination: { ...scene.illumination, lights } };
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="il">
      <canvas class="il-image" data-role="image" width="${SIDE}" height="${SIDE}"
        aria-label="the teapot under the illumination model; drag to move the key light's highlight"></canvas>
      <div class="il-toggles" role="group" aria-label="terms of the model" data-role="terms"></div>
      <div class="il-toggles" role="group" aria-label="shading method" data-role="methods"></div>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
    </div>`,
  );
  const canvas = kit.q<HTMLCanvasElement>('image');
  let state: TeapotTerms = catalog.defaults(ENTRY);
  const loop = frames(kit, ENTRY.name, () => [SIDE, SIDE], () => state, (r, ms) => {
    putImage(canvas, r.images[0]);
    const st = r.stats as unknown as TermsStats;
    const skipped = skippedText(st.skipped);
    kit.status(
      `${st.triangles.toLocaleString('en')} triangles · ${st.lights} lights · ${st.shading} · ${clippedNote(st.tone, st.work.clipped_pixels)} · ${timing(ms, r)}` +
        (skipped ? ` · ${skipped}` : ''),
    );
  });

  function build() {
    const syncTerms = toggleButtons(kit.q('terms'), [...TERMS], (k) => {
      state[k] = !state[k];
      syncTerms((x) => state[x]);
      void loop.changed();
    });
    syncTerms((x) => state[x]);
    const names: Record<string, string> = { flat: 'flat', gouraud: 'Gouraud', phong: 'Phong' };
    const syncMethods = toggleButtons(kit.q('methods'), METHODS.map((m) => ({ key: m, text: names[m] ?? m })), (m) => {
      state.scene.shading = m;
      syncMethods((x) => x === state.scene.shading);
      void loop.changed();
    });
    syncMethods((x) => x === state.scene.shading);
    const tone = toneToggle(state.tone, (t) => {
      state.tone = t;
      void loop.changed();
    });
    kit.q('controls').append(
      tone.el,
      select('tessellation', 'tessellation', [2, 4, 6, 10, 16].map((n) => ({ value: String(n), text: `${n} per patch side` })), String(state.scene.tessellation ?? 10), (v) => {
        state.scene.tessellation = Number(v);
        void loop.changed();
      }),
    );
  }

  const setKey = (light: Direction) => {
    state.scene = withKeyLight(state.scene, light);
    void loop.changed();
  };
  kit.onDestroy(dragHighlight(kit, [canvas], () => state.scene, SIDE, setKey));
  kit.onDestroy(keyTurnLight([canvas], { get: () => keyLight(state.scene), set: setKey }));

  startWith<TeapotTerms>(kit, ENTRY.name, [], (params) => {
    state = params;
    build();
    void loop.changed(false);
  });

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
