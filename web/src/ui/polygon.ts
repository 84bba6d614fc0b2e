// The core's polygon scene as the polygon-rendering widgets vary it (a mesh, its tessellation,
// one directional light, a few material coefficients; everything else at the catalog's
// defaults), and putting its highlight under the pointer. The light for a pixel is the core's
// `highlight-light` query (L = 2(N·V)N − V at the surface point under it): the pointer only
// names the pixel.

import type { LightAnswer, MeshKind, PolygonMaterial, PolygonScene } from '../engine/generated/core';
import { arrowKeys, onDrag, pointerFraction } from './canvas';
import { turned } from './spheres';
import type { Kit } from './kit';

export type Direction = [number, number, number];

export interface SceneChanges {
  mesh: MeshKind;
  tessellation: number;
  /** Towards the one directional light. */
  light: Direction;
  material?: Partial<PolygonMaterial>;
  shading?: PolygonScene['shading'];
  normals?: PolygonScene['normals'];
  framing?: PolygonScene['framing'];
}

/** The direction of `scene`'s first light (the catalog's default light). */
export function firstLight(scene: PolygonScene): Direction {
  const l = scene.illumination.lights[0];
  if (l?.type !== 'directional') throw new Error('the default polygon scene has no directional light');
  return [...l.direction];
}

/** `base` (the catalog's defaults) with `changes`. */
export function polygonScene(base: PolygonScene, changes: SceneChanges): PolygonScene {
  const { light, material, ...rest } = changes;
  const ill = base.illumination;
  const { intensity } = ill.lights[0];
  return {
    ...base,
    ...rest,
    illumination: { ...ill, material: { ...ill.material, ...material }, lights: [{ type: 'directional', direction: light, intensity }] },
  };
}

/** The light that puts the highlight of `scene`, drawn on a `side` × `side` image, under the
 * point (fx, fy) (fractions of the side); null off the mesh, or when a newer query replaced it. */
export async function highlightAt(kit: Kit, channel: string, scene: PolygonScene, side: number, fx: number, fy: number): Promise<Direction | null> {
  const query = { scene, width: side, height: side, x: fx * side, y: fy * side };
  const a = await kit.call(kit.ctx.engine.trace<LightAnswer>(channel, 'highlight-light', query));
  return a?.light ?? null;
}

/** Dragging on any of `els` (images of `scene()` at `side` × `side`) moves the highlight under
 * the pointer, and their arrow keys turn the light: `onLight` gets each light the core answers with (`held`: the pointer is still
 * down; an answer can land after the release), `onEnd` the release. Returns the detacher. */
export function dragHighlight(
  kit: Kit,
  els: HTMLElement[],
  scene: () => PolygonScene,
  side: number,
  onLight: (l: Direction, held: boolean) => void,
  onEnd: () => void = () => {},
): () => void {
  const channel = `${kit.root.dataset.widget}:highlight`;
  let held = false;
  const end = () => {
    held = false;
    onEnd();
  };
  const offs = els.map((el) =>
    onDrag(
      el,
      async (ev) => {
        held = true;
        const { fx, fy } = pointerFraction(el, ev);
        const l = await highlightAt(kit, channel, scene(), side, fx, fy);
        if (l) onLight(l, held);
      },
      end,
    ),
  );
  // The keyboard turns the same light 5° (15° with shift) per arrow key.
  offs.push(
    arrowKeys(els, 'focus and turn the light with the arrow keys (shift: larger steps)', (dx, dy, big) => {
      onLight(turned(firstLight(scene()), dx, dy, big ? 15 : 5), false);
      end();
    }),
  );
  return () => offs.forEach((off) => off());
}
