// bump-surface: a bump-mapped object drawn by the core's polygon renderer (slides "Bump Mapping
// Principle", "Examples", "Calculation"). Drag to move the light, click for the slide's
// quantities at that point (replayed from the renderer's probe), switch the bump map off to see
// the smooth geometry underneath, pick one of the example surfaces.

import * as catalog from '../engine/catalog';
import type { BumpAnswer, LightAngles, MappingScene } from '../engine/generated/core';
import { select, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { bumpNumbers } from './bump-numbers';
import { attachSceneView, edited, showFrame, SIDE, workLine } from './detail-view';
import './detail.css';

export interface BumpSurfaceConfig {
  presets: string[];
  /** All the steps of the calculation, or only n, N' and the tilt. */
  full: boolean;
}

const TITLES: Record<string, string> = {
  'bump-sphere': 'sphere with ridges',
  'bump-grid': 'grid on a plane',
  'bump-strawberry': 'strawberry-like pits',
  'bump-coin': 'coin relief',
};

interface State {
  preset: string;
  bumped: boolean;
  light: LightAngles;
  probe: [number, number] | null;
}

export function bumpSurface(config: BumpSurfaceConfig): MountFn {
  return (root, ctx) => {
    const kit = new Kit(
      root,
      ctx,
      `<div class="dv">
        <div class="dv-figure">
          <canvas class="dv-image" width="${SIDE}" height="${SIDE}" data-role="image" tabindex="0"
            aria-label="bump-mapped object; drag to move the light (or the arrow keys), click for the bump calculation at a point"></canvas>
          <div data-role="chrome"></div>
        </div>
        <div class="dv-side">
          <div class="widget-controls dv-controls" data-role="controls"></div>
          <div class="dv-readout" data-role="numbers" aria-live="polite"></div>
        </div>
      </div>`,
    );
    const canvas = kit.q<HTMLCanvasElement>('image');
    const numbers = kit.q('numbers');
    const id = root.dataset.widget ?? root.dataset.widgetPending ?? 'bump-surface';
    let state: State = { preset: config.presets[0], bumped: true, light: { azimuth_deg: 0, elevation_deg: 0 }, probe: null };
    let base: MappingScene = catalog.defaults(catalog.scene(state.preset));
    let answer: BumpAnswer | null = null;

    const scene = () => edited(base, (s) => {
      s.light = state.light;
      if (!state.bumped) s.material.bump = null;
    });

    async function frame(report: boolean) {
      if (report) kit.report({ ...state });
      const t0 = performance.now();
      const r = await kit.call(ctx.engine.render(id, state.preset, scene(), SIDE, SIDE, { onProgress: (d, t) => kit.progress(d, t, id) }));
      if (!r) return;
      const ms = performance.now() - t0;
      showFrame(canvas, r, answer?.hit ? state.probe : null);
      kit.status(workLine(r, ms));
      kit.frame(ms, state);
    }

    async function probe() {
      if (!state.probe) {
        answer = null;
        numbers.innerHTML = bumpNumbers(null, config.full);
        return;
      }
      const [x, y] = state.probe;
      const a = await kit.call(ctx.engine.trace<BumpAnswer>(`${id}:probe`, 'bump-probe', { scene: scene(), width: SIDE, height: SIDE, x, y }));
      if (!a) return;
      answer = a;
      root.dataset.probe = JSON.stringify(a);
      numbers.innerHTML = bumpNumbers(a, config.full);
    }

    /** A new preset or bump switch: new numbers at the same pixel, then the frame. */
    async function rebuild(report = true) {
      await probe();
      await frame(report);
    }

    function buildControls() {
      const controls = kit.q('controls');
      if (config.presets.length > 1) {
        controls.append(
          select('preset', 'surface', config.presets.map((p) => ({ value: p, text: TITLES[p] ?? p })), state.preset, (v) => {
            state.preset = v;
            base = catalog.defaults(catalog.scene(v));
            state.light = base.light;
            void rebuild();
          }),
        );
      }
      controls.append(
        toggle('bumped', 'bump map on (off: the smooth geometry alone)', state.bumped, (v) => {
          state.bumped = v;
          void rebuild();
        }).el,
      );
    }

    kit.onDestroy(
      attachSceneView(canvas, {
        light: () => state.light,
        onLight: (l) => {
          state.light = l;
          void frame(true);
        },
        onClick: (x, y) => {
          state.probe = [Math.floor(x), Math.floor(y)];
          void rebuild();
        },
      }),
    );

    void (async () => {
      const raw = (ctx.initialState ?? {}) as Partial<State>;
      const problems: string[] = [];
      if (raw.preset !== undefined && !config.presets.includes(raw.preset)) problems.push(`preset (kept ${state.preset})`);
      else if (raw.preset) state.preset = raw.preset;
      base = catalog.defaults(catalog.scene(state.preset));
      // The core checks the light (and drops the rest of what the link says about the scene).
      const restored = await kit.restore<MappingScene>(state.preset, ['preset', 'bumped', 'probe']);
      if (kit.destroyed) return;
      state.light = raw.light === undefined ? base.light : restored.params.light;
      if (typeof restored.own.bumped === 'boolean') state.bumped = restored.own.bumped;
      const p = restored.own.probe;
      if (Array.isArray(p) && p.length === 2 && p.every((c) => Number.isFinite(c) && c >= 0 && c < SIDE)) state.probe = [Math.floor(p[0]), Math.floor(p[1])];
      else if (p !== undefined && p !== null) problems.push('probe (must be a pixel [x, y] of the picture)');
      kit.showProblems([...problems, ...restored.problems]);
      buildControls();
      if (!state.probe && config.full) state.probe = [Math.round(SIDE * 0.45), Math.round(SIDE * 0.4)];
      await rebuild(false);
    })();

    return { state: () => ({ ...state }), destroy: () => kit.destroy() };
  };
}

const EXAMPLES = ['bump-sphere', 'bump-grid', 'bump-strawberry', 'bump-coin'];
export const mount: MountFn = bumpSurface({ presets: EXAMPLES, full: true });
export const principle = bumpSurface({ presets: ['bump-sphere', 'bump-grid'], full: false });
export const examples = bumpSurface({ presets: EXAMPLES, full: false });
