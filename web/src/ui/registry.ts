// The widget registry and what every widget is: a module that mounts into a root element and
// renders by asking the engine. Widgets are imported lazily, when their slide is shown.

import type { EngineApi } from '../engine/client';

export interface WidgetContext {
  /** The engine pool; requests wait while the widget cannot be seen (off screen, in a hidden
   * tab or browser tab), except before its first frame. */
  engine: EngineApi;
  /** State restored from the URL, or undefined; the widget validates it (through the core). */
  initialState: unknown;
  /** Called whenever the state worth sharing changes (the deck writes it into the URL). */
  onStateChange: (state: unknown) => void;
}

export interface WidgetInstance {
  /** The current state as a JSON-able object. */
  state(): unknown;
  destroy(): void;
}

export type MountFn = (root: HTMLElement, ctx: WidgetContext) => WidgetInstance;

/** A mapping widget: the generic one of ../widgets/mapping, configured for its slide. */
const mapping = (id: string) => () => import('../widgets/mapping-widgets').then((m) => ({ mount: m.mountFor(id) }));

/** An intersection widget (slides 54–62): the generic one of ../widgets/intersect, configured per id. */
const intersect = (id: string) => () => import('../widgets/intersect').then((m) => ({ mount: m.mountFor(id) }));

/** Widgets by id, each imported lazily when its slide is shown. */
export const registry: Record<string, () => Promise<{ mount: MountFn }>> = {
  'lambert-sphere': () => import('../widgets/lambert-sphere'),
  'shading-compare': () => import('../widgets/shading-compare'),
  'gouraud-highlight': () => import('../widgets/gouraud-highlight'),
  'phong-normals': () => import('../widgets/phong-normals'),
  'gouraud-stepper': () => import('../widgets/gouraud-stepper'),
  'mach-bands': () => import('../widgets/mach-bands'),
  'accel-compare': () => import('../widgets/accel-compare'),
  'grid-traversal': () => import('../widgets/grid-traversal'),
  'octree-view': () => import('../widgets/octree-view'),
  'radiosity-scene': () => import('../widgets/radiosity-scene'),
  'form-factor': () => import('../widgets/form-factor'),
  'hemicube': () => import('../widgets/hemicube'),
  'radiosity-matrix': () => import('../widgets/radiosity-matrix'),
  'gather-vs-shoot': () => import('../widgets/gather-vs-shoot'),
  'radiosity-aspects': () => import('../widgets/radiosity-aspects'),
  'illumination-teapot': () => import('../widgets/illumination-teapot'),
  'ambient-scene': () => import('../widgets/ambient-scene'),
  'incidence': () => import('../widgets/incidence'),
  'diffuse-row': () => import('../widgets/diffuse-row'),
  'highlight': () => import('../widgets/highlight'),
  'fresnel': () => import('../widgets/fresnel'),
  'phong-blinn': () => import('../widgets/phong-blinn'),
  'specular-table': () => import('../widgets/specular-table'),
  'build-up': () => import('../widgets/build-up'),
  'surface-methods': mapping('surface-methods'),
  'envmap-principle': mapping('envmap-principle'),
  'envmap-calculation': mapping('envmap-calculation'),
  'envmap-example': mapping('envmap-example'),
  'envmap-filtering': mapping('envmap-filtering'),
  'envmap-example-room': mapping('envmap-example-room'),
  'surface-detail': mapping('surface-detail'),
  'texture-principle': mapping('texture-principle'),
  'texture-samples': mapping('texture-samples'),
  'texture-scan': mapping('texture-scan'),
  'texture-dt': mapping('texture-dt'),
  'texture-inverse': mapping('texture-inverse'),
  'texture-cylinder': mapping('texture-cylinder'),
  'texture-filter': mapping('texture-filter'),
  'solid-texture': mapping('solid-texture'),
  'solid-examples': mapping('solid-examples'),
  'procedural': mapping('procedural'),
  // Surface detail: bump mapping, its problems, displacement, multitexturing (one module each,
  // configured per slide).
  'bump-principle': () => import('../widgets/bump-surface').then((m) => ({ mount: m.principle })),
  'bump-examples': () => import('../widgets/bump-surface').then((m) => ({ mount: m.examples })),
  'bump-calculation': () => import('../widgets/bump-surface'),
  'bump-representation': () => import('../widgets/bump-representation'),
  'bump-problems': () => import('../widgets/bump-problem'),
  'bump-grazing': () => import('../widgets/bump-problem').then((m) => ({ mount: m.grazing })),
  'bump-silhouette': () => import('../widgets/bump-problem').then((m) => ({ mount: m.silhouette })),
  'bump-shadows': () => import('../widgets/bump-problem').then((m) => ({ mount: m.shadows })),
  'bump-back-side': () => import('../widgets/bump-problem').then((m) => ({ mount: m.backSide })),
  'displacement-mapping': () => import('../widgets/displacement-mapping'),
  'multitexturing': () => import('../widgets/multitexturing'),
  'multitexture-bump-env': () => import('../widgets/multitexturing').then((m) => ({ mount: m.bumpEnvTexture })),
  'raytrace': () => import('../widgets/raytrace'),
  'global-illumination': intersect('global-illumination'),
  'ray-surfaces': intersect('ray-surfaces'),
  'sphere-precision': intersect('sphere-precision'),
  'ray-polyhedron': intersect('ray-polyhedron'),
  'ray-tree': () => import('../widgets/ray-tree'),
  'ray-diagram': () => import('../widgets/ray-diagram'),
};
