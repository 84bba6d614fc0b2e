// The intersection widgets (slides 54–62): each slide opens its widget, ready with non-constant
// pictures; the inside-outside verdict of the core matches an even-odd crossing count computed
// here; the f32 sphere errors are measured (finite, stable below naive far away); the bounding
// sphere and front-face selection cut the face tests without changing the picture; the
// watertight test does not leak.

import type { Locator } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { test, expect, slides, atSlide, distinctColours, canvasHash } from './fixtures';

const WIDGET_OF: Record<number, string> = {
  54: 'global-illumination', 55: 'ray-surfaces', 56: 'ray-surfaces', 57: 'sphere-precision', 58: 'sphere-precision',
  59: 'ray-polyhedron', 60: 'ray-polyhedron', 61: 'ray-polyhedron', 62: 'ray-surfaces',
};
const CATALOG = JSON.parse(readFileSync('web/src/engine/generated/catalog.json', 'utf8')) as { traces: { name: string; defaults: Record<string, unknown> }[] };
const json = async (root: Locator, attr: string) => JSON.parse((await root.getAttribute(attr)) ?? 'null');

for (const [n, id] of Object.entries(WIDGET_OF)) {
  test(`slide ${n}: ${id} is ready with non-constant pictures`, async ({ page, problems }) => {
    expect(slides.find((s) => s.n === Number(n))!.widgets).toEqual([id]);
    await page.goto(`./#/${n}`);
    await atSlide(page, Number(n));
    const root = page.locator(`[data-widget="${id}"]`);
    await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
    await expect(root).toHaveAttribute('data-error', '');
    await expect.poll(() => distinctColours(page, `[data-widget="${id}"] canvas[data-role=image]`), { timeout: 30_000 }).toBeGreaterThan(4);
    await expect(root.locator('[data-role=status]')).not.toContainText('NaN');
    expect(problems.list).toEqual([]);
  });
}

/** Even-odd rule by a horizontal ray to +x, computed here independently of the core. */
function insideEvenOdd(p: [number, number], poly: [number, number][]): boolean {
  let inside = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i];
    const [xj, yj] = poly[j];
    if (yi > p[1] !== yj > p[1] && p[0] < xj + ((p[1] - yj) * (xi - xj)) / (yi - yj)) inside = !inside;
  }
  return inside;
}

test('inside-outside: the core verdict matches an even-odd count for points inside, in the notch and outside', async ({ page, problems }) => {
  await page.goto('./#/61');
  const root = page.locator('[data-widget="ray-polyhedron"]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  const polygon = CATALOG.traces.find((t) => t.name === 'inside-outside')!.defaults.polygon as [number, number][];
  const x = root.locator('input[data-param=point-x]');
  const y = root.locator('input[data-param=point-y]');
  const seen: boolean[] = [];
  for (const p of [[0.3, 0.2], [-1.5, 0.05], [2, 0.5], [2.8, 1.5]] as [number, number][]) {
    await x.fill(String(p[0]));
    await y.fill(String(p[1]));
    await expect.poll(async () => json(root, 'data-point')).toEqual(p);
    const expected = insideEvenOdd(p, polygon);
    await expect(root).toHaveAttribute('data-inside', String(expected));
    seen.push(expected);
  }
  expect(seen).toContain(true);
  expect(seen).toContain(false);
  await expect(root.locator('[data-role=verdict]')).toContainText('crossings');
  expect(problems.list).toEqual([]);
});

test('sphere precision: every error is finite, the stable root beats the naive one far away', async ({ page, problems }) => {
  await page.goto('./#/58');
  const root = page.locator('[data-widget="sphere-precision"]');
  await expect(root).toHaveAttribute('data-curve', /distance/, { timeout: 60_000 });
  const pts = (await json(root, 'data-curve')) as { distance: number; naive: { rms_relative_error: number }; stable: { rms_relative_error: number } }[];
  expect(pts.length).toBeGreaterThan(3);
  for (const q of pts) for (const e of [q.naive.rms_relative_error, q.stable.rms_relative_error]) expect(Number.isFinite(e) && e >= 0).toBe(true);
  const far = pts[pts.length - 1];
  expect(far.stable.rms_relative_error).toBeLessThan(far.naive.rms_relative_error);
  expect(pts[0].naive.rms_relative_error).toBeLessThan(far.naive.rms_relative_error);
  expect(problems.list).toEqual([]);
});

test('polyhedron: bounding sphere and front faces cut the triangle/plane tests, not the picture; watertight does not leak', async ({ page, problems }) => {
  await page.goto('./#/59');
  const root = page.locator('[data-widget="ray-polyhedron"]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(root).toHaveAttribute('data-leaks', /watertight/);
  const leaks = await json(root, 'data-leaks');
  expect(leaks.watertight).toEqual({ leaks: 0, double_hits: 0 });
  expect(leaks.rays).toBeGreaterThan(0);
  const total = (w: Record<string, number>) => Object.values(w).reduce((a, b) => a + b, 0);
  const image = `[data-widget="ray-polyhedron"] canvas[data-role=image]`;
  const before = await json(root, 'data-work');
  const hash = await canvasHash(page, image);
  await root.locator('input[data-param=bounding_sphere]').uncheck();
  await expect.poll(async () => total(await json(root, 'data-work'))).not.toBe(total(before));
  const noSphere = await json(root, 'data-work');
  await root.locator('input[data-param=front_faces]').uncheck();
  await expect.poll(async () => total(await json(root, 'data-work'))).toBeGreaterThan(total(noSphere));
  expect(await canvasHash(page, image)).toBe(hash);
  expect(problems.list).toEqual([]);
});
