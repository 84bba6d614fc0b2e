// The intersection widgets by id (slides 54–62): which core scene each renders, at what size,
// which of the scene's parameters it offers as controls, and which traces go beside the picture.
// Every default comes from the core's catalog; only the choice of knobs is made here. A widget
// that serves several slides opens each in its own setting (a preset names widget state only).

import type { Preset } from '../ui/radiosity-presets';

/** A widget's state: the core scene's parameters plus the fields its extras own. */
export type Params = Record<string, unknown>;

export type Knob =
  | { kind: 'choice'; path: string; label: string }
  | { kind: 'toggle'; path: string; label: string }
  | { kind: 'ladder'; path: string; label: string; values: number[] };

/** A trace shown beside the picture: its catalog name and what the widget makes of it. */
export type Extra = 'precision-curve' | 'inside-outside' | 'leaks';

/** An experiment plotted beside the picture: its catalog name, the knob in words, and for a
 * state the experiment's parameters and the setting to ring (null: no plot for this state). */
export interface CurveSpec {
  name: string;
  knob: string;
  ask: (s: Params) => { params: Params; setting: number } | null;
}

export interface Config {
  /** The catalog scene rendered. */
  scene: string;
  width: number;
  height: number;
  /** A caption per image of the scene, in the scene's order. */
  captions: string[];
  knobs: Knob[];
  extras: Extra[];
  /** The settings of the slides the widget serves (none: one slide, the catalog's defaults). */
  presets?: Preset<Params>[];
  /** The frames before the full one, coarse first (e.g. fewer samples, one ray per block). */
  progressive?: (p: Params) => Params[];
  /** The error against run time of what the scene approximates. */
  curve?: CurveSpec;
}

/** The state fields an extra owns, each checked by the core as a field of a trace's parameters. */
export const OWN: Record<Extra, Record<string, { entry: string; path: string }>> = {
  'precision-curve': {},
  'inside-outside': { point: { entry: 'inside-outside', path: 'point' }, rule: { entry: 'inside-outside', path: 'rule' } },
  leaks: { leak_mesh: { entry: 'leaks', path: 'mesh' }, leak_precision: { entry: 'leaks', path: 'precision' } },
};

/** The inside-outside extra's step (the edge shown), which the widget checks itself. */
export const STEP = 'step';

