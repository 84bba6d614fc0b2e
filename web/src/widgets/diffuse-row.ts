// diffuse-row: the row of spheres of slide "Diffuse Reflection Coefficient", k_d = 0, 0.2, …, 1
// under one light with I_a = 0, each rendered by the core with I = k_a·I_a + k_d·I_l·(N·L). The
// night side stays black until I_a is raised (the next slide's ambient term). Drag on a sphere to
// move the light: the core turns it towards the normal under the pointer (L = N).

import * as catalog from '../engine/catalog';
import type { DiffuseRow, SpheresStats } from '../engine/generated/core';
import { Kit } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { dragSphereLight, showSpheres, sphereFigures } from '../ui/spheres';
import { clippedNote, toneToggle } from '../ui/tone';
import { frames, numberSlider, startWith, timing } from './illumination-common';
import './illumination.css';

const ENTRY = catalog.scene('diffuse-row');
const SIDE = 128;

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="il">
      <div data-role="row"></div>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
    </div>`,
  );
  const row = kit.q('row');
  let state: DiffuseRow = catalog.defaults(ENTRY);
  let detach = () => {};
  kit.onDestroy(() => detach());

  const loop = frames(kit, ENTRY.name, () => [SIDE, SIDE], () => state, (r, ms) => {
    const st = r.stats as unknown as SpheresStats;
    showSpheres(row, r.images, st.spheres, (b) => `k<sub>d</sub> = ${b.kd.toFixed(2)}<br>peak ${b.peak.toFixed(2)}`);
    root.dataset.spheres = String(r.images.length);
    kit.status(`${r.images.length} spheres · I_a = ${state.lighting.ia.toFixed(2)} · ${clippedNote(st.tone, st.clipped_pixels)} · ${timing(ms, r)}`);
  });

  function build() {
    const canvases = sphereFigures(row, state.kd.length, state.kd.length, SIDE, (k) => `k_d = ${state.kd[k]}`);
    detach = dragSphereLight(kit, canvases, SIDE, 'brightest', {
      get: () => state.lighting.direction,
      set: (l) => {
        state.lighting.direction = l;
        void loop.changed();
      },
    });
    const controls = kit.q('controls');
    for (const [key, label] of [['ia', 'I<sub>a</sub>'], ['il', 'I<sub>l</sub>']] as const) {
      controls.append(
        numberSlider(ENTRY, `lighting.${key}`, label, state.lighting[key], (v) => {
          state.lighting[key] = v;
          void loop.changed();
        }),
      );
    }
    controls.append(
      numberSlider(ENTRY, 'ka', 'k<sub>a</sub>', state.ka, (v) => {
        state.ka = v;
        void loop.changed();
      }),
      toneToggle(state.tone, (t) => {
        state.tone = t;
        void loop.changed();
      }).el,
    );
  }

  startWith<DiffuseRow>(kit, ENTRY.name, [], (params) => {
    state = params;
    build();
    void loop.changed(false);
  });

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
