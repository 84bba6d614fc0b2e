// The illumination widgets (slides 0–20): their controls change their pixels, the rows and
// tables show the right number of spheres with the brightness the core measured, pointer drags go
// through the core's queries, links restore the state and a bad one names the field.

import type { Locator, Page } from '@playwright/test';
import { test, expect, canvasHash } from './fixtures';

const state = async (root: Locator) => JSON.parse((await root.getAttribute('data-state')) ?? 'null');
const stats = async (root: Locator) => JSON.parse((await root.getAttribute('data-stats')) ?? 'null');

async function open(page: Page, slide: number, widget: string, link?: unknown): Promise<Locator> {
  const q = link === undefined ? '' : `?${widget}=${encodeURIComponent(JSON.stringify(link))}`;
  await page.goto(`./#/${slide}${q}`);
  const root = page.locator(`[data-widget=${widget}]`);
  await expect(root).toHaveAttribute('data-ready', 'true');
  return root;
}

/** Drags across `el` from fractions (x0, y0) to (x1, y1). */
async function drag(page: Page, el: Locator, from: [number, number], to: [number, number]) {
  const b = (await el.boundingBox())!;
  await page.mouse.move(b.x + b.width * from[0], b.y + b.height * from[1]);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) {
    const t = i / 8;
    await page.mouse.move(b.x + b.width * (from[0] + (to[0] - from[0]) * t), b.y + b.height * (from[1] + (to[1] - from[1]) * t));
  }
  await page.mouse.up();
}

interface Control {
  widget: string;
  slide: number;
  canvas: string;
  change: (root: Locator) => Promise<unknown>;
  changed: (s: any) => boolean;
}

const slider = (root: Locator, param: string, value: string) => root.locator(`input[data-param=${param}]`).first().fill(value);

const controls: Control[] = [
  { widget: 'illumination-teapot', slide: 0, canvas: 'canvas[data-role=image]', change: (r) => r.locator('button[data-param=specular]').click(), changed: (s) => s.specular === false },
  { widget: 'illumination-teapot', slide: 1, canvas: 'canvas[data-role=image]', change: (r) => r.locator('button[data-param=flat]').click(), changed: (s) => s.scene.shading === 'flat' },
  { widget: 'ambient-scene', slide: 5, canvas: 'canvas[data-role=image]', change: (r) => slider(r, 'teapot_ka', '0.2'), changed: (s) => s.teapot_ka === 0.2 },
  { widget: 'incidence', slide: 6, canvas: 'canvas[data-role=patch]', change: (r) => slider(r, 'theta_deg', '70'), changed: (s) => s.theta_deg === 70 },
  { widget: 'diffuse-row', slide: 9, canvas: 'canvas[data-index="0"]', change: (r) => slider(r, 'ia', '0.5'), changed: (s) => s.lighting.ia === 0.5 },
  { widget: 'highlight', slide: 14, canvas: 'canvas[data-index="1"]', change: (r) => slider(r, 'shiny_ns', '1'), changed: (s) => s.shiny_ns === 10 },
  { widget: 'fresnel', slide: 16, canvas: 'canvas[data-index="0"]', change: (r) => r.locator('select[data-param=medium]').selectOption('water'), changed: (s) => s.medium === 'water' },
  { widget: 'phong-blinn', slide: 19, canvas: 'canvas[data-role=blinn]', change: (r) => r.locator('select[data-param=blinn]').selectOption('same'), changed: (s) => s.blinn === 'same' },
  { widget: 'specular-table', slide: 18, canvas: 'canvas[data-index="0"]', change: (r) => slider(r, 'kd', '0.8'), changed: (s) => s.kd === 0.8 },
  { widget: 'build-up', slide: 20, canvas: 'canvas[data-index="2"]', change: (r) => r.locator('button[data-param="0"]').click(), changed: (s) => s.lights[0] === false },
];