export const CONFIGS: Record<string, Config> = {
  'global-illumination': {
    scene: 'global-illumination',
    width: 160,
    height: 120,
    captions: ['Whitted ray tracer', 'path tracer (global illumination)', 'difference, amplified'],
    knobs: [
      { kind: 'ladder', path: 'paths', label: 'paths per pixel', values: [1, 4, 16, 64] },
      { kind: 'ladder', path: 'options.max_depth', label: 'depth limit', values: [1, 2, 3, 5, 8] },
    ],
    extras: [],
    // The path tracer on this scene: its RMSE against paths per pixel and seconds.
    curve: {
      name: 'path-samples',
      knob: 'paths per pixel',
      ask: (s) => ({ params: { scene: s.scene, options: s.options }, setting: Number(s.paths) }),
    },
    // One path per 4 × 4 pixels first, then one path per pixel, then the paths asked for.
    progressive: (p) => {
      const o = p.options as Params;
      const paths = Number(p.paths);
      const stages = [{ ...p, paths: 1, options: { ...o, block: 4 } }];
      if (paths > 1) stages.push({ ...p, paths: 1, options: { ...o, block: 1 } });
      return stages;
    },
  },
  'ray-surfaces': {
    scene: 'surfaces',
    width: 192,
    height: 144,
    captions: ['ray traced', 'intersection work per pixel'],
    knobs: [
      { kind: 'choice', path: 'surface', label: 'surface' },
      { kind: 'ladder', path: 'tolerance', label: 'root tolerance (teapot)', values: [1e-2, 1e-4, 1e-7, 1e-10] },
      { kind: 'toggle', path: 'options.shadows', label: 'shadow feelers' },
    ],
    extras: [],
    // The teapot's patches: Newton's tolerance against the error in t and the time.
    curve: {
      name: 'patch-tolerance',
      knob: 'Newton tolerance',
      ask: (s) => (s.surface === 'teapot' ? { params: { tolerance: s.tolerance }, setting: Number(s.tolerance) } : null),
    },
    presets: [
      {
        key: 'csg',
        text: 'CSG: a die (box ∩ ball − three cylinders)',
        slides: [55],
        state: { surface: 'dice' },
        point: 'A CSG object can be ray traced because each ray’s intervals inside every part are combined recursively, and its normal is that of the part whose surface bounds the interval: the heat map counts the tests per pixel.',
      },
      {
        key: 'quadric',
        text: 'a quadric: the ellipsoid',
        slides: [56],
        state: { surface: 'ellipsoid' },
        point: 'P = P₀ + s·u put into the ellipsoid’s quadric equation gives a quadratic in s: one test per ray (primary, shadow feeler or reflected), its smallest positive root the hit.',
      },
      {
        key: 'patches',
        text: 'spline patches: the Bézier teapot',
        slides: [62],
        state: { surface: 'teapot' },
        point: 'A bicubic patch has no closed-form root: Newton’s method solves for the patch parameters where the ray meets it, starting in sub-patches whose control-point boxes hold the ray and subdividing where it fails. The heat map counts the Newton iterations; try the root tolerance.',
      },
    ],
  },
  'sphere-precision': {
    scene: 'sphere-precision',
    width: 160,
    height: 120,
    captions: ['naive formula (f32)', 'stable formula (f32)'],
    knobs: [{ kind: 'ladder', path: 'distance', label: 'distance to the sphere', values: [10, 100, 1000, 2000, 10000, 100000] }],
    extras: ['precision-curve'],
    presets: [
      {
        key: 'quadratic',
        text: 'the quadratic at a moderate distance',
        slides: [57],
        state: { distance: 100 },
        point: 'Put P₀ + s·u into |P − P_c|² = r²: s = u·ΔP ± √((u·ΔP)² − |ΔP|² + r²). At 100 radii both f32 forms still draw a clean sphere; the plot shows the naive error already growing with distance.',
      },
      {
        key: 'far',
        text: 'a small sphere far away (r² ≪ |ΔP|²)',
        slides: [58],
        state: { distance: 10000 },
        point: 'At 10⁴ radii (u·ΔP)² and |ΔP|² agree in almost every f32 digit: the naive discriminant cancels and the sphere frays, while r² − |ΔP − (u·ΔP)u|² keeps its digits and the stable form stays clean.',
      },
    ],
  },
  'ray-polyhedron': {
    scene: 'polyhedron',
    width: 192,
    height: 144,
    captions: ['ray traced polyhedron'],
    knobs: [
      { kind: 'choice', path: 'shape', label: 'polyhedron' },
      { kind: 'toggle', path: 'bounding_sphere', label: 'bounding-sphere rejection' },
      { kind: 'toggle', path: 'front_faces', label: 'front faces only (u·N < 0)' },
    ],
    extras: ['inside-outside', 'leaks'],
    presets: [
      {
        key: 'bounding-sphere',
        text: 'bounding-sphere rejection',
        slides: [59],
        state: { bounding_sphere: true, front_faces: false },
        point: 'A ray that misses the bounding sphere costs one sphere test and no face test: turn the rejection off and watch the plane tests in the status line grow while the picture stays the same.',
      },
      {
        key: 'front-faces',
        text: 'front faces only (u·N < 0)',
        slides: [60],
        state: { bounding_sphere: true, front_faces: true },
        point: 'Only faces with u·N < 0 can be where a ray enters a closed polyhedron, so only they are solved for s = −(D + N·P₀)/(N·u): turn the selection off and the plane tests in the status line grow, the picture does not change.',
      },
      {
        key: 'inside-outside',
        text: 'inside-outside test and triangle leaks',
        slides: [61],
        state: { point: [-1.5, 0.05], rule: 'even_odd', leak_mesh: 'cube', leak_precision: 'f32' },
        point: 'The plane’s hit point lies in the notch: the test ray to +x crosses two edges, an even count, so it is outside although it lies between the polygon’s extremes — step through the edges below. On the cube’s shared edges Möller–Trumbore in f32 leaks and hits twice, the watertight test never.',
      },
    ],
  },
};
