// The radiosity widgets (slides 70–96): each ready with non-constant pictures on every slide that
// shows it; the camera turns without a new solve; stepping changes the picture and the shooter;
// moving a patch changes its form factor, and the numbers are those of `illum formfactor` for the
// same patches; clicks choose patches and cells; deep links restore a widget and a bad one names
// the field. (The crash recovery of each widget is in recovery.spec.ts.)

import type { Locator } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { test, expect, slides, atSlide, distinctColours, canvasHash } from './fixtures';

const CLI = ['wasm/target/debug/illum', 'wasm/target/release/illum'].find((p) => existsSync(p));
const RADIOSITY = slides.filter((s) => s.n >= 70 && s.n <= 96);
const state = async (root: Locator) => JSON.parse((await root.getAttribute('data-state')) ?? 'null');
const link = (n: number, id: string, s: unknown) => `./#/${n}?${id}=${encodeURIComponent(JSON.stringify(s))}`;

test('every slide from 70 to 96 has a radiosity widget', () => {
  expect(RADIOSITY.map((s) => s.n)).toEqual(Array.from({ length: 27 }, (_, k) => 70 + k));
  for (const s of RADIOSITY) expect(s.widgets.length, `slide ${s.n}`).toBeGreaterThan(0);
});

/** The setting each slide opens its widget in (the slides with a widget of their own have none). */
const PRESET_OF: Record<number, string> = {
  70: 'cornell', 71: 'direct', 72: 'flat', 73: 'emission', 74: 'furnace', 75: 'furnace', 76: 'coarse', 77: 'direct-solve',
  78: 'equation', 79: 'channels', 80: 'nusselt', 81: 'angles', 82: 'small-far', 83: 'close', 84: 'reciprocity', 86: 'size',
  87: 'gathering', 88: 'row-column', 89: 'first-shot', 90: 'unshot', 91: 'ambient', 92: 'walk', 93: 'fine', 94: 'dim', 95: 'gouraud',
};

for (const s of RADIOSITY) {
  test(`slide ${s.n} (${s.title}): its widget is ready in the slide's setting and every picture is non-constant`, async ({ page, problems }) => {
    await page.goto(`./#/${s.n}`);
    await atSlide(page, s.n);
    for (const id of s.widgets) {
      const root = page.locator(`[data-widget="${id}"]`);
      await expect(root).toHaveAttribute('data-ready', 'true');
      await expect(root).toHaveAttribute('data-error', '');
      if (PRESET_OF[s.n]) {
        await expect(root).toHaveAttribute('data-preset', PRESET_OF[s.n]);
        await expect(root.locator('select[data-param=preset]')).toHaveValue(PRESET_OF[s.n]);
        await expect(root.locator('[data-role=point]')).not.toBeEmpty();
      }
      // Pictures (the core's images, the drawn diagrams); the plots are lines on a background.
      const pictures = 'canvas:not(.rad-lines):not(.uplot canvas)';
      const n = await root.locator(pictures).count();
      for (let k = 0; k < n; k++) {
        const sel = `[data-widget="${id}"] ${pictures} >> nth=${k}`;
        await expect.poll(() => distinctColours(page, sel), { message: `${id} canvas ${k}` }).toBeGreaterThan(16);
      }
      for (const plot of await root.locator('.uplot canvas').all()) await expect(plot).toBeVisible();
    }
    expect(problems.list).toEqual([]);
  });
}

test('radiosity-scene: the camera turns and the display changes without a new solve', async ({ page, problems }) => {
  await page.goto('./#/76');
  const root = page.locator('[data-widget=radiosity-scene]');
  await expect(root).toHaveAttribute('data-shown', 'radiosity');
  const summary = await root.getAttribute('data-summary');
  const img = root.locator('canvas[data-role=image]');
  const before = await canvasHash(page, '[data-widget=radiosity-scene] canvas[data-role=image]');
  const box = (await img.boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + box.width * (0.5 + 0.03 * i), box.y + box.height * 0.5);
  await page.mouse.up();
  await expect.poll(async () => (await state(root)).yaw).toBeLessThan(-5);
  await expect.poll(() => canvasHash(page, '[data-widget=radiosity-scene] canvas[data-role=image]')).not.toBe(before);
  await root.locator('select[data-param=interpolation]').selectOption('flat');
  await expect.poll(async () => (await state(root)).interpolation).toBe('flat');
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-cache'))!).built).toBe(0);
  expect(await root.getAttribute('data-summary')).toBe(summary);
  // A new subdivision is a new solve.
  await root.locator('input[data-param=subdivide]').fill('2');
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-summary'))!).elements).toBe(84);
  expect(problems.list).toEqual([]);
});

