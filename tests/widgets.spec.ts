import { test, expect, slides, atSlide, distinctColours, canvasHash, settled, watchBlankAtReady, blankAtReady } from './fixtures';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const axe = readFileSync(fileURLToPath(new URL('../node_modules/axe-core/axe.min.js', import.meta.url)), 'utf8');

const W = '[data-widget=lambert-sphere]';
const IMG = `${W} canvas[data-role=image]`;

for (const s of slides.filter((s) => s.widgets.length > 0)) {
  // One visit of each slide checks three things: its widgets (ready, a real picture), that it
  // fits the 1280×720 screen without scrolling, and that axe-core finds no serious or critical
  // accessibility violation on it, widgets included. (The phone's 360×640 is in layout.spec.)
  test(`slide ${s.n} (${s.title}): every widget becomes ready with a non-constant canvas; it fits 1280×720; axe finds nothing serious`, async ({ page, problems }) => {
    await watchBlankAtReady(page);
    await page.goto(`./#/${s.n}`);
    await atSlide(page, s.n);
    for (const id of s.widgets) {
      // Several widgets on a slide sit behind tabs.
      if (s.widgets.length > 1) await page.locator(`[data-tab="${id}"]`).click();
      const root = page.locator(`[data-widget="${id}"]`);
      await expect(root).toHaveAttribute('data-ready', 'true');
      const ms = Number(await root.getAttribute('data-frame-ms'));
      expect(ms).toBeGreaterThan(0);
      JSON.parse((await root.getAttribute('data-state'))!);
      const canvases = await root.locator('canvas').all();
      for (const c of canvases) await expect(c).toBeVisible();
      // Some pictures are flat by design (a sphere with k_d = 0, silhouettes under ambient light
      // only): the widget as a whole must show a real picture.
      let most = 0;
      for (let k = 0; k < canvases.length; k++) most = Math.max(most, await distinctColours(page, `[data-widget="${id}"] canvas >> nth=${k}`));
      expect(most).toBeGreaterThan(16);
    }
    // Ready means every picture is on screen: none was still blank at that moment.
    expect(await blankAtReady(page)).toEqual([]);
    // The fit runs on the next frames after the widgets change size (a plot or a status line
    // may arrive after the ready signal), so the page gets a few seconds to settle.
    const size = () => page.evaluate(() => ({ w: document.documentElement.scrollWidth, h: document.documentElement.scrollHeight }));
    const over = (m: { w: number; h: number }) => m.w > 1281 || m.h > 721;
    let m = await size();
    for (let k = 0; k < 30 && over(m); k++) {
      await page.waitForTimeout(100);
      m = await size();
    }
    expect(over(m), `the page is ${m.w}×${m.h}, more than the 1280×720 screen`).toBe(false);
    // Every plot shown fills its place: no narrower than the 160 px Plot draws at least, and
    // its canvas no wider than its container (a plot drawn wider than its place once held a
    // tab open, slides 28 and 29).
    const plots = () =>
      page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>('.uplot')]
          .filter((p) => p.offsetParent !== null)
          .map((p) => ({ root: p.getBoundingClientRect().width, canvas: p.querySelector('canvas')!.getBoundingClientRect().width, place: p.parentElement!.clientWidth })),
      );
    const misfit = (p: { root: number; canvas: number; place: number }) => p.root < 159.5 || p.canvas > p.place + 1;
    await expect.poll(async () => (await plots()).filter(misfit), { timeout: 3000 }).toEqual([]);
    await page.evaluate(axe);
    const violations = await page.evaluate(async () => {
      const r = await (window as any).axe.run(document, { resultTypes: ['violations'] });
      return r.violations
        .filter((v: any) => v.impact === 'serious' || v.impact === 'critical')
        .map((v: any) => `${v.id} (${v.impact}) at ${v.nodes.map((n: any) => n.target.join(' ')).slice(0, 3).join('; ')}`);
    });
    expect(violations).toEqual([]);
    expect(problems.list).toEqual([]);
  });
}

test('moving the k_d slider changes the pixels and the state', async ({ page, problems }) => {
  await page.goto('./#/10');
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true');
  const before = await canvasHash(page, IMG);
  await page.locator(`${W} input[data-param=kd]`).fill('0.25');
  await expect.poll(async () => JSON.parse((await page.locator(W).getAttribute('data-state'))!).kd).toBe(0.25);
  await expect.poll(() => canvasHash(page, IMG)).not.toBe(before);
  // The state is in the URL: a reload restores it.
  await expect(page).toHaveURL(/lambert-sphere=.*kd%22%3A0\.25/);
  await page.reload();
  await expect(page.locator(`${W} input[data-param=kd]`)).toHaveValue('0.25');
  expect(problems.list).toEqual([]);
});

