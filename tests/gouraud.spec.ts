// The Gouraud widgets of issue 3: the scanline stepper (slides 24–27) and the Mach-band profile
// (slides 28–29). Numbers shown are checked against the slide formulas computed here,
// independently of the core.

import type { Page } from '@playwright/test';
import { test, expect, atSlide, canvasHash } from './fixtures';

const GS = '[data-widget=gouraud-stepper]';
const GRID = `${GS} canvas[data-role=image]`;
const MB = '[data-widget=mach-bands]';

interface V {
  x: number;
  y: number;
  i: number;
}
const TRI: V[] = [
  { x: 3, y: 1, i: 0.9 },
  { x: 1, y: 11, i: 0.1 },
  { x: 15, y: 9, i: 0.5 },
];

/** Slide 26 on scanline y_s: the two crossed edges (upper endpoint 1, lower 2), left one first. */
function slide26(tri: V[], ys: number) {
  const crossings = [
    [0, 1],
    [1, 2],
    [2, 0],
  ]
    .map(([a, b]) => (tri[a].y < tri[b].y ? [tri[a], tri[b]] : [tri[b], tri[a]]))
    .filter(([v1, v2]) => v1.y <= ys && ys < v2.y)
    .map(([v1, v2]) => ({
      x: v1.x + ((ys - v1.y) * (v2.x - v1.x)) / (v2.y - v1.y),
      I: ((ys - v2.y) / (v1.y - v2.y)) * v1.i + ((v1.y - ys) / (v1.y - v2.y)) * v2.i,
    }))
    .sort((p, q) => p.x - q.x);
  expect(crossings).toHaveLength(2);
  const [p4, p5] = crossings;
  const ip = (xp: number) => ((p5.x - xp) / (p5.x - p4.x)) * p4.I + ((xp - p4.x) / (p5.x - p4.x)) * p5.I;
  return { x4: p4.x, i4: p4.I, x5: p5.x, i5: p5.I, ip };
}

async function state(page: Page, sel: string) {
  return JSON.parse((await page.locator(sel).getAttribute('data-state'))!);
}
const num = async (page: Page, sel: string, attr: string) => Number(await page.locator(sel).getAttribute(attr));

function link(n: number, id: string, s: unknown) {
  return `./#/${n}?${id}=${encodeURIComponent(JSON.stringify(s))}`;
}

test('stepping moves the scanline and shows the slide-26 numbers', async ({ page, problems }) => {
  await page.goto(link(26, 'gouraud-stepper', { tri: TRI, evaluation: 'direct', step: 0 }));
  const root = page.locator(GS);
  await expect(root).toHaveAttribute('data-ready', 'true');
  // The first scanline is the first row whose centre is at or below the top vertex.
  const first = Math.ceil(Math.min(...TRI.map((v) => v.y)) - 0.5);
  await expect(root).toHaveAttribute('data-scanline', String(first));
  // Rows 1 and 3 cross edges 1–2 and 1–3; row 9 lies below vertex 3 and crosses edge 3–2.
  for (const row of [first, first + 2, first + 8]) {
    if (row !== first) {
      const before = await canvasHash(page, GRID);
      const clicks = row - Number(await root.getAttribute('data-scanline'));
      for (let k = 0; k < clicks; k++) await root.locator('[data-role=next-line]').click();
      await expect(root).toHaveAttribute('data-scanline', String(row));
      expect(await canvasHash(page, GRID)).not.toBe(before);
    }
    const want = slide26(TRI, row + 0.5);
    for (const [role, v] of [['formula-i4', want.i4], ['formula-i5', want.i5]] as const) {
      const f = root.locator(`[data-role=${role}]`);
      expect(Number(await f.getAttribute('data-value'))).toBeCloseTo(v, 12);
      await expect(f).toContainText(v.toFixed(4));
    }
    // The caption names the edge points.
    await expect(root.locator('[data-role=math]')).toContainText(want.x4.toFixed(4));
    await expect(root.locator('[data-role=math]')).toContainText(want.x5.toFixed(4));
  }
  // One step further: the first pixel of the scanline, whose centre is the first at or right of x4.
  const row = Number(await root.getAttribute('data-scanline'));
  const want = slide26(TRI, row + 0.5);
  const before = await canvasHash(page, GRID);
  await root.locator('[data-role=forward]').click();
  const column = Math.ceil(want.x4 - 0.5);
  await expect(root).toHaveAttribute('data-pixel', String(column));
  const ip = root.locator('[data-role=formula-ip]');
  expect(Number(await ip.getAttribute('data-value'))).toBeCloseTo(want.ip(column + 0.5), 12);
  await expect(ip).toContainText(want.ip(column + 0.5).toFixed(4));
  expect(await canvasHash(page, GRID)).not.toBe(before);
  // And the next pixel: one column to the right, a different I_p.
  await root.locator('[data-role=forward]').click();
  await expect(root).toHaveAttribute('data-pixel', String(column + 1));
  await expect(ip).toContainText(want.ip(column + 1.5).toFixed(4));
  expect((await state(page, GS)).step).toBeGreaterThan(0);
  expect(problems.list).toEqual([]);
});

