// Shared test fixtures: the slides as the files define them (read independently of the app's own
// loader), and a page that records console errors, page errors and failed requests.

import { test as base, expect, type Locator, type Page } from '@playwright/test';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const slidesDir = fileURLToPath(new URL('../slides/', import.meta.url));

export interface SlideMeta {
  n: number;
  title: string;
  section: string;
  widgets: string[];
}

function unquote(v: string): string {
  v = v.trim();
  if (v.startsWith('"')) return JSON.parse(v) as string;
  if (v.startsWith("'")) return v.slice(1, -1).replace(/''/g, "'");
  return v;
}

export const slides: SlideMeta[] = readdirSync(slidesDir)
  .filter((f) => f.endsWith('.md'))
  .sort()
  .map((f) => {
    const text = readFileSync(join(slidesDir, f), 'utf8');
    const fm = /^---\n([\s\S]*?)\n---/.exec(text)![1];
    const get = (k: string) => new RegExp(`^${k}:(.*)$`, 'm').exec(fm)?.[1] ?? '';
    const w = get('widgets').trim().replace(/^\[|\]$/g, '');
    return {
      n: Number(get('n')),
      title: unquote(get('title')),
      section: unquote(get('section')),
      widgets: w.trim() ? w.split(',').map((s) => s.trim()) : [],
    };
  });

export interface Problems {
  list: string[];
}

export const test = base.extend<{ problems: Problems }>({
  problems: async ({ page }, use) => {
    const problems: Problems = { list: [] };
    page.on('console', (m) => {
      if (m.type() === 'error') problems.list.push(`console: ${m.text()}`);
    });
    page.on('pageerror', (e) => problems.list.push(`pageerror: ${e.message}`));
    page.on('requestfailed', (r) => {
      // A reload or navigation cancels what the old page was still loading: not a failure.
      if (r.failure()?.errorText === 'net::ERR_ABORTED') return;
      problems.list.push(`requestfailed: ${r.url()} (${r.failure()?.errorText})`);
    });
    page.on('response', (r) => {
      if (r.status() >= 400) problems.list.push(`HTTP ${r.status()}: ${r.url()}`);
    });
    await use(problems);
  },
});

export { expect };

/** Waits until the deck shows slide n. */
export async function atSlide(page: Page, n: number) {
  await expect(page.locator('#app')).toHaveAttribute('data-slide', String(n));
}

/** Waits until `el`'s box has stayed the same for `ms`. A widget may still grow after its first
 * frame (a plot's data or a longer status come later) and the deck then refits the column to the
 * screen, so that a control moves: a click aimed just before lands beside it. */
export async function settled(el: Locator, ms = 400) {
  let last = '';
  let since = Date.now();
  await expect
    .poll(
      async () => {
        const box = JSON.stringify(await el.boundingBox());
        if (box !== last) [last, since] = [box, Date.now()];
        return Date.now() - since >= ms;
      },
      { intervals: [50] },
    )
    .toBe(true);
}

/** Number of distinct RGBA values in a canvas: 1 means a constant (blank) image. */
export async function distinctColours(page: Page, selector: string): Promise<number> {
  return page.locator(selector).first().evaluate((c: HTMLCanvasElement) => {
    const g = c.getContext('2d')!;
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < d.length; i += 4) seen.add((d[i] << 24) | (d[i + 1] << 16) | (d[i + 2] << 8) | d[i + 3]);
    return seen.size;
  });
}

/** A cheap fingerprint of a canvas's pixels. */
export async function canvasHash(page: Page, selector: string): Promise<string> {
  return page.locator(selector).first().evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let h1 = 0x811c9dc5, h2 = 0;
    for (let i = 0; i < d.length; i++) {
      h1 = Math.imul(h1 ^ d[i], 16777619);
      h2 = (h2 + d[i] * (i % 251)) >>> 0;
    }
    return `${h1 >>> 0}:${h2}`;
  });
}

/** Watches, from the page's start, each widget's moment of `data-ready`: a picture canvas shown
 * then (not a plot's, which fills in later by design) that has not a single painted pixel means
 * the widget said ready before all its pictures were on screen. `blankAtReady` lists them. */
export async function watchBlankAtReady(page: Page) {
  await page.addInitScript(() => {
    const blank: string[] = [];
    (window as unknown as { blankAtReady: string[] }).blankAtReady = blank;
    const checked = new WeakSet<Element>();
    new MutationObserver((changes) => {
      for (const c of changes) {
        const el = c.target as HTMLElement;
        if (el.dataset.ready !== 'true' || checked.has(el)) continue;
        checked.add(el);
        for (const cv of el.querySelectorAll<HTMLCanvasElement>('canvas')) {
          if (cv.closest('.uplot') || cv.offsetParent === null || cv.width === 0 || cv.height === 0) continue;
          const g = cv.getContext('2d', { willReadFrequently: true });
          if (!g) continue;
          const d = g.getImageData(0, 0, cv.width, cv.height).data;
          let painted = false;
          for (let i = 3; i < d.length && !painted; i += 4) painted = d[i] > 0;
          if (!painted) blank.push(`${el.dataset.widget}/${cv.dataset.role ?? cv.className}`);
        }
      }
    }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
  });
}

export const blankAtReady = (page: Page) => page.evaluate(() => (window as unknown as { blankAtReady: string[] }).blankAtReady);
