// incidence: the slide "Illumination and Shading" made live. Drag on the figure (or the θ slider)
// to tilt the light: the core draws the beam, N, L, the angle θ and the strip w/cos θ the beam's
// light spreads over, shades the patch at I = k_d·I_l·cos θ, and traces the curve I(θ) with the
// current angle marked. Past 90° the light reaches only the back. The pointer's angle is the
// core's answer too (incidence-angle).

import * as catalog from '../engine/catalog';
import type { AngleAnswer, IncidenceScene, IncidenceStats, LambertCurve, LambertCurveRequest } from '../engine/generated/core';
import { onDrag } from '../ui/canvas';
import { slider } from '../ui/controls';
import { putFigure } from '../ui/figure';
import { localFraction } from '../ui/spheres';
import { Kit } from '../ui/kit';
import { Plot } from '../ui/plot';
import type { MountFn } from '../ui/registry';
import { frames, numberSlider, startWith, timing } from './illumination-common';
import './illumination.css';

const ENTRY = catalog.scene('incidence');
const CURVE = catalog.trace('lambert-curve');
const [W, H] = [360, 240];

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="il">
      <div class="il-row il-wide" style="--cols:2">
        <figure><canvas data-role="diagram" width="${W}" height="${H}" style="aspect-ratio:${W}/${H}"
          aria-label="light falling on a surface; drag to change the angle of incidence"></canvas>
          <figcaption>drag to tilt the light</figcaption></figure>
        <figure><canvas data-role="patch" width="${W}" height="${H}" style="aspect-ratio:${W}/${H}"
          aria-label="the surface patch at the intensity the light gives it"></canvas>
          <figcaption>the patch at I = k<sub>d</sub>·I<sub>l</sub>·max(0, cos θ)</figcaption></figure>
      </div>
      <figure class="widget-plot"><div data-role="plot"></div>
        <figcaption data-role="plot-caption">I(θ) = k<sub>d</sub>·I<sub>l</sub>·max(0, cos θ), cos θ dashed</figcaption></figure>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
    </div>`,
  );
  const diagram = kit.q<HTMLCanvasElement>('diagram');
  const plot = new Plot(kit.q('plot'), { x: { label: 'θ (°)', range: [-180, 180] }, y: { label: 'I', range: (_, max) => [-1, Math.max(1, max)] }, height: 140 });
  kit.onDestroy(() => plot.destroy());
  let state: IncidenceScene = catalog.defaults(ENTRY);
  let thetaSlider: ReturnType<typeof slider> | null = null;

  const loop = frames(kit, ENTRY.name, () => [W, H], () => state, (r, ms) => {
    const st = r.stats as unknown as IncidenceStats;
    putFigure(diagram, r.images[0], st.labels);
    putFigure(kit.q<HTMLCanvasElement>('patch'), r.images[1], st.patch_labels);
    const fp = st.footprint === null ? 'the front is unlit' : `lit width w/cos θ = ${st.footprint.toFixed(2)} w`;
    kit.status(`θ = ${st.theta_deg.toFixed(1)}° · cos θ = ${st.cos_theta.toFixed(3)} · I = k_d·I_l·max(0, cos θ) = ${st.intensity.toFixed(3)} · ${fp} · ${timing(ms, r)}`);
    root.dataset.intensity = String(st.intensity);
  });

  async function curve() {
    const c = await kit.call(ctx.engine.trace<LambertCurve>('incidence:curve', CURVE.name, { ...catalog.defaults<LambertCurveRequest>(CURVE), ...state }));
    if (!c) return;
    plot.set([
      { label: 'cos θ', colour: '#6c7386', x: c.theta_deg, y: c.cos, points: false, dash: true },
      { label: 'I(θ)', colour: '#ffcc4d', x: c.theta_deg, y: c.intensity, points: false },
      { label: 'now', colour: '#5ec8ff', x: [c.at.x], y: [c.at.y], points: true, mark: 0 },
    ]);
  }

  function changed(report = true) {
    void loop.changed(report);
    void curve();
  }

  function build() {
    const controls = kit.q('controls');
    const r = catalog.range(ENTRY, 'theta_deg');
    thetaSlider = slider({ key: 'theta_deg', label: 'θ (°)', ...r, step: 0.5, value: state.theta_deg, digits: 1 }, (v) => {
      state.theta_deg = v;
      changed();
    });
    controls.append(thetaSlider.el);
    for (const [key, label] of [['kd', 'k<sub>d</sub>'], ['il', 'I<sub>l</sub>']] as const) {
      controls.append(
        numberSlider(ENTRY, key, label, state[key], (v) => {
          state[key] = v;
          changed();
        }),
      );
    }
  }

  kit.onDestroy(
    onDrag(diagram, async (ev) => {
      const { fx, fy } = localFraction(diagram, ev);
      const a = await kit.call(ctx.engine.trace<AngleAnswer>('incidence:angle', 'incidence-angle', { width: W, height: H, x: fx * W, y: fy * H }));
      if (!a) return;
      state.theta_deg = Math.round(a.theta_deg * 10) / 10;
      thetaSlider?.set(state.theta_deg);
      changed();
    }),
  );

  startWith<IncidenceScene>(kit, ENTRY.name, [], (params) => {
    state = params;
    build();
    changed(false);
  });

  return { state: () => structuredClone(state), destroy: () => kit.destroy() };
};
