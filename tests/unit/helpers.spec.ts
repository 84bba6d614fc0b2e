// Unit tests of the front end's pure helpers, run by Playwright without a browser page.

import { test, expect } from '@playwright/test';
import { balancedRows, learnRows, mergeStats, splitRows } from '../../web/src/engine/bands';
import type { Band } from '../../web/src/engine/protocol';
import { align } from '../../web/src/ui/plot-data';
import { formatHash, parseHash } from '../../web/src/deck/url';
import { LinkState } from '../../web/src/ui/link-state';

test('bands cover the rows exactly once, as equal as can be', () => {
  for (const [h, n] of [[512, 2], [37, 4], [5, 8], [1, 3], [100, 1]]) {
    const b = splitRows(h, n);
    expect(b.length).toBe(Math.min(n, h));
    expect(b[0][0]).toBe(0);
    expect(b[b.length - 1][1]).toBe(h);
    for (let k = 1; k < b.length; k++) expect(b[k][0]).toBe(b[k - 1][1]);
    const sizes = b.map(([s, e]) => e - s);
    expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
    expect(sizes.every((s) => s > 0)).toBe(true);
  }
  expect(splitRows(10, 0)).toEqual([[0, 10]]);
});

test('balanced bands cut the learnt work into equal parts and cover the rows once', () => {
  // Work only in the middle rows (a teapot): 4 equal bands measured, the outer ones took nothing.
  const last = [
    { band: [0, 128] as Band, ms: 0 },
    { band: [128, 256] as Band, ms: 4 },
    { band: [256, 384] as Band, ms: 1 },
    { band: [384, 512] as Band, ms: 0 },
  ];
  const work = learnRows(512, undefined, last);
  // The work per row: 4/128 in rows 128–255, 1/128 in rows 256–383, plus the 2 % floor. The cut
  // for 2 bands is where the cumulative work reaches half of the total, worked out by hand:
  // total = 5 + 0.1 = 5.1; half = 2.55 = 128·f + (y − 128)·(4/128 + f), f = 0.1/512.
  const f = 0.1 / 512;
  const y = 128 + (2.55 - 128 * f) / (4 / 128 + f);
  const two = balancedRows(512, 2, work);
  expect(two[0][0]).toBe(0);
  expect(two[1][1]).toBe(512);
  expect(two[0][1]).toBe(two[1][0]);
  expect(Math.abs(two[0][1] - Math.ceil(y))).toBeLessThanOrEqual(1);
  for (const n of [1, 3, 4, 7]) {
    const b = balancedRows(512, n, work);
    expect(b.length).toBe(n);
    expect(b[0][0]).toBe(0);
    expect(b[n - 1][1]).toBe(512);
    for (let k = 1; k < n; k++) expect(b[k][0]).toBe(b[k - 1][1]);
    expect(b.every(([s, e]) => e > s)).toBe(true);
  }
  // All the work in one row still leaves every band a row.
  const spike = balancedRows(10, 4, learnRows(10, undefined, [{ band: [3, 4], ms: 100 }]));
  expect(spike.map(([s, e]) => e - s).every((r) => r >= 1)).toBe(true);
  expect(spike[3][1]).toBe(10);
  // Nothing usable: equal bands.
  expect(balancedRows(512, 2, undefined)).toEqual(splitRows(512, 2));
  expect(balancedRows(512, 2, learnRows(512, undefined, [{ band: [0, 512], ms: 0 }]))).toEqual(splitRows(512, 2));
  expect(balancedRows(512, 2, learnRows(512, undefined, [{ band: [0, 512], ms: NaN }]))).toEqual(splitRows(512, 2));
  expect(balancedRows(3, 8, work.subarray(0, 3))).toEqual([[0, 1], [1, 2], [2, 3]]);
});

test('learning from successive frames balances the bands of a frame whose true work is known', () => {
  // A made-up truth: 1 per row everywhere and 40 per row in rows 300–339. Each "frame" measures
  // the truth summed over the bands the learnt work gave; after a few frames the two workers'
  // bands take the same time within 5 %, which equal bands (halves at row 256) are far from.
  const truth = Float64Array.from({ length: 512 }, (_, y) => (y >= 300 && y < 340 ? 40 : 1));
  const measure = (bands: Band[]) => bands.map((band) => ({ band, ms: truth.slice(band[0], band[1]).reduce((a, b) => a + b, 0) }));
  const equal = measure(splitRows(512, 2));
  expect(equal[1].ms / equal[0].ms).toBeGreaterThan(5);
  let work = learnRows(512, undefined, measure(splitRows(512, 4)));
  let times = measure(balancedRows(512, 2, work));
  for (let frame = 0; frame < 8; frame++) {
    work = learnRows(512, work, times);
    times = measure(balancedRows(512, 2, work));
  }
  expect(Math.abs(times[0].ms - times[1].ms) / (times[0].ms + times[1].ms)).toBeLessThan(0.05);
});

