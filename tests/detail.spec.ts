// The bump, displacement and multitexturing widgets (slides 116–132) against what can be derived
// independently: the slide's N' formula from the probe's own P_u, P_v, n, b_u, b_v; the closed
// forms of finite-difference errors on a sine field; the displaced sphere's exact outline; and
// laws every repair must obey (bump mapping never changes the outline, a shadow or a mask only
// takes light away, dirt only darkens).

import type { Page } from '@playwright/test';
import { test, expect, canvasHash } from './fixtures';

type V = [number, number, number];
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const add = (a: V, b: V): V => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (k: number, a: V): V => [k * a[0], k * a[1], k * a[2]];
const norm = (a: V): V => scale(1 / Math.hypot(...a), a);

async function ready(page: Page, id: string) {
  const root = page.locator(`[data-widget="${id}"]`);
  await expect(root).toHaveAttribute('data-ready', 'true');
  return root;
}

/** Mean grey level and the mask of non-black pixels of a canvas. */
async function picture(page: Page, selector: string) {
  return page.locator(selector).first().evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let sum = 0;
    const mask: number[] = [];
    for (let i = 0; i < d.length; i += 4) {
      sum += (d[i] + d[i + 1] + d[i + 2]) / 3;
      mask.push(d[i] + d[i + 1] + d[i + 2] > 0 ? 1 : 0);
    }
    return { mean: sum / (d.length / 4), covered: mask.reduce((a, b) => a + b, 0), mask: mask.join('') };
  });
}

const state = async (root: ReturnType<Page['locator']>) => JSON.parse((await root.getAttribute('data-state'))!);

test('bump calculation: the probe numbers obey N\' = N + b_v(P_u × n) + b_u(n × P_v)', async ({ page, problems }) => {
  await page.goto('./#/119');
  const root = await ready(page, 'bump-calculation');
  for (const preset of ['bump-grid', 'bump-sphere']) {
    await root.locator('select[data-param=preset]').selectOption(preset);
    await expect.poll(async () => (await state(root)).preset).toBe(preset);
    for (const [fx, fy] of [[0.45, 0.4], [0.52, 0.58], [0.4, 0.55]]) {
      const box = (await root.locator('canvas[data-role=image]').boundingBox())!;
      const before = await root.getAttribute('data-probe');
      await page.mouse.click(box.x + box.width * fx, box.y + box.height * fy);
      await expect.poll(() => root.getAttribute('data-probe')).not.toBe(before);
      const a = JSON.parse((await root.getAttribute('data-probe'))!);
      expect(a.hit).toBe(true);
      const surface = a.steps.find((s: { kind: string }) => s.kind === 'surface');
      const terms = a.steps.find((s: { kind: string }) => s.kind === 'terms');
      const result = a.steps.find((s: { kind: string }) => s.kind === 'result');
      const [pu, pv, n] = [surface.p_u as V, surface.p_v as V, surface.n as V];
      // N = P_u × P_v and n = N/|N|.
      const N = cross(pu, pv);
      N.forEach((x, k) => expect(surface.big_n[k]).toBeCloseTo(x, 4));
      norm(N).forEach((x, k) => expect(n[k]).toBeCloseTo(x, 4));
      // The two terms and their sum.
      const t1 = scale(a.b_v, cross(pu, n));
      const t2 = scale(a.b_u, cross(n, pv));
      // The renderer's n is the interpolated vertex normal, which on the sphere differs from
      // P_u × P_v normalized by about 1e-4: three decimals.
      t1.forEach((x, k) => expect(terms.b_v_pu_x_n[k]).toBeCloseTo(x, 3));
      t2.forEach((x, k) => expect(terms.b_u_n_x_pv[k]).toBeCloseTo(x, 3));
      const np = add(N, add(t1, t2));
      np.forEach((x, k) => expect(result.n_prime[k]).toBeCloseTo(x, 3));
      norm(np).forEach((x, k) => expect(result.n_prime_unit[k]).toBeCloseTo(x, 3));
      const tilt = (Math.acos(Math.max(-1, Math.min(1, norm(np).reduce((s, x, k) => s + x * n[k], 0)))) * 180) / Math.PI;
      expect(a.tilt_deg).toBeCloseTo(tilt, 1);
    }
  }
  await expect(root.locator('[data-value=n_prime_unit]')).toBeVisible();
  expect(problems.list).toEqual([]);
});

