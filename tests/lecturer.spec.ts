// The lecturer's and the student's features: the presenter view in sync with the audience view,
// print and PDF, the single offline file, themes, swipes, announcements, hostile links, and a
// worker stopped in the middle of a render.

import { test, expect, atSlide, slides, canvasHash } from './fixtures';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { pdfPages, writePdf } from './pdf.mjs';

const W = '[data-widget=lambert-sphere]';
const state = async (page: import('@playwright/test').Page) => JSON.parse((await page.locator(W).getAttribute('data-state')) ?? '{}');

test('the presenter view and the audience view follow each other, slides and widgets, both ways', async ({ context, problems }) => {
  // Two pages render at once beside the rest of the suite: give each step room on a loaded machine.
  test.setTimeout(180_000);
  const audience = await context.newPage();
  await audience.goto('./#/10');
  await expect(audience.locator(W)).toHaveAttribute('data-ready', 'true');
  const presenter = await context.newPage();
  await presenter.goto('./?presenter#/10');
  await expect(presenter.locator('[data-role=timer]')).toBeVisible();
  await expect(presenter.locator('[data-role=next]')).toContainText(slides[11].title);
  await expect(presenter.locator(W)).toHaveAttribute('data-ready', 'true');
  // The slide, from either side.
  await audience.keyboard.press('ArrowRight');
  await atSlide(presenter, 11);
  await presenter.keyboard.press('ArrowLeft');
  await atSlide(audience, 10);
  await expect(audience.locator(W)).toHaveAttribute('data-ready', 'true');
  await expect(presenter.locator(W)).toHaveAttribute('data-ready', 'true');
  // A widget's state, from either side.
  await audience.locator(`${W} input[data-param=kd]`).fill('0.3');
  await expect.poll(async () => (await state(presenter)).kd, { timeout: 45_000 }).toBe(0.3);
  await presenter.locator(`${W} input[data-param=ka]`).fill('0.45');
  await expect.poll(async () => (await state(audience)).ka, { timeout: 45_000 }).toBe(0.45);
  await expect(audience.locator(`${W} input[data-param=ka]`)).toHaveValue('0.45');
  // A reload of the presenter resumes where it was.
  await presenter.reload();
  await atSlide(presenter, 10);
  await expect.poll(async () => (await state(presenter)).ka, { timeout: 45_000 }).toBe(0.45);
  expect(problems.list).toEqual([]);
});

