// The intersection widgets by id (slides 54–62): which core scene each renders, at what size,
// which of the scene's parameters it offers as controls, and which traces go beside the picture.
// Every default comes from the core's catalog; only the choice of knobs is made here.

export type Knob =
  | { kind: 'choice'; path: string; label: string }
  | { kind: 'toggle'; path: string; label: string }
  | { kind: 'ladder'; path: string; label: string; values: number[] };

/** A trace shown beside the picture: its catalog name and what the widget makes of it. */
export type Extra = 'precision-curve' | 'inside-outside' | 'leaks';

export interface Config {
  /** The catalog scene rendered. */
  scene: string;
  width: number;
  height: number;
  /** A caption per image of the scene, in the scene's order. */
  captions: string[];
  knobs: Knob[];
  extras: Extra[];
}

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
  },
  'sphere-precision': {
    scene: 'sphere-precision',
    width: 160,
    height: 120,
    captions: ['naive formula (f32)', 'stable formula (f32)'],
    knobs: [{ kind: 'ladder', path: 'distance', label: 'distance to the sphere', values: [10, 100, 1000, 2000, 10000, 100000] }],
    extras: ['precision-curve'],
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
  },
};
