// The mapping widgets (slides 97–115): one catalog scene of the core rendered into a row of
// pictures, the slide's parameters as controls, a probe that asks the core what happens at the
// pixel under the pointer (its numbers in a table, its points and outlines marked on the
// pictures), and where the slide's method approximates, the core's error-against-run-time
// curves. What each slide shows is a configuration (./mapping-presets*); this file only asks the
// engine and shows its answers.

import * as catalog from '../engine/catalog';
import type { RenderResult } from '../engine/client';
import type { Image } from '../engine/protocol';
import { onDrag, pointerLocal } from '../ui/canvas';
import { offered, select, slider, toggle } from '../ui/controls';
import { Kit, type ChromeWords } from '../ui/kit';
import type { MountFn } from '../ui/registry';
import { curvesPanel } from './mapping-plot';
import { uploadControl } from './mapping-upload';
import { getPath, layout, paint, setPath, showRows, type Mark } from './mapping-view';
import './mapping.css';

/** Parameters, stats and probe answers of the entry a preset names, as the core's JSON. One
 * widget serves many entries, so each preset reads its own entry's fields (named by the types
 * in ../engine/generated/core). */
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- see above
export type Params = any;

export interface ControlSpec {
  path: string;
  label: string;
  kind: 'slider' | 'select' | 'toggle' | 'upload';
  min?: number;
  max?: number;
  step?: number;
  digits?: number;
  options?: { value: string; text: string }[];
  /** A select whose options stand for whole values (`{type: 'room'}`): the value of each. */
  values?: Record<string, unknown>;
  /** A toggle's values when on and off (default true and false). */
  on?: unknown;
  off?: unknown;
  /** The control's accessible name (default: its path). */
  aria?: string;
}

export interface ProbeView {
  rows: [string, string, number?][];
  marks: Mark[];
}

export interface Config {
  entry: string;
  captions: string[];
  /** Pictures per row (default: all in one row), and their order on screen (default: the core's). */
  columns?: number;
  order?: number[];
  /** Which of the render's images each picture shows (default: the k-th). */
  pictures?: number[];
  size: [number, number];
  /** The slide's starting point, applied to the entry's defaults. */
  start?: (p: Params) => void;
  controls: ControlSpec[];
  status: (stats: Params, p: Params) => string;
  /** A second render, shown as the last picture (the environment map beside the object). */
  extra?: { entry: string; params: (p: Params) => unknown; size: [number, number] };
  probe?: {
    trace: string;
    /** The pictures a click probes, and where the probe starts (fractions of the picture). */
    on: number[];
    start: [number, number];
    params: (p: Params, x: number, y: number, w: number, h: number, picture: number) => unknown;
    show: (answer: Params, p: Params) => ProbeView;
  };
  plot?: {
    /** `marked`: the experiment whose ladder the current setting is on. */
    experiments: { name: string; label: string; colour: string; marked?: boolean }[];
    params: unknown;
    /** The current setting, ringed on the curves (from the parameters or the frame's stats). */
    mark?: (p: Params, stats: Params) => number | undefined;
    /** Ring the ladder's nearest setting (log scale) instead of an equal one. */
    nearest?: boolean;
    /** The caption's words for the ring. */
    ringLabel?: (setting: number, ringed: number | undefined) => string;
    x: string;
    y: string;
  };
  /** A quick frame first (the parameters `fast` gives), its images shown on `pictures`, while
   * the full frame follows; a quick answer with every picture (the core kept the slow part) is
   * the full frame. */
  progressive?: { fast: (p: Params) => Params; pictures: number[]; status: (stats: Params, p: Params) => string };
  /** The widget's own words in another language (the German slide). */
  words?: { probeHint: string; frame: string; core: string; chrome?: ChromeWords };
}