test('bump principle: the bump map changes the shading but neither the outline nor the triangles', async ({ page, problems }) => {
  await page.goto('./#/116');
  const root = await ready(page, 'bump-principle');
  const img = '[data-widget="bump-principle"] canvas[data-role=image]';
  const bumped = await picture(page, img);
  const status = await root.locator('[data-role=status]').textContent();
  await root.locator('input[data-param=bumped]').uncheck();
  await expect.poll(async () => (await state(root)).bumped).toBe(false);
  await expect.poll(async () => (await picture(page, img)).mean).not.toBe(bumped.mean);
  const smooth = await picture(page, img);
  expect(smooth.mask).toBe(bumped.mask);
  expect(smooth.covered).toBeGreaterThan(1000);
  const triangles = (s: string | null) => /([\d,]+) triangles/.exec(s ?? '')![1];
  expect(triangles(await root.locator('[data-role=status]').textContent())).toBe(triangles(status));
  expect(status).toContain('bump lookups');
  expect(problems.list).toEqual([]);
});

/** The closed-form RMSE of the raster's b_u, b_v on b = A sin(2πku) sin(2πkv) at the texel
 * centres of an N × N raster: forward A/2·√(c² + ω² − 2cω cos(ωΔ/2)), c = 2 sin(ωΔ/2)/Δ;
 * central A/2·|sin(ωΔ)/Δ − ω|. */
function closedForm(a: number, k: number, n: number, scheme: string) {
  const w = 2 * Math.PI * k, d = 1 / n;
  if (scheme === 'forward') {
    const c = (2 * Math.sin((w * d) / 2)) / d;
    return 0.5 * a * Math.sqrt(c * c + w * w - 2 * c * w * Math.cos((w * d) / 2));
  }
  return 0.5 * a * Math.abs(Math.sin(w * d) / d - w);
}

test('bump representation: finite-difference errors against the closed form, orders 1 and 2', async ({ page, problems }) => {
  await page.goto('./#/120');
  const root = await ready(page, 'bump-representation');
  const stats = async () => JSON.parse((await root.getAttribute('data-stats'))!);
  let s = await stats();
  const st = await state(root);
  expect(s.rms_error).toBeCloseTo(closedForm(st.field.amplitude, st.field.cycles, st.texels, st.scheme), 6);
  await root.locator('select[data-param=scheme]').selectOption('central');
  await root.locator('select[data-param=texels]').selectOption('32');
  await expect.poll(async () => (await stats()).texels).toBe(32);
  await expect.poll(async () => (await state(root)).scheme).toBe('central');
  s = await stats();
  expect(s.rms_error).toBeCloseTo(closedForm(st.field.amplitude, st.field.cycles, 32, 'central'), 6);
  // The two curves, every point against the closed form.
  await expect.poll(async () => root.getAttribute('data-curves-done'), { timeout: 30_000 }).toBeTruthy();
  const curves = JSON.parse((await root.getAttribute('data-curves'))!);
  for (const scheme of ['forward', 'central']) {
    expect(curves[scheme].points.length).toBe(7);
    for (const p of curves[scheme].points) {
      const want = closedForm(st.field.amplitude, st.field.cycles, p.setting, scheme);
      expect(Math.abs(p.error - want)).toBeLessThan(1e-3 * want + 2e-6);
    }
  }
  // Error against N: slope −1 forward, −2 central (the log-log fit over the ladder).
  expect(curves.forward.order).toBeCloseTo(-1, 0);
  expect(curves.central.order).toBeLessThan(-1.6);
  // A texel's numbers: the quotient and the exact derivative at its centre.
  const map = root.locator('canvas[data-role=map-0]');
  const box = (await map.boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.3, box.y + box.height * 0.6);
  await expect.poll(() => root.getAttribute('data-probe')).toBeTruthy();
  const a = JSON.parse((await root.getAttribute('data-probe'))!);
  const d = a.differences;
  expect(d.b_u).toBeCloseTo((d.b_u_plus - d.b_u_minus) / d.span_u, 4);
  const w = 2 * Math.PI * st.field.cycles, A = st.field.amplitude;
  const [u, v] = a.uv;
  expect(a.exact[0]).toBeCloseTo(A * w * Math.cos(w * u) * Math.sin(w * v), 8);
  expect(a.exact[1]).toBeCloseTo(A * w * Math.sin(w * u) * Math.cos(w * v), 8);
  expect(a.texel).toEqual([Math.floor(0.3 * 32), Math.floor(0.6 * 32)]);
  expect(problems.list).toEqual([]);
});

