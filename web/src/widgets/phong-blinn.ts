// phong-blinn: slides "Simple Specular Reflection" and "Simplified Specular Reflection". The same
// sphere with Phong's (V·R)^n and with Blinn's (N·H)^n′, and their difference; n′ is fitted to n by
// the core (least RMSE between the lobes on the sphere), or the classic 4n, or n, or given. Drag on
// the Phong or Blinn image to read the vectors N, L, R = (2N·L)N − L, V and H = (L + V)/|L + V| at
// a point, drawn and evaluated by the core; drag on the difference to move the highlight.

import * as catalog from '../engine/catalog';
import type { BlinnExponent, PhongBlinn, PhongBlinnStats, VectorStats } from '../engine/generated/core';
import { arrowKeys, onDrag, putImage } from '../ui/canvas';
import { logSlider, offered, select, slider } from '../ui/controls';
import { putFigure } from '../ui/figure';
import { Kit } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { dragSphereLight, localFraction } from '../ui/spheres';
import { clippedNote, toneToggle } from '../ui/tone';
import { frames, timing } from './illumination-common';
import { fitText, layout, numbers } from './phong-blinn-view';
import './illumination.css';

const ENTRY = catalog.scene('phong-blinn');
const VECTORS = catalog.scene('specular-vectors');
const NS = offered(ENTRY, 'ns', { min: 1, max: 1e4 });
const SIDE = 160;
const FIG: [number, number] = [300, 220];
const CHOICES: Record<BlinnExponent, string> = { fitted: "fitted by the core", classic: 'classic 4n', same: 'same n', custom: 'n′ as set' };

type State = PhongBlinn & { probe: [number, number] };

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, layout(SIDE, FIG));
  const d = catalog.defaults<{ x: number; y: number; side: number }>(VECTORS);
  let state: State = { ...catalog.defaults<PhongBlinn>(ENTRY), probe: [(d.x / d.side) * SIDE, (d.y / d.side) * SIDE] };
  const params = (): PhongBlinn => {
    const { probe: _, ...p } = state;
    return p;
  };
  let blinnSelect: HTMLSelectElement | null = null;

  const loop = frames(kit, ENTRY.name, () => [SIDE, SIDE], params, (r, ms) => {
    const st = r.stats as unknown as PhongBlinnStats;
    (['phong', 'blinn', 'difference'] as const).forEach((role, k) => putImage(kit.q<HTMLCanvasElement>(role), r.images[k]));
    kit.q('blinn-caption').innerHTML = `Blinn (N·H)<sup>n′</sup>, n′ = ${st.blinn_ns.toFixed(1)}`;
    kit.q('difference-caption').innerHTML = `Blinn − Phong ×${state.gain}`;
    kit.q('fit').innerHTML = fitText(st);
    root.dataset.blinnNs = String(st.blinn_ns);
    kit.status(`${clippedNote(st.tone, st.spheres[0].clipped_pixels + st.spheres[1].clipped_pixels)} · ${timing(ms, r)}`);
  }, () => state);

  async function probe() {
    const q = { scene: params(), side: SIDE, x: state.probe[0], y: state.probe[1] };
    const r = await kit.call(ctx.engine.render('phong-blinn:vectors', VECTORS.name, q, FIG[0], FIG[1]));
    if (!r) return;
    const v = r.stats as unknown as VectorStats;
    putFigure(kit.q<HTMLCanvasElement>('vectors'), r.images[0], v.labels);
    kit.q('numbers').innerHTML = numbers(v);
    root.dataset.vectors = JSON.stringify(v);
  }

  function changed() {
    void loop.changed();
    void probe();
  }

  function build() {
    const controls = kit.q('controls');
    const nb = logSlider({ key: 'blinn_ns', label: 'n′ (as set)', min: NS.min, max: NS.max, value: state.blinn_ns }, (v) => {
      state.blinn_ns = v;
      state.blinn = 'custom';
      if (blinnSelect) blinnSelect.value = 'custom';
      changed();
    });
    const options = catalog.options(ENTRY, 'blinn').map((b) => ({ value: b, text: CHOICES[b as BlinnExponent] ?? b }));
    const sel = select('blinn', 'Blinn n′', options, state.blinn, (v) => {
      state.blinn = v as BlinnExponent;
      changed();
    });
    blinnSelect = sel.querySelector('select');
    const ks = catalog.range(ENTRY, 'ks');
    controls.append(
      logSlider({ key: 'ns', label: 'Phong n', min: NS.min, max: NS.max, value: state.ns }, (v) => {
        state.ns = v;
        changed();
      }).el,
      sel,
      nb.el,
      slider({ key: 'ks', label: 'k<sub>s</sub>', ...ks, step: 0.01, value: state.ks }, (v) => {
        state.ks = v;
        changed();
      }).el,
      toneToggle(state.tone, (t) => {
        state.tone = t;
        changed();
      }).el,
    );
  }

  // The keyboard moves the probed point a pixel (8 with shift) per arrow key.
  const probes = ['phong', 'blinn'].map((role) => kit.q<HTMLCanvasElement>(role));
  kit.onDestroy(
    arrowKeys(probes, 'focus and move the probed point with the arrow keys (shift: larger steps)', (dx, dy, big) => {
      const d = big ? 8 : 1;
      const at = (v: number) => Math.min(SIDE - 0.5, Math.max(0.5, v));
      state.probe = [at(state.probe[0] + dx * d), at(state.probe[1] + dy * d)];
      kit.report(structuredClone(state));
      void probe();
    }),
  );
  for (const role of ['phong', 'blinn']) {
    const c = kit.q<HTMLCanvasElement>(role);
    kit.onDestroy(
      onDrag(c, (ev) => {
        const { fx, fy } = localFraction(c, ev);
        state.probe = [fx * SIDE, fy * SIDE];
        kit.report(structuredClone(state));
        void probe();
      }),
    );
  }
  kit.onDestroy(
    dragSphereLight(kit, [kit.q<HTMLCanvasElement>('difference')], SIDE, 'highlight', {
      get: () => state.lighting.direction,
      set: (l) => {
        state.lighting.direction = l;
        changed();
      },
    }),
  );

  void (async () => {
    const restored = await kit.restore<PhongBlinn>(ENTRY.name, ['probe']);
    if (kit.destroyed) return;
    const p = restored.own.probe;
    const ok = Array.isArray(p) && p.length === 2 && p.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= 1e6);
    state = { ...restored.params, probe: ok ? (p as [number, number]) : state.probe };
    kit.showProblems([...restored.problems, ...(p !== undefined && !ok ? [`probe: must be two pixel coordinates [x, y] (kept the default ${JSON.stringify(state.probe)})`] : [])]);
    build();
    // The vectors' figure first (a small picture): the frame's ready signal then means that
    // every picture is on screen.
    await probe();
    if (kit.destroyed) return;
    void loop.changed(false);
  })();

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
