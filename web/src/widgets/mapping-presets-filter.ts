// What slides 112–115 show: the filters side by side on a tilted checkerboard (each with its
// difference from the exact area average, its RMSE, time and the mip levels it never read), a
// pixel's footprint and each filter's answer there, the filters' error against run time; solid
// textures on an object cut open; a procedural texture's slice and the noise that disturbs it.

import * as catalog from '../engine/catalog';
import type { Config, ControlSpec, Params } from './mapping';
import { count, num, vec } from './mapping-view';

const METHODS = ['nearest', 'bilinear', 'mipmap', 'sat'];
const NAME: Record<string, string> = { nearest: 'nearest', bilinear: 'bilinear', mipmap: 'mip-map', sat: 'summed-area table', reference: 'exact' };
const COLOUR: Record<string, string> = { nearest: '#ef8354', bilinear: '#e0a526', mipmap: '#7bd88f', sat: '#6cb6ff' };

const SOLID = catalog.defaults<Params>(catalog.scene('solid-texture')).material.solid.pattern;
const pattern = (path: string): ControlSpec => ({
  path,
  label: 'pattern',
  kind: 'select',
  options: [
    { value: 'wood', text: 'wood' },
    { value: 'marble', text: 'marble' },
    { value: 'foam', text: 'foam' },
  ],
  values: { wood: SOLID, marble: { type: 'marble' }, foam: { type: 'foam' } },
});