test('displacement: the bump outline keeps its error A/√2, the displaced one converges', async ({ page, problems }) => {
  await page.goto('./#/130');
  const root = await ready(page, 'displacement-mapping');
  const stats = async () => JSON.parse((await root.getAttribute('data-stats'))!);
  const A = 0.15;
  let s = await stats();
  expect(s.bump_outline_rmse).toBeCloseTo(A / Math.SQRT2, 2);
  await root.locator('select[data-param=slices]').selectOption('8');
  await expect.poll(async () => (await state(root)).slices).toBe(8);
  await expect.poll(async () => (await stats()).displaced.triangles).toBeLessThan(200);
  const coarse = await stats();
  await root.locator('select[data-param=slices]').selectOption('128');
  await expect.poll(async () => (await stats()).displaced.triangles).toBeGreaterThan(coarse.displaced.triangles);
  s = await stats();
  expect(s.outline_rmse).toBeLessThan(coarse.outline_rmse / 4);
  expect(s.outline_rmse).toBeLessThan(0.01);
  // The pixels inside one outline only are where bump and displacement disagree: they stay.
  expect(s.outline_pixels).toBeGreaterThan(100);
  expect(s.bump_outline_rmse).toBeCloseTo(A / Math.SQRT2, 2);
  await expect(root).toHaveAttribute('data-curve-points', '9', { timeout: 30_000 });
  const points = JSON.parse((await root.getAttribute('data-curve'))!);
  expect(points[points.length - 1].error).toBeLessThan(points[0].error / 10);
  expect(problems.list).toEqual([]);
});

test('bump problems: each repair changes the picture, shadows and the back-side mask only take light away', async ({ page, problems }) => {
  const cases: [number, string, string, (before: string, after: string) => void][] = [
    [122, 'bump-grazing', 'parallax lookups', () => {}],
    [126, 'bump-shadows', 'horizon-map lookups', () => {}],
    [128, 'bump-back-side', '', () => {}],
    [124, 'bump-silhouette', '', (b, a) => expect(Number(/([\d,]+) triangles/.exec(a)![1].replace(/,/g, ''))).toBeGreaterThan(Number(/([\d,]+) triangles/.exec(b)![1].replace(/,/g, '')))],
  ];
  for (const [n, id, count, check] of cases) {
    await page.goto(`./#/${n}`);
    const root = await ready(page, id);
    const img = `[data-widget="${id}"] canvas[data-role=image]`;
    const before = await picture(page, img);
    const statusBefore = (await root.locator('[data-role=status]').textContent())!;
    if (count) expect(statusBefore).not.toContain(count);
    await root.locator('input[data-param=repaired]').check();
    await expect(root).toHaveAttribute('data-shown', /:true$/);
    const after = await picture(page, img);
    const statusAfter = (await root.locator('[data-role=status]').textContent())!;
    expect(after.mean).not.toBe(before.mean);
    if (count) expect(statusAfter).toContain(count);
    if (id === 'bump-shadows' || id === 'bump-back-side') {
      expect(after.mean).toBeLessThan(before.mean);
      expect(after.mask).toBe(before.mask);
    }
    if (id === 'bump-silhouette') expect(after.mask).not.toBe(before.mask);
    check(statusBefore, statusAfter);
  }
  expect(problems.list).toEqual([]);
});

