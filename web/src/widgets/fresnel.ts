// fresnel: slide "Fresnel Specular Reflection Coefficient". Above, W(θ) of glass, water, diamond,
// gold, silver and aluminium from the Fresnel equations (solid) and by Schlick (dashed), traced by
// the core, with the chosen medium's Brewster angle (and, seen from inside, its critical angle:
// total internal reflection beyond) marked. Below, a sphere whose specular coefficient is W(θ)
// beside the same sphere with the constant k_s = W(0°): with the light from behind, the grazing
// highlight is much brighter for dielectrics and about the same for metals. Beside them, what
// Schlick's approximation costs and saves against the exact equations (fresnel-cost.ts).

import * as catalog from '../engine/catalog';
import type { FresnelCurveSet, FresnelSphere, Medium, SpheresStats } from '../engine/generated/core';
import { logSlider, offered, select, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import { Plot, type Rule } from '../ui/plot';
import type { MountFn } from '../ui/registry';
import { dragSphereLight, showSpheres, sphereFigures } from '../ui/spheres';
import { fresnelCost } from './fresnel-cost';
import { clippedNote, toneToggle } from '../ui/tone';
import { frames, timing } from './illumination-common';
import './illumination.css';

const ENTRY = catalog.scene('fresnel-sphere');
const CURVES = catalog.trace('fresnel-curves');
const NS = offered(ENTRY, 'ns', { min: 1, max: 1e4 });
const COLOUR: Record<string, string> = { glass: '#9ad1ff', water: '#5ec8ff', diamond: '#e6e9f0', gold: '#ffcc4d', silver: '#b8bcc8', aluminium: '#8f96a8', copper: '#ef8354' };
const SIDE = 180;

type State = FresnelSphere & { inside: boolean };

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="il">
      <figure class="widget-plot"><div data-role="plot"></div>
        <figcaption data-role="plot-caption">W(θ) against the angle of incidence θ</figcaption></figure>
      <div class="il-main il-side">
        <div data-role="pair"></div>
        <figure class="widget-plot"><div data-role="cost"></div>
          <figcaption class="il-note" data-role="cost-caption">Schlick against exact: error and time</figcaption></figure>
      </div>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
    </div>`,
  );
  const pair = kit.q('pair');
  const plot = new Plot(kit.q('plot'), { x: { label: 'θ (°)', range: [0, 90] }, y: { label: 'W(θ)', range: [0, 1] }, height: 150, legend: false });
  kit.onDestroy(() => plot.destroy());
  let state: State = { ...catalog.defaults<FresnelSphere>(ENTRY), inside: false };
  const params = (): FresnelSphere => {
    const { inside: _, ...p } = state;
    return p;
  };

  const loop = frames(kit, ENTRY.name, () => [SIDE, SIDE], params, (r, ms) => {
    const st = r.stats as unknown as SpheresStats;
    showSpheres(pair, r.images, st.spheres, (b, k) => (k ? `constant k<sub>s</sub> = W(0°) = ${b.ks.toFixed(3)}` : `W(θ) of ${b.fresnel}`) + ` · peak specular ${b.peak_specular.toFixed(3)}`);
    kit.status(`${state.medium} · n_s = ${state.ns} · ${clippedNote(st.tone, st.clipped_pixels)} · ${timing(ms, r)}`);
  }, () => state);

  async function curves() {
    const c = await kit.call(ctx.engine.trace<FresnelCurveSet>('fresnel:curves', CURVES.name, { ...catalog.defaults<object>(CURVES), inside: state.inside }));
    if (!c) return;
    plot.set(
      c.media.flatMap((m) => [
        { label: m.name, colour: COLOUR[m.name] ?? '#ccc', x: c.theta_deg, y: m.exact, points: false },
        { label: `${m.name} Schlick`, colour: COLOUR[m.name] ?? '#ccc', x: c.theta_deg, y: m.schlick, points: false, dash: true },
      ]),
      markers(c),
    );
    root.dataset.curves = String(c.media.length);
  }

  /** The chosen medium's Brewster and critical angles, from the core's trace. */
  function markers(c: FresnelCurveSet): Rule[] {
    const m = c.media.find((x) => x.name === state.medium);
    const caption = kit.q('plot-caption');
    if (!m) return [];
    const b = m.brewster_deg, t = m.critical_deg;
    const key = c.media.map((x) => `<b style="color:${COLOUR[x.name] ?? '#ccc'}">${x.name}</b>`).join(' ');
    caption.innerHTML =
      `${key} — exact (solid), Schlick (dashed); metals: luminance of the RGB W${state.inside ? '; dielectrics seen from inside' : ''}` +
      (b !== null ? ` · ${m.name}: Brewster ${b.toFixed(1)}° (green)` : '') +
      (t !== null ? `, total reflection past ${t.toFixed(1)}° (red)` : '');
    return [...(b !== null ? [{ x: b, colour: '#7bd88f' }] : []), ...(t !== null ? [{ x: t, colour: '#ef8354' }] : [])];
  }

  function build() {
    const canvases = sphereFigures(pair, 2, 2, SIDE, (k) => (k ? 'constant k_s' : 'W(θ)'));
    kit.onDestroy(
      dragSphereLight(kit, canvases, SIDE, 'highlight', {
        get: () => state.lighting.direction,
        set: (l) => {
          state.lighting.direction = l;
          void loop.changed();
        },
      }),
    );
    const media = catalog.options(ENTRY, 'medium').map((m) => ({ value: m, text: m }));
    kit.q('controls').append(
      select('medium', 'medium', media, state.medium, (v) => {
        state.medium = v as Medium;
        void loop.changed();
        void curves();
      }),
      logSlider({ key: 'ns', label: 'n<sub>s</sub>', min: NS.min, max: NS.max, value: state.ns }, (v) => {
        state.ns = v;
        void loop.changed();
      }).el,
      toggle('inside', 'curves: light leaving the dielectric (n → 1)', state.inside, (on) => {
        state.inside = on;
        kit.report(structuredClone(state));
        void curves();
      }).el,
      toneToggle(state.tone, (t) => {
        state.tone = t;
        void loop.changed();
      }).el,
    );
  }

  void (async () => {
    const restored = await kit.restore<FresnelSphere>(ENTRY.name, ['inside']);
    if (kit.destroyed) return;
    const inside = restored.own.inside;
    const problems = [...restored.problems];
    if (inside !== undefined && typeof inside !== 'boolean') problems.push('inside: must be true or false (kept the default false)');
    state = { ...restored.params, inside: inside === true };
    kit.showProblems(problems);
    build();
    void loop.changed(false);
    void curves();
    fresnelCost(kit, kit.q('cost'), kit.q('cost-caption'));
  })();

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
