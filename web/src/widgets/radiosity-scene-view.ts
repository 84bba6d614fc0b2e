// radiosity-scene's controls: the scene and what it is solved with, how the solution is shown.
// Options and ranges come from the core's catalog; the ranges offered are narrower where a
// larger value would not stay interactive.

import * as catalog from '../engine/catalog';
import type { FormFactorKind, Interpolation, RadiosityScene, SolverKind } from '../engine/generated/core';
import { offered, select, slider, toggle } from '../ui/controls';
import { button, SCENE, SOLVER_TEXT } from '../ui/radiosity';

export interface State {
  scene: RadiosityScene;
  blocks: boolean;
  subdivide: number;
  solver: SolverKind;
  form_factors: FormFactorKind;
  bounces: number | null;
  light: number;
  rho: number;
  interpolation: Interpolation;
  mesh: boolean;
  exposure: number;
  yaw: number;
  pitch: number;
  zoom: number;
}

export const SCENES = catalog.options(SCENE, 'solve.scene') as RadiosityScene[];
export const SOLVERS = catalog.options(SCENE, 'solve.solver') as SolverKind[];
export const FORM_FACTORS = catalog.options(SCENE, 'solve.form_factors') as FormFactorKind[];
export const INTERPOLATIONS = catalog.options(SCENE, 'interpolation') as Interpolation[];
/** Subdivisions offered: up to 1,344 elements (the direct solver, O(n³), up to 756). */
export const SUBDIVIDE = offered(SCENE, 'solve.subdivide', { min: 1, max: 8 });
export const DIRECT_MAX = 6;
/** Bounce counts offered (null: until converged); only Jacobi, hierarchical and stochastic
 * radiosity count bounces. */
export const BOUNCES = [null, 0, 1, 2, 3, 5, 10];
export const BOUNCING: SolverKind[] = ['jacobi', 'hierarchical', 'stochastic'];

const SCENE_TEXT: Record<string, string> = { cornell: 'Cornell box', furnace: 'furnace (closed, uniform)' };
const FF_TEXT: Record<string, string> = { analytic: 'analytic', hemicube: 'hemicube', montecarlo: 'Monte Carlo' };

export const LAYOUT = (side: number) => `<div class="rs">
  <div class="rs-figure">
    <canvas class="rs-canvas" data-role="image" width="${side}" height="${side}" tabindex="0"
      aria-label="the radiosity solution rendered by the polygon renderer; drag to turn the camera"></canvas>
    <div class="rs-hint">drag to turn the camera</div>
    <div data-role="chrome"></div>
  </div>
  <div class="widget-controls rs-controls" data-role="controls"></div>
</div>`;

export interface Callbacks {
  /** A change of what is solved (`true`) or of how it is shown. */
  changed: (problem: boolean) => void;
  resetView: () => void;
}

/** Fills `box` with the controls of `s`; returns an updater for the controls that depend on
 * others (the bounces, the scene's own sliders). */
export function buildControls(box: HTMLElement, s: State, cb: Callbacks): () => void {
  const sceneSel = select('scene', 'scene', SCENES.map((v) => ({ value: v, text: SCENE_TEXT[v] ?? v })), s.scene, (v) => {
    s.scene = v as RadiosityScene;
    cb.changed(true);
    sync();
  });
  const sub = slider({ key: 'subdivide', label: 'subdivision <small>n×n</small>', ...SUBDIVIDE, step: 1, value: s.subdivide, digits: 0 }, (v) => {
    s.subdivide = v;
    if (s.solver === 'direct' && v > DIRECT_MAX) s.solver = 'gauss-seidel';
    cb.changed(true);
    sync();
  });
  const solverSel = select('solver', 'solver', SOLVERS.map((v) => ({ value: v, text: SOLVER_TEXT[v] ?? v })), s.solver, (v) => {
    s.solver = v as SolverKind;
    if (!BOUNCING.includes(s.solver)) s.bounces = null;
    if (s.solver === 'direct') s.subdivide = Math.min(s.subdivide, DIRECT_MAX);
    cb.changed(true);
    sync();
  });
  const ffSel = select('form_factors', 'form factors', FORM_FACTORS.map((v) => ({ value: v, text: FF_TEXT[v] ?? v })), s.form_factors, (v) => {
    s.form_factors = v as FormFactorKind;
    cb.changed(true);
  });
  const bouncesSel = select('bounces', 'bounces', BOUNCES.map((b) => ({ value: String(b), text: b === null ? 'all (converged)' : String(b) })), String(s.bounces), (v) => {
    s.bounces = v === 'null' ? null : Number(v);
    // Only some solvers keep the bounces apart: counting them picks Jacobi.
    if (s.bounces !== null && !BOUNCING.includes(s.solver)) s.solver = 'jacobi';
    cb.changed(true);
    sync();
  });
  const light = slider({ key: 'light', label: 'light ×', ...offered(SCENE, 'solve.light', { min: 0, max: 4 }), step: 0.05, value: s.light }, (v) => {
    s.light = v;
    cb.changed(true);
  });
  const blocks = toggle('blocks', 'the two blocks', s.blocks, (v) => {
    s.blocks = v;
    cb.changed(true);
  });
  // Up to ρ = 1, where the closed furnace's system is singular (the core says so).
  const rho = slider({ key: 'rho', label: 'ρ (every face)', ...offered(SCENE, 'solve.rho', { min: 0, max: 1 }), step: 0.001, value: s.rho, digits: 3 }, (v) => {
    s.rho = v;
    cb.changed(true);
  });
  const interp = select('interpolation', 'display', INTERPOLATIONS.map((v) => ({ value: v, text: v === 'gouraud' ? 'Gouraud (vertex radiosities)' : 'flat (one B per patch)' })), s.interpolation, (v) => {
    s.interpolation = v as Interpolation;
    cb.changed(false);
  });
  const mesh = toggle('mesh', 'patch mesh', s.mesh, (v) => {
    s.mesh = v;
    cb.changed(false);
  });
  const exposure = slider({ key: 'exposure', label: 'exposure', ...offered(SCENE, 'exposure', { min: 0.05, max: 4 }), step: 0.05, value: s.exposure }, (v) => {
    s.exposure = v;
    cb.changed(false);
  });
  const reset = button('reset-view', 'reset camera', () => cb.resetView());
  box.append(sceneSel, sub.el, solverSel, ffSel, bouncesSel, light.el, blocks.el, rho.el, interp, mesh.el, exposure.el, reset);
  const sync = () => {
    (solverSel.querySelector('select') as HTMLSelectElement).value = s.solver;
    (bouncesSel.querySelector('select') as HTMLSelectElement).value = String(s.bounces);
    sub.set(s.subdivide);
    light.el.hidden = s.scene !== 'cornell';
    blocks.el.hidden = s.scene !== 'cornell';
    rho.el.hidden = s.scene !== 'furnace';
    // Hierarchical radiosity refines by its own oracle; stochastic radiosity needs no form factors.
    ffSel.hidden = s.solver === 'hierarchical' || s.solver === 'stochastic';
    sub.el.hidden = s.solver === 'hierarchical';
  };
  sync();
  return sync;
}
