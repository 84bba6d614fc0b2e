// The settings of the ray-tracing widgets per slide: which built-in scene, which passes of the
// Whitted tracer are on, which light or material. A preset only names widget state; the core
// traces everything as usual and reports what it skipped.

import type { Preset } from '../ui/radiosity-presets';

/** The built-in scenes (each a catalog entry whose defaults hold the scene description). */
export const SCENES = {
  spheres: { entry: 'raytrace', text: 'mirror and glass spheres' },
  'light-sources': { entry: 'raytrace-light-sources', text: 'light sources (ball and box)' },
  effects: { entry: 'raytrace-effects', text: 'surface effects (ball before a wall)' },
  aspects: { entry: 'raytrace-aspects', text: 'fog, attenuation and a spotlight' },
} as const;
export type SceneKey = keyof typeof SCENES;

/** The materials the effects scene offers for its ball, and the light menus of the scenes. */
export const MATERIALS = ['matte', 'shiny', 'glass', 'mirror'] as const;
export const LIGHTS: Partial<Record<SceneKey, string[]>> = {
  'light-sources': ['directional (the sun)', 'point (a lamp)', 'area (a window)'],
  aspects: ['point, attenuated with distance', 'Warn spotlight'],
};

export interface State {
  scene: SceneKey;
  /** The light shown alone (light-sources, aspects), or -1 for all of the scene's lights. */
  light: number;
  /** n of the area light's n × n samples (light-sources). */
  area: number;
  /** The ball's material (effects). */
  material: (typeof MATERIALS)[number];
  fog: boolean;
  shadows: boolean;
  reflection: boolean;
  refraction: boolean;
  max_depth: number;
  /** n of n × n primary rays per pixel. */
  samples: number;
  /** The clicked pixel whose ray tree is shown (ray-tree). */
  x: number;
  y: number;
}

export const DEFAULTS: State = {
  scene: 'spheres',
  light: -1,
  area: 6,
  material: 'matte',
  fog: true,
  shadows: true,
  reflection: true,
  refraction: true,
  max_depth: 5,
  samples: 1,
  // A pixel on the mirror sphere of the spheres scene (at 384 × 288).
  x: 118,
  y: 150,
};

export const PRESETS: Preset<State>[] = [
  {
    key: 'area-light',
    text: 'an area light (a window)',
    slides: [2],
    state: { scene: 'light-sources', light: 2, area: 6 },
    point: 'The area light sends rays from many points: the shadow has a soft penumbra. Switch to the directional or the point light and the edge turns hard; the plot shows what fewer or more area-light samples cost and how far off they are.',
  },
  {
    key: 'effects',
    text: 'diffuse, specular, transparent, mirror',
    slides: [3],
    state: { scene: 'effects', material: 'shiny' },
    point: 'Change the ball’s material: matte scatters evenly, shiny adds a highlight, glass lets the wall show through, the mirror shows the floor and the red box — light arriving indirectly from other surfaces.',
  },
  {
    key: 'aspects',
    text: 'fog and a Warn spotlight',
    slides: [21],
    state: { scene: 'aspects', light: 1, fog: true },
    point: 'The spotlight’s cone (Warn model) lights a disc of the floor, the fog fades the far spheres towards grey, the glass sphere refracts and every ball casts a shadow. Switch to the attenuated point light or turn the fog off.',
  },
  {
    key: 'overview',
    text: 'the full Whitted tracer',
    slides: [36, 40, 41, 49],
    state: {},
    point: 'Shadows, reflection and refraction in one framework: the mirror shows the other objects, the glass bends what lies behind it. Turn passes off to see what each one adds, and watch the ray counts.',
  },
  {
    key: 'primary',
    text: 'primary rays only',
    slides: [37],
    state: { shadows: false, max_depth: 0 },
    point: 'One ray from the eye through each pixel, shaded locally: exactly width × height primary rays, no shadows, no secondary rays (both listed as skipped).',
  },
  {
    key: 'closest',
    text: 'closest hit with shadow feelers',
    slides: [38],
    state: { max_depth: 0 },
    point: 'The closest hit is the visible surface; a shadow feeler per light decides whether the light counts. Still no secondary rays: the mirror is dark grey.',
  },
  {
    key: 'recursion',
    text: 'recursion: reflected and refracted rays',
    slides: [39],
    state: { max_depth: 2 },
    point: 'At each hit new rays go off in the mirror and refraction directions. Raise the depth limit: each level adds what the mirror and the glass see; the plot shows the error of each limit against its time.',
  },
  {
    key: 'examples',
    text: 'an example image (3×3 rays per pixel)',
    slides: [52, 53],
    state: { samples: 3 },
    point: 'Sharp reflections, refraction through the glass and hard shadows of point lights — and, typical of classic ray tracing, only a constant ambient term where no light reaches directly.',
  },
];

export const TREE_PRESETS: Preset<State>[] = [
  {
    key: 'mirror-pixel',
    text: 'a pixel on the mirror',
    slides: [50],
    state: {},
    point: 'The primary ray hits the mirror; its reflected child goes on to the other objects. Click any pixel of the image for its tree; leaves are misses, depth-limited or too weak rays.',
  },
  {
    key: 'glass-pixel',
    text: 'a pixel on the glass sphere',
    slides: [51],
    state: { x: 238, y: 184 },
    point: 'The glass sphere spawns both a reflected and a transmitted ray at every hit: the steps list the basic algorithm for this pixel — the ray, each shadow feeler, step 3 and step 4 — with the numbers the tracer used.',
  },
];
