// The polygon-shading widgets: shading-compare (slides 22, 23, 35), gouraud-highlight (28, 29,
// 34) and phong-normals (30–33). Numbers are read from the data attributes the widgets set from
// the core's stats and traces, and compared with what the widgets show.

import type { Page } from '@playwright/test';
import { test, expect, canvasHash, distinctColours } from './fixtures';

const SC = '[data-widget=shading-compare]';
const GH = '[data-widget=gouraud-highlight]';
const PN = '[data-widget=phong-normals]';

const json = async <T = any>(page: Page, sel: string, attr: string): Promise<T> =>
  JSON.parse((await page.locator(sel).getAttribute(attr)) ?? 'null') as T;

interface MethodStats {
  shading: string;
  rmse: number;
  ms: number;
  peak: number;
}

async function drag(page: Page, sel: string, from: [number, number], to: [number, number], steps = 8) {
  const box = (await page.locator(sel).first().boundingBox())!;
  const at = (f: [number, number]) => [box.x + box.width * f[0], box.y + box.height * f[1]] as const;
  await page.mouse.move(...at(from));
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) {
    const t = i / steps;
    await page.mouse.move(...at([from[0] + (to[0] - from[0]) * t, from[1] + (to[1] - from[1]) * t]));
  }
  await page.mouse.up();
}

