import { test, expect, slides, atSlide } from './fixtures';
import { existsSync, readFileSync } from 'node:fs';

test('the lecture has 133 slides, numbered 0..132', () => {
  expect(slides.length).toBe(133);
  slides.forEach((s, i) => expect(s.n).toBe(i));
});

test('walk every slide with the keyboard, forward and back', async ({ page, problems }) => {
  test.setTimeout(180_000);
  await page.goto('./');
  await atSlide(page, 0);
  const slide = page.locator('[data-role=slide]');
  const counter = page.locator('[data-role=counter]');
  const section = page.locator('[data-role=section]');
  const keys = ['ArrowRight', 'Space', 'PageDown'];
  for (let i = 0; i < slides.length; i++) {
    const s = slides[i];
    await atSlide(page, s.n);
    await expect(slide).toHaveAttribute('data-title', s.title);
    await expect(slide.locator('h1')).toBeVisible();
    await expect(counter).toHaveText(`${i + 1} / 133`);
    await expect(section).toHaveText(s.section);
    await expect(slide.locator('.math-error')).toHaveCount(0);
    if (i < slides.length - 1) await page.keyboard.press(keys[i % keys.length]);
  }
  // Past the end stays at the end.
  await page.keyboard.press('ArrowRight');
  await atSlide(page, 132);
  for (let i = slides.length - 1; i >= 0; i--) {
    await atSlide(page, slides[i].n);
    await expect(slide).toHaveAttribute('data-title', slides[i].title);
    if (i > 0) await page.keyboard.press(i % 2 ? 'ArrowLeft' : 'PageUp');
  }
  await page.keyboard.press('End');
  await atSlide(page, 132);
  await page.keyboard.press('Home');
  await atSlide(page, 0);
  expect(problems.list).toEqual([]);
});

