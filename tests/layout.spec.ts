// On a phone in portrait (360×640) nothing scrolls sideways on any slide. (That every slide fits
// a 1280×720 screen without scrolling is checked by widgets.spec, on its visit of each slide.)

import { test, expect, slides } from './fixtures';

const [width, height] = [360, 640];
test(`every slide fits at ${width}×${height}`, async ({ browser }) => {
  test.setTimeout(300_000);
  const page = await browser.newPage({ viewport: { width, height } });
  const bad: string[] = [];
  for (const s of slides) {
    await page.goto(`./#/${s.n}`);
    await expect(page.locator('#app')).toHaveAttribute('data-slide', String(s.n));
    for (const id of s.widgets) await expect(page.locator(`[data-widget="${id}"]`)).toHaveAttribute('data-ready', 'true');
    // The fit runs on the next frames after the widgets change size (a plot or a status line
    // may arrive after the ready signal), so the page gets a few seconds to settle. A phone
    // scrolls down, so only the width is bounded.
    const measure = () => page.evaluate(() => ({ w: document.documentElement.scrollWidth, h: document.documentElement.scrollHeight }));
    const over = (m: { w: number; h: number }) => m.w > width + 1;
    let m = await measure();
    for (let k = 0; k < 30 && over(m); k++) {
      await page.waitForTimeout(100);
      m = await measure();
    }
    if (over(m)) bad.push(`slide ${s.n}: ${m.w}×${m.h}`);
  }
  expect(bad).toEqual([]);
  await page.close();
});

// At two device pixels per CSS pixel (a high-density screen, or a page zoomed to 200 %), every
// canvas of every widget kind is sharp: a drawn canvas has a backing pixel for each device pixel,
// and a picture of the core's that the screen magnifies shows its pixels as crisp squares.
test('every canvas is sharp at device pixel ratio 2', async ({ browser }) => {
  test.setTimeout(300_000);
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 2 });
  const seen = new Set<string>();
  const blurred: string[] = [];
  let drawnChecked = 0;
  for (const s of slides) {
    if (s.widgets.every((id) => seen.has(id))) continue;
    s.widgets.forEach((id) => seen.add(id));
    await page.goto(`./#/${s.n}`);
    await expect(page.locator('#app')).toHaveAttribute('data-slide', String(s.n));
    for (const id of s.widgets) await expect(page.locator(`[data-widget="${id}"]`).first()).toHaveAttribute('data-ready', 'true');
    await page.waitForTimeout(200);
    const found = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLCanvasElement>('[data-widget] canvas')]
        .filter((c) => c.offsetParent !== null && c.getBoundingClientRect().width > 0)
        .map((c) => ({
          widget: c.closest('[data-widget]')!.getAttribute('data-widget'),
          role: c.dataset.role ?? c.className,
          perDevicePixel: c.width / (c.getBoundingClientRect().width * devicePixelRatio),
          pixelated: getComputedStyle(c).imageRendering === 'pixelated',
        })),
    );
    for (const c of found) {
      if (c.perDevicePixel >= 0.95) drawnChecked += 1;
      else if (!c.pixelated) blurred.push(`slide ${s.n}: ${c.widget}/${c.role} at ${c.perDevicePixel.toFixed(2)} pixels per device pixel, smoothed`);
    }
  }
  expect(blurred).toEqual([]);
  // The drawn canvases (plots, diagrams, the stepper's grid) did follow the density.
  expect(drawnChecked).toBeGreaterThan(25);
  // The ray diagram and the stepper are drawn in fixed units: their backing store doubled.
  for (const [n, sel] of [[42, '[data-widget="ray-diagram"] canvas[data-role="image"]'], [25, '[data-widget="gouraud-stepper"] canvas.gs-grid']] as const) {
    await page.goto(`./#/${n}`);
    const c = page.locator(sel);
    await expect(c).toBeVisible();
    await expect(page.locator(sel.split(' ')[0])).toHaveAttribute('data-ready', 'true');
    await expect.poll(() => c.evaluate((el: HTMLCanvasElement) => el.width / el.getBoundingClientRect().width)).toBeGreaterThan(1.9);
  }
  await page.close();
});
