// The horizon map beside the march on "Bump Mapping: Missing Bump Shadows": the core compares
// the two over the whole height field for the light the picture is lit by (how many texel
// corners they disagree on, and what each costs), and its two experiments give the RMSE of the
// horizon map's shadow against the march over k azimuths, against the time to build the map and
// shade every point, and to shade alone. The current k is ringed.

import type { Curve } from '../engine/generated/core';
import type { BumpSpec, HorizonAnswer, MappingScene } from '../engine/generated/core';
import { select } from '../ui/controls';
import type { Kit } from '../ui/kit';
import type { WidgetContext } from '../ui/registry';
import { Plot } from '../ui/plot';

export type ShadowMethod = 'march' | 'horizon_map';
export const METHODS: { value: ShadowMethod; text: string }[] = [
  { value: 'horizon_map', text: 'horizon map (precomputed)' },
  { value: 'march', text: 'march per pixel (exact)' },
];
export const DIRECTIONS = [4, 8, 16, 32];
const EXPERIMENTS = ['bump-horizon-build', 'bump-horizon-shade'] as const;
const COLOURS = { 'bump-horizon-build': '#e0a526', 'bump-horizon-shade': '#5ec8ff' };
/** Light changes this long apart re-measure the curves (each point builds maps). */
const SETTLE_MS = 500;

export interface ShadowSettings {
  shadow_method: ShadowMethod;
  horizon_directions: number;
}

/** The markup of the comparison and its plot. */
export const SHADOWS_HTML = `<div class="dv-horizon" data-role="horizon-box">
  <p class="dv-readout" data-role="horizon">Comparing the horizon map with the march…</p>
  <figure class="widget-plot"><div class="plot" data-role="horizon-plot"></div>
    <figcaption data-role="horizon-caption">shadow RMSE against the march, against ms, by azimuths k</figcaption></figure>
</div>`;

/** The comparison panel of the bump-shadows setting. */
export function shadowsPanel(kit: Kit, ctx: WidgetContext, root: HTMLElement, id: string) {
  const box = kit.q('horizon-box');
  const readout = kit.q('horizon');
  const caption = kit.q('horizon-caption');
  const plot = new Plot(kit.q('horizon-plot'), { x: { label: 'ms', log: true }, y: { label: 'RMSE', log: true }, height: 120 });
  kit.onDestroy(() => plot.destroy());
  const curves: Partial<Record<(typeof EXPERIMENTS)[number], Curve>> = {};
  let directions = 8;
  let measured = '';
  let timer: ReturnType<typeof setTimeout> | null = null;
  kit.onDestroy(() => timer !== null && clearTimeout(timer));

  function redraw() {
    const series = EXPERIMENTS.filter((n) => curves[n]).map((n) => {
      const c = curves[n]!;
      const mark = c.points.findIndex((p) => p.setting === directions);
      return {
        label: n === 'bump-horizon-build' ? 'build + shade' : 'shade only',
        colour: COLOURS[n],
        x: c.points.map((p) => Math.max(p.seconds * 1e3, 1e-4)),
        y: c.points.map((p) => Math.max(p.error, 1e-6)),
        points: true,
        mark: mark < 0 ? undefined : mark,
      };
    });
    plot.set(series);
    const now = curves['bump-horizon-build']?.points.find((p) => p.setting === directions);
    caption.textContent =
      'shadow RMSE against the march (every texel corner) against ms, k = 4…32 azimuths' +
      (now ? ` · now k = ${directions}: RMSE ${now.error.toExponential(2)}, build + shade ${(now.seconds * 1e3).toFixed(1)} ms` : '');
    root.dataset.horizonCurves = EXPERIMENTS.map((n) => curves[n]?.points.length ?? 0).join(',');
    root.dataset.horizonCurve = JSON.stringify(curves);
  }

  async function measure(bump: BumpSpec, light: number[]) {
    for (const n of EXPERIMENTS) {
      const ch = `${id}:${n}`;
      const c = await kit.call(
        ctx.engine.experiment(ch, n, { bump, light }, (partial) => {
          curves[n] = partial;
          redraw();
          kit.progress(partial.points.length, DIRECTIONS.length, ch);
        }),
      );
      if (!c) return;
      curves[n] = c;
      redraw();
    }
  }

  return {
    /** Hides the panel outside the bump-shadows setting. */
    show(on: boolean) {
      box.hidden = !on;
    },
    /** Compares the horizon map with the march for `scene` (its repairs give k). */
    async update(scene: MappingScene, side: number) {
      const bump = scene.material.bump;
      if (!bump) return;
      directions = bump.repairs.horizon_directions;
      const a = await kit.call(ctx.engine.trace<HorizonAnswer>(`${id}:horizon`, 'bump-horizon-compare', { scene, width: side, height: side, x: side / 2, y: side / 2 }));
      if (!a) return;
      root.dataset.horizon = JSON.stringify(a);
      const c = a.comparison;
      if (!c || !a.light_st) {
        readout.textContent = `No comparison: ${a.message ?? 'nothing to compare'}.`;
        return;
      }
      const pct = (100 * c.disagree) / Math.max(1, c.points);
      readout.innerHTML =
        `Light ${scene.light.elevation_deg.toFixed(0)}° up (${(a.elevation_deg ?? 0).toFixed(1)}° in the height field's s, t, height units). <b>Horizon map</b>, k = ${a.directions}: built in ${a.build_ms.toFixed(0)} ms (once per height field), ` +
        `shades all ${c.points.toLocaleString('en')} texel corners in ${a.horizon_ms.toFixed(1)} ms; the <b>march</b> takes ${a.march_ms.toFixed(1)} ms. ` +
        `They disagree at <b data-role="disagree">${c.disagree.toLocaleString('en')}</b> corners (${pct.toFixed(2)} %), RMSE ${c.rmse.toFixed(3)}; ${((100 * c.lit) / Math.max(1, c.points)).toFixed(0)} % lit.`;
      redraw();
      const key = JSON.stringify([bump.image, bump.scale, bump.wrap, a.light_st]);
      if (key === measured) return;
      if (timer !== null) clearTimeout(timer);
      timer = setTimeout(() => {
        timer = null;
        measured = key;
        void measure({ ...bump, repairs: { ...bump.repairs, bump_shadows: false } }, a.light_st!);
      }, SETTLE_MS);
    },
  };
}

/** The method and k controls. */
export function shadowControls(s: ShadowSettings, onChange: () => void): HTMLElement[] {
  return [
    select('shadow_method', 'bump shadows by', METHODS, s.shadow_method, (v) => {
      s.shadow_method = v as ShadowMethod;
      onChange();
    }),
    select('horizon_directions', 'horizon azimuths k', DIRECTIONS.map((k) => ({ value: String(k), text: String(k) })), String(s.horizon_directions), (v) => {
      s.horizon_directions = Number(v);
      onChange();
    }),
  ];
}
