// What the texture-mapping slides (103–111) show: detail as facets against one textured polygon;
// the chain (s, t) → (u, v) → (x, y) with a point carried through it (German labels on the
// German slide); texture scanning against inverse scanning with the holes counted; textured
// objects; the quarter cylinder with its formulas evaluated at the probed pixel.

import type { Config, ControlSpec, Params, ProbeView } from './mapping';
import { levels } from './mapping-presets-env';
import { count, num, vec } from './mapping-view';

const mt = (k: string, label: string): ControlSpec => ({ path: `m_t.${k}`, label, kind: 'slider', min: -2, max: 2, step: 0.05 });
const MT = [mt('a_u', 'a<sub>u</sub>'), mt('b_u', 'b<sub>u</sub>'), mt('c_u', 'c<sub>u</sub>'), mt('a_v', 'a<sub>v</sub>'), mt('b_v', 'b<sub>v</sub>'), mt('c_v', 'c<sub>v</sub>')];
const filter = (path: string): ControlSpec => ({
  path,
  label: 'filter',
  kind: 'select',
  options: ['nearest', 'bilinear', 'mipmap', 'sat', 'reference'].map((m) => ({ value: m, text: m === 'sat' ? 'summed-area table' : m === 'reference' ? 'exact average' : m })),
});

// The German slide: every word of the widget in German, the core's phrases looked up (an
// unknown one stays as the core wrote it).
const MT_DE: [string, string][] = [
  ['a_u', 'a<sub>u</sub> <small>(Anteil von s an u)</small>'],
  ['b_u', 'b<sub>u</sub> <small>(Anteil von t an u)</small>'],
  ['c_u', 'c<sub>u</sub> <small>(Verschiebung von u)</small>'],
  ['a_v', 'a<sub>v</sub> <small>(Anteil von s an v)</small>'],
  ['b_v', 'b<sub>v</sub> <small>(Anteil von t an v)</small>'],
  ['c_v', 'c<sub>v</sub> <small>(Verschiebung von v)</small>'],
];
const FILTER_DE: Record<string, string> = { nearest: 'nächster Texel', bilinear: 'bilinear', mipmap: 'Mip-Map (trilinear)', sat: 'Summentabelle (SAT)', reference: 'exakter Mittelwert' };
const PHRASES_DE: Record<string, string> = {
  'second mip level': 'zweite Mip-Stufe',
  'the footprint is at most one texel (magnification)': 'Footprint höchstens ein Texel: Vergrößerung',
  'the footprint is at or beyond the coarsest level': 'Footprint so groß wie die gröbste Stufe oder größer',
  "the footprint matches the level's texel size exactly": 'Footprint genau so groß wie ein Texel der Stufe',
  'interpolating a table corner': 'Interpolation einer Tabellenecke',
  'the corner lies on the texel grid': 'die Ecke liegt auf dem Texelraster',
  'revisiting texels of repeated periods': 'wiederholte Perioden erneut lesen',
  "the box is wider than the texture: each texel's weight is its whole coverage": 'das Rechteck ist breiter als die Textur: jedes Texel zählt mit seiner ganzen Überdeckung',
  'clipping a texel cell against the footprint': 'Clipping einer Texelzelle am Footprint',
  'the cell lies wholly inside the parallelogram': 'die Zelle liegt ganz im Parallelogramm',
  'the ray misses the surface': 'der Strahl verfehlt die Fläche',
  'M_T maps the texel off the surface': 'M_T bildet das Texel neben die Fläche ab',
  'the point is behind the eye': 'der Punkt liegt hinter dem Auge',
};
const de = (phrase: string) => PHRASES_DE[phrase] ?? phrase;
const countDe = (n: number) => n.toLocaleString('de-DE');
const MT_GERMAN: ControlSpec[] = MT_DE.map(([k, label]) => ({ ...mt(k, label), aria: `M_T-Koeffizient ${k.replace('_', ' ')}` }));
const FILTER_GERMAN: ControlSpec = {
  ...filter('filter'),
  label: 'Filter',
  aria: 'Texturfilter',
  options: Object.entries(FILTER_DE).map(([value, text]) => ({ value, text })),
};

const SPACES = ['texture', 'surface', 'screen'] as const;
const ENGLISH = ['texture space', 'object space', 'image space'];
const GERMAN = ['Textur-Raum', 'Objekt-Raum', 'Bild-Raum'];


