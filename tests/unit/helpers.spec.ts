// Unit tests of the front end's pure helpers, run by Playwright without a browser page.

import { test, expect } from '@playwright/test';
import { mergeStats, splitRows } from '../../web/src/engine/bands';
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
  expect(link.problems).toEqual(['play must be true or false']);
  expect(new LinkState([1]).problems).toEqual(['state is not an object']);
});
