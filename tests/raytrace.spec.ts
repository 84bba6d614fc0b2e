// The ray-tracing widgets (slides 2, 3, 21 and 36–53): each slide opens its widget in its own
// setting; the rays the tracer reports match closed forms (one primary ray per pixel, none of
// a pass that is off or that no material needs, listed as skipped); frames are progressive; the
// ray tree of a pixel on the mirror has a reflected child and is the one `illum trace` records;
// the depth limit cuts the tree; the diagrams obey the mirror rule and Snell's law; the
// area-light and supersampling curves are measured; a bad link names the field.

import type { Locator, Page } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { test, expect, slides, atSlide, distinctColours, canvasHash } from './fixtures';

const CLI = ['wasm/target/debug/illum', 'wasm/target/release/illum'].find((p) => existsSync(p));
const TRACED = [2, 3, 21, ...Array.from({ length: 18 }, (_, k) => 36 + k)];
const json = async (root: Locator, attr: string) => JSON.parse((await root.getAttribute(attr)) ?? 'null');
const link = (n: number, id: string, s: unknown) => `./#/${n}?${id}=${encodeURIComponent(JSON.stringify(s))}`;
const W = 384;
const H = 288;

/** The setting each slide opens in (the diagram slides open on their own diagram). */
const PRESET_OF: Record<number, string> = {
  2: 'area-light', 3: 'effects', 21: 'aspects', 36: 'overview', 37: 'primary', 38: 'closest', 39: 'recursion', 40: 'overview',
  41: 'overview', 49: 'overview', 50: 'mirror-pixel', 51: 'glass-pixel', 52: 'examples', 53: 'examples',
};
const DIAGRAM_OF: Record<number, string> = { 42: 'diffuse', 43: 'shadow', 44: 'shading', 45: 'reflection', 46: 'reflection_ray', 47: 'transparency', 48: 'transparency_ray' };

test('every ray-tracing slide and the three illumination slides have a ray-tracing widget', () => {
  for (const n of TRACED) {
    const s = slides.find((x) => x.n === n)!;
    expect(s.widgets.some((w) => ['raytrace', 'ray-tree', 'ray-diagram'].includes(w)), `slide ${n}`).toBe(true);
  }
});

for (const n of TRACED) {
  test(`slide ${n}: its widget is ready in the slide's setting with a non-constant picture`, async ({ page, problems }) => {
    const s = slides.find((x) => x.n === n)!;
    await page.goto(`./#/${n}`);
    await atSlide(page, n);
    const id = s.widgets[0];
    const root = page.locator(`[data-widget="${id}"]`);
    await expect(root).toHaveAttribute('data-ready', 'true');
    await expect(root).toHaveAttribute('data-error', '');
    if (PRESET_OF[n]) {
      await expect(root).toHaveAttribute('data-preset', PRESET_OF[n]);
      await expect(root.locator('[data-role=point]')).not.toBeEmpty();
      await expect(root).toHaveAttribute('data-block', '1');
    }
    if (DIAGRAM_OF[n]) expect((await json(root, 'data-diagram')).slide).toBe(DIAGRAM_OF[n]);
    await expect.poll(() => distinctColours(page, `[data-widget="${id}"] canvas[data-role=image]`)).toBeGreaterThan(16);
    expect(problems.list).toEqual([]);
  });
}

test('primary rays only: exactly one ray per pixel, the other passes skipped with 0 rays', async ({ page, problems }) => {
  await page.goto('./#/37');
  const root = page.locator('[data-widget=raytrace]');
  await expect(root).toHaveAttribute('data-block', '1');
  const work = await json(root, 'data-work');
  expect([work.primary, work.shadow, work.reflection, work.refraction]).toEqual([W * H, 0, 0, 0]);
  const passes = (await json(root, 'data-skipped')).map((s: { pass: string }) => s.pass);
  expect(passes).toEqual(expect.arrayContaining(['shadow feelers', 'reflection rays', 'refraction rays']));
  await expect(root.locator('[data-role=status]')).toContainText('refraction rays: skipped, 0 cast');
  // Depth 1: the reflections come on, and the mirror and glass spawn secondary rays.
  await root.locator('input[data-param=max_depth]').fill('1');
  await expect.poll(async () => (await json(root, 'data-work'))?.reflection ?? 0).toBeGreaterThan(0);
  expect(problems.list).toEqual([]);
});