for (const c of controls) {
  test(`${c.widget} on slide ${c.slide}: a control changes the state and the pixels`, async ({ page, problems }) => {
    const root = await open(page, c.slide, c.widget);
    const before = await canvasHash(page, `[data-widget=${c.widget}] ${c.canvas}`);
    await c.change(root);
    await expect.poll(async () => c.changed(await state(root))).toBe(true);
    await expect.poll(() => canvasHash(page, `[data-widget=${c.widget}] ${c.canvas}`)).not.toBe(before);
    expect(problems.list).toEqual([]);
  });
}

test('the diffuse row shows six spheres of increasing brightness, black without ambient light', async ({ page, problems }) => {
  const root = await open(page, 9, 'diffuse-row');
  await expect(root.locator('canvas[data-role=sphere]')).toHaveCount(6);
  const means = await root.locator('[data-role=caption]').evaluateAll((els) => els.map((e) => Number((e as HTMLElement).dataset.mean)));
  expect(means).toHaveLength(6);
  for (let k = 1; k < 6; k++) expect(means[k]).toBeGreaterThan(means[k - 1]);
  expect(means[0]).toBe(0);
  // The pixels agree: the k_d = 1 sphere is brighter than the k_d = 0.2 one.
  const sum = (k: number) =>
    root.locator(`canvas[data-index="${k}"]`).evaluate((c: HTMLCanvasElement) => c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data.reduce((a, b) => a + b, 0));
  expect(await sum(5)).toBeGreaterThan(await sum(1));
  expect(problems.list).toEqual([]);
});

test('the specular table is 3 × 5: brighter with k_s down a column, smaller with n_s along a row', async ({ page, problems }) => {
  const root = await open(page, 18, 'specular-table');
  await expect(root.locator('canvas[data-role=sphere]')).toHaveCount(15);
  await expect(root).toHaveAttribute('data-table', '3x5');
  const s = (await stats(root)).spheres as { peak_specular: number; highlight_pixels: number; ks: number; ns: number }[];
  for (let c = 0; c < 5; c++) {
    expect(s[c].peak_specular).toBeGreaterThan(s[5 + c].peak_specular);
    expect(s[5 + c].peak_specular).toBeGreaterThan(s[10 + c].peak_specular);
  }
  for (let r = 0; r < 3; r++) expect(s[r * 5].highlight_pixels).toBeGreaterThan(s[r * 5 + 4].highlight_pixels);
  expect(s.map((b) => b.ns).slice(0, 5)).toEqual([8, 16, 32, 64, 128]);
  expect(problems.list).toEqual([]);
});

test('the highlight shrinks as n_s grows, and dragging places it', async ({ page, problems }) => {
  const root = await open(page, 15, 'highlight');
  const area = async () => JSON.parse((await root.getAttribute('data-highlights'))!)[1] as number;
  const input = root.locator('input[data-param=shiny_ns]');
  let last = Infinity;
  for (const lg of ['0.5', '1.5', '2.5', '3.5']) {
    await input.fill(lg);
    await expect.poll(async () => (await state(root)).shiny_ns).toBe(Number((10 ** Number(lg)).toPrecision(3)));
    await expect.poll(async () => (await stats(root)).spheres[1].ns).toBe(Number((10 ** Number(lg)).toPrecision(3)));
    const a = await area();
    expect(a).toBeLessThan(last);
    last = a;
  }
  const light0 = (await state(root)).lighting.direction;
  await drag(page, root.locator('canvas[data-index="1"]'), [0.5, 0.5], [0.7, 0.35]);
  await expect.poll(async () => (await state(root)).lighting.direction).not.toEqual(light0);
  await expect(root.locator('[data-role=plot] canvas').first()).toBeVisible();
  expect(problems.list).toEqual([]);
});

test('the incidence figure: dragging sets the angle through the core, past 90° the patch is black', async ({ page, problems }) => {
  const root = await open(page, 6, 'incidence');
  const fig = root.locator('canvas[data-role=diagram]');
  // Straight up from the point of incidence is θ = 0: full intensity k_d·I_l.
  await drag(page, fig, [0.45, 0.2], [0.5, 0.15]);
  await expect.poll(async () => Math.abs((await state(root)).theta_deg)).toBeLessThan(3);
  await expect.poll(async () => Number(await root.getAttribute('data-intensity'))).toBeGreaterThan(0.79);
  // Below the surface on the right: the light comes from behind.
  await drag(page, fig, [0.7, 0.5], [0.9, 0.8]);
  await expect.poll(async () => (await state(root)).theta_deg).toBeGreaterThan(90);
  await expect.poll(async () => Number(await root.getAttribute('data-intensity'))).toBe(0);
  await expect(root.locator('.widget-status')).toContainText('the front is unlit');
  expect(problems.list).toEqual([]);
});

