// radiosity-scene's setting per slide: the slide's point as a state of the widget.

import type { Preset } from '../ui/radiosity-presets';
import type { State } from './radiosity-scene-view';

export const PRESETS: Preset<State>[] = [
  {
    key: 'cornell',
    text: 'the Cornell box',
    slides: [70],
    state: {},
    point: 'All the light in the box bounces diffusely: the red and green walls tint the blocks, and the ceiling, which the lamp cannot reach, is lit too.',
  },
  {
    key: 'direct',
    text: 'direct light only (1 bounce)',
    slides: [71],
    state: { solver: 'jacobi', bounces: 1 },
    point: 'One bounce: only what the lamp reaches directly is lit, the ceiling and the shadows are black. Set bounces to all: every surface becomes a light source for the others.',
  },
  {
    key: 'flat',
    text: 'one B per patch (flat)',
    slides: [72],
    state: { interpolation: 'flat' },
    point: 'Each patch shows its radiosity B, the power per area leaving it. Raise light ×: every B grows in proportion, the equation is linear in E.',
  },
  {
    key: 'emission',
    text: 'emission only (0 bounces)',
    slides: [73],
    state: { solver: 'jacobi', bounces: 0, mesh: true },
    point: 'With no bounce B = E: only the lamp shines, every other patch (the mesh) is black. Each further bounce adds one more ρ ∫ dB.',
  },
  {
    key: 'furnace',
    text: 'closed furnace, ρ = 0.9',
    slides: [74, 75],
    state: { scene: 'furnace', rho: 0.9, mesh: true, interpolation: 'flat', yaw: 35, pitch: 20 },
    point: 'A closed box whose faces all emit E = 1 and reflect ρ: no light escapes, so every patch ends at B = E/(1 − ρ) = 10. Move ρ towards 1 and the iterations grow like 1/(1 − ρ); at ρ = 1 there is no finite solution.',
  },
  {
    key: 'coarse',
    text: '21 patches, flat with mesh',
    slides: [76],
    state: { subdivide: 1, mesh: true, interpolation: 'flat' },
    point: '21 patches with one constant B each cannot show a shadow. Raise the subdivision: the shadows appear, and the form factors take n² time.',
  },
  {
    key: 'direct-solve',
    text: 'Gaussian elimination',
    slides: [77],
    state: { solver: 'direct' },
    point: 'The discrete equation solved directly. Switch the solver: every one solves the same B_i = E_i + ρ_i Σ B_j F_ij and gives the same picture.',
  },
  {
    key: 'walk',
    text: 'a walk around the room',
    slides: [92],
    state: { yaw: 30, pitch: 12 },
    point: 'Drag the picture: the solution stays and only the image is rendered again (the frame time in the status line).',
  },
  {
    key: 'fine',
    text: 'fine mesh, shooting with hemicubes',
    slides: [93],
    state: { subdivide: 6, solver: 'progressive', form_factors: 'hemicube' },
    point: '756 elements solved by progressive refinement: a hemicube is computed only on the patches that shoot.',
  },
  {
    key: 'dim',
    text: 'the lamp dimmed, no blocks',
    slides: [94],
    state: { light: 0.4, blocks: false },
    point: 'A different lighting of the same room: change light × or bring the blocks back, and only the solve repeats.',
  },
  {
    key: 'gouraud',
    text: 'Gouraud over the patch mesh',
    slides: [95],
    state: { mesh: true, yaw: -25 },
    point: 'Vertex radiosities, each the mean of the patches around it, interpolated across the triangles; switch to flat to see the patches, turn the camera: no new solve.',
  },
];
