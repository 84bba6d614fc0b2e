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
  await page.goto('./#/60');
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

/** The setting each slide opens its widget in (slide 54 has a widget of its own: none). */
const PRESET_OF: Record<number, string> = {
  55: 'csg', 56: 'quadric', 62: 'patches', 57: 'quadratic', 58: 'far', 59: 'bounding-sphere', 60: 'front-faces', 61: 'inside-outside',
};
const state = async (root: Locator) => JSON.parse((await root.getAttribute('data-state')) ?? 'null');
const link = (n: number, id: string, s: unknown) => `./#/${n}?${id}=${encodeURIComponent(JSON.stringify(s))}`;

test('slides 55–62 each open their widget in the slide’s setting', async ({ page, problems }) => {
  test.setTimeout(180_000);
  const expected: Record<string, Record<string, unknown>> = {
    csg: { surface: 'dice' }, quadric: { surface: 'ellipsoid' }, patches: { surface: 'teapot' }, quadratic: { distance: 100 }, far: { distance: 10000 },
    'bounding-sphere': { bounding_sphere: true, front_faces: false }, 'front-faces': { bounding_sphere: true, front_faces: true },
    'inside-outside': { point: [-1.5, 0.05], leak_mesh: 'cube', leak_precision: 'f32' },
  };
  for (const [n, key] of Object.entries(PRESET_OF)) {
    await page.goto(`./#/${n}`);
    await atSlide(page, Number(n));
    const root = page.locator(`[data-widget="${WIDGET_OF[Number(n)]}"]`);
    await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
    await expect(root).toHaveAttribute('data-preset', key);
    await expect(root.locator('select[data-param=preset]')).toHaveValue(key);
    await expect(root.locator('[data-role=point]')).not.toBeEmpty();
    const s = await state(root);
    for (const [k, v] of Object.entries(expected[key])) expect(s[k], `slide ${n}: ${k}`).toEqual(v);
  }
  expect(problems.list).toEqual([]);
});