test('the incremental toggle shows I′ = I + ΔI and its difference from the direct value', async ({ page, problems }) => {
  await page.goto(link(27, 'gouraud-stepper', { tri: TRI, evaluation: 'direct', step: 0 }));
  const root = page.locator(GS);
  await expect(root).toHaveAttribute('data-ready', 'true');
  await root.locator('[data-role=next-line]').click();
  await root.locator('[data-role=next-line]').click();
  const row = Number(await root.getAttribute('data-scanline'));
  const math = root.locator('[data-role=math]');
  await expect(math).not.toContainText('ΔI');
  await expect(root.locator('[data-role=difference]')).toContainText('direct evaluation');
  await root.locator('input[data-param=incremental]').check();
  await expect.poll(async () => (await state(page, GS)).evaluation).toBe('incremental');
  // Same scanline, now stepped from the one above: I4' = I4 + ΔI, with ΔI = (I1 − I2)/(y1 − y2).
  await expect(root).toHaveAttribute('data-scanline', String(row));
  await expect(math).toContainText('ΔI');
  const want = slide26(TRI, row + 0.5);
  const i4 = Number(await root.locator('[data-role=formula-i4]').getAttribute('data-value'));
  expect(Math.abs(i4 - want.i4)).toBeLessThan(1e-12);
  const slope = (TRI[0].i - TRI[1].i) / (TRI[0].y - TRI[1].y); // edge 1–2 is the left edge here
  await expect(root.locator('[data-role=formula-i4]')).toContainText(Math.abs(slope).toFixed(4));
  // The difference line reports |incremental − direct| and the core's bound.
  await expect(root.locator('[data-role=difference]')).toContainText('bound');
  const bound = await num(page, GS, 'data-bound');
  expect(bound).toBeGreaterThan(0);
  expect(bound).toBeLessThan(1e-10);
  expect(await num(page, GS, 'data-difference')).toBeLessThanOrEqual(bound);
  // Back to direct: the fractions again.
  await root.locator('input[data-param=incremental]').uncheck();
  await expect(math).not.toContainText('ΔI');
  expect(problems.list).toEqual([]);
});

test('dragging a vertex re-rasterizes while the pointer moves', async ({ page, problems }) => {
  await page.goto(link(25, 'gouraud-stepper', { tri: TRI, evaluation: 'direct', step: 0 }));
  const root = page.locator(GS);
  await expect(root).toHaveAttribute('data-ready', 'true');
  await root.locator('[data-role=last]').click();
  const steps0 = await num(page, GS, 'data-steps');
  const before = await canvasHash(page, GRID);
  const box = (await page.locator(GRID).boundingBox())!;
  const at = (gx: number, gy: number) => [box.x + (gx / 16) * box.width, box.y + (gy / 12) * box.height] as const;
  await page.mouse.move(...at(15, 9));
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(...at(15 - k * 0.5, 9 - k * 0.5));
  // Still dragging: the state and the picture have already followed.
  await expect.poll(async () => (await state(page, GS)).tri[2]).toEqual({ x: 11, y: 5, i: 0.5 });
  await expect.poll(() => canvasHash(page, GRID)).not.toBe(before);
  await page.mouse.up();
  await expect.poll(() => num(page, GS, 'data-steps')).not.toBe(steps0);
  await expect(page).toHaveURL(/gouraud-stepper=/);
  expect(problems.list).toEqual([]);
});

test('intensity sliders, play and the grid keys; the deck keeps its arrows elsewhere', async ({ page, problems }) => {
  await page.goto(link(24, 'gouraud-stepper', { tri: TRI, step: 0 }));
  const root = page.locator(GS);
  await expect(root).toHaveAttribute('data-ready', 'true');
  const before = await canvasHash(page, GRID);
  await root.locator('input[data-param=i2]').fill('0.8');
  await expect.poll(async () => (await state(page, GS)).tri[1].i).toBe(0.8);
  await expect.poll(() => canvasHash(page, GRID)).not.toBe(before);
  // Play advances on its own; pause stops it.
  await root.locator('[data-role=play]').click();
  await expect(root).toHaveAttribute('data-playing', 'true');
  await expect.poll(() => num(page, GS, 'data-step')).toBeGreaterThan(2);
  await root.locator('[data-role=play]').click();
  await expect(root).toHaveAttribute('data-playing', 'false');
  // Keys on the focused grid step; the slide stays.
  await page.locator(GRID).focus();
  const s0 = await num(page, GS, 'data-step');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => num(page, GS, 'data-step')).toBe(s0 + 2);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(() => num(page, GS, 'data-step')).toBe(s0 + 1);
  await page.keyboard.press('Home');
  await expect.poll(() => num(page, GS, 'data-step')).toBe(0);
  await atSlide(page, 24);
  // Anywhere else the arrows turn the slide.
  await page.locator(GRID).blur();
  await page.keyboard.press('ArrowRight');
  await atSlide(page, 25);
  expect(problems.list).toEqual([]);
});