test.describe('shading-compare', () => {
  test('on a coarse sphere flat > Gouraud > Phong in RMSE, and the numbers shown are the core stats', async ({ page, problems }) => {
    await page.goto('./#/35');
    const root = page.locator(SC);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const st = await json<{ triangles: number; methods: MethodStats[] }>(page, SC, 'data-stats');
    expect(st.methods.map((m) => m.shading)).toEqual(['flat', 'gouraud', 'phong']);
    // The default sphere: 10 slices, 5 stacks → 2·10·4 triangles.
    expect(st.triangles).toBe(80);
    const [flat, gouraud, phong] = st.methods;
    expect(flat.rmse).toBeGreaterThan(gouraud.rmse);
    expect(gouraud.rmse).toBeGreaterThan(phong.rmse);
    expect(phong.rmse).toBeGreaterThan(0);
    for (const m of st.methods) {
      const rmse = root.locator(`[data-role=rmse][data-method=${m.shading}]`);
      await expect(rmse).toHaveText(`RMSE ${m.rmse.toFixed(4)}`);
      await expect(rmse).toHaveAttribute('data-value', String(m.rmse));
      await expect(root.locator(`[data-role=ms][data-method=${m.shading}]`)).toHaveText(`${m.ms.toFixed(2)} ms`);
      // Each method has its image and its difference image, both non-constant.
      expect(await distinctColours(page, `${SC} canvas[data-role=image][data-method=${m.shading}]`)).toBeGreaterThan(16);
      expect(await distinctColours(page, `${SC} canvas[data-role=difference][data-method=${m.shading}]`)).toBeGreaterThan(2);
    }
    expect(problems.list).toEqual([]);
  });

  test('the method toggles and the mesh select change the images', async ({ page, problems }) => {
    await page.goto('./#/22');
    const root = page.locator(SC);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const first = `${SC} canvas[data-role=image]`;
    const before = await canvasHash(page, first);
    // Flat off: the first image is now Gouraud's.
    await root.locator('button[data-param=method][data-method=flat]').click();
    await expect(root.locator('button[data-method=flat]')).toHaveAttribute('aria-pressed', 'false');
    await expect.poll(async () => (await json(page, SC, 'data-stats')).methods.map((m: MethodStats) => m.shading)).toEqual(['gouraud', 'phong']);
    await expect.poll(() => canvasHash(page, first)).not.toBe(before);
    expect((await json(page, SC, 'data-state')).methods).toEqual(['gouraud', 'phong']);
    // The reference itself can be shown: its difference is zero.
    await root.locator('button[data-param=method][data-method=exact]').click();
    await expect.poll(async () => (await json(page, SC, 'data-stats')).methods.length).toBe(3);
    const exact = (await json(page, SC, 'data-stats')).methods.find((m: MethodStats) => m.shading === 'exact');
    expect(exact.rmse).toBe(0);
    // The teapot.
    const sphere = await canvasHash(page, first);
    await root.locator('select[data-param=mesh]').selectOption('teapot');
    await expect.poll(async () => (await json(page, SC, 'data-stats')).triangles).toBeGreaterThan(900);
    await expect.poll(() => canvasHash(page, first)).not.toBe(sphere);
    expect((await json(page, SC, 'data-state')).mesh).toBe('teapot');
    expect(problems.list).toEqual([]);
  });

  test('dragging on an image moves the light and changes the pixels', async ({ page }) => {
    await page.goto('./#/35');
    const root = page.locator(SC);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const light0 = (await json(page, SC, 'data-state')).light;
    const img = `${SC} canvas[data-role=image][data-method=phong]`;
    const before = await canvasHash(page, img);
    await drag(page, img, [0.5, 0.5], [0.7, 0.65]);
    await expect.poll(async () => (await json(page, SC, 'data-state')).light).not.toEqual(light0);
    // The drag ends with a full-resolution frame.
    await expect(root).toHaveAttribute('data-side', '256');
    await expect.poll(() => canvasHash(page, img)).not.toBe(before);
  });

  test('the tessellation slider re-renders with the new mesh', async ({ page }) => {
    await page.goto('./#/23');
    const root = page.locator(SC);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const first = `${SC} canvas[data-role=image]`;
    const before = await canvasHash(page, first);
    const rmse0 = (await json(page, SC, 'data-stats')).methods[0].rmse;
    await root.locator('input[data-param=tessellation]').fill('24');
    await expect.poll(async () => (await json(page, SC, 'data-stats')).triangles).toBe(2 * 24 * 11);
    expect((await json(page, SC, 'data-state')).tessellation).toBe(24);
    await expect.poll(() => canvasHash(page, first)).not.toBe(before);
    // A finer mesh: flat shading's error falls.
    expect((await json(page, SC, 'data-stats')).methods[0].rmse).toBeLessThan(rmse0);
  });

  test('the log-log plot has a curve for each method with the current tessellation marked', async ({ page, problems }) => {
    await page.goto('./#/35');
    const root = page.locator(SC);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const toggle = root.locator('button[data-method=exact]');
    const box0 = (await toggle.boundingBox())!;
    // The sphere ladder (7 settings) plus the current tessellation 10.
    await expect.poll(() => json(page, SC, 'data-curves'), { timeout: 30_000 }).toEqual({ flat: 8, gouraud: 8, phong: 8 });
    // The curves and their caption come after the first frame into the room kept for them: the
    // controls stay where they were (once they moved by up to 174 px, and a click aimed at one missed).
    const box1 = (await toggle.boundingBox())!;
    expect(Math.abs(box1.x - box0.x) + Math.abs(box1.y - box0.y)).toBeLessThan(1);
    expect(await json(page, SC, 'data-curve-marked')).toEqual(['flat', 'gouraud', 'phong']);
    await expect(root.locator('[data-role=plot-caption]')).toContainText('now 10');
    expect(await distinctColours(page, `${SC} [data-role=plot] canvas`)).toBeGreaterThan(3);
    // A tessellation off the ladder joins it.
    await root.locator('input[data-param=tessellation]').fill('14');
    await expect.poll(() => json(page, SC, 'data-curves'), { timeout: 30_000 }).toEqual({ flat: 8, gouraud: 8, phong: 8 });
    await expect.poll(() => json(page, SC, 'data-curve-marked'), { timeout: 30_000 }).toEqual(['flat', 'gouraud', 'phong']);
    await expect(root.locator('[data-role=plot-caption]')).toContainText('now 14');
    expect(problems.list).toEqual([]);
  });

  test('a deep link restores the state; a bad one falls back with a message', async ({ page, problems }) => {
    const state = { mesh: 'teapot', tessellation: 3, methods: ['gouraud', 'phong'], light: [0.2, -1, 0.5] };
    await page.goto(`./#/35?shading-compare=${encodeURIComponent(JSON.stringify(state))}`);
    const root = page.locator(SC);
    await expect(root).toHaveAttribute('data-ready', 'true');
    expect(await json(page, SC, 'data-state')).toEqual(state);
    await expect(root.locator('input[data-param=tessellation]')).toHaveValue('3');
    await page.goto(`./#/35?shading-compare=${encodeURIComponent(JSON.stringify({ mesh: 'cube', tessellation: 500, methods: [] }))}`);
    await expect(root.locator('[data-role=notice]')).toContainText('mesh');
    await expect(root.locator('[data-role=notice]')).toContainText('methods');
    await expect(root).toHaveAttribute('data-ready', 'true');
    expect((await json(page, SC, 'data-state')).methods).toEqual(['flat', 'gouraud', 'phong']);
    expect(problems.list).toEqual([]);
  });
});

