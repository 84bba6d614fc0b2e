// What the environment-mapping slides (97–102) show: the envmap scene beside its map, the
// probe's R = 2(N·V)N − V and where it (and the pixel's reflected area) lands on the map, the
// prefiltered map with its error against run time; on the overview slide, the three mappings
// switched on and off on one object.

import * as catalog from '../engine/catalog';
import type { Config, ControlSpec, Params } from './mapping';
import { count, num, vec } from './mapping-view';

const ENV = catalog.defaults<Params>(catalog.scene('envmap')).material;
const TEXTURED = catalog.defaults<Params>(catalog.scene('texture-samples')).material.texture;
const BUMP = catalog.defaults<Params>(catalog.scene('bump-sphere')).material.bump;
const MAP: [number, number] = [256, 192];

const objects = (list: string[]): ControlSpec => ({
  path: 'object',
  label: 'object',
  kind: 'select',
  options: list.map((o) => ({ value: o, text: o })),
});
const orbit: ControlSpec = { path: 'orbit.azimuth_deg', label: 'view azimuth <small>(°)</small>', kind: 'slider', min: -180, max: 180, step: 1, digits: 0 };
const mapKind: ControlSpec = {
  path: 'material.environment.map',
  label: 'map',
  kind: 'select',
  options: [
    { value: 'cube', text: 'cube map' },
    { value: 'sphere', text: 'sphere map' },
    { value: 'latlong', text: 'latitude–longitude' },
  ],
};
const source: ControlSpec = {
  path: 'material.environment.source',
  label: 'surroundings',
  kind: 'select',
  options: [
    { value: 'sky', text: 'sky with sun' },
    { value: 'room', text: 'room with window' },
  ],
  values: { sky: ENV.environment.source, room: { type: 'room' } },
};
const upload: ControlSpec = { path: 'material.environment.source', label: 'your own surroundings <small>(PNG, JPEG or HDR, lat–long)</small>', kind: 'upload' };
const blur: ControlSpec = { path: 'material.environment.blur', label: 'blur <small>(map level)</small>', kind: 'slider', min: 0, max: 6, step: 0.5, digits: 1 };

/** Levels of the map never read, from the per-level counts of the frame's work. */
export function levels(reads: number[]): string {
  const used = reads.filter((n) => n > 0).length;
  return used ? `mip levels read ${used}, never sampled ${reads.length - used}` : 'no mip level read';
}

const envStatus = (st: Params) =>
  `${count(st.triangles)} triangles · ${count(st.work.environment_lookups)} environment lookups · ` +
  `${count(st.work.background_lookups)} background lookups` +
  (st.skipped.length ? ` · skipped: ${st.skipped.map((s: Params) => s.pass).join(', ')}` : '');

function envmap(start: (p: Params) => void, controls: ControlSpec[], plot = false): Config {
  return {
    entry: 'envmap',
    captions: ['reflective object (drag to probe)', 'environment map, unfolded'],
    size: [256, 256],
    start,
    controls,
    status: envStatus,
    extra: { entry: 'envmap-image', params: (p) => ({ environment: p.material.environment }), size: MAP },
    probe: {
      trace: 'envmap-probe',
      on: [0],
      start: [0.42, 0.45],
      params: (p, x, y, w, h) => ({ scene: p, width: w, height: h, x, y, map_width: MAP[0], map_height: MAP[1] }),
      show: (a) => ({
        rows: a.hit
          ? [
              ['N', vec(a.normal)],
              ['V', vec(a.view)],
              ['N·V', num(a.n_dot_v), a.n_dot_v],
              ['R = 2(N·V)N − V', vec(a.reflect)],
              ['R on the map', vec(a.map, 1)],
            ]
          : [['pixel', 'shows the background: the view ray itself reads the map'], ['ray on the map', vec(a.background, 1)]],
        marks: [
          ...(a.map ? [{ on: 1, points: [[a.map[0] / MAP[0], a.map[1] / MAP[1]]] as [number, number][], colour: '#ff5fa2', label: 'R' }] : []),
          ...(a.area ? [{ on: 1, points: a.area.map(([x, y]: number[]) => [x / MAP[0], y / MAP[1]]), colour: '#7bd88f' }] : []),
          ...(a.background ? [{ on: 1, points: [[a.background[0] / MAP[0], a.background[1] / MAP[1]]] as [number, number][], colour: '#ff5fa2' }] : []),
        ],
      }),
    },
    plot: plot
      ? {
          experiments: [
            { name: 'envmap-prefilter-box', label: 'box levels', colour: '#e0a526', marked: true },
            { name: 'envmap-prefilter-cosine', label: 'cosine lobe', colour: '#7bd88f' },
          ],
          params: {},
          mark: (p) => p.material.environment.blur,
          x: 'ms',
          y: 'RMSE',
        }
      : undefined,
  };
}

export const ENV_PRESETS: Record<string, Config> = {
  'surface-methods': {
    entry: 'mapping-scene',
    captions: ['one object, three mappings'],
    size: [256, 256],
    start: (p) => {
      p.material.texture = structuredClone(TEXTURED);
      p.material.kr = 0.35;
    },
    controls: [
      { path: 'material.environment', label: 'environment mapping', kind: 'toggle', on: ENV.environment, off: null },
      { path: 'material.texture', label: 'texture mapping', kind: 'toggle', on: TEXTURED, off: null },
      { path: 'material.bump', label: 'bump mapping', kind: 'toggle', on: BUMP, off: null },
      objects(['teapot', 'sphere', 'cylinder', 'cube']),
      orbit,
    ],
    status: (st) => {
      const w = st.work;
      return `${count(st.triangles)} triangles · texture samples ${count(w.texture_samples)} · bump lookups ${count(w.bump_lookups)} · environment lookups ${count(w.environment_lookups)}`;
    },
  },
  'envmap-principle': envmap(() => {}, [objects(['teapot', 'sphere', 'cylinder', 'cube']), mapKind, source, orbit]),
  // Averaging an area reads the cube map's prefiltered levels: no other map kind offered here.
  'envmap-calculation': envmap((p) => (p.material.environment.area = true), [
    { path: 'material.environment.area', label: 'average the reflected pixel area', kind: 'toggle' },
    objects(['sphere', 'teapot', 'cylinder', 'cube']),
    orbit,
  ]),
  'envmap-example': envmap((p) => (p.object = 'sphere'), [source, upload, objects(['sphere', 'teapot', 'cylinder', 'cube']), mapKind, orbit, { path: 'background', label: 'show the surroundings', kind: 'toggle' }]),
  'envmap-filtering': envmap((p) => (p.material.environment.blur = 3), [blur, { path: 'material.environment.area', label: 'average the reflected pixel area', kind: 'toggle' }, objects(['teapot', 'sphere']), orbit], true),
  'envmap-example-room': envmap(
    (p) => {
      p.object = 'cube';
      p.material.environment.source = { type: 'room' };
    },
    [source, objects(['cube', 'sphere', 'teapot', 'cylinder']), orbit, blur],
  ),
};
