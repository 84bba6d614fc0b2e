// specular-table: the table of slide "Specular Reflection Results" rendered by the core — rows
// k_s = 0.5, 0.3, 0.1, columns n_s = 8 … 128, I = k_a·I_a + k_d·I_l·(N·L) + k_s·I_l·(V·R)^n_s.
// Down a column the highlight fades, along a row it shrinks. Drag on any sphere to move the
// highlight (the core's L = 2(N·V)N − V); the light is the same for all.

import * as catalog from '../engine/catalog';
import type { Specular, SpecularTable, SpheresStats } from '../engine/generated/core';
import { select } from '../ui/controls';
import { Kit } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { dragSphereLight, showSpheres, sphereFigures } from '../ui/spheres';
import { clippedNote, toneToggle } from '../ui/tone';
import { frames, numberSlider, startWith, timing } from './illumination-common';
import './illumination.css';

const ENTRY = catalog.scene('specular-table');
const SIDE = 96;

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="il">
      <div data-role="table"></div>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
    </div>`,
  );
  const table = kit.q('table');
  let state: SpecularTable = catalog.defaults(ENTRY);
  let detach = () => {};
  kit.onDestroy(() => detach());

  const loop = frames(kit, ENTRY.name, () => [SIDE, SIDE], () => state, (r, ms) => {
    const st = r.stats as unknown as SpheresStats;
    showSpheres(table, r.images, st.spheres, (b) => `k<sub>s</sub> ${b.ks} · n ${b.ns}`);
    root.dataset.spheres = String(r.images.length);
    root.dataset.table = `${st.rows}x${st.columns}`;
    kit.status(`${st.rows} × ${st.columns} spheres · ${clippedNote(st.tone, st.clipped_pixels)} · ${timing(ms, r)}`);
  });

  function build() {
    const cols = state.ns.length;
    const canvases = sphereFigures(table, state.ks.length * cols, cols, SIDE, (k) => `k_s ${state.ks[Math.floor(k / cols)]}, n_s ${state.ns[k % cols]}`);
    detach = dragSphereLight(kit, canvases, SIDE, 'highlight', {
      get: () => state.lighting.direction,
      set: (l) => {
        state.lighting.direction = l;
        void loop.changed();
      },
    });
    const controls = kit.q('controls');
    const models = catalog.options(ENTRY, 'model').map((m) => ({ value: m, text: m === 'phong' ? 'Phong (V·R)ⁿ (the slide)' : 'Blinn (N·H)ⁿ' }));
    controls.append(
      numberSlider(ENTRY, 'kd', 'k<sub>d</sub>', state.kd, (v) => {
        state.kd = v;
        void loop.changed();
      }),
      numberSlider(ENTRY, 'lighting.il', 'I<sub>l</sub>', state.lighting.il, (v) => {
        state.lighting.il = v;
        void loop.changed();
      }),
      select('model', 'specular', models, state.model, (v) => {
        state.model = v as Specular;
        void loop.changed();
      }),
      toneToggle(state.tone, (t) => {
        state.tone = t;
        void loop.changed();
      }).el,
    );
  }

  startWith<SpecularTable>(kit, ENTRY.name, [], (params) => {
    state = params;
    build();
    void loop.changed(false);
  });

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
