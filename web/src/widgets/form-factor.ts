// form-factor: two patches the user places — i fixed in the floor plane, j moved, tilted and
// turned — and their form factor F_ij by the core's three methods side by side (analytic
// reference, hemicube at a resolution, Monte Carlo at a sample count) with errors and times, the
// slides' small-patch formula, and the Nusselt analog: j projected onto the hemisphere over the
// centre of i and down onto its base circle, whose covered share is the point's form factor.
// Every line and number is the core's `form-factor` trace; `illum formfactor --from … --to …`
// with the patches in data-from / data-to gives the same values.

import * as catalog from '../engine/catalog';
import type { FormFactorAnswer, FormFactorRequest } from '../engine/generated/core';
import { offered, select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { arrowKeys, onDrag, pointerLocal } from '../ui/canvas';
import { button } from '../ui/radiosity';
import type { MountFn } from '../ui/registry';
import { presetControl, presetOf, withPreset, type Preset } from '../ui/radiosity-presets';
import { errorPlot } from './form-factor-plot';
import { PRESETS as PLACEMENTS } from './form-factor-presets';
import { drawDiagram, drawDisc, LAYOUT, showGeometry, showNumbers } from './form-factor-view';
import './radiosity.css';

const TRACE = catalog.trace('form-factor');
const BASE = catalog.defaults<FormFactorRequest>(TRACE);
const W = BASE.width;
const H = BASE.height;
const RESOLUTIONS = [4, 8, 16, 32, 64, 128, 256];
const HEMICUBES = [1, 2, 4, 8];
const SAMPLES = [16, 64, 256, 1024, 4096, 16384, 65536];

interface State {
  x: number;
  y: number;
  z: number;
  tilt: number;
  turn: number;
  width: number;
  height: number;
  resolution: number;
  hemicubes: number;
  samples: number;
  seed: number;
  yaw: number;
  pitch: number;
}

const [x0, y0, z0] = BASE.target.centre;
const DEFAULTS: State = {
  x: x0,
  y: y0,
  z: z0,
  tilt: BASE.target.tilt,
  turn: BASE.target.turn,
  width: BASE.target.width,
  height: BASE.target.height,
  resolution: BASE.resolution,
  hemicubes: BASE.hemicubes,
  samples: BASE.samples,
  seed: BASE.seed,
  yaw: BASE.view.yaw,
  pitch: BASE.view.pitch,
};

const PRESETS = PLACEMENTS as Preset<State>[];

const requestOf = (s: State): FormFactorRequest => ({
  ...BASE,
  target: { centre: [s.x, s.y, s.z], tilt: s.tilt, turn: s.turn, width: s.width, height: s.height },
  resolution: s.resolution,
  hemicubes: s.hemicubes,
  samples: s.samples,
  seed: s.seed,
  view: { ...BASE.view, yaw: s.yaw, pitch: s.pitch },
});

const CORE: CoreParams<State> = {
  entry: TRACE.name,
  params: requestOf,
  fields: { 'target.centre': 'x', 'target.tilt': 'tilt', 'target.turn': 'turn', 'target.width': 'width', 'target.height': 'height', resolution: 'resolution', hemicubes: 'hemicubes', samples: 'samples', seed: 'seed', 'view.yaw': 'yaw', 'view.pitch': 'pitch' },
};

const SLIDERS: { key: keyof State; label: string; ui: { min: number; max: number }; path: string; step: number }[] = [
  { key: 'x', label: 'j: x', ui: { min: -1.5, max: 1.5 }, path: 'target.centre', step: 0.01 },
  { key: 'y', label: 'j: y', ui: { min: -1.5, max: 1.5 }, path: 'target.centre', step: 0.01 },
  { key: 'z', label: 'j: height', ui: { min: -0.5, max: 2 }, path: 'target.centre', step: 0.01 },
  { key: 'tilt', label: 'j: tilt °', ui: { min: -180, max: 180 }, path: 'target.tilt', step: 1 },
  { key: 'turn', label: 'j: turn °', ui: { min: -180, max: 180 }, path: 'target.turn', step: 1 },
  { key: 'width', label: 'j: width', ui: { min: 0.05, max: 2 }, path: 'target.width', step: 0.01 },
  { key: 'height', label: 'j: depth', ui: { min: 0.05, max: 2 }, path: 'target.height', step: 0.01 },
];

/** The widget checks the placements and choices it offers; the core checks the rest. */
function read(link: LinkState, s: State) {
  for (const d of SLIDERS) {
    const r = offered(TRACE, d.path, d.ui);
    link.number(d.key, r.min, r.max, (v) => ((s as unknown as Record<string, number>)[d.key] = v));
  }
  link.oneOf('resolution', RESOLUTIONS, (v) => (s.resolution = v));
  link.oneOf('hemicubes', HEMICUBES, (v) => (s.hemicubes = v));
  link.oneOf('samples', SAMPLES, (v) => (s.samples = v));
  for (const k of ['seed', 'yaw', 'pitch'] as const) link.raw(k, (v) => (s[k] = v as number));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT);
  const diagram = kit.q<HTMLCanvasElement>('diagram');
  const disc = kit.q<HTMLCanvasElement>('disc');
  // The slide's own setting is where the widget starts (a link changes it field by field).
  const start = withPreset(DEFAULTS, presetOf(PRESETS, root));
  let state = structuredClone(start);
  const snapshot = (): State => structuredClone(state);
  let answer: FormFactorAnswer | null = null;
  const ringPlot = errorPlot(kit);
  let presets: { sync(s: State): void } = { sync: () => {} };

  function draw() {
    if (!answer) return;
    drawDiagram(diagram, answer, W, H);
    drawDisc(disc, answer);
  }

  async function changed(report = true) {
    if (report) kit.report(snapshot());
    presets.sync(state);
    ringPlot(state.resolution, state.samples);
    const t0 = performance.now();
    const a = await kit.call(ctx.engine.trace<FormFactorAnswer>('form-factor', TRACE.name, requestOf(state)));
    if (!a) return;
    answer = a;
    draw();
    showNumbers(kit.q('numbers'), a, state.resolution, state.hemicubes, state.samples);
    showGeometry(kit.q('geometry'), a);
    kit.q('disc-caption').textContent = `the base circle from above: ${(100 * a.nusselt.covered_fraction).toFixed(2)} % covered`;
    Object.assign(root.dataset, { from: a.from, to: a.to, formFactor: String(a.analytic.form_factor) });
    const ms = performance.now() - t0;
    kit.status(`F_ij = ${a.analytic.form_factor.toFixed(6)} · request ${ms.toFixed(1)} ms`);
    kit.frame(ms, snapshot());
  }

  function build() {
    const box = kit.q('controls');
    box.replaceChildren();
    const menu = presetControl(root, PRESETS, DEFAULTS, (p) => {
      state = withPreset(DEFAULTS, p);
      build();
      void changed();
    }, ['yaw', 'pitch', 'seed', 'resolution', 'hemicubes', 'samples']);
    presets = menu;
    box.append(menu.el);
    for (const d of SLIDERS) {
      const r = offered(TRACE, d.path, d.ui);
      const s = slider({ key: d.key, label: d.label, min: r.min, max: r.max, step: d.step, value: state[d.key], digits: d.step < 1 ? 2 : 0 }, (v) => {
        (state as unknown as Record<string, number>)[d.key] = v;
        void changed();
      });
      box.append(s.el);
    }
    const choice = (key: 'resolution' | 'hemicubes' | 'samples', label: string, list: number[], text: (v: number) => string) =>
      select(key, label, list.map((v) => ({ value: String(v), text: text(v) })), String(state[key]), (v) => {
        state[key] = Number(v);
        void changed();
      });
    const reroll = button('reroll', 'new Monte Carlo samples', () => {
      state.seed = (state.seed + 1) % 1_000_000;
      void changed();
    });
    box.append(
      choice('resolution', 'hemicube', RESOLUTIONS, (v) => `${v} × ${v} pixels`),
      choice('hemicubes', 'hemicubes on i', HEMICUBES, (v) => `${v} × ${v}`),
      choice('samples', 'Monte Carlo', SAMPLES, (v) => `${v.toLocaleString('en')} samples`),
      reroll,
    );
  }

  // Dragging on the picture turns the view (the angles only; the core projects).
  const yaw = catalog.range(TRACE, 'view.yaw');
  const pitch = catalog.range(TRACE, 'view.pitch');
  let last: { x: number; y: number } | null = null;
  const clamp = (v: number, r: { min: number; max: number }) => Math.min(r.max, Math.max(r.min, v));
  kit.onDestroy(
    onDrag(
      diagram,
      (ev) => {
        const at = pointerLocal(diagram, ev);
        if (last && ev.type !== 'pointerdown') {
          state.yaw = clamp(state.yaw - (at.x - last.x) * 0.5, yaw);
          state.pitch = clamp(state.pitch + (at.y - last.y) * 0.4, pitch);
          void changed();
        }
        last = at;
      },
      () => (last = null),
    ),
  );
  // The keyboard turns the view 5° (15° with shift) per arrow key, as a drag to the same side.
  kit.onDestroy(
    arrowKeys([diagram], 'focus and turn the view with the arrow keys (shift: larger steps)', (dx, dy, big) => {
      const d = big ? 15 : 5;
      state.yaw = clamp(state.yaw - dx * d, yaw);
      state.pitch = clamp(state.pitch + dy * d, pitch);
      void changed();
    }),
  );
  const resize = new ResizeObserver(() => draw());
  resize.observe(diagram);
  kit.onDestroy(() => resize.disconnect());

  startFromLink(kit, start, read, CORE, (restored) => {
    state = restored;
    build();
    void changed(false);
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