test('a band the machine slowed once moves the next cut half the way, in ratio', () => {
  // Uniform work, learnt as 256 per band of 256 rows; then band 0 takes twice as long once. Its
  // rows are scaled by √2, not 2: the cut y halves the estimate where y·√2 = (256·√2 + 256)/2,
  // y = 128·(1 + 1/√2) ≈ 218.5 (the 2 % floor moves it by under a row). Scaled in full, y·2 =
  // (512 + 256)/2 gives 192, and in the next frame the other band has 320 rows: 1.25 times the
  // balanced time, against 293.5/256 ≈ 1.15.
  const rows = (n: number) => Float64Array.from({ length: n }, () => 1);
  const work = learnRows(512, rows(512), [
    { band: [0, 256], ms: 512 },
    { band: [256, 512], ms: 256 },
  ]);
  const [first] = balancedRows(512, 2, work);
  expect(Math.abs(first[1] - 128 * (1 + 1 / Math.SQRT2))).toBeLessThanOrEqual(2);
});

test('band stats: work and cache counts add up, everything else is the first band’s', () => {
  const a = { shading: 'phong', triangles: 10, work: { fragments: 3, depth_rejected: 1 }, cache: { built: 1, reused: 0 }, skipped: [{ pass: 'x', reason: 'y' }] };
  const b = { shading: 'phong', triangles: 10, work: { fragments: 4, depth_rejected: 0 }, cache: { built: 0, reused: 1 }, skipped: [{ pass: 'x', reason: 'y' }] };
  expect(mergeStats([a, b])).toEqual({ ...a, work: { fragments: 7, depth_rejected: 1 }, cache: { built: 1, reused: 1 } });
  expect(mergeStats([a])).toEqual(a);
  expect(mergeStats([{ n: 1 }, { n: 2 }])).toEqual({ n: 1 });
  // Reads per mip level add up level by level (not as text).
  expect(mergeStats([{ work: { levels: [1, 0, 2] } }, { work: { levels: [3, 1, 0] } }])).toEqual({ work: { levels: [4, 1, 2] } });
});

test('plot series with their own x values share one axis', () => {
  const data = align([
    { label: 'a', colour: '', x: [3, 1], y: [30, 10] },
    { label: 'b', colour: '', x: [2, 3, NaN], y: [20, null, 5] },
  ]);
  expect(data).toEqual([[1, 2, 3], [10, null, 30], [null, 20, null]]);
  // On log axes, values ≤ 0 have no place.
  expect(align([{ label: 'a', colour: '', x: [0, 1, 2], y: [1, 0, 4] }], true, true)).toEqual([[1, 2], [null, 4]]);
});

test('hash links round-trip and malformed ones give a message', () => {
  const loc = { n: 25, widgets: { 'lambert-sphere': { kd: 0.4, light: [0, 0, 1] } } };
  expect(parseHash(formatHash(loc))).toEqual(loc);
  expect(parseHash('')).toEqual({ n: 0, widgets: {} });
  expect('error' in parseHash('#/abc')).toBe(true);
  // Not JSON: handed to the widget as text, which rejects it with a message.
  expect(parseHash('#/3?x=%7Bnot')).toEqual({ n: 3, widgets: { x: '{not' } });
});

test('link state keeps good fields and names bad ones', () => {
  const got: Record<string, unknown> = {};
  const link = new LinkState({ step: 3, play: 'yes', mode: 'b', bad: 1 });
  link.integer('step', 0, 10, (v) => (got.step = v));
  link.boolean('play', (v) => (got.play = v));
  link.oneOf('mode', ['a', 'b'] as const, (v) => (got.mode = v));
  link.number('absent', 0, 1, (v) => (got.absent = v));
  expect(got).toEqual({ step: 3, mode: 'b' });
  // A field no reader asked for is named and dropped; so are many, five by name.
  expect(link.problems).toEqual(['play must be true or false', "'bad' is not a field of this widget; dropped"]);
  const many = new LinkState({ a: 1, b: 2, c: 3, d: 4, e: 5, f: 6, g: 7 });
  many.checkedElsewhere(['g']);
  expect(many.problems).toEqual(["'a', 'b', 'c', 'd', 'e' and 1 more are not fields of this widget; dropped"]);
  expect(new LinkState([1]).problems).toEqual(['state is not an object']);
});
