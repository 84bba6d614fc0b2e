// bump-representation ("Bump Mapping Representation"): a height field stored as an N × N raster,
// the normal map its finite differences give, and their error against the exact derivatives —
// all made by the core. The curves are the core's experiments: the RMSE of the raster's b_u, b_v
// against the step Δu = 1/N, forward and central, with the current raster ringed. Click a map
// for that texel's differences.

import * as catalog from '../engine/catalog';
import type { BumpRepresentation, Curve, RepresentationAnswer, RepresentationStats } from '../engine/generated/core';
import { arrowKeys, pointerLocal, putImage } from '../ui/canvas';
import { offered, select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { MountFn } from '../ui/registry';
import './detail.css';

const ENTRY = catalog.scene('bump-representation');
const SCHEMES = ['forward', 'central'] as const;
const EXPERIMENTS = { forward: catalog.experiment('bump-fd-forward'), central: catalog.experiment('bump-fd-central') };
const LADDER = EXPERIMENTS.forward.settings;
const SIDE = 192;
const COLOURS = { forward: '#e0a526', central: '#5ec8ff' };
const f = (x: number) => (Math.abs(x) < 1e-3 && x !== 0 ? x.toExponential(3) : x.toFixed(5));

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="dv dv-wide">
      <div class="dv-figure">
        <div class="dv-row">
          ${ENTRY.images.map((name, k) => `<figure><canvas width="${SIDE}" height="${SIDE}" data-role="map-${k}"
            aria-label="${name}; click a texel for its finite differences"></canvas><figcaption>${name}</figcaption></figure>`).join('')}
        </div>
        <div data-role="chrome"></div>
      </div>
      <div class="dv-side">
        <div class="widget-controls dv-controls" data-role="controls"></div>
        <figure class="widget-plot"><div class="plot" data-role="plot"></div>
          <figcaption data-role="plot-caption">RMSE of b_u, b_v against the step Δu = 1/N</figcaption></figure>
        <div class="dv-readout" data-role="numbers" aria-live="polite">Click a texel of a map for its differences.</div>
      </div>
    </div>`,
  );
  const maps = ENTRY.images.map((_, k) => kit.q<HTMLCanvasElement>(`map-${k}`));
  maps[1].dataset.role = 'image';
  const plot = new Plot(kit.q('plot'), { x: { label: 'Δu', log: true }, y: { label: 'RMSE', log: true }, height: 140 });
  kit.onDestroy(() => plot.destroy());
  const caption = kit.q('plot-caption');
  const numbers = kit.q('numbers');
  let state: BumpRepresentation = catalog.defaults(ENTRY);
  let probe: [number, number] | null = null;
  const curves: Partial<Record<(typeof SCHEMES)[number], Curve>> = {};

  async function frame(report = true) {
    if (report) kit.report({ ...state });
    const t0 = performance.now();
    const r = await kit.call(ctx.engine.render('bump-representation', 'bump-representation', state, SIDE, SIDE));
    if (!r) return;
    r.images.forEach((img, k) => putImage(maps[k], img));
    const ms = performance.now() - t0;
    const s = r.stats as unknown as RepresentationStats;
    root.dataset.stats = JSON.stringify(s);
    kit.status(
      `N = ${s.texels} (Δu = ${f(s.step)}) · ${state.scheme} differences · RMSE ${s.rms_error.toExponential(3)}, largest ${s.max_error.toExponential(3)} ` +
        `(largest slope ${s.max_slope.toFixed(3)}) · normals off by up to ${s.max_normal_error_deg.toFixed(3)}° · ${ms.toFixed(0)} ms`,
    );
    kit.frame(ms, state);
    redrawPlot();
    if (probe) void probeAt(...probe);
  }

  async function probeAt(x: number, y: number) {
    probe = [x, y];
    const a = await kit.call(ctx.engine.trace<RepresentationAnswer>('bump-representation:probe', 'bump-representation-probe', { scene: state, width: SIDE, height: SIDE, x, y }));
    if (!a) return;
    root.dataset.probe = JSON.stringify(a);
    if (!a.inside || !a.differences || !a.exact || !a.texel || !a.uv) {
      numbers.textContent = 'Outside the map.';
      return;
    }
    const d = a.differences;
    const forward = state.scheme === 'forward';
    numbers.innerHTML =
      `<b>texel (${a.texel.join(', ')})</b> at (u, v) = (${a.uv.map(f).join(', ')}), b = ${f(a.b ?? 0)}<br>` +
      (forward
        ? `b<sub>u</sub> ≈ (b(u+Δu) − b(u))/Δu = (${f(d.b_u_plus)} − ${f(d.b_u_minus)})/${f(d.span_u)} = <b>${f(d.b_u)}</b>`
        : `b<sub>u</sub> ≈ (b(u+Δu) − b(u−Δu))/2Δu = (${f(d.b_u_plus)} − ${f(d.b_u_minus)})/${f(d.span_u)} = <b>${f(d.b_u)}</b>`) +
      `; exact ${f(a.exact[0])}, error ${(d.b_u - a.exact[0]).toExponential(2)}<br>` +
      `b<sub>v</sub> ≈ <b>${f(d.b_v)}</b>; exact ${f(a.exact[1])}, error ${(d.b_v - a.exact[1]).toExponential(2)}<br>` +
      `normal from the map ${fmtV(a.normal)} against exact ${fmtV(a.exact_normal)}: ${(a.normal_error_deg ?? 0).toFixed(3)}° apart`;
  }
  const fmtV = (v: number[] | null) => (v ? `(${v.map((x) => x.toFixed(4)).join(', ')})` : '—');

  function redrawPlot() {
    const series = SCHEMES.filter((s) => curves[s]).map((s) => {
      const c = curves[s]!;
      const mark = c.points.findIndex((p) => p.setting === state.texels);
      // A flat field has no error at all: nothing to draw on a log axis.
      return { label: s, colour: COLOURS[s], x: c.points.map((p) => 1 / p.setting), y: c.points.map((p) => (p.error > 0 ? p.error : null)), points: true, mark: s === state.scheme && mark >= 0 ? mark : undefined };
    });
    plot.set(series);
    const orders = SCHEMES.filter((s) => curves[s]?.order != null).map((s) => `${s}: slope ${(-curves[s]!.order!).toFixed(2)}`);
    caption.textContent = `RMSE of b_u, b_v against the step Δu = 1/N (log-log)${orders.length ? ' · ' + orders.join(', ') : ''}`;
    root.dataset.curves = JSON.stringify(curves);
  }

  let cancelTimer = () => {};
  function scheduleExperiments() {
    cancelTimer();
    cancelTimer = kit.later(async () => {
      for (const s of SCHEMES) {
        const ch = `bump-representation:${s}`;
        const c = await kit.call(
          ctx.engine.experiment(ch, EXPERIMENTS[s].name, state.field, (partial) => {
            curves[s] = partial;
            redrawPlot();
            kit.progress(partial.points.length, LADDER.length, ch);
          }),
        );
        if (!c) return;
        curves[s] = c;
        redrawPlot();
      }
      root.dataset.curvesDone = JSON.stringify(state.field);
    }, 150);
  }

  function buildControls() {
    const controls = kit.q('controls');
    controls.append(
      select('texels', 'texels N', LADDER.map((n) => ({ value: String(n), text: `${n} × ${n} (Δu = 1/${n})` })), String(state.texels), (v) => {
        state.texels = Number(v);
        void frame();
      }),
      select('scheme', 'differences', SCHEMES.map((s) => ({ value: s, text: s === 'forward' ? 'forward (slide)' : 'central' })), state.scheme, (v) => {
        state.scheme = v as BumpRepresentation['scheme'];
        void frame();
      }),
      slider({ key: 'amplitude', label: 'amplitude A', ...offered(ENTRY, 'field.amplitude', { min: 0, max: 0.2 }), step: 0.005, value: state.field.amplitude, digits: 3 }, (v) => {
        state.field.amplitude = v;
        void frame();
        scheduleExperiments();
      }).el,
      select('cycles', 'cycles k', [1, 2, 3].map((k) => ({ value: String(k), text: String(k) })), String(state.field.cycles), (v) => {
        state.field.cycles = Number(v);
        void frame();
        scheduleExperiments();
      }),
    );
  }

  for (const c of maps) {
    c.addEventListener('click', (ev) => {
      const p = pointerLocal(c, ev);
      const scale = c.width / (c.clientWidth || c.width);
      void probeAt(p.x * scale, p.y * scale);
    });
  }
  // The keyboard's way to click: the arrow keys move the probed point a pixel (8 with shift).
  kit.onDestroy(
    arrowKeys(maps, 'focus and move the probed point with the arrow keys (shift: larger steps)', (dx, dy, big) => {
      const [x, y] = probe ?? [SIDE / 2, SIDE / 2];
      const d = big ? 8 : 1;
      const at = (v: number) => Math.min(SIDE - 0.5, Math.max(0.5, v));
      void probeAt(at(x + dx * d), at(y + dy * d));
    }),
  );

  void (async () => {
    const restored = await kit.restore<BumpRepresentation>('bump-representation');
    if (kit.destroyed) return;
    state = restored.params;
    kit.showProblems(restored.problems);
    buildControls();
    await frame(false);
    scheduleExperiments();
  })();

  return { state: () => ({ ...state }), destroy: () => kit.destroy() };
};