test('deep links survive reload and back/forward', async ({ page, problems }) => {
  await page.goto('./#/25');
  await atSlide(page, 25);
  await expect(page.locator('[data-role=slide]')).toHaveAttribute('data-title', 'Gouraud Shading');
  await page.reload();
  await atSlide(page, 25);
  await page.keyboard.press('ArrowRight');
  await atSlide(page, 26);
  await expect(page).toHaveURL(/#\/26$/);
  await page.goBack();
  await atSlide(page, 25);
  await page.goForward();
  await atSlide(page, 26);
  expect(problems.list).toEqual([]);
});

test('a malformed link shows a message and the deck keeps working', async ({ page, problems }) => {
  await page.goto('./#/999');
  await expect(page.locator('.notice[data-role=notice]')).toContainText('no slide 999');
  await page.goto('./#/10?lambert-sphere=%7B');
  await expect(page.locator('.widget-notice')).toContainText('Ignored part of the link');
  await expect(page.locator('[data-widget=lambert-sphere]')).toHaveAttribute('data-ready', 'true');
  await page.goto('./#/not-a-slide');
  await expect(page.locator('.notice[data-role=notice]')).toContainText('Could not read the link');
  await page.goto('./#/abc');
  await atSlide(page, 0);
  await page.keyboard.press('ArrowRight');
  await atSlide(page, 1);
  await expect(page.locator('.notice[data-role=notice]')).toBeHidden();
  expect(problems.list).toEqual([]);
});

test('the overview lists every slide by section and jumps to the one clicked', async ({ page, problems }) => {
  await page.goto('./#/3');
  await page.keyboard.press('o');
  const overview = page.locator('[data-role=overview]');
  await expect(overview).toBeVisible();
  await expect(overview.locator('[data-goto]')).toHaveCount(133);
  const sections = [...new Set(slides.map((s) => s.section))];
  await expect(overview.locator('h3')).toHaveText(sections);
  const target = slides.find((s) => s.title === 'Progressive Refinement Radiosity (1)')!;
  await overview.locator(`[data-goto="${target.n}"]`).click();
  await expect(overview).toBeHidden();
  await atSlide(page, target.n);
  await page.keyboard.press('O');
  await expect(overview).toBeVisible();
  // The deck behind does not move while the overview has the keys; Enter picks the focused slide.
  await page.keyboard.press('ArrowRight');
  await atSlide(page, target.n);
  await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  await expect(overview).toBeHidden();
  await atSlide(page, target.n + 1);
  await page.keyboard.press('O');
  await page.keyboard.press('Escape');
  await expect(overview).toBeHidden();
  expect(problems.list).toEqual([]);
});

test('F toggles fullscreen', async ({ page }) => {
  await page.goto('./#/2');
  await page.keyboard.press('f');
  await expect.poll(() => page.evaluate(() => document.fullscreenElement !== null)).toBe(true);
  await page.keyboard.press('f');
  await expect.poll(() => page.evaluate(() => document.fullscreenElement !== null)).toBe(false);
  await atSlide(page, 2);
});

test('on a phone in portrait the widget sits below the slide', async ({ browser }) => {
  const page = await browser.newPage({ viewport: { width: 390, height: 844 } });
  await page.goto('./#/10');
  const widget = page.locator('[data-widget=lambert-sphere]');
  await expect(widget).toHaveAttribute('data-ready', 'true');
  const text = await page.locator('[data-role=slide]').boundingBox();
  const box = await widget.boundingBox();
  expect(box!.y).toBeGreaterThanOrEqual(text!.y + text!.height - 1);
  expect(box!.x + box!.width).toBeLessThanOrEqual(391);
  await page.close();
});

test('the built site loads KaTeX and the favicon from itself', async ({ page, problems, baseURL }) => {
  const external: string[] = [];
  page.on('request', (r) => {
    if (!r.url().startsWith(baseURL!) && !r.url().startsWith('data:') && !r.url().startsWith('blob:'))
      external.push(r.url());
  });
  await page.goto('./#/20');
  await expect(page.locator('.katex').first()).toBeVisible();
  const icon = await page.locator('link[rel=icon]').getAttribute('href');
  const res = await page.request.get(new URL(icon!, page.url()).href);
  expect(res.status()).toBe(200);
  expect(external).toEqual([]);
  expect(problems.list).toEqual([]);
});

// The Content-Security-Policy of the built page and of the single file: scripts only from the
// site (or by hash), never inline or eval'd (compiling wasm is allowed), and a walk over widget
// slides of every part of the lecture breaks none of it.
test('the Content-Security-Policy allows no inline script and no eval, and nothing breaks it', async ({ page, problems }) => {
  const scriptSrc = (html: string) => {
    const policy = /<meta http-equiv="Content-Security-Policy" content="([^"]*)"/.exec(html)?.[1] ?? '';
    return policy.split(';').map((d) => d.trim()).find((d) => d.startsWith('script-src')) ?? '';
  };
  const files = ['../dist/index.html', '../dist-single/index.html'].map((f) => new URL(f, import.meta.url)).filter((u) => existsSync(u));
  expect(files.length).toBeGreaterThan(0);
  for (const f of files) {
    const src = scriptSrc(readFileSync(f, 'utf8'));
    expect(src, f.pathname).toContain("'wasm-unsafe-eval'");
    expect(src, f.pathname).not.toMatch(/'unsafe-inline'|'unsafe-eval'/);
  }
  await page.addInitScript(() => {
    (window as unknown as { violations: string[] }).violations = [];
    document.addEventListener('securitypolicyviolation', (e) => (window as unknown as { violations: string[] }).violations.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  for (const n of [10, 30, 50, 66, 80, 100, 120]) {
    await page.goto(`./#/${n}`);
    await expect(page.locator('[data-widget]').first()).toHaveAttribute('data-ready', 'true');
  }
  expect(await page.evaluate(() => (window as unknown as { violations: string[] }).violations)).toEqual([]);
  expect(problems.list).toEqual([]);
});

// A link's field that a widget does not have is named in the widget's message and dropped, on
// every widget kind; the widget's own state, sent back in a link, has no such field.
test('every widget names an unknown field of its link and drops it', async ({ page, problems }) => {
  test.setTimeout(240_000);
  const seen = new Set<string>();
  const wrong: string[] = [];
  for (const s of slides) {
    for (const id of s.widgets) {
      if (seen.has(id)) continue;
      seen.add(id);
      await page.goto(`./#/${s.n}`);
      const first = page.locator(`[data-widget="${id}"]`);
      await expect(first).toHaveAttribute('data-ready', 'true');
      const own = JSON.parse((await first.getAttribute('data-state')) ?? '{}');
      await page.goto(`./#/${s.n}?${id}=${encodeURIComponent(JSON.stringify({ ...own, zzz_unknown: 1 }))}`);
      const root = page.locator(`[data-widget="${id}"]`);
      await expect(root).toHaveAttribute('data-ready', 'true');
      const text = (await root.textContent()) ?? '';
      if (!/'zzz_unknown' is not a field/.test(text) && !/zzz_unknown[^.]*unknown|unknown[^.]*zzz_unknown/.test(text)) wrong.push(`${s.n} ${id}: not named`);
      if (/are not fields/.test(text)) wrong.push(`${s.n} ${id}: its own fields called unknown: ${text.slice(0, 160)}`);
      expect(await root.getAttribute('data-state')).not.toContain('zzz_unknown');
    }
  }
  expect(wrong).toEqual([]);
  expect(problems.list).toEqual([]);
});