export function widget(id: string, cfg: Config): MountFn {
  return (root, ctx) => {
    const ENTRY = catalog.scene(cfg.entry);
    const kit = new Kit(root, ctx, layout(id, cfg.captions, !!cfg.plot, cfg.columns ?? cfg.captions.length, cfg.order));
    if (cfg.words?.chrome) kit.localize(cfg.words.chrome);
    const canvases = [...root.querySelectorAll<HTMLCanvasElement>('.mp-fig canvas')];
    const images: (Image | null)[] = canvases.map(() => null);
    let params: Params = catalog.defaults(ENTRY);
    cfg.start?.(params);
    let probeAt: { picture: number; fx: number; fy: number } | null = cfg.probe ? { picture: cfg.probe.on[0], fx: cfg.probe.start[0], fy: cfg.probe.start[1] } : null;
    let marks: Mark[] = [];
    const snapshot = () => ({ ...structuredClone(params), ...(probeAt ? { probe: [probeAt.picture, probeAt.fx, probeAt.fy] } : {}) });

    function repaint() {
      canvases.forEach((c, k) => {
        const img = images[k];
        if (img) paint(c, img, marks.filter((m) => m.on === k));
      });
    }

    function buildControls() {
      const box = kit.q('controls');
      for (const c of cfg.controls) {
        const value = getPath(params, c.path);
        const set = (v: unknown) => {
          setPath(params, c.path, v);
          changed();
        };
        if (c.kind === 'slider') {
          let r = { min: c.min ?? 0, max: c.max ?? 1 };
          try {
            r = offered(ENTRY, c.path, r);
          } catch {
            // A field inside a variant has no single range in the listing: the core checks it.
          }
          const s = slider({ key: c.path, label: c.label, min: r.min, max: r.max, step: c.step ?? 0.01, value: Number(value), digits: c.digits }, set);
          box.append(s.el);
        } else if (c.kind === 'select') {
          const same = (k: string) => JSON.stringify(c.values![k]) === JSON.stringify(value) || (c.values![k] as Params)?.type === (value as Params)?.type;
          const current = c.values ? Object.keys(c.values).find(same) ?? Object.keys(c.values)[0] : String(value);
          box.append(select(c.path, c.label, c.options ?? [], current, (v) => set(c.values ? structuredClone(c.values[v]) : v)));
        } else if (c.kind === 'upload' && cfg.extra) {
          // Tried on the small second render (the map alone) before the widget takes it.
          const extra = cfg.extra;
          const trial = (v: unknown) => {
            const p = structuredClone(params);
            setPath(p, c.path, v);
            return ctx.engine.render(`${id}:upload`, extra.entry, extra.params(p), 16, 16);
          };
          box.append(uploadControl(c.path, c.label, trial, set));
        } else {
          const on = c.on ?? true;
          const isOn = JSON.stringify(value) === JSON.stringify(on);
          box.append(toggle(c.path, c.label, isOn, (v) => set(structuredClone(v ? on : 'off' in c ? c.off : false))).el);
        }
        if (c.aria) box.lastElementChild?.querySelector(`[data-param="${c.path}"]`)?.setAttribute('aria-label', c.aria);
      }
    }

    let seq = 0;
    async function frame() {
      const t0 = performance.now();
      const [w, h] = cfg.size;
      const mine = ++seq;
      const pr = cfg.progressive;
      let r: RenderResult | null = null;
      if (pr) {
        // The quick pictures first; the full frame only once no newer change came meanwhile.
        const q = await kit.call(ctx.engine.render(`${id}:fast`, cfg.entry, pr.fast(params), w, h));
        if (!q || mine !== seq) return;
        if (q.images.length < canvases.length) {
          pr.pictures.forEach((c, k) => (images[c] = q.images[k] ?? images[c]));
          // The pictures still to come show the previous view, dimmed.
          canvases.forEach((c, k) => c.classList.toggle('mp-stale', !pr.pictures.includes(k)));
          repaint();
          const ms = performance.now() - t0;
          root.dataset.fastMs = ms.toFixed(2);
          kit.status(`${pr.status(q.stats, params)} · quick frame ${ms.toFixed(1)} ms (core ${q.coreMs.toFixed(1)})`);
          // Let a drag go on before the slow frame takes a worker.
          await new Promise((done) => setTimeout(done, 120));
          if (mine !== seq) return;
        } else r = q;
      }
      const main = r ? null : kit.call(ctx.engine.render(id, cfg.entry, params, w, h, { onProgress: (d, t) => kit.progress(d, t, id) }));
      const extra = cfg.extra ? kit.call(ctx.engine.render(`${id}:extra`, cfg.extra.entry, cfg.extra.params(params), ...cfg.extra.size)) : null;
      r = r ?? (await main);
      if (!r) return;
      canvases.forEach((_, k) => (images[k] = r.images[cfg.pictures?.[k] ?? k] ?? images[k]));
      const e = extra ? await extra : null;
      if (e) images[canvases.length - 1] = e.images[0];
      canvases.forEach((c) => c.classList.remove('mp-stale'));
      repaint();
      const ms = performance.now() - t0;
      root.dataset.stats = JSON.stringify(r.stats);
      kit.status(`${cfg.status(r.stats, params)} · ${cfg.words?.frame ?? 'frame'} ${ms.toFixed(1)} ms (${cfg.words?.core ?? 'core'} ${r.coreMs.toFixed(1)})`);
      curves?.redraw(params, r.stats);
      await probe();
      kit.frame(ms, snapshot());
    }

    async function probe() {
      if (!cfg.probe || !probeAt) return;
      const c = canvases[probeAt.picture];
      const w = images[probeAt.picture]?.width ?? cfg.size[0];
      const h = images[probeAt.picture]?.height ?? cfg.size[1];
      const a = await kit.call(ctx.engine.trace<Params>(`${id}:probe`, cfg.probe.trace, cfg.probe.params(params, probeAt.fx * w, probeAt.fy * h, w, h, probeAt.picture)));
      if (!a || !c) return;
      const view = cfg.probe.show(a, params);
      marks = [{ on: probeAt.picture, points: [[probeAt.fx, probeAt.fy]], colour: '#ffd166' }, ...view.marks];
      root.dataset.probe = JSON.stringify(a);
      showRows(kit.q('probe'), view.rows);
      repaint();
    }

    function changed(report = true) {
      if (report) kit.report(snapshot());
      void frame();
    }

    // A click or drag on a probed picture asks the core about the pixel under the pointer.
    for (const k of cfg.probe?.on ?? []) {
      const c = canvases[k];
      c.classList.add('mp-probed');
      c.tabIndex = 0;
      c.setAttribute('aria-label', `${c.getAttribute('aria-label')}; ${cfg.words?.probeHint ?? 'click or drag to probe a pixel, or move the probe with the arrow keys'}`);
      kit.onDestroy(
        onDrag(c, (ev) => {
          const { x, y } = pointerLocal(c, ev);
          probeAt = { picture: k, fx: Math.min(1, Math.max(0, x / (c.offsetWidth || 1))), fy: Math.min(1, Math.max(0, y / (c.offsetHeight || 1))) };
          kit.report(snapshot());
          void probe().then(() => kit.frame(Number(root.dataset.frameMs ?? 0), snapshot()));
        }),
      );
      c.addEventListener('keydown', (ev) => {
        const step: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
        const d = step[ev.key];
        if (!d || !probeAt) return;
        ev.preventDefault();
        ev.stopPropagation();
        const f = ev.shiftKey ? 0.1 : 0.02;
        probeAt = { picture: k, fx: Math.min(1, Math.max(0, probeAt.fx + d[0] * f)), fy: Math.min(1, Math.max(0, probeAt.fy + d[1] * f)) };
        void probe();
      });
    }

    // The error curves do not depend on the controls: measured once, after the first frame.
    const curves = cfg.plot ? curvesPanel(kit, ctx, root, id, cfg.plot) : null;

    void (async () => {
      const restored = await kit.restore<Params>(cfg.entry, ['probe']);
      if (kit.destroyed) return;
      if (ctx.initialState !== undefined) params = restored.params;
      // The slide's start may name a variant by its tag only: the core fills in its defaults.
      else if (cfg.start) params = (await ctx.engine.sanitize<Params>(cfg.entry, params)).value;
      if (kit.destroyed) return;
      const p = restored.own.probe;
      if (cfg.probe && Array.isArray(p) && p.length === 3 && cfg.probe.on.includes(p[0]) && p.slice(1).every((v) => typeof v === 'number' && v >= 0 && v <= 1))
        probeAt = { picture: p[0], fx: p[1], fy: p[2] };
      kit.showProblems(restored.problems);
      buildControls();
      changed(false);
      kit.later(() => void curves?.measure(), 300);
    })();

    return { state: snapshot, destroy: () => kit.destroy() };
  };
}
