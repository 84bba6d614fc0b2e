// Working with widgets: the PNG export of a widget's picture, cancelling a long computation
// (queued and running), requests held while a widget cannot be seen, and the keyboard's way to do
// what is otherwise dragged.

import { test, expect } from './fixtures';
import { readFileSync } from 'node:fs';

const LS = '[data-widget=lambert-sphere]';
const GS = '[data-widget=gouraud-stepper]';
type Win = { illum: { engine: { size: number; stats: { sent: number; cancelled: number }; request(c: string, r: unknown): Promise<unknown>; cancel(c: string): void } } };
const state = async (page: import('@playwright/test').Page, sel: string) => JSON.parse((await page.locator(sel).getAttribute('data-state')) ?? '{}');

test('the PNG button saves exactly the pixels of the widget picture', async ({ page, problems }) => {
  await page.goto('./#/10');
  await expect(page.locator(LS)).toHaveAttribute('data-ready', 'true');
  const download = page.waitForEvent('download');
  await page.locator(`${LS} [data-role=export]`).click();
  const file = await download;
  expect(file.suggestedFilename()).toBe('illum-lambert-sphere.png');
  const bytes = readFileSync((await file.path())!);
  expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  // Decoded by the browser, the file holds the canvas's pixels, byte for byte.
  const same = await page.evaluate(async (b64) => {
    const blob = new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' });
    const bmp = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
    const src = document.querySelector<HTMLCanvasElement>('[data-widget=lambert-sphere] canvas[data-role=image]')!;
    if (bmp.width !== src.width || bmp.height !== src.height) return `size ${bmp.width}×${bmp.height} vs ${src.width}×${src.height}`;
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d')!;
    g.drawImage(bmp, 0, 0);
    const a = g.getImageData(0, 0, c.width, c.height).data;
    const o = src.getContext('2d')!.getImageData(0, 0, src.width, src.height).data;
    let diff = 0;
    for (let i = 0; i < a.length; i++) diff = Math.max(diff, Math.abs(a[i] - o[i]));
    return diff;
  }, bytes.toString('base64'));
  expect(same).toBe(0);
  expect(problems.list).toEqual([]);
});

test('a long computation can be cancelled, queued or running, and the widget goes on', async ({ page, problems }) => {
  await page.goto('./#/10');
  await expect(page.locator(LS)).toHaveAttribute('data-ready', 'true');
  // Every worker busy for a long while: the widget's next frame waits in the queue.
  const size = await page.evaluate(() => (window as unknown as Win).illum.engine.size);
  const busy = page.evaluate(
    (n) =>
      Promise.all(
        Array.from({ length: n }, (_, k) =>
          (window as unknown as Win).illum.engine.request(`busy-${k}`, { kind: 'test-busy', ms: 30_000 }).then(
            () => 'finished',
            (e: Error) => e.name,
          ),
        ),
      ),
    size,
  );
  await expect.poll(() => page.evaluate(() => (window as unknown as Win).illum.engine.stats.sent)).toBeGreaterThanOrEqual(size);
  const before = await state(page, LS);
  await page.locator(`${LS} input[data-param=kd]`).fill('0.35');
  const cancel = page.locator(`${LS} [data-role=cancel]`);
  await expect(cancel).toBeVisible();
  await expect(page.locator(`${LS} [data-role=progress]`)).toBeVisible();
  await cancel.click();
  await expect(page.locator(LS)).toHaveAttribute('data-cancelled', '1');
  await expect(cancel).toBeHidden();
  await expect(page.locator(`${LS} [data-role=status]`)).toContainText('Cancelled');
  expect((await state(page, LS)).kd).toBe(before.kd);
  // The running jobs stop at once when cancelled (their workers are replaced), long before 30 s.
  const t0 = Date.now();
  await page.evaluate((n) => {
    for (let k = 0; k < n; k++) (window as unknown as Win).illum.engine.cancel(`busy-${k}`);
  }, size);
  expect(await busy).toEqual(Array(size).fill('Cancelled'));
  expect(Date.now() - t0).toBeLessThan(10_000);
  expect(await page.evaluate(() => (window as unknown as Win).illum.engine.stats.cancelled)).toBeGreaterThanOrEqual(size);
  // Any change computes again, on fresh workers.
  await page.locator(`${LS} input[data-param=kd]`).fill('0.4');
  await expect.poll(async () => (await state(page, LS)).kd).toBe(0.4);
  await expect(page.locator(`${LS} [data-role=error]`)).toBeHidden();
  expect(problems.list).toEqual([]);
});