test("each slide's notes are in the presenter view and not in the audience view", async ({ context }) => {
  const dir = fileURLToPath(new URL('../slides/', import.meta.url));
  for (const n of [10, 57, 120]) {
    const file = readdirSync(dir).find((f) => f.startsWith(`${String(n).padStart(3, '0')}-`))!;
    const notes = readFileSync(join(dir, file), 'utf8').split(/^## Notes[ \t]*$/m)[1] ?? '';
    // A run of plain words, which reads the same after the Markdown and KaTeX rendering.
    const phrase = /[A-Za-z][A-Za-z ,']{24,}[A-Za-z]/.exec(notes)?.[0];
    expect(phrase, `slide ${n} has notes`).toBeTruthy();
    const presenter = await context.newPage();
    await presenter.goto(`./?presenter#/${n}`);
    await expect(presenter.locator('[data-role=notes]')).toContainText(phrase!);
    const audience = await context.newPage();
    await audience.goto(`./#/${n}`);
    await expect(audience.locator('#app')).toHaveAttribute('data-slide', String(n));
    expect(await audience.locator('#app').innerText()).not.toContain(phrase!);
    await presenter.close();
    await audience.close();
  }
});

test('the print view shows every slide with its widgets as pictures, and prints one page per slide', async ({ page }) => {
  test.setTimeout(240_000);
  await page.goto('./?print');
  await expect(page.locator('#app')).toHaveAttribute('data-print-ready', 'true', { timeout: 200_000 });
  await expect(page.locator('.print-slide')).toHaveCount(slides.length);
  // No blank canvases: every widget picture is an image now.
  expect(await page.locator('.print-slide canvas').count()).toBe(0);
  const pictures = page.locator('.print-widgets img');
  expect(await pictures.count()).toBeGreaterThan(slides.filter((s) => s.widgets.length).length);
  // Printed as `npm run pdf` prints it (tests/pdf.mjs).
  expect(pdfPages(await writePdf(page))).toBe(slides.length);
});

const single = fileURLToPath(new URL('../dist-single/index.html', import.meta.url));

test('the single file works from file:// with every network request blocked', async ({ page }) => {
  test.skip(!existsSync(single), 'dist-single is built by npm test (npm run build:single)');
  const blocked: string[] = [];
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.route('**/*', (r) => {
    const u = r.request().url();
    if (/^(file|data|blob):/.test(u)) return r.continue();
    blocked.push(u);
    return r.abort();
  });
  await page.goto(`file://${single}#/10`);
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  await expect(page.locator('.katex').first()).toBeVisible();
  const before = await canvasHash(page, `${W} canvas[data-role=image]`);
  await page.locator(`${W} input[data-param=kd]`).fill('0.2');
  await expect.poll(() => canvasHash(page, `${W} canvas[data-role=image]`)).not.toBe(before);
  await page.locator(`${W} input[data-param=kd]`).blur();
  await page.keyboard.press('ArrowRight');
  await atSlide(page, 11);
  expect(blocked).toEqual([]);
  expect(errors).toEqual([]);
  // One file, everything inside it.
  expect(readFileSync(single, 'utf8')).toContain('wasm-unsafe-eval');
});

test('themes switch with T and are remembered', async ({ page }) => {
  await page.goto('./#/4');
  const theme = () => page.evaluate(() => document.documentElement.dataset.theme);
  expect(await theme()).toBe('dark');
  await page.keyboard.press('t');
  expect(await theme()).toBe('light');
  await page.keyboard.press('t');
  expect(await theme()).toBe('projector');
  await page.reload();
  await atSlide(page, 4);
  expect(await theme()).toBe('projector');
});

test('a swipe on the slide text turns the slide, a drag in a widget does not; changes are announced', async ({ page }) => {
  await page.goto('./#/10');
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true');
  const swipe = (selector: string, dx: number) =>
    page.locator(selector).first().evaluate((el, dx) => {
      const r = el.getBoundingClientRect();
      const at = (x: number, type: string) =>
        el.dispatchEvent(new PointerEvent(type, { pointerType: 'touch', pointerId: 7, bubbles: true, clientX: x, clientY: r.top + r.height / 2 }));
      const x0 = r.left + r.width / 2;
      at(x0, 'pointerdown');
      at(x0 + dx / 2, 'pointermove');
      at(x0 + dx, 'pointerup');
    }, dx);
  await swipe('[data-role=slide]', -150);
  await atSlide(page, 11);
  await expect(page.locator('[data-role=announce]')).toHaveText(`Slide 12 of ${slides.length}: ${slides[11].title.replace(/\$/g, '')}`);
  await swipe('[data-role=slide]', 150);
  await atSlide(page, 10);
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true');
  await swipe(`${W} canvas[data-role=image]`, -150);
  await page.waitForTimeout(300);
  await atSlide(page, 10);
});

test('hostile links give a message and the defaults, never an exception, and unknown parts are dropped', async ({ page, problems }) => {
  const links = [
    '#/-1', '#/999', '#/abc', '#/10?lambert-sphere=%7B', '#/10?lambert-sphere=%E0%A4%A',
    `#/10?__proto__=${encodeURIComponent('{"polluted":1}')}`, '#/10?lambert-sphere={"kd":1e308}',
    `#/10?lambert-sphere=${encodeURIComponent(JSON.stringify({ kd: 'x'.repeat(1_000_000) }))}`,
    `#/10?lambert-sphere=${encodeURIComponent(JSON.stringify({ constructor: { prototype: { x: 1 } } }))}`,
  ];
  for (const link of links) {
    await page.goto(`./${link}`);
    await expect(page.locator('#app')).toHaveAttribute('data-deck-ready', 'true');
    if (link.startsWith('#/10')) await expect(page.locator(W), link.slice(0, 60)).toHaveAttribute('data-ready', 'true');
  }
  expect(await page.evaluate(() => ({} as Record<string, unknown>).polluted)).toBeUndefined();
  // An unknown link parameter is named and never written back into the URL.
  await page.goto(`./#/10?nonsense=${encodeURIComponent('{"big":"' + 'y'.repeat(200_000) + '"}')}&lambert-sphere=${encodeURIComponent('{"kd":0.5}')}`);
  await expect(page.locator('.notice[data-role=notice]')).toContainText("'nonsense'");
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true');
  expect((await state(page)).kd).toBe(0.5);
  await page.locator(`${W} input[data-param=ka]`).fill('0.2');
  await expect(page).toHaveURL(/ka%22%3A0\.2/);
  expect(page.url()).not.toContain('nonsense');
  expect(page.url().length).toBeLessThan(2000);
  expect(problems.list).toEqual([]);
});

test('a worker stopped in the middle of a render recovers without losing the widget state', async ({ page }) => {
  await page.goto('./#/10?lambert-sphere=%7B%22samples%22%3A16%2C%22kd%22%3A0.35%7D');
  await expect(page.locator(W)).toHaveAttribute('data-samples-shown', '16');
  const kept = await state(page);
  // A slow frame in flight, then every worker stopped.
  await page.locator(`${W} input[data-param=il]`).fill('1.7');
  await page.evaluate(() => {
    const e = (window as any).illum.engine;
    for (let i = 0; i < e.size; i++) e.kill(i);
  });
  await expect(page.locator(`${W} [data-role=error]`)).toContainText('stopped');
  expect((await state(page)).kd).toBe(kept.kd);
  // The next change renders with fresh workers, from the state the widget kept.
  await page.locator(`${W} input[data-param=il]`).fill('1.2');
  await expect(page.locator(`${W} [data-role=error]`)).toBeHidden();
  await expect.poll(async () => (await state(page)).il).toBe(1.2);
  expect((await state(page)).kd).toBe(0.35);
  await expect(page.locator(W)).toHaveAttribute('data-samples-shown', '16');
});
