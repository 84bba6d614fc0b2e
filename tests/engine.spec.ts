// The engine as a whole: every catalog scene renders the same pixels natively (the CLI) and in
// the browser (wasm in the worker pool); frames split into bands across workers are the frames
// of one worker; a drag whose frames span several bands ends on the right frame.

import { test, expect, atSlide } from './fixtures';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const listing = JSON.parse(readFileSync('web/src/engine/generated/catalog.json', 'utf8')) as { scenes: { name: string }[] };
const CLI = ['wasm/target/debug/illum', 'wasm/target/release/illum'].find((p) => existsSync(p));
const W = 96;
const H = 72;

/** Pixels of PNG files decoded by the browser, and of the engine's render of the same scene. */
async function compareInBrowser(page: import('@playwright/test').Page, scene: string, pngs: string[]) {
  return page.evaluate(
    async ({ scene, pngs, w, h }) => {
      const engine = (window as any).illum.engine;
      const r = await engine.render('round-trip', scene, {}, w, h, { bands: 1 });
      const out = [];
      for (let i = 0; i < pngs.length; i++) {
        // Decoded by hand: the site's Content-Security-Policy allows no fetch of data: URLs.
        const blob = new Blob([Uint8Array.from(atob(pngs[i]), (c) => c.charCodeAt(0))], { type: 'image/png' });
        const bmp = await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
        const c = new OffscreenCanvas(bmp.width, bmp.height);
        const g = c.getContext('2d')!;
        g.drawImage(bmp, 0, 0);
        const native = g.getImageData(0, 0, bmp.width, bmp.height).data;
        const wasm = r.images[i].pixels as Uint8ClampedArray;
        let differ = 0, worst = 0;
        for (let k = 0; k < native.length; k++) {
          const d = Math.abs(native[k] - wasm[k]);
          if (d) differ++;
          worst = Math.max(worst, d);
        }
        out.push({ same: native.length === wasm.length, differ, worst, bytes: native.length });
      }
      return { images: r.images.length, out };
    },
    { scene, pngs, w: W, h: H },
  );
}

test('every catalog scene renders the same natively and in the browser', async ({ page, problems }) => {
  test.skip(!CLI, 'the native CLI is not built (cargo test builds it)');
  const dir = mkdtempSync(join(tmpdir(), 'illum-rt-'));
  await page.goto('./#/1');
  await page.waitForFunction(() => (window as any).illum?.engine);
  for (const s of listing.scenes) {
    const out = JSON.parse(
      execFileSync(CLI!, ['render', '--scene', s.name, '--width', String(W), '--height', String(H), '--out', join(dir, `${s.name}.png`), '--json']).toString(),
    );
    const pngs = (out.images as string[]).map((p) => readFileSync(p).toString('base64'));
    const r = await compareInBrowser(page, s.name, pngs);
    expect(r.images, s.name).toBe(pngs.length);
    for (const img of r.out) {
      expect(img.same, s.name).toBe(true);
      // Documented tolerance: the native and the wasm builds use different libm routines for
      // pow, sin and cos, which may round the last bit differently; a byte can then move by 1.
      expect(img.worst, s.name).toBeLessThanOrEqual(1);
      expect(img.differ / img.bytes, s.name).toBeLessThan(0.005);
    }
  }
  expect(problems.list).toEqual([]);
});

test('a frame shared by the pool is the frame of one worker, pixel for pixel', async ({ page }) => {
  await page.goto('./#/1');
  await page.waitForFunction(() => (window as any).illum?.engine);
  const r = await page.evaluate(async () => {
    const engine = (window as any).illum.engine;
    const results = [];
    for (const [scene, params] of [
      ['polygon-scene', { mesh: 'teapot', tessellation: 6 }],
      ['lambert-sphere', { samples: 2 }],
    ] as const) {
      const one = await engine.render('pool', scene, params, 200, 150, { bands: 1 });
      const many = await engine.render('pool', scene, params, 200, 150, { bands: 5 });
      let differ = 0;
      for (let k = 0; k < one.pixels.length; k++) if (one.pixels[k] !== many.pixels[k]) differ++;
      results.push({ scene, differ, bands: [one.bands, many.bands], work: [one.stats.work, many.stats.work], size: engine.size });
    }
    return results;
  });
  for (const x of r) {
    expect(x.bands, x.scene).toEqual([1, 5]);
    expect(x.differ, x.scene).toBe(0);
    expect(x.work[1], x.scene).toEqual(x.work[0]);
  }
});