test('a widget in a hidden browser tab holds its requests until it is seen again', async ({ page, problems }) => {
  await page.goto('./#/10');
  const root = page.locator(LS);
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect(root).toHaveAttribute('data-visible', 'true');
  const setHidden = (hidden: boolean) =>
    page.evaluate((h) => {
      Object.defineProperty(document, 'hidden', { value: h, configurable: true });
      Object.defineProperty(document, 'visibilityState', { value: h ? 'hidden' : 'visible', configurable: true });
      document.dispatchEvent(new Event('visibilitychange'));
    }, hidden);
  await setHidden(true);
  await expect(root).toHaveAttribute('data-visible', 'false');
  const sent = await page.evaluate(() => (window as unknown as Win).illum.engine.stats.sent);
  await root.locator('input[data-param=ka]').fill('0.3');
  await expect(root).toHaveAttribute('data-held', 'true');
  await page.waitForTimeout(800);
  expect(await page.evaluate(() => (window as unknown as Win).illum.engine.stats.sent)).toBe(sent);
  expect((await state(page, LS)).ka).not.toBe(0.3);
  await setHidden(false);
  await expect.poll(async () => (await state(page, LS)).ka).toBe(0.3);
  await expect(root).not.toHaveAttribute('data-held', 'true');
  expect(problems.list).toEqual([]);
});

test('a widget scrolled off screen holds its requests until it is scrolled back', async ({ browser }) => {
  // A short phone screen: the widget sits below the slide's text, out of sight at first.
  const page = await browser.newPage({ viewport: { width: 360, height: 420 } });
  await page.goto('./#/10');
  const root = page.locator(LS);
  await expect(root).toHaveAttribute('data-visible', 'false');
  await root.scrollIntoViewIfNeeded();
  await expect(root).toHaveAttribute('data-visible', 'true');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await page.evaluate(() => window.scrollTo(0, 0));
  await expect(root).toHaveAttribute('data-visible', 'false');
  const sent = await page.evaluate(() => (window as unknown as Win).illum.engine.stats.sent);
  await root.locator('input[data-param=ka]').evaluate((el: HTMLInputElement) => {
    el.value = '0.3';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await expect(root).toHaveAttribute('data-held', 'true');
  await page.waitForTimeout(800);
  expect(await page.evaluate(() => (window as unknown as Win).illum.engine.stats.sent)).toBe(sent);
  await root.scrollIntoViewIfNeeded();
  await expect.poll(async () => (await state(page, LS)).ka).toBe(0.3);
  await expect(root).not.toHaveAttribute('data-held', 'true');
  await page.close();
});

test('the widget behind a tab is not seen; its tab shows it', async ({ page, problems }) => {
  await page.goto('./#/28');
  const second = page.locator('[data-widget=gouraud-highlight]');
  await expect(second).toHaveAttribute('data-ready', 'true');
  await expect(second).toHaveAttribute('data-visible', 'false');
  await expect(page.locator('[data-widget=mach-bands]')).toHaveAttribute('data-visible', 'true');
  await page.locator('[data-tab=gouraud-highlight]').click();
  await expect(second).toHaveAttribute('data-visible', 'true');
  await expect(page.locator('[data-widget=mach-bands]')).toHaveAttribute('data-visible', 'false');
  expect(problems.list).toEqual([]);
});

test('the keyboard turns the light and moves the stepper vertices', async ({ page, problems }) => {
  await page.goto('./#/10');
  const canvas = page.locator(`${LS} canvas[data-role=image]`);
  await expect(page.locator(LS)).toHaveAttribute('data-ready', 'true');
  const l0 = (await state(page, LS)).light as number[];
  await canvas.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await state(page, LS)).light[0]).toBeGreaterThan(l0[0]);
  const l1 = (await state(page, LS)).light as number[];
  // A 5° turn about the vertical axis: y kept, unit length kept, the angle between them 5°.
  expect(l1[1]).toBeCloseTo(l0[1] / Math.hypot(...l0), 5);
  expect(Math.hypot(...l1)).toBeCloseTo(1, 5);
  const xz = (v: number[]) => Math.atan2(v[0], v[2]);
  expect(((xz(l1) - xz(l0)) * 180) / Math.PI).toBeCloseTo(5, 3);
  // The slide did not turn: the keys belonged to the picture.
  await expect(page.locator('#app')).toHaveAttribute('data-slide', '10');

  await page.goto('./#/25');
  const gs = page.locator(GS);
  await expect(gs).toHaveAttribute('data-ready', 'true');
  const x1 = gs.locator('input[data-param=x1]');
  const t0 = (await state(page, GS)).tri;
  await x1.focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await state(page, GS)).tri[0].x).toBe(t0[0].x + 0.25);
  await gs.locator('input[data-param=y2]').fill('3.1');
  await expect.poll(async () => (await state(page, GS)).tri[1].y).toBe(3);
  await expect(page.locator('#app')).toHaveAttribute('data-slide', '25');
  expect(problems.list).toEqual([]);
});