test('gather-vs-shoot: stepping changes the picture and the highlighted shooter', async ({ page, problems }) => {
  await page.goto(link(90, 'gather-vs-shoot', { method: 'progressive', step: 1 }));
  const root = page.locator('[data-widget=gather-vs-shoot]');
  await expect(root).toHaveAttribute('data-step', '1');
  const image = '[data-widget=gather-vs-shoot] canvas[data-role=image]';
  const seen = new Set<string>();
  let hash = await canvasHash(page, image);
  seen.add((await root.getAttribute('data-shooter'))!);
  for (let k = 2; k <= 6; k++) {
    await root.locator('button[data-role=forward]').click();
    await expect(root).toHaveAttribute('data-step', String(k));
    await expect.poll(() => canvasHash(page, image)).not.toBe(hash);
    hash = await canvasHash(page, image);
    seen.add((await root.getAttribute('data-shooter'))!);
    await expect(root.locator('[data-role=step]')).toContainText(`Shot ${k}`);
  }
  expect(seen.size).toBeGreaterThan(2);
  // Gathering: one sweep per step, the error falling.
  await root.locator('select[data-param=method]').selectOption('gauss-seidel');
  await root.locator('button[data-role=first]').click();
  await expect(root).toHaveAttribute('data-step', '0');
  const e0 = Number(await root.getAttribute('data-step-error'));
  await root.locator('button[data-role=forward]').click();
  await expect(root).toHaveAttribute('data-step', '1');
  await expect(root).toHaveAttribute('data-shooter', '');
  await expect.poll(async () => Number(await root.getAttribute('data-step-error'))).toBeLessThan(e0);
  await expect(root.locator('[data-role=step]')).toContainText('Sweep 1');
  // The plot holds every solver.
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-curves')) ?? '[]').length, { timeout: 40_000 }).toBe(7);
  expect(problems.list).toEqual([]);
});