test('bump shadows: the horizon map beside the march, its disagreement counted and its curves measured; a deep link restores the method', async ({ page, problems }) => {
  await page.goto('./#/126');
  let root = await ready(page, 'bump-shadows');
  const img = '[data-widget="bump-shadows"] canvas[data-role=image]';
  const compared = async () => JSON.parse((await root.getAttribute('data-horizon')) ?? 'null');
  await expect(root).toHaveAttribute('data-horizon', /comparison/);
  let a = await compared();
  expect(a.directions).toBe(8);
  const points = 256 * 256;
  expect(a.comparison.points).toBe(points);
  // The two agree on most of the field but not everywhere, and the count is on screen.
  expect(a.comparison.disagree).toBeGreaterThan(0);
  expect(a.comparison.disagree).toBeLessThan(0.2 * points);
  const coarse = a.comparison.disagree;
  await expect(root.locator('[data-role=disagree]')).toHaveText(a.comparison.disagree.toLocaleString('en'));
  expect(a.build_ms).toBeGreaterThan(0);
  expect(a.march_ms).toBeGreaterThan(a.horizon_ms);
  await root.locator('input[data-param=repaired]').check();
  await expect(root.locator('[data-role=status]')).toContainText('horizon-map lookups');
  const byHorizon = await picture(page, img);
  await root.locator('select[data-param=shadow_method]').selectOption('march');
  await expect(root.locator('[data-role=status]')).toContainText('bump-shadow marches');
  await expect(root.locator('[data-role=status]')).not.toContainText('horizon-map lookups');
  const byMarch = await picture(page, img);
  // The same shadows up to their edges: the mean grey within a few percent.
  expect(Math.abs(byHorizon.mean - byMarch.mean)).toBeLessThan(0.05 * byMarch.mean);
  await root.locator('select[data-param=horizon_directions]').selectOption('32');
  await expect.poll(async () => (await compared()).directions).toBe(32);
  a = await compared();
  // The light lies between two of the 8 stored azimuths; 32 bring it close to one.
  expect(a.comparison.disagree).toBeLessThan(coarse);
  expect(a.comparison.disagree).toBeLessThan(0.05 * points);
  // Both curves, each over k = 4, 8, 16, 32; more azimuths do not shade worse.
  await expect(root).toHaveAttribute('data-horizon-curves', '4,4', { timeout: 60_000 });
  const curves = JSON.parse((await root.getAttribute('data-horizon-curve'))!);
  const build = curves['bump-horizon-build'].points;
  expect(build.map((p: { setting: number }) => p.setting)).toEqual([4, 8, 16, 32]);
  expect(build[3].error).toBeLessThanOrEqual(build[0].error);
  expect(build[3].seconds).toBeGreaterThan(build[0].seconds);
  await page.goto(`./#/126?bump-shadows=${encodeURIComponent(JSON.stringify({ repaired: true, shadow_method: 'horizon_map', horizon_directions: 16 }))}`);
  root = await ready(page, 'bump-shadows');
  await expect(root.locator('select[data-param=horizon_directions]')).toHaveValue('16');
  await expect(root.locator('select[data-param=shadow_method]')).toHaveValue('horizon_map');
  await expect.poll(async () => (await compared())?.directions).toBe(16);
  expect(problems.list).toEqual([]);
});

test('grazing angles: steep parallax marches the view ray, so the picture changes again and each pixel costs a march', async ({ page, problems }) => {
  await page.goto('./#/122');
  const root = await ready(page, 'bump-grazing');
  const img = '[data-widget="bump-grazing"] canvas[data-role=image]';
  await root.locator('input[data-param=repaired]').check();
  await expect(root).toHaveAttribute('data-shown', 'grazing:true');
  const status = root.locator('[data-role=status]');
  await expect(status).toContainText('parallax lookups');
  const plain = await canvasHash(page, img);
  await root.locator('input[data-param=relief]').check();
  await expect(status).toContainText('relief marches');
  await expect(status).not.toContainText('parallax lookups');
  await expect.poll(() => canvasHash(page, img)).not.toBe(plain);
  expect((await state(root)).relief).toBe(true);
  expect(problems.list).toEqual([]);
});