test('phong-blinn: the core fits n′, and a drag reads the vectors at a point', async ({ page, problems }) => {
  const root = await open(page, 19, 'phong-blinn');
  await expect(root.locator('[data-role=fit]')).toContainText('fitted n′');
  const fitted = Number(await root.getAttribute('data-blinn-ns'));
  await root.locator('select[data-param=blinn]').selectOption('classic');
  await expect.poll(async () => Number(await root.getAttribute('data-blinn-ns'))).toBe(4 * (await state(root)).ns);
  expect(fitted).not.toBe(4 * (await state(root)).ns);
  await drag(page, root.locator('canvas[data-role=phong]'), [0.3, 0.3], [0.4, 0.35]);
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-vectors'))!).hit).toBe(true);
  const v = JSON.parse((await root.getAttribute('data-vectors'))!);
  expect(v.labels.map((l: { text: string }) => l.text)).toEqual(['N', 'L', 'R', 'V', 'H']);
  await expect(root.locator('[data-role=numbers]')).toContainText('N·L');
  expect(problems.list).toEqual([]);
});

test('tone: intensities above 1 are counted and shown clamped or by c/(1 + c)', async ({ page, problems }) => {
  const root = await open(page, 20, 'build-up');
  const cap = root.locator('[data-role=caption][data-index="2"]');
  await expect(cap).toContainText('px above 1 clipped');
  const clipped = Number(await cap.getAttribute('data-clipped'));
  expect(clipped).toBeGreaterThan(0);
  const before = await canvasHash(page, '[data-widget=build-up] canvas[data-index="2"]');
  await root.locator('input[data-param=tone]').check();
  await expect(cap).toContainText('shown by c/(1 + c)');
  await expect.poll(() => canvasHash(page, '[data-widget=build-up] canvas[data-index="2"]')).not.toBe(before);
  expect(problems.list).toEqual([]);
});

interface Link {
  widget: string;
  slide: number;
  good: unknown;
  bad: unknown;
  field: string;
}

const links: Link[] = [
  { widget: 'illumination-teapot', slide: 1, good: { diffuse: false, tone: 'reinhard' }, bad: { tone: 'sepia' }, field: 'tone' },
  { widget: 'ambient-scene', slide: 4, good: { ia: 0.5, cone_ka: 0.8 }, bad: { ia: 99 }, field: 'ia' },
  { widget: 'incidence', slide: 6, good: { theta_deg: -60 }, bad: { theta_deg: 400 }, field: 'theta_deg' },
  { widget: 'diffuse-row', slide: 9, good: { kd: [0.1, 0.5, 0.9] }, bad: { lighting: { il: -1 } }, field: 'lighting.il' },
  { widget: 'highlight', slide: 12, good: { shiny_ns: 1000, specular_term: false }, bad: { dull_ns: 'x' }, field: 'dull_ns' },
  { widget: 'fresnel', slide: 16, good: { medium: 'diamond', inside: true }, bad: { medium: 'unobtainium' }, field: 'medium' },
  { widget: 'phong-blinn', slide: 17, good: { ns: 50, blinn: 'custom', blinn_ns: 120, probe: [60, 70] }, bad: { blinn: 'guess' }, field: 'blinn' },
  { widget: 'specular-table', slide: 18, good: { ks: [0.4, 0.2], ns: [10, 100] }, bad: { ns: [10, 2e6] }, field: 'ns' },
  { widget: 'build-up', slide: 20, good: { lights: [true, false, true], tone: 'reinhard' }, bad: { lights: [true] }, field: 'lights' },
];

