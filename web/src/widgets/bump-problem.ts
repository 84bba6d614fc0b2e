// bump-problem: the problems of bump mapping, each on the scene the core makes for it, with a
// toggle from the artefact to its repair — parallax lookup at grazing angles, displacement
// mapping for the silhouette, the height field marched towards the light for the bumps' own
// shadows (by a precomputed horizon map, or marched per pixel; bump-shadows-view.ts compares the
// two), the geometric normal's terminator kept for light on the back side. Drag to move the
// light; at grazing angles the view's elevation is a slider.

import * as catalog from '../engine/catalog';
import type { LightAngles, MappingScene } from '../engine/generated/core';
import { select, slider, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { DIRECTIONS, METHODS, SHADOWS_HTML, shadowControls, shadowsPanel, type ShadowMethod } from './bump-shadows-view';
import { attachSceneView, edited, showFrame, SIDE, workLine } from './detail-view';
import './detail.css';

export type Problem = 'grazing' | 'silhouette' | 'shadows' | 'back-side';

const PROBLEMS: Record<Problem, { scene: string; title: string; repair: string; light?: LightAngles }> = {
  grazing: { scene: 'bump-grazing', title: 'grazing angles', repair: 'parallax: read the map where the view ray meets the bumps' },
  silhouette: { scene: 'bump-silhouette', title: 'wrong silhouette', repair: 'displacement mapping: move the vertices instead' },
  // The preset's light (10° up) shadows whole cells; a little higher the shadows stay short.
  shadows: { scene: 'bump-shadows', title: 'missing bump shadows', repair: 'bump shadows: the height field hides the light', light: { azimuth_deg: -70, elevation_deg: 25 } },
  'back-side': { scene: 'bump-back-side', title: 'light on the back side', repair: "no light where the geometric normal faces away (n·L ≤ 0)" },
};
const NAMES = Object.keys(PROBLEMS) as Problem[];
/** Sphere slices for the displaced sphere: enough vertices that each dimple is moved as a dimple. */
const DISPLACED_SLICES = 320;

interface State {
  problem: Problem;
  repaired: boolean;
  light: LightAngles;
  /** The view's elevation above the plane (grazing angles only). */
  view_elevation_deg: number;
  /** How the bump shadows are found, and the horizon map's azimuths (missing shadows only). */
  shadow_method: ShadowMethod;
  horizon_directions: number;
  /** Grazing angles: steep parallax (the view ray marched through the height field). */
  relief: boolean;
}

/** The scene of `s`: the problem's preset with its repair switched on or off. */
function sceneOf(base: MappingScene, s: State): MappingScene {
  return edited(base, (m) => {
    m.light = s.light;
    const bump = m.material.bump;
    if (!bump) return;
    if (s.problem === 'grazing') m.orbit.elevation_deg = s.view_elevation_deg;
    if (s.problem === 'shadows') {
      bump.repairs.shadow_method = s.shadow_method;
      bump.repairs.horizon_directions = s.horizon_directions;
    }
    if (!s.repaired) return;
    if (s.problem === 'grazing') Object.assign(bump.repairs, { parallax: true, relief: s.relief });
    if (s.problem === 'shadows') bump.repairs.bump_shadows = true;
    if (s.problem === 'back-side') bump.repairs.back_side = true;
    if (s.problem === 'silhouette') {
      // The same height field, applied to the geometry: P' = P + b·n at every vertex.
      m.material.displacement = { image: bump.image, scale: bump.scale, wrap: bump.wrap, m_t: bump.m_t };
      m.material.bump = null;
      m.tessellation = DISPLACED_SLICES;
    }
  });
}

export function bumpProblem(fixed: Problem | null): MountFn {
  return (root, ctx) => {
    const kit = new Kit(
      root,
      ctx,
      `<div class="dv">
        <div class="dv-figure">
          <canvas class="dv-image" width="${SIDE}" height="${SIDE}" data-role="image" tabindex="0"
            aria-label="bump mapping problem; drag to move the light, or use the arrow keys"></canvas>
          <div data-role="chrome"></div>
        </div>
        <div class="dv-side">
          <div class="widget-controls dv-controls" data-role="controls"></div>
          <p class="dv-readout" data-role="about"></p>
          ${SHADOWS_HTML}
        </div>
      </div>`,
    );
    const canvas = kit.q<HTMLCanvasElement>('image');
    const about = kit.q('about');
    const id = root.dataset.widget ?? root.dataset.widgetPending ?? 'bump-problem';
    const first: Problem = fixed ?? 'grazing';
    let base: MappingScene = catalog.defaults(catalog.scene(PROBLEMS[first].scene));
    const lightOf = (p: Problem) => PROBLEMS[p].light ?? base.light;
    let state: State = { problem: first, repaired: false, light: lightOf(first), view_elevation_deg: base.orbit.elevation_deg, shadow_method: 'horizon_map', horizon_directions: 8, relief: false };
    const horizonPanel = shadowsPanel(kit, ctx, root, id);
    let shadowEls: HTMLElement[] = [];
    let repairToggle: ReturnType<typeof toggle> | null = null;
    let elevation: ReturnType<typeof slider> | null = null;
    let relief: ReturnType<typeof toggle> | null = null;
    const elevationRange = { min: 2, max: 80 };

    function describe() {
      const p = PROBLEMS[state.problem];
      about.textContent = state.repaired ? `Repaired — ${p.repair}.` : `The artefact: ${p.title}. Tick the repair to compare.`;
      repairToggle?.el.querySelector('.control-name')?.replaceChildren(`repair: ${p.repair}`);
      if (elevation) elevation.el.style.display = state.problem === 'grazing' ? '' : 'none';
      if (relief) relief.el.style.display = state.problem === 'grazing' ? '' : 'none';
      for (const el of shadowEls) el.style.display = state.problem === 'shadows' ? '' : 'none';
      horizonPanel.show(state.problem === 'shadows');
    }

    async function frame(report = true) {
      if (report) kit.report({ ...state });
      describe();
      const t0 = performance.now();
      const r = await kit.call(ctx.engine.render(id, PROBLEMS[state.problem].scene, sceneOf(base, state), SIDE, SIDE, { onProgress: (d, t) => kit.progress(d, t, id) }));
      if (!r) return;
      const ms = performance.now() - t0;
      showFrame(canvas, r, null);
      kit.status(workLine(r, ms));
      root.dataset.shown = `${state.problem}:${state.repaired}`;
      kit.frame(ms, state);
      if (state.problem === 'shadows') await horizonPanel.update(sceneOf(base, { ...state, repaired: false }), SIDE);
    }

    function buildControls() {
      const controls = kit.q('controls');
      if (!fixed) {
        controls.append(
          select('problem', 'problem', NAMES.map((p) => ({ value: p, text: PROBLEMS[p].title })), state.problem, (v) => {
            state.problem = v as Problem;
            base = catalog.defaults(catalog.scene(PROBLEMS[state.problem].scene));
            state.light = lightOf(state.problem);
            void frame();
          }),
        );
      }
      repairToggle = toggle('repaired', 'repair', state.repaired, (v) => {
        state.repaired = v;
        void frame();
      });
      elevation = slider({ key: 'view_elevation_deg', label: 'view elevation °', ...elevationRange, step: 1, value: state.view_elevation_deg, digits: 0 }, (v) => {
        state.view_elevation_deg = v;
        void frame();
      });
      shadowEls = shadowControls(state, () => void frame());
      relief = toggle('relief', 'steep parallax: march the view ray through the bumps', state.relief, (v) => {
        state.relief = v;
        void frame();
      });
      controls.append(repairToggle.el, relief.el, elevation.el, ...shadowEls);
    }

    kit.onDestroy(
      attachSceneView(canvas, {
        light: () => state.light,
        onLight: (l) => {
          state.light = l;
          void frame();
        },
      }),
    );

    void (async () => {
      const raw = (ctx.initialState ?? {}) as Partial<State>;
      const problems: string[] = [];
      if (raw.problem !== undefined) {
        if (!fixed && NAMES.includes(raw.problem)) state.problem = raw.problem;
        else if (raw.problem !== state.problem) problems.push(`problem (kept ${state.problem})`);
      }
      base = catalog.defaults(catalog.scene(PROBLEMS[state.problem].scene));
      const restored = await kit.restore<MappingScene>(PROBLEMS[state.problem].scene, ['problem', 'repaired', 'view_elevation_deg', 'shadow_method', 'horizon_directions', 'relief']);
      if (kit.destroyed) return;
      state.light = raw.light === undefined ? lightOf(state.problem) : restored.params.light;
      state.view_elevation_deg = base.orbit.elevation_deg;
      if (typeof restored.own.repaired === 'boolean') state.repaired = restored.own.repaired;
      if (typeof restored.own.relief === 'boolean') state.relief = restored.own.relief;
      const e = restored.own.view_elevation_deg;
      if (typeof e === 'number' && e >= elevationRange.min && e <= elevationRange.max) state.view_elevation_deg = e;
      else if (e !== undefined) problems.push(`view_elevation_deg (must be in [${elevationRange.min}, ${elevationRange.max}])`);
      const { shadow_method: m, horizon_directions: k } = restored.own;
      if (METHODS.some((o) => o.value === m)) state.shadow_method = m as ShadowMethod;
      else if (m !== undefined) problems.push('shadow_method (must be march or horizon_map)');
      if (typeof k === 'number' && DIRECTIONS.includes(k)) state.horizon_directions = k;
      else if (k !== undefined) problems.push(`horizon_directions (must be one of ${DIRECTIONS.join(', ')})`);
      kit.showProblems([...problems, ...restored.problems]);
      buildControls();
      await frame(false);
    })();

    return { state: () => ({ ...state }), destroy: () => kit.destroy() };
  };
}

export const mount: MountFn = bumpProblem(null);
export const grazing = bumpProblem('grazing');
export const silhouette = bumpProblem('silhouette');
export const shadows = bumpProblem('shadows');
export const backSide = bumpProblem('back-side');
