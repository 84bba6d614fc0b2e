// form-factor's setting per slide: where patch j sits to make the slide's point.

import type { Preset } from '../ui/radiosity-presets';

/** The fields of form-factor's state a preset sets. */
export interface Placement {
  x: number;
  y: number;
  z: number;
  tilt: number;
  turn: number;
  width: number;
  height: number;
  resolution: number;
  hemicubes: number;
  samples: number;
}

export const PRESETS: Preset<Placement>[] = [
  {
    key: 'nusselt',
    text: 'the projection of j',
    slides: [80],
    state: { x: 0.35, y: 0.25, z: 0.8, tilt: 25, turn: 20, width: 0.9, height: 0.7 },
    point: 'Patch j projected onto the hemisphere over the centre of i, then down onto its base: the covered share of the circle is the form factor from that point.',
  },
  {
    key: 'angles',
    text: 'the angles φi, φj and r',
    slides: [81],
    state: { x: 0, y: 0.9, z: 0.9, tilt: -40, turn: 0, width: 0.6, height: 0.6 },
    point: 'j beside and above i, turned towards it: r joins the centres, φi and φj are the angles of that line to each normal. Tilt j past 90° from i and F falls to 0.',
  },
  {
    key: 'small-far',
    text: 'a small patch far away',
    slides: [82],
    state: { x: 0, y: 0, z: 2, tilt: 0, turn: 0, width: 0.1, height: 0.1 },
    point: 'Small and far: the slide’s cos φi cos φj Aj / (π r²) comes within 8 % of the exact value (i itself is 1 × 1). Bring j close or make it large and the formula fails.',
  },
  {
    key: 'close',
    text: 'a large patch close by',
    slides: [83],
    state: { x: 0, y: 0.2, z: 0.3, tilt: 0, turn: 0, width: 1.6, height: 1.2, resolution: 16, samples: 64 },
    point: 'Close and large, the cosines and r vary across both patches: only the double integral is right. Raise the hemicube resolution, the hemicubes on i and the samples, and watch the errors fall.',
  },
  {
    key: 'reciprocity',
    text: 'reciprocity: j four times i',
    slides: [84],
    state: { x: 0, y: 0, z: 1, tilt: 0, turn: 0, width: 2, height: 2 },
    point: 'Parallel squares, j four times the area of i: Ai Fij = Aj Fji, so Fji is a quarter of Fij.',
  },
];