test('the arrow keys on a focused slider move the slider, not the deck', async ({ page }) => {
  await page.goto('./#/7');
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true');
  const kd = page.locator(`${W} input[data-param=kd]`);
  const v0 = Number(await kd.inputValue());
  await kd.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await atSlide(page, 7);
  expect(Number(await kd.inputValue())).toBeCloseTo(v0 + 0.02, 5);
  await page.keyboard.press('ArrowLeft');
  await atSlide(page, 7);
  // Away from the control the keys turn the slide again.
  await kd.blur();
  await page.keyboard.press('ArrowRight');
  await atSlide(page, 8);
});

test('dragging on the image moves the light', async ({ page }) => {
  await page.goto('./#/8');
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true');
  const light0 = JSON.parse((await page.locator(W).getAttribute('data-state'))!).light;
  const before = await canvasHash(page, IMG);
  await settled(page.locator(W));
  const box = (await page.locator(IMG).boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + box.width * (0.5 + i * 0.03), box.y + box.height * (0.5 + i * 0.02));
  await page.mouse.up();
  // Dragged right and down: the light comes from the lower right. (The state shown passes
  // through the drag's earlier points first, so the last one is waited for.)
  const light = async () => JSON.parse((await page.locator(W).getAttribute('data-state'))!).light as number[];
  await expect.poll(light).not.toEqual(light0);
  await expect.poll(async () => (await light())[0]).toBeGreaterThan(0.2);
  expect((await light())[1]).toBeLessThan(-0.1);
  await expect.poll(() => canvasHash(page, IMG)).not.toBe(before);
});

test('samples per pixel: the log-log curve is measured and the setting marked', async ({ page, problems }) => {
  await page.goto('./#/11');
  const root = page.locator(W);
  await expect(root).toHaveAttribute('data-curve-points', '8');
  await root.locator('select[data-param=samples]').selectOption('4');
  await expect(root).toHaveAttribute('data-samples-shown', '4');
  await expect(root.locator('[data-role=plot-caption]')).toContainText('now 4×4');
  expect(await distinctColours(page, `${W} [data-role=plot] canvas`)).toBeGreaterThan(2);
  expect(problems.list).toEqual([]);
});

test('a deep link restores the widget state; a bad one falls back with a message', async ({ page, problems }) => {
  const state = { ka: 0.3, ia: 0.5, kd: 0.4, il: 2, light: [0, 0, 1], samples: 2 };
  await page.goto(`./#/10?lambert-sphere=${encodeURIComponent(JSON.stringify(state))}`);
  const root = page.locator(W);
  await expect(root).toHaveAttribute('data-ready', 'true');
  expect(JSON.parse((await root.getAttribute('data-state'))!)).toEqual(state);
  await expect(root.locator('input[data-param=il]')).toHaveValue('2');
  await page.goto(`./#/10?lambert-sphere=${encodeURIComponent(JSON.stringify({ kd: 9, samples: 5 }))}`);
  await expect(root.locator('[data-role=notice]')).toContainText('kd');
  await expect(root).toHaveAttribute('data-ready', 'true');
  expect(JSON.parse((await root.getAttribute('data-state'))!).kd).toBe(0.8);
  expect(problems.list).toEqual([]);
});

test('a panic in the core is shown in the widget and the engine recovers', async ({ page }) => {
  await page.goto('./#/10');
  const root = page.locator(W);
  await expect(root).toHaveAttribute('data-ready', 'true');
  const reply = await page.evaluate(() => (window as any).illum.testPanic('boom'));
  expect(reply).toContain('test panic: boom');
  await expect(root.locator('[data-role=error]')).toContainText('boom');
  expect(await page.evaluate(() => (window as any).illum.engine.stats.restarts)).toBeGreaterThanOrEqual(1);
  // The next change renders again with a fresh worker.
  const before = await canvasHash(page, IMG);
  await root.locator('input[data-param=kd]').fill('0.33');
  await expect(root.locator('[data-role=error]')).toBeHidden();
  await expect.poll(() => canvasHash(page, IMG)).not.toBe(before);
  // The deck never froze.
  await root.locator('input[data-param=kd]').blur();
  await page.keyboard.press('ArrowRight');
  await atSlide(page, 11);
});

test('while dragging, stale requests are dropped', async ({ page }) => {
  await page.goto('./#/10');
  const root = page.locator(W);
  await expect(root).toHaveAttribute('data-ready', 'true');
  await root.locator('select[data-param=samples]').selectOption('16');
  await expect(root).toHaveAttribute('data-samples-shown', '16');
  const kd = root.locator('input[data-param=kd]');
  // Fire many input events in one task: only the first and the last can reach the worker.
  const stats = await kd.evaluate((el: HTMLInputElement) => {
    const engine = (window as any).illum.engine;
    const sent0 = engine.stats.sent;
    for (let i = 0; i < 40; i++) {
      el.value = String(0.2 + i * 0.01);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }
    return { sent: engine.stats.sent - sent0, dropped: engine.stats.dropped };
  });
  expect(stats.sent).toBeLessThanOrEqual(2);
  expect(stats.dropped).toBeGreaterThanOrEqual(30);
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-state'))!).kd).toBeCloseTo(0.59, 5);
  await expect(root).toHaveAttribute('data-samples-shown', '16');
});
