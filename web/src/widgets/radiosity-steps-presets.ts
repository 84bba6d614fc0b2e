// The settings per slide of radiosity-matrix (78, 79, 86) and gather-vs-shoot (87–91).

import type { SolverKind } from '../engine/generated/core';
import type { Preset } from '../ui/radiosity-presets';

export interface MatrixFields {
  scene: string;
  channel: number;
  row: number;
  column: number;
}

export const MATRIX_PRESETS: Preset<MatrixFields>[] = [
  {
    key: 'equation',
    text: 'one patch’s equation (red)',
    slides: [78],
    state: { scene: 'cornell', channel: 0, row: 8, column: 12 },
    point: 'Each row is one patch’s equation: 1 on the diagonal, −ρi Fij beside it, Ei on the right. The light’s row is selected; click any cell for another.',
  },
  {
    key: 'channels',
    text: 'the green channel',
    slides: [79],
    state: { scene: 'cornell', channel: 1, row: 2, column: 8 },
    point: 'Between the channels only the reflectivities ρi change; the form factors depend on the geometry alone. The cell shows Fij, Fji and Ai Fij = Aj Fji.',
  },
  {
    key: 'size',
    text: '84 patches',
    slides: [86],
    state: { scene: 'cornell-2', channel: 0 },
    point: 'Four times the patches, sixteen times the entries: 84² = 7,056, all computed before Gaussian elimination or Gauss–Seidel can start.',
  },
];

export interface StepFields {
  method: SolverKind;
  subdivide: number;
  step: number;
  ambient: boolean;
  mesh: boolean;
  matrix: boolean;
}

export const STEP_PRESETS: Preset<StepFields>[] = [
  {
    key: 'gathering',
    text: 'gathering (Gauss–Seidel)',
    slides: [87],
    state: { method: 'gauss-seidel', step: 1 },
    point: 'One sweep recomputes every Bi from the others’ newest values; step on and the error against the direct solution falls about threefold per sweep.',
  },
  {
    key: 'row-column',
    text: 'shooting: one column per shot',
    slides: [88],
    state: { method: 'progressive', step: 1, matrix: false },
    point: 'A shot uses one column of the matrix, a sweep all n rows: compare the two in the plot (times after the matrix), then switch the method.',
  },
  {
    key: 'first-shot',
    text: 'the first shot: the light',
    slides: [89],
    state: { method: 'progressive', step: 1 },
    point: 'The first shooter is the patch with the largest Ai ΔBi, the light; its Fij come from one hemicube-like row, and the receivers get ρj ΔBi Fij Ai / Aj.',
  },
  {
    key: 'unshot',
    text: 'the unshot ΔB, 189 patches',
    slides: [90],
    state: { method: 'progressive', subdivide: 3, step: 4 },
    point: 'The right picture is the unshot ΔB: after its shot the outlined shooter is dark there, and what it reached lights up.',
  },
  {
    key: 'ambient',
    text: 'ten shots with the ambient term',
    slides: [91],
    state: { method: 'progressive', step: 10, ambient: true },
    point: 'With the unshot light shown as an ambient term the picture is usable after a few shots; the plot shows shooting ahead early on.',
  },
];