test.describe('gouraud-highlight', () => {
  test('the animation moves the light and changes the frame; dragging places it', async ({ page, problems }) => {
    await page.goto('./#/34');
    const root = page.locator(GH);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const img = `${GH} canvas[data-role=image][data-method=phong]`;
    const h0 = await canvasHash(page, img);
    const light0 = (await json(page, GH, 'data-state')).light;
    // Frames keep landing while playing: poll both, since one may land between the two reads.
    await expect.poll(() => canvasHash(page, img)).not.toBe(h0);
    await expect.poll(async () => (await json(page, GH, 'data-state')).light).not.toEqual(light0);
    // Pause: the frame stays put.
    await root.locator('button[data-param=playing]').click();
    await expect(root.locator('button[data-param=playing]')).toHaveAttribute('aria-pressed', 'false');
    await expect.poll(async () => (await json(page, GH, 'data-state')).playing).toBe(false);
    await page.waitForTimeout(300);
    const paused = await canvasHash(page, img);
    await page.waitForTimeout(400);
    expect(await canvasHash(page, img)).toBe(paused);
    // Drag: the light follows the pointer.
    const light1 = (await json(page, GH, 'data-state')).light;
    await drag(page, img, [0.5, 0.5], [0.35, 0.4]);
    await expect.poll(async () => (await json(page, GH, 'data-state')).light).not.toEqual(light1);
    await expect.poll(() => canvasHash(page, img)).not.toBe(paused);
    expect(problems.list).toEqual([]);
  });

  test("Phong's peak is at least Gouraud's on the low-poly mesh with a high exponent", async ({ page, problems }) => {
    await page.goto('./#/34');
    const root = page.locator(GH);
    await expect(root).toHaveAttribute('data-ready', 'true');
    expect((await json(page, GH, 'data-state')).ns).toBeGreaterThanOrEqual(100);
    // Sample the peaks while the light moves.
    const seen: { gouraud: number; phong: number; exact: number }[] = [];
    for (let i = 0; i < 12; i++) {
      seen.push(await json(page, GH, 'data-peaks'));
      await page.waitForTimeout(150);
    }
    for (const p of seen) expect(p.phong).toBeGreaterThanOrEqual(p.gouraud - 0.01);
    // The highlight got lost by Gouraud somewhere on the way.
    expect(Math.max(...seen.map((p) => p.phong - p.gouraud))).toBeGreaterThan(0.2);
    // The numbers shown are the core's.
    await root.locator('button[data-param=playing]').click();
    await page.waitForTimeout(300);
    const p = await json(page, GH, 'data-peaks');
    await expect(root.locator('[data-role=peak][data-method=gouraud]')).toHaveText(`peak ${p.gouraud.toFixed(3)}`);
    await expect(root.locator('[data-role=peak][data-method=phong]')).toHaveText(`peak ${p.phong.toFixed(3)}`);
    await expect(root.locator('[data-role=exact-peak]')).toContainText(p.exact.toFixed(3));
    // The cylinder too.
    await root.locator('select[data-param=mesh]').selectOption('cylinder');
    await expect.poll(async () => (await json(page, GH, 'data-state')).mesh).toBe('cylinder');
    await expect.poll(async () => (await json(page, GH, 'data-peaks')).phong).not.toBe(p.phong);
    const c = await json(page, GH, 'data-peaks');
    expect(c.phong).toBeGreaterThanOrEqual(c.gouraud - 0.01);
    expect(problems.list).toEqual([]);
  });
});