test('a deep link wins over the slide’s setting and restores the extras’ settings', async ({ page, problems }) => {
  // Slide 58 opens far away; a link asks for 1,000 radii.
  await page.goto(link(58, 'sphere-precision', { distance: 1000 }));
  let root = page.locator('[data-widget="sphere-precision"]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  expect((await state(root)).distance).toBe(1000);
  await expect(root).toHaveAttribute('data-preset', '');
  await expect(root.locator('select[data-param=distance]')).toHaveValue('1000');
  // Slide 61: the tested point, the rule, the step and the leak test all come from the link.
  const good = { point: [2, 0.5], rule: 'non_zero', step: 3, leak_mesh: 'tetrahedron', leak_precision: 'f64', front_faces: false };
  await page.goto(link(61, 'ray-polyhedron', good));
  root = page.locator('[data-widget="ray-polyhedron"]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(root).toHaveAttribute('data-leaks', /watertight/);
  const s = await state(root);
  for (const [k, v] of Object.entries(good)) expect(s[k], k).toEqual(v);
  expect(await json(root, 'data-point')).toEqual([2, 0.5]);
  await expect(root.locator('input[data-param=point-x]')).toHaveValue('2');
  await expect(root.locator('select[data-param=rule]')).toHaveValue('non_zero');
  await expect(root.locator('select[data-param=mesh]')).toHaveValue('tetrahedron');
  await expect(root.locator('select[data-param=precision]')).toHaveValue('f64');
  await expect(root.locator('input[data-param=front_faces]')).not.toBeChecked();
  await expect(root).toHaveAttribute('data-step', '3');
  expect((await json(root, 'data-leaks')).triangles).toBe(4);
  // A bad field is named and keeps the slide's value.
  await page.goto(link(61, 'ray-polyhedron', { point: [1, 'x'], leak_mesh: 'torus' }));
  await expect(root.locator('[data-role=notice]')).toContainText('point');
  await expect(root.locator('[data-role=notice]')).toContainText('leak_mesh');
  await expect(root).toHaveAttribute('data-ready', 'true');
  expect((await state(root)).point).toEqual([-1.5, 0.05]);
  expect((await state(root)).leak_mesh).toBe('cube');
  expect(problems.list).toEqual([]);
});

/** The even-odd test edge by edge, computed here: for edge i (vertex i to i + 1), whether it
 * straddles the horizontal line through p (half-open: one end strictly above) and whether it
 * crosses it right of p, with the running count. */
function crossingSteps(p: [number, number], poly: [number, number][]) {
  let count = 0;
  return poly.map((a, i) => {
    const b = poly[(i + 1) % poly.length];
    const straddles = a[1] > p[1] !== b[1] > p[1];
    const x = straddles ? a[0] + ((p[1] - a[1]) * (b[0] - a[0])) / (b[1] - a[1]) : NaN;
    const crosses = straddles && x > p[0];
    if (crosses) count++;
    return { edge: i, from: a, to: b, straddles, crosses, crossings: count };
  });
}

test('inside-outside: the core’s step list matches a crossing count made here, edge by edge', async ({ page, problems }) => {
  await page.goto('./#/61');
  const root = page.locator('[data-widget="ray-polyhedron"]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  const polygon = CATALOG.traces.find((t) => t.name === 'inside-outside')!.defaults.polygon as [number, number][];
  for (const p of [[-1.5, 0.05], [0.3, 0.2], [2.8, 1.5], [1.5, -0.5]] as [number, number][]) {
    await root.locator('input[data-param=point-x]').fill(String(p[0]));
    await root.locator('input[data-param=point-y]').fill(String(p[1]));
    await expect.poll(async () => json(root, 'data-point')).toEqual(p);
    const mine = crossingSteps(p, polygon);
    expect(await json(root, 'data-io-steps')).toEqual(mine);
    const rows = root.locator('[data-role=io-steps] tbody tr');
    await expect(rows).toHaveCount(polygon.length);
    for (let i = 0; i < polygon.length; i++) {
      await expect(rows.nth(i).locator('td').last()).toHaveText(String(mine[i].crossings));
      await expect(rows.nth(i)).toHaveAttribute('data-crosses', String(mine[i].crosses));
    }
    await expect(root).toHaveAttribute('data-inside', String(mine[mine.length - 1].crossings % 2 === 1));
  }
  // The stepper walks the edges; each step is in the state.
  await root.locator('.stepper button[data-role=first]').click();
  await expect(root).toHaveAttribute('data-step', '0');
  await root.locator('.stepper button[data-role=forward]').click();
  await root.locator('.stepper button[data-role=forward]').click();
  await expect(root).toHaveAttribute('data-step', '2');
  expect((await state(root)).step).toBe(2);
  await expect(root.locator('[data-role=io-steps] tbody tr').nth(2)).toHaveAttribute('data-current', '');
  await expect(root.locator('[data-role=step-label]')).toContainText('edge 2');
  expect(problems.list).toEqual([]);
});

test('global illumination is progressive: coarse previews come before the full frame', async ({ page, problems }) => {
  await page.goto('./#/54');
  const root = page.locator('[data-widget="global-illumination"]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.evaluate(() => {
    const el = document.querySelector('[data-widget="global-illumination"]') as HTMLElement;
    const seen: string[] = [];
    (window as unknown as { stages: string[] }).stages = seen;
    new MutationObserver(() => seen.push(el.dataset.stage ?? '')).observe(el, { attributes: true, attributeFilter: ['data-stage'] });
  });
  await root.locator('select[data-param=paths]').selectOption('64');
  const stages = () => page.evaluate(() => (window as unknown as { stages: string[] }).stages);
  await expect.poll(stages, { timeout: 60_000 }).toContain('3/3');
  expect((await stages()).slice(0, 3)).toEqual(['1/3', '2/3', '3/3']);
  expect((await json(root, 'data-work')).paths).toBe(64 * 160 * 120);
  expect(problems.list).toEqual([]);
});

test('the setting menu opens another slide’s example and puts the extras’ controls back', async ({ page, problems }) => {
  await page.goto('./#/61');
  const root = page.locator('[data-widget="ray-polyhedron"]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(root).toHaveAttribute('data-preset', 'inside-outside');
  await root.locator('select[data-param=preset]').selectOption('bounding-sphere');
  await expect(root).toHaveAttribute('data-preset', 'bounding-sphere');
  await expect(root.locator('input[data-param=front_faces]')).not.toBeChecked();
  const start = CATALOG.traces.find((t) => t.name === 'inside-outside')!.defaults.point as [number, number];
  await expect.poll(async () => json(root, 'data-point')).toEqual(start);
  await expect(root.locator('input[data-param=point-x]')).toHaveValue(String(start[0]));
  await expect(root.locator('select[data-param=mesh]')).toHaveValue('icosphere');
  // Moving the point is a setting of one's own; stepping through the edges is not.
  await root.locator('.stepper button[data-role=forward]').click();
  await expect(root).toHaveAttribute('data-preset', 'bounding-sphere');
  await root.locator('input[data-param=point-x]').fill('1.5');
  await expect(root).toHaveAttribute('data-preset', '');
  await expect(root.locator('select[data-param=preset]')).toHaveValue('');
  expect(problems.list).toEqual([]);
});

test('the path tracer’s and the patch root finder’s error against run time, the setting ringed', async ({ page, problems }) => {
  test.setTimeout(120_000);
  type CurveState = { name: string; marked: number; points: [number, number, number][] };
  const curveOf = async (root: Locator) => (await json(root, 'data-curve')) as CurveState | null;
  // Slide 54: RMSE against paths per pixel; Monte Carlo's error falls like 1/√N, so 64 times the
  // paths (4 → 256) leave well under a third of the error.
  await page.goto('./#/54');
  const gi = page.locator('[data-widget="global-illumination"]');
  await expect(gi).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect.poll(async () => (await curveOf(gi))?.points.length ?? 0, { timeout: 60_000 }).toBe(9);
  let c = (await curveOf(gi))!;
  expect(c.name).toBe('path-samples');
  const err = (k: number) => c.points.find((p) => p[0] === k)![1];
  expect(err(256) / err(4)).toBeLessThan(1 / 3);
  expect(c.points.every(([, e, s]) => Number.isFinite(e) && e > 0 && s >= 0)).toBe(true);
  const paths = Number(await gi.locator('select[data-param=paths]').inputValue());
  expect(c.points[c.marked][0]).toBe(paths);
  await gi.locator('select[data-param=paths]').selectOption('64');
  await expect.poll(async () => (await curveOf(gi))?.points[(await curveOf(gi))!.marked]?.[0]).toBe(64);
  // Slide 62: the teapot's Newton tolerance; a tighter tolerance gives a smaller error in t. The
  // plot is there only while the surface is the teapot.
  await page.goto('./#/62');
  const rs = page.locator('[data-widget="ray-surfaces"]');
  await expect(rs).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect.poll(async () => (await curveOf(rs))?.name ?? '', { timeout: 60_000 }).toBe('patch-tolerance');
  await expect.poll(async () => (await curveOf(rs))!.points.length, { timeout: 30_000 }).toBeGreaterThanOrEqual(8);
  c = (await curveOf(rs))!;
  expect(err(1e-8)).toBeLessThan(err(1e-2));
  const tol = Number(await rs.locator('select[data-param=tolerance]').inputValue());
  expect(c.points[c.marked][0]).toBe(tol);
  await expect(rs.locator('[data-role=curve-box]')).toBeVisible();
  await rs.locator('select[data-param=surface]').selectOption('dice');
  await expect(rs.locator('[data-role=curve-box]')).toBeHidden();
  expect(problems.list).toEqual([]);
});