test('form-factor: moving a patch changes F, and the numbers are those of illum formfactor', async ({ page, problems }) => {
  await page.goto('./#/83');
  const root = page.locator('[data-widget=form-factor]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const f0 = Number(await root.getAttribute('data-form-factor'));
  await root.locator('input[data-param=z]').fill('1.6');
  await expect.poll(async () => Number(await root.getAttribute('data-form-factor'))).toBeLessThan(f0);
  await root.locator('input[data-param=tilt]').fill('-40');
  await root.locator('select[data-param=resolution]').selectOption('64');
  await root.locator('select[data-param=hemicubes]').selectOption('2');
  await root.locator('select[data-param=samples]').selectOption('1024');
  await expect.poll(async () => (await state(root)).hemicubes).toBe(2);
  await expect.poll(async () => (await state(root)).samples).toBe(1024);
  await expect(root.locator('tr[data-method=montecarlo]')).toContainText('1,024 samples');
  test.skip(!CLI, 'the native CLI is not built (cargo test builds it)');
  const s = await state(root);
  const [from, to] = [(await root.getAttribute('data-from'))!, (await root.getAttribute('data-to'))!];
  const cli = (method: string, ...extra: string[]) =>
    JSON.parse(execFileSync(CLI!, ['formfactor', '--from', from, '--to', to, '--method', method, ...extra, '--json']).toString()).form_factor as number;
  const shown = async (m: string) => Number(await root.locator(`tr[data-method=${m}]`).getAttribute('data-value'));
  expect(await shown('analytic')).toBeCloseTo(cli('analytic'), 12);
  expect(await shown('hemicube')).toBeCloseTo(cli('hemicube', '--resolution', String(s.resolution), '--hemicubes', String(s.hemicubes)), 12);
  expect(await shown('montecarlo')).toBeCloseTo(cli('montecarlo', '--samples', String(s.samples), '--seed', String(s.seed)), 12);
  expect(problems.list).toEqual([]);
});

test('hemicube: a click on a patch moves the hemicube there', async ({ page, problems }) => {
  await page.goto('./#/85');
  const root = page.locator('[data-widget=hemicube]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const items = '[data-widget=hemicube] canvas[data-role=items]';
  const before = await canvasHash(page, items);
  const patch0 = (await state(root)).patch;
  // The back wall, above the tall block.
  const scene = root.locator('canvas[data-role=scene]');
  const box = (await scene.boundingBox())!;
  await scene.click({ position: { x: 0.4 * box.width, y: 0.33 * box.height } });
  await expect.poll(async () => (await state(root)).patch).not.toBe(patch0);
  await expect.poll(() => canvasHash(page, items)).not.toBe(before);
  await expect(root.locator('[data-role=status]')).toContainText('back');
  const sum = Number(await root.getAttribute('data-row-sum'));
  expect(sum).toBeGreaterThan(0.3);
  expect(sum).toBeLessThan(1);
  expect(problems.list).toEqual([]);
});

test('radiosity-matrix: a click selects a cell, and its row holds the solution', async ({ page, problems }) => {
  await page.goto('./#/79');
  const root = page.locator('[data-widget=radiosity-matrix]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const m = root.locator('canvas[data-role=matrix]');
  const box = (await m.boundingBox())!;
  // Row 8 (the light), column 12: the cells are equal.
  await m.click({ position: { x: (12.5 / 21) * box.width, y: (8.5 / 21) * box.height } });
  await expect.poll(async () => [(await state(root)).row, (await state(root)).column]).toEqual([8, 12]);
  await expect.poll(async () => Math.abs(Number(await root.getAttribute('data-lhs')) - Number(await root.getAttribute('data-e')))).toBeLessThan(1e-6);
  expect(Number(await root.getAttribute('data-e'))).toBeGreaterThan(0);
  expect(problems.list).toEqual([]);
});

test('radiosity-aspects: new rays change the stochastic picture, ε the links', async ({ page, problems }) => {
  // Both pictures are on screen when the widget says it is ready (the stochastic one sets the
  // seed it shows): what the seed was at the moment `data-ready` turned true is kept.
  await page.addInitScript(() => {
    new MutationObserver((changes) => {
      for (const c of changes) {
        const el = c.target as HTMLElement;
        if (el.dataset.ready === 'true' && el.dataset.seedAtReady === undefined) el.dataset.seedAtReady = el.dataset.seed ?? 'none';
      }
    }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
  });
  await page.goto('./#/96');
  const root = page.locator('[data-widget=radiosity-aspects]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect(root).toHaveAttribute('data-seed-at-ready', /^\d+$/);
  const pic = '[data-widget=radiosity-aspects] canvas[data-role=stochastic]';
  const before = await canvasHash(page, pic);
  await root.locator('button[data-param=reroll]').click();
  await expect.poll(() => canvasHash(page, pic)).not.toBe(before);
  const links = Number(await root.getAttribute('data-links'));
  await root.locator('input[data-param=epsilon]').fill('0.15');
  await expect.poll(async () => Number(await root.getAttribute('data-links'))).not.toBe(links);
  await expect.poll(async () => Number(await root.getAttribute('data-curve-points')), { timeout: 30_000 }).toBeGreaterThan(1);
  expect(problems.list).toEqual([]);
});

// Closed forms (Howell's catalogue of configuration factors), derived here independently of the core.
/** Parallel, directly opposed a × b rectangles at distance c (Howell C-11). */
function parallelRectangles(a: number, b: number, c: number): number {
  const [x, y] = [a / c, b / c];
  const [x1, y1] = [Math.sqrt(1 + x * x), Math.sqrt(1 + y * y)];
  return (2 / (Math.PI * x * y)) * (
    Math.log((x1 * y1) / Math.sqrt(1 + x * x + y * y)) + x * y1 * Math.atan(x / y1) + y * x1 * Math.atan(y / x1) - x * Math.atan(x) - y * Math.atan(y)
  );
}
/** A point under the corner of a parallel a × b rectangle at distance c (Howell B-3). */
function pointToRectangleCorner(a: number, b: number, c: number): number {
  const [x, y] = [a / c, b / c];
  const [x1, y1] = [Math.sqrt(1 + x * x), Math.sqrt(1 + y * y)];
  return (1 / (2 * Math.PI)) * ((x / x1) * Math.atan(y / x1) + (y / y1) * Math.atan(x / y1));
}

test('form-factor: opposed unit squares give the closed forms, by every method', async ({ page, problems }) => {
  expect(parallelRectangles(1, 1, 1)).toBeCloseTo(0.19982, 5); // the tabulated value
  const placed = { x: 0, y: 0, z: 1, tilt: 0, turn: 0, width: 1, height: 1, resolution: 128, hemicubes: 8, samples: 16384 };
  await page.goto(link(84, 'form-factor', placed));
  const root = page.locator('[data-widget=form-factor]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect.poll(async () => (await state(root)).hemicubes).toBe(8);
  await expect(root.locator('tr[data-method=hemicube]')).toContainText('8×8');
  const value = async (m: string) => Number(await root.locator(`tr[data-method=${m}]`).getAttribute('data-value'));
  const exact = parallelRectangles(1, 1, 1);
  expect(Math.abs((await value('analytic')) - exact)).toBeLessThan(1e-9);
  // 8 × 8 hemicubes of 128² pixels: a few parts in a thousand.
  expect(Math.abs((await value('hemicube')) - exact)).toBeLessThan(3e-3);
  // Monte Carlo within four of its standard errors, which is small at 16,384 samples.
  const se = Number(await root.locator('tr[data-method=montecarlo]').getAttribute('data-se'));
  expect(se).toBeGreaterThan(0);
  expect(se).toBeLessThan(5e-3);
  expect(Math.abs((await value('montecarlo')) - exact)).toBeLessThan(4 * se);
  // The centre of i sees the square as four rectangles over their corners; the covered share of
  // the base circle is that point's form factor.
  expect(Math.abs((await value('nusselt')) - 4 * pointToRectangleCorner(0.5, 0.5, 1))).toBeLessThan(3e-3);
  // The error-against-time plot: the core's hemicube and Monte Carlo experiments, both measured.
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-curves')) ?? '[]'), { timeout: 30_000 }).toEqual(['hemicube', 'montecarlo']);
  await expect(root.locator('[data-role=plot-caption]')).toContainText('Howell');
  // Reciprocity with equal areas: F_ji = F_ij.
  await expect(root.locator('[data-role=geometry]')).toContainText(`F_ij A_i/A_j = ${exact.toFixed(6)}`.replace(/_([a-z])/g, '$1'));
  expect(problems.list).toEqual([]);
});

test('form-factor: the small-patch formula holds far away, not close by', async ({ page, problems }) => {
  await page.goto('./#/82');
  const root = page.locator('[data-widget=form-factor]');
  await expect(root).toHaveAttribute('data-preset', 'small-far');
  const value = async (m: string) => Number(await root.locator(`tr[data-method=${m}]`).getAttribute('data-value'));
  // 0.1 × 0.1 at height 2 over the centre of i: cos φ = 1, A_j / (π r²). Patch i (1 × 1) is
  // not quite small at that distance: within 10 %.
  const formula = 0.01 / (Math.PI * 4);
  expect(await value('small-patch')).toBeCloseTo(formula, 10);
  expect(Math.abs((await value('analytic')) - formula) / formula).toBeLessThan(0.1);
  await root.locator('select[data-param=preset]').selectOption('close');
  await expect(root).toHaveAttribute('data-preset', 'close');
  await expect.poll(async () => Math.abs((await value('small-patch')) - (await value('analytic'))) / (await value('analytic'))).toBeGreaterThan(0.5);
  expect(problems.list).toEqual([]);
});

test('radiosity-scene: the furnace conserves energy, B = E / (1 − ρ), and a solver change keeps the solution', async ({ page, problems }) => {
  const root = page.locator('[data-widget=radiosity-scene]');
  const largest = async () => JSON.parse((await root.getAttribute('data-max')) ?? '[0,0,0]') as number[];
  for (const [rho, solver] of [[0.5, 'direct'], [0.9, 'gauss-seidel'], [0.99, 'progressive']] as const) {
    await page.goto(link(74, 'radiosity-scene', { scene: 'furnace', rho, solver, subdivide: 2 }));
    await expect(root).toHaveAttribute('data-ready', 'true');
    await expect.poll(async () => JSON.parse((await root.getAttribute('data-summary')) ?? 'null')?.solver).toBe(solver);
    await expect.poll(async () => (await largest())[0] > 0).toBe(true);
    for (const b of await largest()) expect(Math.abs(b - 1 / (1 - rho)) / (1 / (1 - rho)), `ρ = ${rho}, ${solver}`).toBeLessThan(1e-3);
  }
  // The Cornell box: Gauss–Seidel and Gaussian elimination agree.
  const solved = async (solver: string) => {
    await page.goto(link(77, 'radiosity-scene', { solver, subdivide: 2 }));
    await expect.poll(async () => JSON.parse((await root.getAttribute('data-summary')) ?? 'null')?.solver).toBe(solver);
    await expect.poll(async () => (await largest())[0] > 0).toBe(true);
    return largest();
  };
  const [d, g] = [await solved('direct'), await solved('gauss-seidel')];
  for (let c = 0; c < 3; c++) expect(Math.abs(g[c] - d[c]) / d[c]).toBeLessThan(1e-4);
  expect(problems.list).toEqual([]);
});

test('radiosity-scene: ρ = 1 in the closed furnace is singular and says so; ρ = 0.999 converges to 1000', async ({ page, problems }) => {
  await page.goto(link(74, 'radiosity-scene', { scene: 'furnace', rho: 1, subdivide: 2 }));
  const root = page.locator('[data-widget=radiosity-scene]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect(root).toHaveAttribute('data-error', /singular/);
  await expect(root).not.toContainText(/NaN|Infinity/);
  await root.locator('input[data-param=rho]').fill('0.999');
  await expect(root).toHaveAttribute('data-error', '');
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-max')) ?? '[0]')[0], { timeout: 30_000 }).toBeGreaterThan(999);
  const b = JSON.parse((await root.getAttribute('data-max'))!) as number[];
  for (const v of b) expect(Math.abs(v - 1000) / 1000).toBeLessThan(1e-3);
  expect(JSON.parse((await root.getAttribute('data-summary'))!).iterations).toBeGreaterThan(1000);
  await expect(root).not.toContainText(/NaN|Infinity/);
  expect(problems.list).toEqual([]);
});

test('gather-vs-shoot: Gauss–Seidel sweeps converge to the direct solution', async ({ page, problems }) => {
  await page.goto('./#/87');
  const root = page.locator('[data-widget=gather-vs-shoot]');
  await expect(root).toHaveAttribute('data-preset', 'gathering');
  await expect(root).toHaveAttribute('data-step', '1');
  const e1 = Number(await root.getAttribute('data-step-error'));
  await root.locator('button[data-role=last]').click();
  await expect.poll(async () => Number(await root.getAttribute('data-step-error'))).toBeLessThan(Math.min(1e-5, e1 * 1e-3));
  expect(problems.list).toEqual([]);
});

test('the setting menu opens another slide’s example, and a change of one’s own leaves it', async ({ page, problems }) => {
  await page.goto('./#/71');
  const root = page.locator('[data-widget=radiosity-scene]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect(root).toHaveAttribute('data-preset', 'direct');
  expect((await state(root)).bounces).toBe(1);
  await root.locator('select[data-param=preset]').selectOption('furnace');
  await expect.poll(async () => (await state(root)).scene).toBe('furnace');
  expect((await state(root)).rho).toBe(0.9);
  await expect(root).toHaveAttribute('data-preset', 'furnace');
  await root.locator('input[data-param=rho]').fill('0.7');
  await expect(root).toHaveAttribute('data-preset', '');
  await expect(root.locator('select[data-param=preset]')).toHaveValue('');
  expect(problems.list).toEqual([]);
});

const LINKS: { n: number; id: string; good: Record<string, unknown>; bad: Record<string, unknown>; field: string }[] = [
  { n: 76, id: 'radiosity-scene', good: { subdivide: 3, mesh: true, interpolation: 'flat', yaw: 20 }, bad: { subdivide: 99 }, field: 'subdivide' },
  { n: 82, id: 'form-factor', good: { z: 1.4, tilt: 45, resolution: 64 }, bad: { resolution: 33 }, field: 'resolution' },
  { n: 85, id: 'hemicube', good: { patch: 7, resolution: 16 }, bad: { patch: 100000 }, field: 'patch' },
  { n: 78, id: 'radiosity-matrix', good: { row: 8, column: 2, channel: 2 }, bad: { row: 500 }, field: 'row' },
  { n: 89, id: 'gather-vs-shoot', good: { method: 'gauss-seidel', step: 2, mesh: false }, bad: { method: 'magic' }, field: 'method' },
  { n: 96, id: 'radiosity-aspects', good: { epsilon: 0.1, rays: 4000 }, bad: { rays: 12345 }, field: 'rays' },
];

for (const c of LINKS) {
  test(`${c.id}: a deep link restores the state, a bad one names the field`, async ({ page, problems }) => {
    await page.goto(link(c.n, c.id, c.good));
    const root = page.locator(`[data-widget=${c.id}]`);
    await expect(root).toHaveAttribute('data-ready', 'true');
    const s = await state(root);
    for (const [k, v] of Object.entries(c.good)) expect(s[k], k).toEqual(v);
    await page.goto(link(c.n, c.id, c.bad));
    await expect(root.locator('[data-role=notice]')).toContainText(c.field);
    await expect(root).toHaveAttribute('data-ready', 'true');
    expect((await state(root))[c.field]).not.toEqual(c.bad[c.field]);
    expect(problems.list).toEqual([]);
  });
}