test('a cheap frame is split where the last frame’s work halves, one band per worker, pixel for pixel the same', async ({ page }) => {
  await page.goto('./#/1');
  await page.waitForFunction(() => (window as any).illum?.engine);
  const r = await page.evaluate(async () => {
    const engine = (window as any).illum.engine;
    const params = { mesh: 'teapot', tessellation: 6 };
    const one = await engine.render('balance', 'polygon-scene', params, 512, 512, { bands: 1 });
    const frames = [];
    for (let i = 0; i < 3; i++) {
      const f = await engine.render('balance', 'polygon-scene', params, 512, 512);
      let differ = 0;
      for (let k = 0; k < one.pixels.length; k++) if (one.pixels[k] !== f.pixels[k]) differ++;
      frames.push({ bands: f.bandRows, ms: f.bandMs, differ, work: f.stats.work });
    }
    return { size: engine.size, frames, work: one.stats.work };
  });
  // The first frame knows nothing yet: equal bands, two per worker.
  expect(r.frames[0].bands.length).toBe(r.size * 2);
  const sizes0 = r.frames[0].bands.map(([s, e]: number[]) => e - s);
  expect(Math.max(...sizes0) - Math.min(...sizes0)).toBeLessThanOrEqual(1);
  for (const f of r.frames) {
    expect(f.differ).toBe(0);
    expect(f.work).toEqual(r.work);
    expect(f.bands[0][0]).toBe(0);
    expect(f.bands[f.bands.length - 1][1]).toBe(512);
  }
  if (r.size > 1) {
    // Later frames: after a frame whose bands took under 50 ms per worker (the client's
    // ONE_BAND_PER_WORKER_MS), one band per worker, cut by the work (the teapot does not fill the
    // rows evenly, so the bands are not equal).
    for (let i = 1; i < r.frames.length; i++) {
      const cheap = r.frames[i - 1].ms.reduce((a: number, b: number) => a + b, 0) / r.size < 50;
      expect(r.frames[i].bands.length).toBe(cheap ? r.size : r.size * 2);
      const sizes = r.frames[i].bands.map(([s, e]: number[]) => e - s);
      expect(Math.max(...sizes) - Math.min(...sizes)).toBeGreaterThan(1);
    }
  }
});

test('a drag whose frames span several bands ends on the frame of its last state', async ({ page }) => {
  await page.goto('./#/10?lambert-sphere=%7B%22samples%22%3A12%7D');
  const root = page.locator('[data-widget=lambert-sphere]');
  await expect(root).toHaveAttribute('data-samples-shown', '12');
  const img = root.locator('canvas[data-role=image]');
  const box = (await img.boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.3);
  await page.mouse.down();
  for (let i = 1; i <= 25; i++) await page.mouse.move(box.x + box.width * (0.3 + i * 0.015), box.y + box.height * (0.3 + i * 0.01));
  await page.mouse.up();
  await expect(root).toHaveAttribute('data-samples-shown', '12');
  // Let the last frame land, then compare the canvas with a fresh render of the shown state.
  await page.waitForTimeout(300);
  await expect(root).toHaveAttribute('data-samples-shown', '12');
  const same = await page.evaluate(async () => {
    const root = document.querySelector('[data-widget=lambert-sphere]') as HTMLElement;
    const state = JSON.parse(root.dataset.state!);
    const c = root.querySelector('canvas[data-role=image]') as HTMLCanvasElement;
    const shown = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const r = await (window as any).illum.engine.render('check', 'lambert-sphere', state, c.width, c.height, { bands: 1 });
    let differ = 0;
    for (let k = 0; k < shown.length; k++) if (shown[k] !== r.pixels[k]) differ++;
    return { differ, bands: root.querySelector('[data-role=status]')!.textContent };
  });
  expect(same.differ).toBe(0);
  expect(same.bands).toMatch(/\d bands?/);
  await atSlide(page, 10);
});