test('a bad stepper link falls back with a message', async ({ page, problems }) => {
  await page.goto(link(26, 'gouraud-stepper', { tri: [{ x: 99, y: 0, i: 0 }], evaluation: 'fast', step: -1 }));
  const root = page.locator(GS);
  await expect(root).toHaveAttribute('data-ready', 'true');
  const notice = root.locator('[data-role=notice]');
  await expect(notice).toContainText('tri');
  await expect(notice).toContainText('evaluation');
  await expect(notice).toContainText('step');
  const s = await state(page, GS);
  expect(s.evaluation).toBe('direct');
  expect(s.tri).toHaveLength(3);
  expect(problems.list).toEqual([]);
});

test('mach bands: dragging the scanline changes the profile plot and the state', async ({ page, problems }) => {
  await page.goto('./#/28');
  const root = page.locator(MB);
  await expect(root).toHaveAttribute('data-ready', 'true');
  const plot = `${MB} [data-role=plot] canvas`;
  const image = `${MB} canvas[data-role=image]`;
  const row0 = (await state(page, MB)).row;
  const plot0 = await canvasHash(page, plot);
  // The Gouraud profile across the low-poly sphere bends at its polygon edges.
  expect(await num(page, MB, 'data-kinks')).toBeGreaterThan(2);
  const box = (await page.locator(image).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height * 0.3);
  await page.mouse.down();
  // Down to the middle of row 120 (the widget renders 200 rows).
  const want = 120;
  for (let k = 1; k <= 6; k++) {
    const f = 0.3 + (k / 6) * ((want + 0.5) / 200 - 0.3);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height * f);
  }
  await page.mouse.up();
  await expect.poll(async () => (await state(page, MB)).row).toBe(want);
  expect(want).not.toBe(row0);
  await expect(root).toHaveAttribute('data-row', String(want));
  await expect.poll(() => canvasHash(page, plot)).not.toBe(plot0);
  // What the widget shows is the core's profile of that row.
  const core = await page.evaluate(
    (row) =>
      (window as any).illum.engine.trace('test:profile', 'scanline-profile', {
        scene: {
          mesh: 'sphere',
          tessellation: 12,
          shading: 'gouraud',
          normals: 'averaged',
          camera: { position: [0, -5.4, 2.4], look_at: [0, 0, 1.4], up: [0, 0, 1], fov_deg: 40 },
          illumination: {
            ia: 1,
            material: { ka: 0.1, kd: 0.7, ks: 0, ns: 30 },
            lights: [{ type: 'directional', direction: [-0.5, -1, 0.8], intensity: 1 }],
          },
        },
        width: 400,
        height: 200,
        row,
      }),
    want,
  );
  expect(core.row).toBe(want);
  expect(core.intensity).toHaveLength(400);
  await expect(root).toHaveAttribute('data-kinks', String(core.kinks.length));
  // Keys on the focused image move the scanline by one row.
  await page.locator(image).focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await state(page, MB)).row).toBe(want - 1);
  await atSlide(page, 28);
  expect(problems.list).toEqual([]);
});

test('mach bands: mesh, tessellation and the Phong comparison change the output; links restore it', async ({ page, problems }) => {
  await page.goto('./#/29');
  const root = page.locator(MB);
  await expect(root).toHaveAttribute('data-ready', 'true');
  const plot = `${MB} [data-role=plot] canvas`;
  const image = `${MB} canvas[data-role=image]`;
  let p = await canvasHash(page, plot);
  await root.locator('input[data-param=phong]').uncheck();
  await expect.poll(() => canvasHash(page, plot)).not.toBe(p);
  p = await canvasHash(page, plot);
  const i = await canvasHash(page, image);
  await root.locator('select[data-param=mesh]').selectOption('cylinder');
  await expect.poll(async () => (await state(page, MB)).mesh).toBe('cylinder');
  await expect.poll(() => canvasHash(page, image)).not.toBe(i);
  await root.locator('input[data-param=tessellation]').fill('5');
  await expect.poll(async () => (await state(page, MB)).tessellation).toBe(5);
  await expect.poll(() => canvasHash(page, plot)).not.toBe(p);
  // A deep link restores the state; a bad one falls back with a message.
  const s = { mesh: 'teapot', tessellation: 2, row: 80, phong: false, specular: true };
  await page.goto(link(29, 'mach-bands', s));
  await expect(root).toHaveAttribute('data-ready', 'true');
  expect(await state(page, MB)).toEqual(s);
  await expect(root.locator('select[data-param=mesh]')).toHaveValue('teapot');
  await page.goto(link(29, 'mach-bands', { mesh: 'cube', row: 1e6 }));
  await expect(root.locator('[data-role=notice]')).toContainText('mesh');
  await expect(root.locator('[data-role=notice]')).toContainText('row');
  await expect(root).toHaveAttribute('data-ready', 'true');
  expect((await state(page, MB)).mesh).toBe('sphere');
  expect(problems.list).toEqual([]);
});