test('multitexturing: each mapping can be switched off; dirt only darkens, a deep link restores it', async ({ page, problems }) => {
  await page.goto('./#/131');
  let root = await ready(page, 'multitexturing');
  const img = '[data-widget="multitexturing"] canvas[data-role=image]';
  const dirty = await picture(page, img);
  await root.locator('input[data-param=layers]').uncheck();
  await expect.poll(async () => (await state(root)).off).toEqual(['layers']);
  await expect.poll(async () => (await picture(page, img)).mean).toBeGreaterThan(dirty.mean);
  await page.goto(`./#/131?multitexturing=${encodeURIComponent(JSON.stringify({ preset: 'multitexture-light-map', off: ['texture'] }))}`);
  root = await ready(page, 'multitexturing');
  expect((await state(root)).preset).toBe('multitexture-light-map');
  await expect(root.locator('input[data-param=texture]')).not.toBeChecked();
  await expect(root.locator('input[data-param=layers]')).toBeChecked();
  await page.goto('./#/132');
  root = await ready(page, 'multitexture-bump-env');
  const full = await canvasHash(page, '[data-widget="multitexture-bump-env"] canvas[data-role=image]');
  await expect(root.locator('[data-role=status]')).toContainText('environment lookups');
  await root.locator('input[data-param=bump]').uncheck();
  await expect.poll(() => canvasHash(page, '[data-widget="multitexture-bump-env"] canvas[data-role=image]')).not.toBe(full);
  await expect(root.locator('[data-role=status]')).not.toContainText('bump lookups');
  expect(problems.list).toEqual([]);
});

test('bump widgets: dragging moves the light and changes the picture', async ({ page, problems }) => {
  await page.goto('./#/117');
  const root = await ready(page, 'bump-examples');
  const img = '[data-widget="bump-examples"] canvas[data-role=image]';
  const l0 = (await state(root)).light;
  const before = await canvasHash(page, img);
  const box = (await page.locator(img).boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + box.width * (0.5 + i * 0.03), box.y + box.height * 0.5);
  await page.mouse.up();
  await expect.poll(async () => (await state(root)).light.azimuth_deg).toBeGreaterThan(l0.azimuth_deg + 5);
  await expect.poll(() => canvasHash(page, img)).not.toBe(before);
  expect(problems.list).toEqual([]);
});

test('bump problems list: a deep link picks the problem and its repair; a bad one falls back with a message', async ({ page, problems }) => {
  const link = { problem: 'silhouette', repaired: true };
  await page.goto(`./#/123?bump-problems=${encodeURIComponent(JSON.stringify(link))}`);
  let root = await ready(page, 'bump-problems');
  expect(await state(root)).toMatchObject(link);
  await expect(root).toHaveAttribute('data-shown', 'silhouette:true');
  await expect(root.locator('select[data-param=problem]')).toHaveValue('silhouette');
  await expect(root.locator('input[data-param=repaired]')).toBeChecked();
  await page.goto(`./#/125?bump-problems=${encodeURIComponent(JSON.stringify({ problem: 'nope', view_elevation_deg: 500 }))}`);
  root = await ready(page, 'bump-problems');
  await expect(root.locator('[data-role=notice]')).toContainText('problem');
  await expect(root.locator('[data-role=notice]')).toContainText('view_elevation_deg');
  expect((await state(root)).problem).toBe('grazing');
  await root.locator('select[data-param=problem]').selectOption('back-side');
  await expect(root).toHaveAttribute('data-shown', 'back-side:false');
  expect(problems.list).toEqual([]);
});

test('the arrow keys on a focused picture turn the light, not the slide', async ({ page, problems }) => {
  await page.goto('./#/131');
  const root = await ready(page, 'multitexturing');
  const l0 = (await state(root)).light;
  await root.locator('canvas[data-role=image]').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');
  await expect(page.locator('#app')).toHaveAttribute('data-slide', '131');
  // The state follows the frames, one key at a time: wait for each key's turn.
  await expect.poll(async () => (await state(root)).light.azimuth_deg).toBeCloseTo(l0.azimuth_deg + 5, 5);
  await expect.poll(async () => (await state(root)).light.elevation_deg).toBeCloseTo(l0.elevation_deg + 5, 5);
  expect(problems.list).toEqual([]);
});
