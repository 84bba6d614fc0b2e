// highlight: the specular highlight of slides "Specular Highlights" to "Specular Reflection
// Coefficient": a dull and a shiny sphere, k_s·I_l·cos^n_s φ with n_s on a log scale from 1 to 10⁴,
// and the lobes cos^n φ of both exponents traced by the core. The specular term can be switched
// off (the diffuse model alone: the bright spot is missing). Drag on a sphere to put the
// highlight under the pointer (the core's L = 2(N·V)N − V).

import * as catalog from '../engine/catalog';
import type { CosPowerCurves, Highlight, Specular, SpheresStats } from '../engine/generated/core';
import { logSlider, offered, select, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { MountFn } from '../ui/registry';
import { dragSphereLight, showSpheres, sphereFigures } from '../ui/spheres';
import { clippedNote, toneToggle } from '../ui/tone';
import { frames, numberSlider, startWith, timing } from './illumination-common';
import './illumination.css';

const ENTRY = catalog.scene('highlight');
const LOBES = catalog.trace('cos-power');
/** Exponents offered on the log slider (the core accepts 0 to 10⁶). */
const NS = offered(ENTRY, 'shiny_ns', { min: 1, max: 1e4 });
const SIDE = 200;
const COLOUR = ['#e0a526', '#5ec8ff'];

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="il">
      <div data-role="pair"></div>
      <figure class="widget-plot"><div data-role="plot"></div>
        <figcaption data-role="plot-caption">cos<sup>n</sup> φ against φ</figcaption></figure>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
    </div>`,
  );
  const pair = kit.q('pair');
  const plot = new Plot(kit.q('plot'), { x: { label: 'φ (°)', range: [0, 90] }, y: { label: 'cos^n φ', range: [0, 1] }, height: 130 });
  kit.onDestroy(() => plot.destroy());
  let state: Highlight = catalog.defaults(ENTRY);

  const loop = frames(kit, ENTRY.name, () => [SIDE, SIDE], () => state, (r, ms) => {
    const st = r.stats as unknown as SpheresStats;
    showSpheres(pair, r.images, st.spheres, (b, k) => `${k ? 'shiny' : 'dull'}: n<sub>s</sub> = ${b.ns} · highlight ${b.highlight_pixels.toLocaleString('en')} px`);
    root.dataset.highlights = JSON.stringify(st.spheres.map((b) => b.highlight_pixels));
    kit.status(`${state.model === 'phong' ? 'Phong (V·R)^n' : 'Blinn (N·H)^n'} · ${clippedNote(st.tone, st.clipped_pixels)} · ${timing(ms, r)}`);
  });

  async function lobes() {
    const c = await kit.call(ctx.engine.trace<CosPowerCurves>('highlight:lobes', LOBES.name, { ns: [state.dull_ns, state.shiny_ns], step_deg: 0.25 }));
    if (!c) return;
    plot.set(c.curves.map((cv, k) => ({ label: `n = ${cv.ns}`, colour: COLOUR[k], x: c.phi_deg, y: cv.values, points: false })));
    kit.q('plot-caption').innerHTML = `cos<sup>n</sup> φ: half width ${c.curves.map((cv) => `${cv.half_width_deg.toFixed(1)}°`).join(' (dull), ')} (shiny)`;
  }

  function changed(curves: boolean) {
    void loop.changed();
    if (curves) void lobes();
  }

  function build() {
    const canvases = sphereFigures(pair, 2, 2, SIDE, (k) => (k ? 'shiny sphere' : 'dull sphere'));
    kit.onDestroy(
      dragSphereLight(kit, canvases, SIDE, 'highlight', {
        get: () => state.lighting.direction,
        set: (l) => {
          state.lighting.direction = l;
          changed(false);
        },
      }),
    );
    const controls = kit.q('controls');
    for (const [key, label] of [['dull_ns', 'n<sub>s</sub> dull'], ['shiny_ns', 'n<sub>s</sub> shiny']] as const) {
      controls.append(
        logSlider({ key, label, min: NS.min, max: NS.max, value: state[key] }, (v) => {
          state[key] = v;
          changed(true);
        }).el,
      );
    }
    for (const [key, label] of [['ks', 'k<sub>s</sub>'], ['kd', 'k<sub>d</sub>']] as const) {
      controls.append(
        numberSlider(ENTRY, key, label, state[key], (v) => {
          state[key] = v;
          changed(false);
        }),
      );
    }
    const models = catalog.options(ENTRY, 'model').map((m) => ({ value: m, text: m === 'phong' ? 'Phong (V·R)ⁿ' : 'Blinn (N·H)ⁿ' }));
    controls.append(
      toggle('specular_term', 'specular term', state.specular_term, (on) => {
        state.specular_term = on;
        changed(false);
      }).el,
      select('model', 'specular', models, state.model, (v) => {
        state.model = v as Specular;
        changed(false);
      }),
      toneToggle(state.tone, (t) => {
        state.tone = t;
        changed(false);
      }).el,
    );
  }

  startWith<Highlight>(kit, ENTRY.name, [], (params) => {
    state = params;
    build();
    void loop.changed(false);
    void lobes();
  });

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