function chainView(a: Params, words: string[]): ProbeView {
  const rows: [string, string, number?][] = [
    [`${words[0]} (s, t)`, vec(a.texture)],
    [`${words[1]} (u, v)`, vec(a.surface)],
    ['P (x, y, z)', vec(a.point)],
    [`${words[2]} (x, y)`, vec(a.screen, 1)],
  ];
  const miss = a.steps.find((s: Params) => s.kind === 'miss');
  if (miss) rows.push(['', words === GERMAN ? de(miss.reason) : miss.reason]);
  const marks = (a.marks as ([number, number] | null)[]).flatMap((m, k) => (m ? [{ on: k, points: [m], colour: '#ff5fa2' }] : []));
  if (a.footprint) marks.push({ on: 0, points: a.footprint, colour: '#7bd88f' });
  return { rows, marks };
}

function chain(words: string[], controls: ControlSpec[], from: 0 | 2 = 0): Config {
  const german = words === GERMAN;
  return {
    entry: 'texture-chain',
    captions: [`${words[0]} (s, t)`, `${words[1]} (u, v)`, `${words[2]} (x, y)`],
    size: [192, 192],
    controls,
    status: (st) =>
      (german
        ? `det M_T ${num(st.determinant)} · ${countDe(st.inverse.rays)} Strahlen für ${countDe(st.inverse.covered)} bedeckte Pixel · ${countDe(st.inverse.filter.texel_reads)} gelesene Texel`
        : `det M_T ${num(st.determinant)} · ${count(st.inverse.rays)} rays for ${count(st.inverse.covered)} covered pixels · ${count(st.inverse.filter.texel_reads)} texel reads`) +
      (!st.inverse.filter.skipped.length
        ? ''
        : german
          ? ` · ausgelassen: ${st.inverse.filter.skipped.map((s: Params) => `${de(s.work)} ×${countDe(s.count)} (${de(s.reason)})`).join(', ')}`
          : ` · skipped: ${st.inverse.filter.skipped.map((s: Params) => `${s.work} ×${count(s.count)} (${s.reason})`).join(', ')}`),
    ...(german
      ? {
          words: {
            probeHint: 'klicken oder ziehen, um ein Pixel abzufragen, oder die Sonde mit den Pfeiltasten bewegen',
            frame: 'Bild',
            core: 'Kern',
            chrome: { lang: 'de', cancel: 'abbrechen', cancelAria: 'die Berechnung abbrechen', exportTitle: 'das Bild als PNG speichern', exportAria: 'das Bild des Widgets als PNG-Datei speichern' },
          },
        }
      : {}),
    probe: {
      trace: 'texture-chain-probe',
      // The first picture listed is the one probed at the start.
      on: from === 2 ? [2, 0, 1] : [0, 1, 2],
      start: from === 2 ? [0.55, 0.62] : [0.5, 0.6],
      params: (p, x, y, w, h, k) => ({ chain: p, width: w, height: h, space: SPACES[k], point: [x / w, y / h] }),
      show: (a) => chainView(a, words),
    },
  };
}


