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