test.describe('phong-normals', () => {
  test('interpolated normals are shorter than 1 between diverging vertex normals, renormalised ones are unit', async ({ page, problems }) => {
    await page.goto('./#/33');
    const root = page.locator(PN);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const lengths = await json<number[]>(page, PN, 'data-lengths');
    const units = await json<number[]>(page, PN, 'data-unit-lengths');
    expect(lengths.length).toBeGreaterThan(5);
    expect(units.length).toBe(lengths.length);
    expect(Math.min(...lengths)).toBeLessThan(0.9);
    for (const l of lengths) expect(l).toBeLessThanOrEqual(1 + 1e-12);
    for (const u of units) expect(Math.abs(u - 1)).toBeLessThan(1e-9);
    await expect(root.locator('[data-role=min-length]')).toHaveText(Math.min(...lengths).toFixed(3));
    await expect(root.locator('[data-role=unit-length]')).toHaveText('1.000');
    expect(problems.list).toEqual([]);
  });

  test('editing a vertex normal changes the trace; equal normals need no renormalisation', async ({ page, problems }) => {
    await page.goto('./#/32');
    const root = page.locator(PN);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const img = `${PN} canvas[data-role=image]`;
    const lengths0 = await json<number[]>(page, PN, 'data-lengths');
    const h0 = await canvasHash(page, img);
    await root.locator('input[data-param=tilt1]').fill('10');
    await expect.poll(() => json(page, PN, 'data-lengths')).not.toEqual(lengths0);
    await expect.poll(() => canvasHash(page, img)).not.toBe(h0);
    expect((await json(page, PN, 'data-state')).normals[0][0]).toBe(10);
    // All three normals along the view axis: nothing to shorten.
    await root.locator('input[data-param=tilt1]').fill('0');
    await root.locator('input[data-param=tilt2]').fill('0');
    await root.locator('input[data-param=tilt3]').fill('0');
    await expect.poll(async () => Math.min(...(await json<number[]>(page, PN, 'data-lengths')))).toBeGreaterThan(1 - 1e-9);
    expect(problems.list).toEqual([]);
  });

  test('dragging a normal tip edits it; clicking a row picks the scanline', async ({ page, problems }) => {
    await page.goto('./#/31');
    const root = page.locator(PN);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const img = `${PN} canvas[data-role=image]`;
    const tips = await json<[number, number][]>(page, img, 'data-tips');
    const box = (await page.locator(img).boundingBox())!;
    // The deck may scale the slide (CSS zoom): data-tips are in the canvas's own pixels.
    const z = box.width / (await page.locator(img).evaluate((el) => (el as HTMLElement).offsetWidth));
    const tip = [tips[1][0] * z, tips[1][1] * z];
    const n0 = (await json(page, PN, 'data-state')).normals[1];
    await page.mouse.move(box.x + tip[0], box.y + tip[1]);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(box.x + tip[0] - 4 * i, box.y + tip[1] + 3 * i);
    await page.mouse.up();
    await expect.poll(async () => (await json(page, PN, 'data-state')).normals[1]).not.toEqual(n0);
    await expect(root.locator('input[data-param=tilt2]')).not.toHaveValue(String(n0[0]));
    // Click low in the triangle: another scanline.
    const row0 = Number(await root.getAttribute('data-row'));
    await page.mouse.click(box.x + box.width * 0.42, box.y + box.height * 0.75);
    await expect.poll(async () => Number(await root.getAttribute('data-row'))).toBeGreaterThan(row0);
    expect((await json(page, PN, 'data-state')).row).toBe(Number(await root.getAttribute('data-row')));
    expect(problems.list).toEqual([]);
  });
});