export const TEXTURE_PRESETS: Record<string, Config> = {
  'surface-detail': {
    entry: 'surface-detail',
    // The textured polygon comes first in the page, the facets are shown first (left).
    captions: ['one polygon with a texture', 'facets (one colour each)'],
    pictures: [1, 0],
    order: [1, 0],
    size: [224, 224],
    controls: [
      { path: 'checks', label: 'checks per side', kind: 'slider', min: 1, max: 64, step: 1, digits: 0 },
      { path: 'tilt_deg', label: 'tilt <small>(°)</small>', kind: 'slider', min: 0, max: 80, step: 1, digits: 0 },
      { path: 'light.azimuth_deg', label: 'light azimuth <small>(°)</small>', kind: 'slider', min: -180, max: 180, step: 1, digits: 0 },
    ],
    status: (st) =>
      `facets: ${count(st.facets.triangles)} triangles, ${count(st.facets.vertices)} vertices, ${num(st.facets.ms, 2)} ms · ` +
      `texture: ${count(st.texture.triangles)} triangles, ${count(st.texture.work.texture_samples)} texture samples, ${num(st.texture.ms, 2)} ms`,
  },
  'texture-principle': chain(ENGLISH, [filter('filter'), MT[0], MT[4]]),
  'texture-dt': chain(GERMAN, [FILTER_GERMAN, ...MT_GERMAN]),
  'texture-inverse': chain(ENGLISH, [filter('filter'), MT[0], MT[4]], 2),
  'texture-scan': {
    entry: 'texture-scan',
    captions: ['inverse scanning (x, y) → (s, t)', 'texture scanning (s, t) → (x, y)'],
    pictures: [1, 0],
    order: [1, 0],
    size: [224, 224],
    controls: [{ path: 'texels', label: 'texels per side', kind: 'slider', min: 8, max: 512, step: 8, digits: 0 }, filter('filter'), MT[0], MT[4]],
    status: (st) => {
      const f = st.forward;
      return (
        `forward: ${count(f.splatted)} texels splatted, ${count(f.holes)} holes in ${count(f.pixels_covered)} covered pixels, ` +
        `${count(f.overdraw)} overdrawn, ${num(st.forward_ms, 2)} ms · inverse: ${count(st.inverse.covered)} pixels, ${num(st.inverse_ms, 2)} ms`
      );
    },
  },
  'texture-samples': {
    entry: 'texture-samples',
    captions: ['texture-mapped object'],
    size: [256, 256],
    controls: [
      {
        path: 'material.texture.image',
        label: 'texture',
        kind: 'select',
        options: ['bricks', 'checker', 'text', 'grid', 'spots', 'noise'].map((v) => ({ value: v, text: v })),
        values: { bricks: { type: 'bricks' }, checker: { type: 'checker' }, text: { type: 'text' }, grid: { type: 'grid' }, spots: { type: 'spots' }, noise: { type: 'noise' } },
      },
      { path: 'object', label: 'object', kind: 'select', options: ['teapot', 'sphere', 'cylinder', 'cube', 'plane'].map((v) => ({ value: v, text: v })) },
      filter('material.texture.filter'),
      { path: 'material.texture.m_t.a_u', label: 'a<sub>u</sub> <small>(repeats)</small>', kind: 'slider', min: 0.1, max: 4, step: 0.05 },
      { path: 'material.texture.m_t.b_v', label: 'b<sub>v</sub>', kind: 'slider', min: 0.1, max: 4, step: 0.05 },
      { path: 'orbit.azimuth_deg', label: 'view azimuth <small>(°)</small>', kind: 'slider', min: -180, max: 180, step: 1, digits: 0 },
    ],
    status: (st) => `${count(st.triangles)} triangles · ${count(st.work.texture_samples)} texture samples · ${count(st.work.texel_reads)} texel reads · ${levels(st.work.mip_level_reads)}`,
  },
  'texture-cylinder': {
    entry: 'texture-cylinder',
    captions: ['quarter cylinder (drag to probe)', 'texture (s, t)'],
    size: [224, 224],
    controls: [
      { path: 'radius', label: 'radius r', kind: 'slider', min: 0.2, max: 2, step: 0.05 },
      { path: 'height', label: 'height h', kind: 'slider', min: 0.2, max: 3, step: 0.05 },
      filter('filter'),
    ],
    status: () => 'inverse scanning: pixel → (x, y, z) → (u, v) → (s, t)',
    probe: {
      trace: 'cylinder-probe',
      on: [0],
      start: [0.5, 0.5],
      params: (p, x, y, w, h) => ({ cylinder: p, width: w, height: h, x, y }),
      show: (a) => ({
        rows: a.hit
          ? [
              ['(x, y, z)', vec(a.point)],
              ['u = θ = atan2(y, x)', num(a.u, 5), a.u],
              ['u = cos⁻¹(x / r)', num(a.u_acos, 5), a.u_acos],
              ['v = z', num(a.v, 4), a.v],
              ['s = 2u / π', num(a.s, 4), a.s],
              ['t = v / h', num(a.t, 4), a.t],
              ['round trip |P − P(s, t)|', a.round_trip === null ? '–' : a.round_trip.toExponential(1), a.round_trip],
            ]
          : [['pixel', 'misses the quarter cylinder']],
        marks: a.hit ? [{ on: 1, points: [[a.s, a.t]], colour: '#ff5fa2' }] : [],
      }),
    },
  },
};