test('a scene with k_t = 0 everywhere skips refraction; a glass ball brings it back', async ({ page, problems }) => {
  await page.goto('./#/3');
  const root = page.locator('[data-widget=raytrace]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await root.locator('select[data-param=material]').selectOption('matte');
  await expect.poll(async () => (await json(root, 'data-state')).material).toBe('matte');
  await expect(root).toHaveAttribute('data-block', '1');
  await expect
    .poll(async () => (await json(root, 'data-skipped')).find((s: { pass: string }) => s.pass === 'refraction rays')?.reason)
    .toBe('k_t = 0 on every surface');
  expect((await json(root, 'data-work')).refraction).toBe(0);
  expect((await json(root, 'data-work')).reflection).toBe(0);
  await root.locator('select[data-param=material]').selectOption('glass');
  await expect.poll(async () => (await json(root, 'data-work')).refraction).toBeGreaterThan(0);
  expect((await json(root, 'data-skipped')).some((s: { pass: string }) => s.pass === 'refraction rays')).toBe(false);
  expect(problems.list).toEqual([]);
});

test('frames are progressive: a coarse frame of 8 × 8 blocks, then the full one', async ({ page }) => {
  await page.goto('./#/36');
  const root = page.locator('[data-widget=raytrace]');
  await expect(root).toHaveAttribute('data-block', '1');
  await root.evaluate((el) => {
    const seen: string[] = ((window as any).blocks = []);
    new MutationObserver(() => seen.push((el as HTMLElement).dataset.block ?? '')).observe(el, { attributes: true, attributeFilter: ['data-block'] });
  });
  const before = await canvasHash(page, '[data-widget=raytrace] canvas[data-role=image]');
  await root.locator('input[data-param=shadows]').uncheck();
  await expect.poll(() => page.evaluate(() => (window as any).blocks.join(','))).toBe('8,1');
  await expect.poll(() => canvasHash(page, '[data-widget=raytrace] canvas[data-role=image]')).not.toBe(before);
  expect((await json(root, 'data-work')).shadow).toBe(0);
});

async function treeOf(root: Locator) {
  await expect.poll(async () => (await json(root, 'data-tree')) !== null).toBe(true);
  return json(root, 'data-tree') as Promise<{ id: number; kind: string; depth: number; material: string | null; children: number[]; stopped: string[] }[]>;
}

test('the ray tree of a pixel on the mirror has a reflected child, as `illum trace` records it', async ({ page, problems }) => {
  await page.goto('./#/50');
  const root = page.locator('[data-widget=ray-tree]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const tree = await treeOf(root);
  expect(tree[0]).toMatchObject({ kind: 'primary', depth: 0, material: 'mirror' });
  const children = tree.filter((n) => tree[0].children.includes(n.id));
  expect(children.map((c) => c.kind)).toContain('reflected');
  // The mirror does not transmit: no transmitted child anywhere below a mirror-only path.
  expect(children.map((c) => c.kind)).not.toContain('transmitted');
  await expect(root.locator('[data-role=tree] [data-kind=reflected]')).not.toHaveCount(0);
  await expect(root.locator('[data-role=side] [data-ray=reflected]')).not.toHaveCount(0);
  if (CLI) {
    const state = await json(root, 'data-state');
    const out = JSON.parse(
      execFileSync(CLI, ['trace', '--name', 'ray-tree', '--params', JSON.stringify({ width: W, height: H, x: state.x, y: state.y }), '--json']).toString(),
    ).trace;
    expect(out.nodes).toBe(tree.length);
    const radiance = await json(root, 'data-radiance');
    radiance.forEach((v: number, k: number) => expect(v).toBeCloseTo(out.tree.radiance[k], 9));
  }
  expect(problems.list).toEqual([]);
});

test('clicking a pixel of the glass sphere gives both children; the depth limit cuts the tree', async ({ page, problems }) => {
  await page.goto('./#/51');
  const root = page.locator('[data-widget=ray-tree]');
  const tree = await treeOf(root);
  expect(tree[0].material).toBe('glass');
  const kinds = tree.filter((n) => tree[0].children.includes(n.id)).map((c) => c.kind).sort();
  expect(kinds).toEqual(['reflected', 'transmitted']);
  // The basic algorithm's steps: a ray, feelers, step 3 and step 4 for the root, sums at the end.
  const steps = await root.locator('[data-role=steps] li').evaluateAll((l) => l.map((x) => (x as HTMLElement).dataset.step));
  expect(steps[0]).toBe('ray');
  expect(steps).toEqual(expect.arrayContaining(['feeler', 'reflection', 'transparency', 'sum']));
  // Step 2 runs once per light at every hit; a light behind the surface needs no feeler and is
  // listed as skipped with 0 cast.
  const hits = tree.filter((n) => n.material !== null).length;
  expect(steps.filter((x) => x === 'feeler').length).toBe(3 * hits);
  const skipped = Number(await root.getAttribute('data-feelers-skipped'));
  expect(skipped).toBeGreaterThan(0);
  await expect(root.locator('[data-role=steps] li[data-skipped=true]')).toHaveCount(skipped);
  await expect(root.locator('[data-role=steps] li[data-skipped=true]').first()).toContainText('skipped, 0 cast');
  await root.locator('input[data-param=max_depth]').fill('1');
  await expect.poll(async () => Math.max(...(await json(root, 'data-tree')).map((n: { depth: number }) => n.depth))).toBe(1);
  const cut = await json(root, 'data-tree');
  expect(cut.some((n: { stopped: string[] }) => n.stopped.some((s) => /depth/.test(s)))).toBe(true);
  // A click elsewhere picks another pixel.
  const img = root.locator('canvas[data-role=image]');
  const box = (await img.boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.75, box.y + box.height * 0.2);
  // The click lands within a pixel of three quarters across (the deck scales the widget).
  await expect.poll(async () => Math.abs((await json(root, 'data-pixel'))[0] - 0.75 * W)).toBeLessThanOrEqual(1);
  expect(problems.list).toEqual([]);
});

async function diagram(page: Page, n: number, s?: unknown) {
  await page.goto(s ? link(n, 'ray-diagram', s) : `./#/${n}`);
  const root = page.locator('[data-widget=ray-diagram]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  return { root, d: await json(root, 'data-diagram') };
}

test('reflection ray: the angles to N are equal and R = (2 N·V) N − V', async ({ page, problems }) => {
  const { d } = await diagram(page, 46);
  const h = d.first;
  expect(h.theta_i).toBeCloseTo(h.theta_reflect, 9);
  const nv = h.n[0] * h.v[0] + h.n[1] * h.v[1];
  expect(h.r[0]).toBeCloseTo(2 * nv * h.n[0] - h.v[0], 9);
  expect(h.r[1]).toBeCloseTo(2 * nv * h.n[1] - h.v[1], 9);
  expect(problems.list).toEqual([]);
});

test('transparency ray: Snell’s law at the first hit, and T from the slide’s formula', async ({ page, problems }) => {
  const { d } = await diagram(page, 48);
  const h = d.first;
  const [ei, er] = h.eta;
  const rad = Math.PI / 180;
  expect(ei * Math.sin(h.theta_i * rad)).toBeCloseTo(er * Math.sin(h.theta_t * rad), 9);
  const ci = h.n[0] * h.v[0] + h.n[1] * h.v[1];
  const q = ei / er;
  const cr = Math.sqrt(1 - q * q * (1 - ci * ci));
  expect(h.t[0]).toBeCloseTo(-q * h.v[0] - (cr - q * ci) * h.n[0], 9);
  expect(h.t[1]).toBeCloseTo(-q * h.v[1] - (cr - q * ci) * h.n[1], 9);
  expect(problems.list).toEqual([]);
});

test('shadow feeler: the slide’s light behind the opaque ball is blocked; above the hit it counts', async ({ page, problems }) => {
  // The slide's own setting: the feeler from the floor runs through the ball for 0 < s < 1.
  const { root, d } = await diagram(page, 43);
  expect(d.first.visible).toBe(false);
  expect(d.first.diffuse).toBe(0);
  await expect(root.locator('[data-role=numbers]')).toContainText('no: blocked for s in');
  // Straight above the hit point nothing is in the way: N·L = 1 and the diffuse term is k_d.
  const free = await diagram(page, 43, { slide: 'shadow', light: [-2.6, 4.0] });
  expect(free.d.first.visible).toBe(true);
  expect(free.d.first.n_dot_l).toBeCloseTo(1, 9);
  expect(free.d.first.diffuse).toBeGreaterThan(0);
  expect(problems.list).toEqual([]);
});

test('area light: the stratified and random curves are measured, the current samples ringed', async ({ page, problems }) => {
  await page.goto('./#/2');
  const root = page.locator('[data-widget=raytrace]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect
    .poll(async () => (await json(root, 'data-curves'))?.map((c: { name: string; points: number }) => `${c.name}:${c.points}`), { timeout: 45_000 })
    .toEqual(['area-light-stratified:8', 'area-light-random:8']);
  await expect(root.locator('[data-role=plot-caption]')).toContainText('now area-light-stratified at 36');
  // A hard light: the feelers of the area light are gone, one per hit for the point light.
  await root.locator('select[data-param=light]').selectOption('1');
  await expect.poll(async () => (await json(root, 'data-state')).light).toBe(1);
  await expect(root).toHaveAttribute('data-block', '1');
  const work = await json(root, 'data-work');
  expect(work.feelers_saved).toBe(0);
  expect(work.shadow).toBeLessThanOrEqual(work.primary);
  expect(problems.list).toEqual([]);
});

test('a link restores the ray tracer; a bad field is named and keeps the slide’s value', async ({ page, problems }) => {
  await page.goto(link(39, 'raytrace', { max_depth: 1, shadows: false }));
  const root = page.locator('[data-widget=raytrace]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  expect(await json(root, 'data-state')).toMatchObject({ max_depth: 1, shadows: false });
  await expect(root.locator('input[data-param=max_depth]')).toHaveValue('1');
  await page.goto(link(37, 'raytrace', { max_depth: 99, scene: 'teapot' }));
  await expect(page.locator('[data-widget=raytrace]')).toHaveAttribute('data-ready', 'true');
  await expect(page.locator('[data-widget=raytrace] [data-role=notice]')).toContainText('max_depth must be');
  await expect(page.locator('[data-widget=raytrace] [data-role=notice]')).toContainText('scene must be one of');
  expect((await json(page.locator('[data-widget=raytrace]'), 'data-state')).max_depth).toBe(0);
  expect(problems.list).toEqual([]);
});