// Everything dragged in a picture has a keyboard way: the picture takes focus, says in its
// accessible name what the keys do, and its arrow keys change the widget's state, not the slide.
const KEYED: { slide: number; widget: string; keys: string[]; attr?: string }[] = [
  { slide: 0, widget: 'illumination-teapot', keys: ['ArrowRight'] },
  { slide: 17, widget: 'phong-blinn', keys: ['ArrowLeft'] },
  { slide: 20, widget: 'build-up', keys: ['ArrowUp'] },
  { slide: 22, widget: 'shading-compare', keys: ['ArrowRight'] },
  { slide: 28, widget: 'gouraud-highlight', keys: ['ArrowRight'] },
  { slide: 30, widget: 'phong-normals', keys: ['2', 'ArrowRight'] },
  { slide: 42, widget: 'ray-diagram', keys: ['e', 'ArrowRight'] },
  { slide: 65, widget: 'octree-view', keys: ['ArrowRight'] },
  { slide: 70, widget: 'radiosity-scene', keys: ['ArrowLeft'] },
  { slide: 78, widget: 'radiosity-matrix', keys: ['ArrowRight', 'ArrowDown'] },
  { slide: 80, widget: 'form-factor', keys: ['ArrowDown'] },
  { slide: 85, widget: 'hemicube', keys: ['ArrowUp', 'ArrowUp', 'ArrowUp', 'ArrowUp'] },
  // A probe, not state: the answer the core gave for the probed point changes.
  { slide: 120, widget: 'bump-representation', keys: ['Shift+ArrowRight'], attr: 'data-probe' },
];

test('every dragged picture has arrow keys that do the drag', async ({ page, problems }) => {
  test.setTimeout(120_000);
  const moved: Record<string, [unknown, unknown]> = {};
  for (const c of KEYED) {
    await page.goto(`./#/${c.slide}`);
    const root = page.locator(`[data-widget="${c.widget}"]`);
    await expect(root).toHaveAttribute('data-ready', 'true');
    if (c.widget === 'gouraud-highlight') await page.locator('[data-tab=gouraud-highlight]').click();
    const pic = root.locator('canvas[aria-label*="arrow keys"]').first();
    await expect(pic).toHaveAttribute('tabindex', '0');
    // The widget's state as the link carries it: a keyed change is a change worth sharing.
    const linked = () => {
      const q = new URL(page.url()).hash.split('?')[1];
      const text = q ? new URLSearchParams(q).get(c.widget) : null;
      return text ? JSON.parse(text) : null;
    };
    // The URL is written at most every 200 ms: let the first frame's report land first.
    await page.waitForTimeout(400);
    if (c.attr) {
      await pic.focus();
      await page.keyboard.press(c.keys[0]);
      const first = await expect.poll(() => root.getAttribute(c.attr!)).not.toBeNull().then(() => root.getAttribute(c.attr!));
      // A texel is wider than one step: three steps reach the next.
      for (let k = 0; k < 3; k++) await page.keyboard.press(c.keys[0]);
      await expect.poll(() => root.getAttribute(c.attr!), { message: c.widget }).not.toBe(first);
      continue;
    }
    const before = linked() ?? (await state(page, `[data-widget="${c.widget}"]`));
    await pic.focus();
    for (const k of c.keys) await page.keyboard.press(k);
    await expect.poll(() => JSON.stringify(linked() ?? before), { message: c.widget }).not.toBe(JSON.stringify(before));
    await page.waitForTimeout(400);
    await expect(page.locator('#app')).toHaveAttribute('data-slide', String(c.slide));
    moved[c.widget] = [before, linked()];
  }
  // The picked handle moved by the step: normal 2 turned 5° about the screen's normal, the eye
  // 0.1 to the right, and nothing else of them changed.
  const [n0, n1] = moved['phong-normals'] as [{ normals: number[][] }, { normals: number[][] }];
  expect(n1.normals[1][1] - n0.normals[1][1]).toBeCloseTo(5, 6);
  expect(n1.normals[0]).toEqual(n0.normals[0]);
  const [e0, e1] = moved['ray-diagram'] as [{ eye: number[] | null }, { eye: number[] }];
  if (e0.eye) expect(e1.eye[0] - e0.eye[0]).toBeCloseTo(0.1, 6);
  else expect(e1.eye).toHaveLength(2);
  expect(problems.list).toEqual([]);
});
