// intersect: the generic widget of slides 54–62 (global illumination and ray-surface
// intersection). Each id names a core scene (./intersect-presets) whose images stand side by
// side, with controls made from that scene's parameters and a status line with the work the core
// counted; the traces that go with a slide (the f32 error against distance, the inside-outside
// test, the edge leaks) are drawn by ./intersect-extras from what the core returns.

import * as catalog from '../engine/catalog';
import { putImage } from '../ui/canvas';
import { select, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { CONFIGS, type Config, type Knob } from './intersect-presets';
import { mountExtras } from './intersect-extras';
import './intersect.css';

type Params = Record<string, unknown>;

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
      </div>`,
    );
    const canvases = cfg.captions.map((_, k) => kit.q<HTMLCanvasElement>(`image${k ? k : ''}`));
    let params: Params = catalog.defaults<Params>(entry);
    let generation = 0;
    const extras = mountExtras(kit, ctx, root, cfg.extras, () => params);

    async function render() {
      const gen = ++generation;
      const t0 = performance.now();
      const r = await kit.call(
        ctx.engine.render(id, cfg.scene, params, cfg.width, cfg.height, { onProgress: (d, t) => kit.progress(d, t, id) }),
      );
      if (!r || gen !== generation) return;
      r.images.forEach((img, k) => canvases[k] && putImage(canvases[k], img));
      const ms = performance.now() - t0;
      const st = (r.stats ?? {}) as { work?: Record<string, unknown>; skipped?: { pass: string; reason: string }[]; heat?: string; heat_max?: number; faces?: number };
      root.dataset.work = JSON.stringify(st.work ?? {});
      root.dataset.skipped = JSON.stringify(st.skipped ?? []);
      const parts = [workText(st.work)];
      if (st.faces) parts.push(`${st.faces} faces`);
      if (st.heat) parts.push(`heat map: ${st.heat}, white at ${shortNumber(st.heat_max ?? 0)}`);
      for (const s of st.skipped ?? []) parts.push(`${s.pass}: skipped (${s.reason})`);
      parts.push(`frame ${ms.toFixed(0)} ms`);
      kit.status(parts.filter(Boolean).join(' · '));
      kit.frame(ms, params);
    }

    async function changed() {
      kit.report(params);
      await Promise.all([render(), extras.update()]);
    }

    function control(k: Knob): HTMLElement {
      const value = get(params, k.path);
      const key = k.path.replace(/\./g, '-');
      if (k.kind === 'toggle')
        return toggle(key, k.label, Boolean(value), (v) => {
          put(params, k.path, v);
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
        put(params, k.path, k.kind === 'choice' ? v : Number(v));
        void changed();
      });
    }

    const ready = (async () => {
      const restored = await kit.restore<Params>(cfg.scene);
      params = restored.params;
      kit.showProblems(restored.problems);
      const box = kit.q('controls');
      box.replaceChildren(...cfg.knobs.map(control));
      await Promise.all([render(), extras.update()]);
    })();
    void ready;
    return { state: () => structuredClone(params), destroy: () => kit.destroy() };
  };
}

export function mountFor(id: string): MountFn {
  const cfg = CONFIGS[id];
  if (!cfg) throw new Error(`no intersection widget '${id}'`);
  return widget(id, cfg);
}