export const FILTER_PRESETS: Record<string, Config> = {
  'texture-filter': {
    entry: 'texture-filter',
    captions: ['exact area average', ...METHODS.flatMap((m) => [NAME[m], `${NAME[m]} − exact`])],
    columns: 5,
    // The exact average and the four filters in the first row, their differences below.
    order: [0, 1, 6, 2, 7, 3, 8, 4, 9],
    size: [96, 96],
    start: (p) => (p.size = 256),
    controls: [
      { path: 'tilt_deg', label: 'tilt <small>(°)</small>', kind: 'slider', min: 0, max: 85, step: 1, digits: 0 },
      { path: 'repeat', label: 'repeats', kind: 'slider', min: 0.5, max: 32, step: 0.5, digits: 1 },
      { path: 'check', label: 'check side <small>(texels)</small>', kind: 'slider', min: 1, max: 32, step: 1, digits: 0 },
    ],
    status: (st) =>
      st.methods
        .map((m: Params) => `${NAME[m.method]} RMSE ${num(m.rmse, 4)} in ${num(m.ms, 2)} ms${m.levels_never_sampled === null ? '' : ` (mip levels never sampled: ${m.levels_never_sampled})`}`)
        .join(' · ') + ` · exact ${num(st.reference_ms, 1)} ms over ${count(st.covered_pixels)} pixels`,
    // While a control moves, the four filtered pictures come first (milliseconds); the exact
    // average and the differences follow (the core keeps the exact average of each view).
    progressive: {
      fast: (p) => ({ ...p, exact: false }),
      pictures: [1, 3, 5, 7],
      status: (st) => `${st.methods.map((m: Params) => `${NAME[m.method]} ${num(m.ms, 2)} ms`).join(' · ')} · the exact average follows…`,
    },
    probe: {
      trace: 'texture-footprint',
      on: [0, 1, 3, 5, 7],
      start: [0.5, 0.7],
      params: (p, x, y, w, h) => ({ filter: p, width: w, height: h, x, y }),
      show: (a) => ({
        rows: a.hit
          ? [
              ['footprint centre (s, t)', vec(a.st, 4)],
              ['ρ = max(|dx|, |dy|) (texels)', num(a.size, 2), a.size],
              ['area (texels)', num(a.area, 1), a.area],
              ...a.traces.map((t: Params): [string, string, number] => [NAME[t.method], num(t.value, 4), t.value]),
            ]
          : [['pixel', 'shows no texture']],
        marks: [],
      }),
    },
    plot: {
      experiments: METHODS.map((m) => ({ name: `texfilter-${m}`, label: NAME[m], colour: COLOUR[m], marked: true })),
      params: {},
      // The curves run over the minification M; the view's own is the footprint at its centre.
      mark: (_p, st) => st?.centre_minification ?? undefined,
      nearest: true,
      ringLabel: (m, ringed) => `; ringed: M = ${ringed ?? '–'}, nearest the picture centre's ${num(m, 1)} texels per pixel`,
      x: 'ms',
      y: 'RMSE',
    },
  },
  'solid-texture': {
    entry: 'solid-texture',
    captions: ['object cut open, coloured by T(x, y, z)'],
    size: [256, 256],
    controls: [
      pattern('material.solid.pattern'),
      { path: 'object', label: 'object', kind: 'select', options: ['cut_cube', 'cut_sphere', 'teapot', 'sphere', 'cube'].map((v) => ({ value: v, text: v.replace('cut_', 'cut ') })) },
      { path: 'material.solid.scale', label: 'scale', kind: 'slider', min: 0.2, max: 4, step: 0.05 },
      { path: 'orbit.azimuth_deg', label: 'view azimuth <small>(°)</small>', kind: 'slider', min: -180, max: 180, step: 1, digits: 0 },
    ],
    status: (st) =>
      `${count(st.triangles)} triangles · ${count(st.work.solid_evaluations)} evaluations of T(x, y, z) · ${count(st.work.texture_samples)} 2D texture samples` +
      (st.skipped.length ? ` · skipped: ${st.skipped.map((s: Params) => s.pass).join(', ')}` : ''),
  },
  'solid-examples': {
    entry: 'solid-texture',
    captions: ['a curved object carved from the solid texture'],
    size: [256, 256],
    start: (p) => {
      p.object = 'teapot';
      p.material.solid.pattern = { type: 'marble' };
    },
    controls: [
      pattern('material.solid.pattern'),
      { path: 'object', label: 'object', kind: 'select', options: ['teapot', 'cut_sphere', 'sphere', 'cut_cube'].map((v) => ({ value: v, text: v.replace('cut_', 'cut ') })) },
      { path: 'orbit.azimuth_deg', label: 'view azimuth <small>(°)</small>', kind: 'slider', min: -180, max: 180, step: 1, digits: 0 },
    ],
    status: (st) => `${count(st.triangles)} triangles · ${count(st.work.solid_evaluations)} evaluations of T(x, y, z), no (u, v) needed`,
  },
  procedural: {
    entry: 'procedural-slice',
    captions: ['T(x, y, z) on the plane z = const', 'the noise that disturbs it'],
    size: [224, 224],
    // The slide's example: marble, regular stripes sin(x + a·noise) disturbed by noise.
    start: (p) => {
      p.solid.pattern = { type: 'marble' };
      p.solid.tint = [0.95, 0.93, 0.9];
    },
    controls: [
      { path: 'solid.pattern.amount', label: 'a <small>(noise amount)</small>', kind: 'slider', min: 0, max: 20, step: 0.1, digits: 1 },
      { path: 'solid.pattern.frequency', label: 'stripe frequency', kind: 'slider', min: 0.5, max: 12, step: 0.1, digits: 1 },
      { path: 'solid.pattern.octaves', label: 'noise octaves', kind: 'slider', min: 1, max: 8, step: 1, digits: 0 },
      { path: 'z', label: 'z of the slice', kind: 'slider', min: -2, max: 2, step: 0.02 },
      { path: 'solid.seed', label: 'noise seed', kind: 'slider', min: 0, max: 20, step: 1, digits: 0 },
    ],
    status: (_st, p) => `marble: I = sin(f·x + a·turbulence) with f = ${num(p.solid.pattern.frequency, 1)}, a = ${num(p.solid.pattern.amount, 1)} · slice z = ${num(p.z, 2)} · seed ${p.solid.seed}`,
  },
};
