// Every slide with its widgets fits a 1280×720 screen without scrolling, and on a phone in
// portrait (360×640) nothing scrolls sideways.

import { test, expect, slides } from './fixtures';

for (const [width, height] of [
  [1280, 720],
  [360, 640],
] as const) {
  test(`every slide fits at ${width}×${height}`, async ({ browser }) => {
    test.setTimeout(300_000);
    const page = await browser.newPage({ viewport: { width, height } });
    const bad: string[] = [];
    for (const s of slides) {
      await page.goto(`./#/${s.n}`);
      await expect(page.locator('#app')).toHaveAttribute('data-slide', String(s.n));
      for (const id of s.widgets) await expect(page.locator(`[data-widget="${id}"]`)).toHaveAttribute('data-ready', 'true');
      // The fit runs on the next frames after the widgets change size (a plot or a status line
      // may arrive after the ready signal), so the page gets a few seconds to settle.
      const measure = () => page.evaluate(() => ({ w: document.documentElement.scrollWidth, h: document.documentElement.scrollHeight }));
      const over = (m: { w: number; h: number }) => m.w > width + 1 || (width > height && m.h > height + 1);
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
}
