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
  'raytrace': () => import('../widgets/raytrace'),
  'ray-tree': () => import('../widgets/ray-tree'),
  'ray-diagram': () => import('../widgets/ray-diagram'),
};
