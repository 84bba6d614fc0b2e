// gather-vs-shoot's view: the layout, the words for a step (filled in with the core's numbers)
// and the convergence plot's series of every solver.

import type { StepRecord, StepsTrace } from '../engine/generated/core';
import type { Rule, Series } from '../ui/plot';

export const LAYOUT = (side: number) => `<div class="gs2">
  <div class="rad-pair">
    <figure><canvas class="gs2-image" data-role="image" width="${side}" height="${side}"
      aria-label="the radiosity after the current step"></canvas>
      <figcaption data-role="caption">B after the step</figcaption></figure>
    <figure><canvas class="gs2-image" data-role="second" width="${side}" height="${side}"
      aria-label="shooting: the radiosity not yet shot; gathering: the converged solution"></canvas>
      <figcaption data-role="second-caption"></figcaption></figure>
  </div>
  <div data-role="transport"></div>
  <div class="rad-note" data-role="step" aria-live="polite"></div>
  <div data-role="chrome"></div>
  <div class="widget-controls" data-role="controls"></div>
  <figure class="widget-plot"><div data-role="plot"></div>
    <figcaption data-role="plot-caption">measuring every solver…</figcaption></figure>
</div>`;

export const METHOD_TEXT: Record<string, string> = {
  'gauss-seidel': 'gathering (Gauss–Seidel)',
  jacobi: 'gathering (Jacobi)',
  progressive: 'shooting (progressive refinement)',
};

const e3 = (v: number) => v.toExponential(2);
const pct = (v: number) => `${(100 * v).toPrecision(3)} %`;
const rgb = (c: number[]) => `(${c.map((x) => x.toFixed(3)).join(', ')})`;

/** The step in words with its numbers. */
export function stepText(t: StepsTrace, s: StepRecord): string {
  const err = `Error against the direct solution: <b>${pct(s.error)}</b>.`;
  if (s.k === 0) return `Start: B<sub>i</sub> = ΔB<sub>i</sub> = E<sub>i</sub> — only the light is lit. ${err}`;
  if (t.solver === 'progressive') {
    return (
      `Shot ${s.k}: patch <b data-role="shooter">${s.shooter}</b> (${s.shooter_surface}) has the largest unshot power A<sub>i</sub>ΔB<sub>i</sub> = ${e3(s.power ?? 0)}; ` +
      `it shoots ΔB<sub>i</sub> = ${rgb(s.delta_b ?? [])}: every patch j gains Δrad = ρ<sub>j</sub> ΔB<sub>i</sub> F<sub>ij</sub> A<sub>i</sub>/A<sub>j</sub> ` +
      `(one hemicube row, i's own), then ΔB<sub>i</sub> := 0. Unshot power left: ${e3(s.unshot_power ?? 0)}. ${err}`
    );
  }
  const how = t.solver === 'jacobi' ? 'from the previous sweep’s B<sub>j</sub>' : 'from the B<sub>j</sub> as far as this sweep has updated them';
  return `Sweep ${s.k}: every patch gathers B<sub>i</sub> = E<sub>i</sub> + ρ<sub>i</sub> Σ<sub>j≠i</sub> F<sub>ij</sub> B<sub>j</sub> ${how} (all n rows of the matrix). Largest change ${e3(s.update)} of ‖E‖. ${err}`;
}

export const SERIES: { key: string; label: string; colour: string }[] = [
  { key: 'jacobi', label: 'Jacobi', colour: '#7bd88f' },
  { key: 'gauss-seidel', label: 'Gauss–Seidel', colour: '#5ec8ff' },
  { key: 'progressive', label: 'shooting', colour: '#e0a526' },
  { key: 'progressive-hemicube', label: 'shooting, hemicube rows on demand', colour: '#ef8354' },
  { key: 'stochastic', label: 'stochastic', colour: '#c792ea' },
  { key: 'hierarchical', label: 'hierarchical', colour: '#ff6b9d' },
];

/** Milliseconds of a point: from the scene, or (without the matrix) from the solve's start. */
const msOf = (t: StepsTrace, seconds: number, withMatrix: boolean) => 1e3 * (withMatrix ? seconds : seconds - t.offset_seconds);

/** Every solver's error against time, the direct solution's time as a rule, the shown step
 * ringed. */
export function plotSeries(traces: Record<string, StepsTrace>, current: StepsTrace | null, step: StepRecord | null, withMatrix: boolean): { series: Series[]; rules: Rule[] } {
  const series: Series[] = [];
  for (const s of SERIES) {
    const t = traces[s.key];
    if (!t) continue;
    const pts = t.curve.filter((p) => p.iterations > 0);
    series.push({ label: s.label, colour: s.colour, x: pts.map((p) => msOf(t, p.seconds, withMatrix)), y: pts.map((p) => p.error), points: pts.length < 3 });
  }
  if (current && step && step.k > 0) {
    series.push({ label: `now (step ${step.k})`, colour: '#ffffff', x: [msOf(current, step.seconds, withMatrix)], y: [step.error], points: true, mark: 0 });
  }
  const direct = traces.direct;
  const rules: Rule[] = direct ? [{ x: msOf(direct, direct.curve[direct.curve.length - 1].seconds, withMatrix), colour: '#9aa0ab' }] : [];
  return { series, rules };
}
