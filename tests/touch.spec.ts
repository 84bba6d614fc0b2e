// Touch: real touch input through the browser (DevTools Input.dispatchTouchEvent, so the browser
// makes the pointer events itself): a touch drag in a widget moves what it drags and never turns
// the slide; a swipe on the slide text does. And key P opens the presenter view.

import { test, expect, atSlide } from './fixtures';
import type { Page } from '@playwright/test';

test.use({ hasTouch: true });

const W = '[data-widget=lambert-sphere]';
const state = async (page: Page) => JSON.parse((await page.locator(W).getAttribute('data-state')) ?? '{}');

/** A one-finger drag from (x0, y0) by (dx, dy) in `steps` moves, in page coordinates. */
async function touchDrag(page: Page, x0: number, y0: number, dx: number, dy: number, steps = 8) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: x0, y: y0 }] });
  for (let i = 1; i <= steps; i++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x0 + (dx * i) / steps, y: y0 + (dy * i) / steps }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

test('a touch drag on the sphere moves the light and leaves the slide alone', async ({ page, problems }) => {
  await page.goto('./#/10');
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true');
  const l0 = (await state(page)).light as number[];
  const box = (await page.locator(`${W} canvas[data-role=image]`).boundingBox())!;
  // From the centre to the right edge of the sphere: the light swings to +x.
  await touchDrag(page, box.x + box.width / 2, box.y + box.height / 2, box.width * 0.3, 0);
  await expect.poll(async () => (await state(page)).light[0]).toBeGreaterThan(Math.max(l0[0], 0.3));
  await page.waitForTimeout(300);
  await atSlide(page, 10);
  expect(problems.list).toEqual([]);
});

test('a touch swipe on the slide text turns the slide both ways', async ({ page, problems }) => {
  await page.goto('./#/10');
  await expect(page.locator(W)).toHaveAttribute('data-ready', 'true');
  const box = (await page.locator('[data-role=slide]').boundingBox())!;
  const y = box.y + Math.min(box.height / 2, 200);
  await touchDrag(page, box.x + box.width * 0.7, y, -box.width * 0.4, 0);
  await atSlide(page, 11);
  await touchDrag(page, box.x + box.width * 0.3, y, box.width * 0.4, 0);
  await atSlide(page, 10);
  expect(problems.list).toEqual([]);
});

test('key P opens the presenter view of the same slide in a new window', async ({ page, context, problems }) => {
  await page.goto('./#/12');
  await atSlide(page, 12);
  const opened = context.waitForEvent('page');
  await page.keyboard.press('p');
  const presenter = await opened;
  await presenter.waitForLoadState();
  expect(presenter.url()).toContain('?presenter');
  await atSlide(presenter, 12);
  await expect(presenter.locator('[data-role=timer]')).toBeVisible();
  await expect(presenter.locator('[data-role=notes]')).toBeVisible();
  expect(problems.list).toEqual([]);
});
