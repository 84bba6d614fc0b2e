// intersect: the generic widget of slides 54–62 (global illumination and ray-surface
// intersection). Each id names a core scene (./intersect-presets) whose images stand side by
// side, with controls made from that scene's parameters and a status line with the work the core
// counted; the traces that go with a slide (the f32 error against distance, the inside-outside
// test, the edge leaks) are drawn by ./intersect-extras from what the core returns. The state is
// the scene's parameters plus the extras' own fields (the tested point, the leak-test mesh), so
// a link restores all of it; each slide a widget serves opens in its own setting.

import * as catalog from '../engine/catalog';
import { putImage } from '../ui/canvas';
import { select, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import { LinkState, withDefault, withDefaultAt } from '../ui/link-state';
import { presetControl, presetOf, withPreset, type PresetControl } from '../ui/radiosity-presets';
import type { MountFn, WidgetContext } from '../ui/registry';
import { CONFIGS, OWN, STEP, type Config, type Knob, type Params } from './intersect-presets';
import { mountCurves } from './intersect-curves';
import { mountExtras } from './intersect-extras';
import './intersect.css';

/** The value at a dotted path of the parameters. */
function get(p: Params, path: string): unknown {
  return path.split('.').reduce<unknown>((o, k) => (o as Params | undefined)?.[k], p);
}

function put(p: Params, path: string, v: unknown) {
  const keys = path.split('.');
  const last = keys.pop()!;
  const o = keys.reduce<Params>((q, k) => q[k] as Params, p);
  o[last] = v;
}

/** A number as the controls show it: small and large ones in powers of ten. */
export function shortNumber(v: number): string {
  if (!Number.isFinite(v)) return '—';
  if (v !== 0 && (Math.abs(v) < 1e-2 || Math.abs(v) >= 1e5)) return v.toExponential(0);
  return v.toLocaleString('en');
}

/** Every non-zero count of a work record, in words (`triangle: 1,204 tests`). */
export function workText(work: Record<string, unknown> | undefined): string {
  if (!work) return '';
  return Object.entries(work)
    .filter(([, v]) => typeof v === 'number' && Number.isFinite(v) && v !== 0)
    .map(([k, v]) => `${k.replace(/_/g, ' ')}: ${(v as number).toLocaleString('en')}`)
    .join(' · ');
}

/** The widget's starting state: the catalog's defaults of its scene and of its extras' own
 * fields, in the setting of its slide. */
function startOf(cfg: Config, root: HTMLElement): { defaults: Params; start: Params } {
  const defaults: Params = catalog.defaults<Params>(catalog.scene(cfg.scene));
  for (const extra of cfg.extras)
    for (const [k, f] of Object.entries(OWN[extra])) defaults[k] = get(catalog.defaults<Params>(catalog.trace(f.entry)), f.path);
  if (cfg.extras.includes('inside-outside')) defaults[STEP] = 0;
  return { defaults, start: cfg.presets ? withPreset(defaults, presetOf(cfg.presets, root)) : structuredClone(defaults) };
}

/** The fields of `s` an extra owns, and the rest (the scene's parameters). */
function split(cfg: Config, s: Params): { own: Params; core: Params } {
  const keys = new Set([...cfg.extras.flatMap((e) => Object.keys(OWN[e])), ...(cfg.extras.includes('inside-outside') ? [STEP] : [])]);
  const own: Params = {};
  const core: Params = {};
  for (const [k, v] of Object.entries(s)) (keys.has(k) ? own : core)[k] = v;
  return { own, core };
}

/** A link's state over `start` field by field, each part checked by the core (the scene's
 * parameters by the scene, each own field by the trace it belongs to). */
async function restore(ctx: WidgetContext, cfg: Config, start: Params): Promise<{ state: Params; problems: string[] }> {
  const raw = ctx.initialState;
  if (raw === undefined) return { state: structuredClone(start), problems: [] };
  const link = new LinkState(raw, start);
  const fields = raw && typeof raw === 'object' && !Array.isArray(raw) ? (raw as Params) : {};
  const mine = split(cfg, fields);
  const base = split(cfg, start);
  // The scene's checker names any field it does not know; the own fields are checked below.
  link.checkedElsewhere(Object.keys(fields).filter((k) => !(k === STEP && STEP in base.own)));
  const scene = await ctx.engine.sanitize<Params>(cfg.scene, { ...base.core, ...mine.core });
  const state: Params = { ...scene.value, ...base.own };
  const problems = scene.problems.map((p) => withDefaultAt(p, scene.value));
  for (const extra of cfg.extras)
    for (const [k, f] of Object.entries(OWN[extra])) {
      if (!Object.hasOwn(fields, k)) continue;
      const checked = await ctx.engine.sanitize<Params>(f.entry, { [f.path]: fields[k] });
      if (checked.problems.length) problems.push(...checked.problems.map((p) => withDefault(`${k}: ${p.slice(p.indexOf(': ') + 2)}`, start[k])));
      else state[k] = get(checked.value, f.path);
    }
  if (STEP in base.own) link.integer(STEP, 0, 1000, (v) => (state[STEP] = v));
  return { state, problems: [...link.problems, ...problems] };
}

export function widget(id: string, cfg: Config): MountFn {
  return (root, ctx) => {
    const entry = catalog.scene(cfg.scene);
    const figures = cfg.captions
      .map(
        (c, k) => `<figure class="is-fig"><canvas class="is-canvas" data-role="image${k ? k : ''}" width="${cfg.width}" height="${cfg.height}"
          role="img" aria-label="${c}"></canvas><figcaption>${c}</figcaption></figure>`,
      )
      .join('');
    const kit = new Kit(
      root,
      ctx,
      `<div class="is">
        <div class="is-images is-n${cfg.captions.length}">${figures}</div>
        <div data-role="chrome"></div>
        <div class="widget-controls is-controls" data-role="controls"></div>
        <div class="is-extras" data-role="extras"></div>
        <div class="is-curves" data-role="curves"></div>
      </div>`,
    );
    const canvases = cfg.captions.map((_, k) => kit.q<HTMLCanvasElement>(`image${k ? k : ''}`));
    const curves = mountCurves(kit, ctx, root, kit.q('curves'), id, cfg.curve);
    const { defaults, start } = startOf(cfg, root);
    let state: Params = structuredClone(start);
    const params = () => split(cfg, state).core;
    let generation = 0;
    let presets: PresetControl<Params> | null = null;
    let extrasShown: Promise<void> = Promise.resolve();
    const extras = mountExtras(kit, ctx, root, cfg.extras, {
      get: () => state,
      set: (k, v, redraw) => {
        state[k] = v;
        kit.report(structuredClone(state));
        // No frame follows an extra's own setting: the state shown is brought up to date here.
        root.dataset.state = JSON.stringify(state);
        presets?.sync(state);
        if (redraw) void extras.update();
      },
    });

    async function frame(p: Params, gen: number, stage: number, stages: number): Promise<boolean> {
      const t0 = performance.now();
      const r = await kit.call(ctx.engine.render(id, cfg.scene, p, cfg.width, cfg.height, { onProgress: (d, t) => kit.progress(d, t, id) }));
      if (!r || gen !== generation) return false;
      r.images.forEach((img, k) => canvases[k] && putImage(canvases[k], img));
      const ms = performance.now() - t0;
      const st = (r.stats ?? {}) as { work?: Record<string, unknown>; skipped?: { pass: string; reason: string }[]; heat?: string; heat_max?: number; faces?: number };
      root.dataset.work = JSON.stringify(st.work ?? {});
      root.dataset.skipped = JSON.stringify(st.skipped ?? []);
      root.dataset.stage = `${stage + 1}/${stages}`;
      const parts = [workText(st.work)];
      if (st.faces) parts.push(`${st.faces} faces`);
      if (st.heat) parts.push(`heat map: ${st.heat}, white at ${shortNumber(st.heat_max ?? 0)}`);
      for (const s of st.skipped ?? []) parts.push(`${s.pass}: skipped (${s.reason})`);
      parts.push(`frame ${ms.toFixed(0)} ms`);
      if (stage < stages - 1) parts.push(`preview ${stage + 1} of ${stages - 1}, refining…`);
      kit.status(parts.filter(Boolean).join(' · '));
      if (stage === stages - 1) {
        // The first frame also waits for the extras' first pictures and tables, so that the
        // ready signal means everything is on screen.
        await extrasShown;
        if (gen === generation) kit.frame(ms, structuredClone(state));
      }
      return true;
    }

    /** The preview frames (coarse first), then the full one; a newer change ends the run. */
    async function render() {
      const gen = ++generation;
      const p = params();
      const stages = [...(cfg.progressive?.(p) ?? []), p];
      for (let k = 0; k < stages.length; k++) if (!(await frame(stages[k], gen, k, stages.length))) return;
    }

    async function changed() {
      kit.report(structuredClone(state));
      presets?.sync(state);
      await Promise.all([render(), extras.update()]);
      void curves.update(params());
    }

    function control(k: Knob): HTMLElement {
      const value = get(state, k.path);
      const key = k.path.replace(/\./g, '-');
      if (k.kind === 'toggle')
        return toggle(key, k.label, Boolean(value), (v) => {
          put(state, k.path, v);
          void changed();
        }).el;
      const options =
        k.kind === 'choice'
          ? catalog.options(entry, k.path).map((o) => ({ value: o, text: o.replace(/_/g, ' ') }))
          : [...new Set([...k.values, value as number])]
              .filter((v) => {
                const r = catalog.range(entry, k.path);
                return v >= r.min && v <= r.max;
              })
              .sort((a, b) => a - b)
              .map((v) => ({ value: String(v), text: shortNumber(v) }));
      return select(key, k.label, options, String(value), (v) => {
        put(state, k.path, k.kind === 'choice' ? v : Number(v));
        void changed();
      });
    }

    function build() {
      const box = kit.q('controls');
      box.replaceChildren();
      if (cfg.presets) {
        presets = presetControl(root, cfg.presets, defaults, (p) => {
          state = withPreset(defaults, p);
          build();
          extras.sync();
          void changed();
        }, [STEP]);
        box.append(presets.el);
        presets.sync(state);
      }
      box.append(...cfg.knobs.map(control));
    }

    const ready = (async () => {
      const restored = await restore(ctx, cfg, start);
      if (kit.destroyed) return;
      state = restored.state;
      kit.showProblems(restored.problems);
      build();
      extras.sync();
      extrasShown = extras.update();
      await Promise.all([render(), extrasShown]);
      void curves.update(params());
    })();
    void ready;
    return { state: () => structuredClone(state), destroy: () => kit.destroy() };
  };
}

export function mountFor(id: string): MountFn {
  const cfg = CONFIGS[id];
  if (!cfg) throw new Error(`no intersection widget '${id}'`);
  return widget(id, cfg);
}