for (const l of links) {
  test(`${l.widget}: a deep link restores the state, a bad one names ${l.field}`, async ({ page, problems }) => {
    const root = await open(page, l.slide, l.widget, l.good);
    const s = await state(root);
    for (const [k, v] of Object.entries(l.good as Record<string, unknown>)) expect(s[k], k).toEqual(v);
    await expect(root.locator('[data-role=notice]')).toBeHidden();
    const bad = await open(page, l.slide, l.widget, l.bad);
    await expect(bad.locator('[data-role=notice]')).toContainText(l.field);
    await expect(bad).toHaveAttribute('data-error', '');
    expect(problems.list).toEqual([]);
  });
}

test('fresnel: Schlick against the exact equations, error and time measured by the core', async ({ page, problems }) => {
  const root = await open(page, 16, 'fresnel');
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-cost')) ?? '[]').length, { timeout: 20_000 }).toBe(2);
  const cost = JSON.parse((await root.getAttribute('data-cost'))!) as { name: string; points: { setting: number; seconds: number; error: number }[] }[];
  expect(cost.map((c) => c.name)).toEqual(['fresnel-glass', 'fresnel-gold']);
  for (const c of cost) {
    const [schlick, exact] = c.points;
    expect([schlick.setting, exact.setting]).toEqual([1, 2]);
    // The exact equations in f32 differ from f64 only by rounding; Schlick's curve is a
    // visible approximation (for gold most of all, whose k it ignores).
    expect(exact.error).toBeLessThan(1e-5);
    expect(schlick.error).toBeGreaterThan(1e-3);
    expect(schlick.error).toBeLessThan(0.5);
    for (const p of c.points) expect(p.seconds).toBeGreaterThan(0);
  }
  await expect(root.locator('[data-role=cost-caption]')).toContainText('Schlick');
  await expect(root.locator('[data-role=cost] canvas').first()).toBeVisible();
  expect(problems.list).toEqual([]);
});

const keyed: [number, string, string, string, (s: any) => number[]][] = [
  // slide, widget, the canvas to focus, the picture that changes, the light in the state
  [0, 'illumination-teapot', 'canvas[data-role=image]', 'canvas[data-role=image]', (s) => s.scene.illumination.lights[0].direction],
  [9, 'diffuse-row', 'canvas[data-role=sphere] >> nth=-1', 'canvas[data-role=sphere] >> nth=-1', (s) => s.lighting.direction],
  [12, 'highlight', 'canvas[data-role=sphere] >> nth=-1', 'canvas[data-role=sphere] >> nth=-1', (s) => s.lighting.direction],
  [16, 'fresnel', 'canvas[data-role=sphere] >> nth=-1', 'canvas[data-role=sphere] >> nth=-1', (s) => s.lighting.direction],
  [18, 'specular-table', 'canvas[data-role=sphere] >> nth=-1', 'canvas[data-role=sphere] >> nth=-1', (s) => s.lighting.direction],
  [19, 'phong-blinn', 'canvas[data-role=difference]', 'canvas[data-role=phong]', (s) => s.lighting.direction],
  [20, 'build-up', 'canvas[data-index="2"]', 'canvas[data-index="2"]', (s) => s.key],
];

for (const [slide, widget, focus, shown, lightOf] of keyed) {
  test(`${widget}: the arrow keys on a focused picture turn the light, not the slide`, async ({ page, problems }) => {
    const root = await open(page, slide, widget);
    const sphere = root.locator(focus);
    // The brightest sphere of a row (the first one of the diffuse row is black by design).
    const picture = `[data-widget=${widget}] ${shown}`;
    const light0 = lightOf(await state(root));
    const before = await canvasHash(page, picture);
    await sphere.focus();
    await page.keyboard.press('Shift+ArrowRight');
    await expect.poll(async () => lightOf(await state(root))).not.toEqual(light0);
    const l = lightOf(await state(root));
    // A turn about the vertical axis keeps y and the length of L.
    expect(l[1]).toBeCloseTo(light0[1] / Math.hypot(...light0), 5);
    expect(Math.hypot(...l)).toBeCloseTo(1, 5);
    await expect.poll(() => canvasHash(page, picture)).not.toBe(before);
    await expect(page.locator('#app')).toHaveAttribute('data-slide', String(slide));
    expect(problems.list).toEqual([]);
  });
}
