// multitexturing ("Multitexturing: Combination of Mappings"): one object with several mappings
// at once — texture + dirt, texture + light map, texture + bump map, photo + annotations, and
// bump + environment + texture — drawn by the core, each mapping switchable on its own so its
// contribution shows. Drag to move the light.

import * as catalog from '../engine/catalog';
import type { LightAngles, MappingScene } from '../engine/generated/core';
import { select, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { attachSceneView, edited, showFrame, SIDE, workLine } from './detail-view';
import './detail.css';

const TITLES: Record<string, string> = {
  'multitexture-dirt': 'texture + dirt',
  'multitexture-light-map': 'texture + light map',
  'multitexture-bump': 'texture + bump map',
  'multitexture-annotations': 'photo + annotations',
  'multitexture-bump-env-texture': 'bump + environment + texture',
};

type Part = 'texture' | 'layers' | 'bump' | 'environment';
const PARTS: Record<Part, string> = {
  texture: 'texture map (base colour)',
  layers: 'second layer (dirt, light map or annotations)',
  bump: 'bump map (normals)',
  environment: 'environment map (reflection)',
};

/** The mappings a scene has. */
function partsOf(s: MappingScene): Part[] {
  const m = s.material;
  return (Object.keys(PARTS) as Part[]).filter((p) => (p === 'layers' ? m.layers.length > 0 : m[p] != null));
}

function without(s: MappingScene, off: Part[], light: LightAngles): MappingScene {
  return edited(s, (m) => {
    m.light = light;
    for (const p of off) {
      if (p === 'layers') m.material.layers = [];
      else m.material[p] = null;
      if (p === 'environment') m.background = false;
    }
  });
}

interface State {
  preset: string;
  off: Part[];
  light: LightAngles;
}

export function multitexturing(presets: string[]): MountFn {
  return (root, ctx) => {
    const kit = new Kit(
      root,
      ctx,
      `<div class="dv">
        <div class="dv-figure">
          <canvas class="dv-image" width="${SIDE}" height="${SIDE}" data-role="image" tabindex="0"
            aria-label="object with several mappings; drag to move the light, or use the arrow keys"></canvas>
          <div data-role="chrome"></div>
        </div>
        <div class="dv-side">
          <div class="widget-controls dv-controls" data-role="controls"></div>
          <div class="widget-controls dv-controls" data-role="parts"></div>
        </div>
      </div>`,
    );
    const canvas = kit.q<HTMLCanvasElement>('image');
    const id = root.dataset.widget ?? root.dataset.widgetPending ?? 'multitexturing';
    let base: MappingScene = catalog.defaults(catalog.scene(presets[0]));
    let state: State = { preset: presets[0], off: [], light: base.light };

    async function frame(report = true) {
      if (report) kit.report({ ...state, off: [...state.off] });
      const t0 = performance.now();
      const r = await kit.call(ctx.engine.render(id, state.preset, without(base, state.off, state.light), SIDE, SIDE, { onProgress: (d, t) => kit.progress(d, t, id) }));
      if (!r) return;
      const ms = performance.now() - t0;
      showFrame(canvas, r, null);
      kit.status(workLine(r, ms));
      kit.frame(ms, state);
    }

    function buildParts() {
      const box = kit.q('parts');
      box.replaceChildren(
        ...partsOf(base).map(
          (p) =>
            toggle(p, PARTS[p], !state.off.includes(p), (on) => {
              state.off = on ? state.off.filter((q) => q !== p) : [...state.off, p];
              void frame();
            }).el,
        ),
      );
    }

    function buildControls() {
      if (presets.length > 1) {
        kit.q('controls').append(
          select('preset', 'combination', presets.map((p) => ({ value: p, text: TITLES[p] ?? p })), state.preset, (v) => {
            state.preset = v;
            base = catalog.defaults(catalog.scene(v));
            state = { preset: v, off: [], light: base.light };
            buildParts();
            void frame();
          }),
        );
      }
      buildParts();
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
      if (raw.preset !== undefined && !presets.includes(raw.preset)) problems.push(`preset (kept ${state.preset})`);
      else if (raw.preset) state.preset = raw.preset;
      base = catalog.defaults(catalog.scene(state.preset));
      const restored = await kit.restore<MappingScene>(state.preset, ['preset', 'off']);
      if (kit.destroyed) return;
      state.light = raw.light === undefined ? base.light : restored.params.light;
      const off = restored.own.off;
      const known = partsOf(base);
      if (Array.isArray(off) && off.every((p) => known.includes(p as Part))) state.off = off as Part[];
      else if (off !== undefined) problems.push(`off (must list some of ${known.join(', ')})`);
      kit.showProblems([...problems, ...restored.problems]);
      buildControls();
      await frame(false);
    })();

    return { state: () => ({ ...state, off: [...state.off] }), destroy: () => kit.destroy() };
  };
}

export const mount: MountFn = multitexturing(['multitexture-dirt', 'multitexture-light-map', 'multitexture-bump', 'multitexture-annotations']);
export const bumpEnvTexture = multitexturing(['multitexture-bump-env-texture']);
