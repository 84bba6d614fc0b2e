// raytrace: the core's Whitted ray tracer on one of its built-in scenes, configured per slide
// (which passes are on, which light, which material). Frames are progressive: a coarse frame of
// one ray per 8 × 8 pixels first, then the full one. The status names the rays cast by kind
// and the passes the tracer left out with their reason; where the tracer approximates (the area
// light's samples, the depth limit, supersampling) the plot shows its error against run time,
// measured in the worker, the current setting ringed.
//
// The same module serves `ray-tree` (see ./ray-tree): there a click on the image asks the core
// for the ray tree of that pixel.

import * as catalog from '../engine/catalog';
import { catalog as listing } from '../engine/client';
import type { Curve, RayTraceStats, Scene, TraceOptions, Light } from '../engine/generated/core';
import { pointerFraction, putImage } from '../ui/canvas';
import { select, slider, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import { LinkState } from '../ui/link-state';
import { Plot } from '../ui/plot';
import { presetControl, presetOf, withPreset, type Preset, type PresetControl } from '../ui/radiosity-presets';
import type { MountFn, WidgetContext } from '../ui/registry';
import { DEFAULTS, LIGHTS, MATERIALS, PRESETS, SCENES, type SceneKey, type State } from './raytrace-presets';
import './raytrace.css';

export const WIDTH = 384;
export const HEIGHT = 288;
/** The coarse frame's block side (one traced ray per block × block pixels). */
const COARSE = 8;
const RAYTRACE = catalog.scene('raytrace');
const MAX_DEPTH = Math.min(8, catalog.range(RAYTRACE, 'options.max_depth').max);
const SAMPLES = [1, 2, 3, 4].filter((n) => n <= catalog.range(RAYTRACE, 'options.samples').max);
const AREA = [1, 2, 3, 4, 6, 8, 12, 16];

/** The scene description and tracer options that a state stands for. */
export function params(s: State): { scene: Scene; options: TraceOptions } {
  const base = catalog.defaults<{ scene: Scene; options: TraceOptions }>(catalog.scene(SCENES[s.scene].entry));
  const scene = base.scene;
  if (LIGHTS[s.scene] && s.light >= 0 && s.light < scene.lights.length) scene.lights = [scene.lights[s.light]];
  scene.lights = scene.lights.map((l: Light) => (l.type === 'area' ? { ...l, samples: s.area } : l));
  if (s.scene === 'effects') {
    const subject = scene.objects.findIndex((o) => 'material' in o && MATERIALS.includes(o.material as never));
    if (subject >= 0) (scene.objects[subject] as { material: string }).material = s.material;
  }
  if (s.scene === 'aspects' && !s.fog) scene.fog = null;
  const options: TraceOptions = {
    ...base.options,
    shadows: s.shadows,
    reflection: s.reflection,
    refraction: s.refraction,
    max_depth: s.max_depth,
    samples: s.samples,
  };
  return { scene, options };
}

/** Reads a link's state: every field checked, a rejected one keeps the slide's value. */
function read(raw: unknown, start: State): { state: State; problems: string[] } {
  const link = new LinkState(raw, start as unknown as Record<string, unknown>);
  const s = structuredClone(start);
  link.oneOf('scene', Object.keys(SCENES) as SceneKey[], (v) => (s.scene = v));
  link.integer('light', -1, 2, (v) => (s.light = v));
  link.oneOf('area', AREA, (v) => (s.area = v));
  link.oneOf('material', MATERIALS, (v) => (s.material = v));
  for (const k of ['fog', 'shadows', 'reflection', 'refraction'] as const) link.boolean(k, (v) => (s[k] = v));
  link.integer('max_depth', 0, MAX_DEPTH, (v) => (s.max_depth = v));
  link.oneOf('samples', SAMPLES, (v) => (s.samples = v));
  link.integer('x', 0, WIDTH - 1, (v) => (s.x = v));
  link.integer('y', 0, HEIGHT - 1, (v) => (s.y = v));
  return { state: s, problems: link.problems };
}

/** The experiment (or two, to compare) of the state's approximation, with the setting ringed. */
function experimentsOf(s: State): { names: string[]; setting: number; knob: string } | null {
  const light = params(s).scene.lights;
  if (s.scene === 'light-sources' && light.length === 1 && light[0].type === 'area')
    return { names: ['area-light-stratified', 'area-light-random'], setting: s.area * s.area, knob: 'area-light samples' };
  if (s.scene === 'spheres' && s.samples === 1 && listing.experiments.some((x) => x.name === 'trace-depth')) return { names: ['trace-depth'], setting: s.max_depth, knob: 'depth limit' };
  if (s.scene === 'spheres') return { names: ['trace-supersampling-jittered', 'trace-supersampling-regular'], setting: s.samples * s.samples, knob: 'primary rays per pixel' };
  return null;
}

const COLOURS = ['#e0a526', '#5ec8ff'];

/** What the tracer did, in the lecture's words: rays by kind, then every pass it left out. */
export function workText(st: RayTraceStats): string {
  const w = st.work;
  const parts = [
    `${w.primary.toLocaleString('en')} primary`,
    `${w.shadow.toLocaleString('en')} shadow feelers`,
    `${w.reflection.toLocaleString('en')} reflected`,
    `${w.refraction.toLocaleString('en')} refracted rays`,
  ];
  if (w.feelers_saved) parts.push(`${w.feelers_saved.toLocaleString('en')} area-light feelers saved`);
  if (w.depth_limited) parts.push(`${w.depth_limited.toLocaleString('en')} stopped at the depth limit`);
  if (w.cut_off) parts.push(`${w.cut_off.toLocaleString('en')} too weak to trace`);
  if (w.total_internal_reflections) parts.push(`${w.total_internal_reflections.toLocaleString('en')} total internal reflections`);
  const skipped = st.skipped.filter((k) => k.pass !== 'supersampling').map((k) => `${k.pass}: skipped, 0 cast (${k.reason})`);
  const scaled = st.normalised.map((m) => `material ${m.material}: k_d + k_r + k_t = ${m.sum.toFixed(2)} > 1, scaled to 1`);
  return [...parts, ...skipped, ...scaled].join(' · ');
}

export interface TraceView {
  kit: Kit;
  state: () => State;
  /** Called after every full frame (not the coarse one). */
  onFrame?: (st: RayTraceStats) => void;
  /** Called when the image is clicked, with the pixel. */
  onPick?: (x: number, y: number) => void;
}

/** Mounts the traced image, its controls and its plot; `extra` goes below the controls. */
export function mountTracer(root: HTMLElement, ctx: WidgetContext, presets: Preset<State>[], extra = '', hooks: Partial<Pick<TraceView, 'onFrame' | 'onPick'>> = {}) {
  const kit = new Kit(
    root,
    ctx,
    `<div class="rt">
      <div class="rt-figure">
        <div class="rt-image"><canvas class="rt-canvas" width="${WIDTH}" height="${HEIGHT}" data-role="image" tabindex="0"
          aria-label="the ray-traced scene${hooks.onPick ? '; click a pixel to see its ray tree, or move the pixel with the arrow keys' : ''}"></canvas></div>
        <div data-role="chrome"></div>
      </div>
      <div class="rt-side">
        <div class="widget-controls rt-controls" data-role="controls"></div>
        <figure class="widget-plot" data-role="plot-box" hidden>
          <div class="plot" data-role="plot"></div>
          <figcaption data-role="plot-caption"></figcaption>
        </figure>
      </div>
      ${extra}
    </div>`,
  );
  const canvas = kit.q<HTMLCanvasElement>('image');
  const plotBox = kit.q('plot-box');
  const caption = kit.q('plot-caption');
  const plot = new Plot(kit.q('plot'), { x: { label: 'ms', log: true }, y: { label: 'RMSE', log: true }, legendRows: 2 });
  kit.onDestroy(() => plot.destroy());
  const start = withPreset(DEFAULTS, presetOf(presets, root));
  let state = structuredClone(start);
  const snapshot = () => structuredClone(state);
  let curves: Curve[] = [];
  let measured = '';

  let generation = 0;
  async function frame(block: number, gen: number): Promise<boolean> {
    const t0 = performance.now();
    const p = params(state);
    const r = await kit.call(
      ctx.engine.render('raytrace', 'raytrace', { scene: p.scene, options: { ...p.options, block } }, WIDTH, HEIGHT, {
        onProgress: (d, t) => kit.progress(d, t, 'raytrace'),
      }),
    );
    if (!r || gen !== generation) return false;
    putImage(canvas, r.images[0]);
    const ms = performance.now() - t0;
    const st = r.stats as unknown as RayTraceStats;
    root.dataset.block = String(block);
    root.dataset.work = JSON.stringify(st.work);
    root.dataset.skipped = JSON.stringify(st.skipped);
    const coarse = block > 1 ? ` · coarse frame (1 ray per ${block}×${block} pixels), refining…` : '';
    kit.status(`${workText(st)} · ${state.samples}×${state.samples} per pixel · frame ${ms.toFixed(0)} ms${coarse}`);
    if (block === 1) {
      kit.frame(ms, snapshot());
      hooks.onFrame?.(st);
    }
    return true;
  }

  async function changed(report = true) {
    const gen = ++generation;
    if (report) kit.report(snapshot());
    presets_.sync(state);
    if (!(await frame(COARSE, gen))) return;
    if (!(await frame(1, gen))) return;
    scheduleExperiments();
  }

  function redrawPlot() {
    const e = experimentsOf(state);
    if (!e || !curves.length) return;
    const labels = legendLabels(curves);
    plot.set(
      curves.map((c, k) => {
        const mark = c.points.findIndex((p) => p.setting === e.setting);
        return { label: labels[k], colour: COLOURS[k % COLOURS.length], x: c.points.map((p) => p.seconds * 1e3), y: c.points.map((p) => p.error), mark: mark < 0 ? undefined : mark };
      }),
    );
    const c = curves[0];
    const cur = c.points.find((p) => p.setting === e.setting);
    caption.textContent = `${c.metric.toUpperCase()} against ms, ${e.knob} (${c.reference})` + (cur ? ` · now ${c.name} at ${e.setting}: error ${cur.error.toExponential(2)} in ${(cur.seconds * 1e3).toFixed(2)} ms` : '');
    root.dataset.curves = JSON.stringify(curves.map((x) => ({ name: x.name, points: x.points.length })));
  }

  let cancelTimer = () => {};
  function scheduleExperiments() {
    const e = experimentsOf(state);
    plotBox.hidden = e === null;
    if (!e) return;
    // The curves depend on the scene and the passes, not on the knob's own setting.
    const p = params(state);
    const key = JSON.stringify([e.names, p.scene, { ...p.options, samples: 1, max_depth: e.knob === 'depth limit' ? 0 : p.options.max_depth }]);
    if (key === measured) return redrawPlot();
    cancelTimer();
    cancelTimer = kit.later(async () => {
      const out: Curve[] = [];
      for (const name of e.names) {
        const c = await kit.call(
          ctx.engine.experiment('raytrace:experiment', name, p, (partial) => {
            curves = [...out, partial];
            redrawPlot();
          }),
        );
        if (!c) return;
        out.push(c);
      }
      curves = out;
      measured = key;
      redrawPlot();
    }, measured ? 600 : 100);
  }

  let presets_: PresetControl<State> = { el: document.createElement('div'), sync: () => {} };
  function build() {
    const box = kit.q('controls');
    box.replaceChildren();
    presets_ = presetControl(root, presets, DEFAULTS, (p) => {
      state = { ...withPreset(DEFAULTS, p), x: state.x, y: state.y };
      build();
      void changed();
    }, ['x', 'y']);
    box.append(presets_.el);
    const set = <K extends keyof State>(k: K, v: State[K]) => {
      state[k] = v;
      build();
      void changed();
    };
    box.append(select('scene', 'scene', Object.entries(SCENES).map(([value, s]) => ({ value, text: s.text })), state.scene, (v) => set('scene', v as SceneKey)));
    const lights = LIGHTS[state.scene];
    if (lights)
      box.append(select('light', 'light', [{ value: '-1', text: 'all of them' }, ...lights.map((text, k) => ({ value: String(k), text }))], String(state.light), (v) => set('light', Number(v))));
    if (state.scene === 'light-sources')
      box.append(select('area', 'area-light samples', AREA.map((n) => ({ value: String(n), text: `${n}×${n} = ${n * n}` })), String(state.area), (v) => set('area', Number(v))));
    if (state.scene === 'effects') box.append(select('material', 'ball', MATERIALS.map((m) => ({ value: m, text: m })), state.material, (v) => set('material', v as State['material'])));
    if (state.scene === 'aspects') box.append(toggle('fog', 'fog (depth cueing)', state.fog, (v) => set('fog', v)).el);
    box.append(toggle('shadows', 'shadow feelers', state.shadows, (v) => set('shadows', v)).el);
    box.append(toggle('reflection', 'reflected rays (k<sub>r</sub>)', state.reflection, (v) => set('reflection', v)).el);
    box.append(toggle('refraction', 'refracted rays (k<sub>t</sub>)', state.refraction, (v) => set('refraction', v)).el);
    box.append(
      slider({ key: 'max_depth', label: 'depth limit', min: 0, max: MAX_DEPTH, step: 1, value: state.max_depth, digits: 0 }, (v) => {
        state.max_depth = v;
        void changed();
      }).el,
    );
    box.append(select('samples', 'rays per pixel', SAMPLES.map((n) => ({ value: String(n), text: `${n}×${n} = ${n * n}` })), String(state.samples), (v) => set('samples', Number(v))));
    presets_.sync(state);
  }

  if (hooks.onPick) {
    const pick = (ev: { clientX: number; clientY: number }) => {
      const { fx, fy } = pointerFraction(canvas, ev);
      state.x = Math.min(WIDTH - 1, Math.max(0, Math.floor(fx * WIDTH)));
      state.y = Math.min(HEIGHT - 1, Math.max(0, Math.floor(fy * HEIGHT)));
      kit.report(snapshot());
      hooks.onPick?.(state.x, state.y);
    };
    canvas.addEventListener('click', pick);
    canvas.addEventListener('keydown', (ev) => {
      const d: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
      const m = d[ev.key];
      if (!m || ev.altKey || ev.ctrlKey || ev.metaKey) return;
      ev.preventDefault();
      ev.stopPropagation();
      const step = ev.shiftKey ? 16 : 4;
      state.x = Math.min(WIDTH - 1, Math.max(0, state.x + m[0] * step));
      state.y = Math.min(HEIGHT - 1, Math.max(0, state.y + m[1] * step));
      kit.report(snapshot());
      hooks.onPick?.(state.x, state.y);
    });
  }

  const ready = (async () => {
    const restored = read(ctx.initialState, start);
    state = restored.state;
    kit.showProblems(restored.problems);
    build();
    await changed(false);
  })();

  return {
    kit,
    canvas,
    ready,
    state: snapshot,
    instance: { state: snapshot, destroy: () => kit.destroy() },
  };
}

export const mount: MountFn = (root, ctx) => mountTracer(root, ctx, PRESETS).instance;

/** The curves' names in the legend: without the words they all begin with
 * (`trace-supersampling-jittered` beside `…-regular` is `jittered`), so that the legend keeps to
 * the rows kept for it; the caption names the experiment. */
function legendLabels(curves: Curve[]): string[] {
  const words = curves.map((c) => c.name.split('-'));
  let common = 0;
  while (words.every((w) => w.length > common + 1 && w[common] === words[0][common])) common++;
  return words.map((w) => w.slice(common).join('-'));
}
