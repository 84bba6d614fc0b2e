// build-up: slide "Diffuse and Specular Reflection" — I = k_a·I_a + Σ_l I_l·[k_d(N·L_l) + k_s(N·H_l)^n]
// built up on the teapot as on the slide: ambient, + diffuse, + specular, three images from one
// request to the core. Three lights (a warm key light, a cool fill light, a light from behind) can
// each be switched off; drag on an image to put the key light's highlight under the pointer.
// Where the lights add up past 1 the core counts the clipped pixels; the tone switch shows them
// by c/(1 + c) instead.

import * as catalog from '../engine/catalog';
import type { BuildUp, BuildUpStats, Shading, Tone } from '../engine/generated/core';
import { putImage } from '../ui/canvas';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { dragHighlight, type Direction } from '../ui/polygon';
import { keyTurnLight } from '../ui/spheres';
import type { MountFn } from '../ui/registry';
import { clippedNote, toneToggle } from '../ui/tone';
import { frames, skippedText, timing, toggleButtons } from './illumination-common';
import { withKeyLight } from './illumination-teapot';
import './illumination.css';

const ENTRY = catalog.scene('build-up');
const BASE = catalog.defaults<BuildUp>(ENTRY);
const NAMES = ['key light', 'fill light', 'back light'];
const METHODS = (catalog.options(ENTRY, 'scene.shading') as Shading[]).filter((m) => m !== 'exact');
const TONES = catalog.options(ENTRY, 'tone') as Tone[];
const SIDE = 200;
const IMAGES = ['ambient', 'ambient + diffuse', 'ambient + diffuse + specular'];

interface State {
  lights: boolean[];
  key: Direction;
  shading: Shading;
  tone: Tone;
}

const keyOf = (b: BuildUp): Direction => {
  const l = b.scene.illumination.lights[0];
  return l?.type === 'directional' ? [...l.direction] : [0, 0, 1];
};
const DEFAULTS: State = { lights: BASE.scene.illumination.lights.map(() => true), key: keyOf(BASE), shading: BASE.scene.shading, tone: BASE.tone };

/** The build-up's parameters: the catalog's lights that are on, the key light turned. */
function paramsOf(s: State): BuildUp {
  const scene = withKeyLight(BASE.scene, s.key);
  const lights = scene.illumination.lights.filter((_, k) => s.lights[k]);
  return { ...BASE, tone: s.tone, scene: { ...scene, shading: s.shading, illumination: { ...scene.illumination, lights } } };
}

const CORE: CoreParams<State> = { entry: ENTRY.name, params: paramsOf, fields: { 'scene.illumination': 'key', 'scene.shading': 'shading', tone: 'tone' } };

function read(link: LinkState, s: State) {
  const n = DEFAULTS.lights.length;
  link.read('lights', (v): v is boolean[] => Array.isArray(v) && v.length === n && v.every((x) => typeof x === 'boolean'), (v) => (s.lights = v), `a list of ${n} booleans`);
  link.raw('key', (v) => (s.key = v as Direction));
  link.oneOf('shading', METHODS, (v) => (s.shading = v));
  link.oneOf('tone', TONES, (v) => (s.tone = v));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="il">
      <div class="il-row" style="--cols:3">${IMAGES.map(
        (t, k) => `<figure><canvas data-role="image" data-index="${k}" width="${SIDE}" height="${SIDE}" aria-label="${t}; drag to move the key light"></canvas>
          <figcaption data-role="caption" data-index="${k}">${t}</figcaption></figure>`,
      ).join('')}</div>
      <div class="il-toggles" role="group" aria-label="lights" data-role="lights"></div>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
    </div>`,
  );
  const canvases = [...root.querySelectorAll<HTMLCanvasElement>('canvas[data-role=image]')];
  let state = structuredClone(DEFAULTS);

  const loop = frames(kit, ENTRY.name, () => [SIDE, SIDE], () => paramsOf(state), (r, ms) => {
    const st = r.stats as unknown as BuildUpStats;
    r.images.forEach((img, k) => putImage(canvases[k], img));
    const clipped = [st.work.clipped_ambient, st.work.clipped_diffuse, st.work.clipped_full];
    root.querySelectorAll<HTMLElement>('[data-role=caption]').forEach((c, k) => {
      c.innerHTML = `${IMAGES[k]}<br>${clippedNote(st.tone, clipped[k])}`;
      c.dataset.clipped = String(clipped[k]);
    });
    const skipped = skippedText(st.skipped);
    kit.status(`${st.lights} of ${NAMES.length} lights · ${st.triangles.toLocaleString('en')} triangles · ${timing(ms, r)}${skipped ? ' · ' + skipped : ''}`);
  }, () => state);

  function build() {
    const sync = toggleButtons(kit.q('lights'), NAMES.map((t, k) => ({ key: String(k), text: t })), (k) => {
      state.lights[Number(k)] = !state.lights[Number(k)];
      sync((x) => state.lights[Number(x)]);
      void loop.changed();
    });
    sync((x) => state.lights[Number(x)]);
    kit.q('controls').append(
      toneToggle(state.tone, (t) => {
        state.tone = t;
        void loop.changed();
      }).el,
    );
  }

  kit.onDestroy(
    dragHighlight(kit, canvases, () => paramsOf({ ...state, lights: state.lights.map(() => true) }).scene, SIDE, (l) => {
      state.key = l;
      void loop.changed();
    }),
  );
  kit.onDestroy(
    keyTurnLight(canvases, {
      get: () => state.key,
      set: (l) => {
        state.key = l;
        void loop.changed();
      },
    }),
  );

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    build();
    void loop.changed(false);
  });

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
