// The mapping widgets of slides 97–115. Numbers come from the data attributes the widgets set
// from the core's stats and probe answers, and are checked against what the test derives on its
// own: R = 2(N·V)N − V from N and V, the texture chain's M_T and pinhole projection, the quarter
// cylinder's u = atan2(y, x), s = 2u/π, t = z/h, the counts a filter must read, a grid's facets.

import type { Page } from '@playwright/test';
import { test, expect, canvasHash, distinctColours } from './fixtures';

/** The widgets' data attributes, read as the core's JSON. */
type Any = any; // eslint-disable-line @typescript-eslint/no-explicit-any
const W = (id: string) => `[data-widget=${id}]`;
const attr = async (page: Page, id: string, name: string): Promise<Any> => JSON.parse((await page.locator(W(id)).getAttribute(name)) ?? 'null');

async function open(page: Page, n: number, id: string) {
  await page.goto(`./#/${n}`);
  await expect(page.locator(W(id))).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
}

/** Sets a control and waits for the frame that shows it (the state it shows changes). */
async function set(page: Page, id: string, path: string, value: number | string | boolean) {
  const root = page.locator(W(id));
  const before = await root.getAttribute('data-state');
  await root.locator(`[data-param="${path}"]`).evaluate((e: HTMLInputElement | HTMLSelectElement, v) => {
    if (e instanceof HTMLInputElement && e.type === 'checkbox') e.checked = v as boolean;
    else e.value = String(v);
    e.dispatchEvent(new Event(e instanceof HTMLInputElement && e.type === 'range' ? 'input' : 'change', { bubbles: true }));
  }, value);
  await expect.poll(() => root.getAttribute('data-state')).not.toBe(before);
}

async function click(page: Page, sel: string, fx: number, fy: number) {
  const b = (await page.locator(sel).boundingBox())!;
  await page.mouse.click(b.x + b.width * fx, b.y + b.height * fy);
}

const dot = (a: number[], b: number[]) => a.reduce((s, x, i) => s + x * b[i], 0);
const sub = (a: number[], b: number[]) => a.map((x, i) => x - b[i]);
const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a: number[]) => a.map((x) => x / Math.hypot(...a));

test('surface methods (97): each mapping does its lookups only when switched on', async ({ page, problems }) => {
  await open(page, 97, 'surface-methods');
  let st = await attr(page, 'surface-methods', 'data-stats');
  expect(st.work.texture_samples).toBeGreaterThan(0);
  expect(st.work.environment_lookups).toBe(0);
  expect(st.work.bump_lookups).toBe(0);
  await set(page, 'surface-methods', 'material.environment', true);
  await expect.poll(async () => (await attr(page, 'surface-methods', 'data-stats')).work.environment_lookups).toBeGreaterThan(0);
  await set(page, 'surface-methods', 'material.texture', false);
  await expect.poll(async () => (await attr(page, 'surface-methods', 'data-stats')).work.texture_samples).toBe(0);
  st = await attr(page, 'surface-methods', 'data-stats');
  // Every covered pixel of the object reads the environment once (no texture any more).
  expect(st.work.environment_lookups).toBeGreaterThan(1000);
  expect(problems.list).toEqual([]);
});

test('environment mapping (98): the probe reflects V about N, and the map shows where R lands', async ({ page, problems }) => {
  await open(page, 98, 'envmap-principle');
  const shown = page.locator(`${W('envmap-principle')} [data-key="N·V"]`);
  const before = await attr(page, 'envmap-principle', 'data-probe');
  await click(page, `${W('envmap-principle')} canvas[data-index="0"]`, 0.45, 0.5);
  // The widget probes its default point first; wait for the click's answer, in the numbers too.
  await expect
    .poll(async () => {
      const p = await attr(page, 'envmap-principle', 'data-probe');
      return Boolean(p?.hit) && JSON.stringify(p) !== JSON.stringify(before) && String(p.n_dot_v) === (await shown.getAttribute('data-value'));
    })
    .toBe(true);
  const a = await attr(page, 'envmap-principle', 'data-probe');
  const r = sub(a.normal.map((x: number) => 2 * dot(a.normal, a.view) * x), a.view);
  for (let i = 0; i < 3; i++) expect(a.reflect[i]).toBeCloseTo(r[i], 5);
  expect(a.n_dot_v).toBeCloseTo(dot(a.normal, a.view), 5);
  expect(Math.hypot(...a.reflect)).toBeCloseTo(1, 5);
  // The map point lies on the unfolded map's picture.
  expect(a.map[0]).toBeGreaterThanOrEqual(0);
  expect(a.map[0]).toBeLessThanOrEqual(256);
  await expect(shown).toHaveAttribute('data-value', String(a.n_dot_v));
  // Another map kind changes the unfolded picture, not the lookup direction.
  const unfolded = await canvasHash(page, `${W('envmap-principle')} canvas[data-index="1"]`);
  await set(page, 'envmap-principle', 'material.environment.map', 'latlong');
  await expect.poll(() => canvasHash(page, `${W('envmap-principle')} canvas[data-index="1"]`)).not.toBe(unfolded);
  const b = await attr(page, 'envmap-principle', 'data-probe');
  for (let i = 0; i < 3; i++) expect(b.reflect[i]).toBeCloseTo(a.reflect[i], 4);
  expect(problems.list).toEqual([]);
});

test('environment filtering (101): box and cosine prefilter curves, blur changes the map', async ({ page, problems }) => {
  await open(page, 101, 'envmap-filtering');
  await expect.poll(async () => await attr(page, 'envmap-filtering', 'data-curves'), { timeout: 60_000 }).toEqual({ 'envmap-prefilter-box': 7, 'envmap-prefilter-cosine': 7 });
  const before = await canvasHash(page, `${W('envmap-filtering')} canvas[data-index="1"]`);
  await set(page, 'envmap-filtering', 'material.environment.blur', 0);
  await expect.poll(() => canvasHash(page, `${W('envmap-filtering')} canvas[data-index="1"]`)).not.toBe(before);
  expect(problems.list).toEqual([]);
});

test('surface detail (103): facets cost 2n² triangles and (n+1)² vertices, the texture two triangles', async ({ page, problems }) => {
  await open(page, 103, 'surface-detail');
  for (const n of [8, 20]) {
    if (n !== 8) await set(page, 'surface-detail', 'checks', n);
    await expect.poll(async () => (await attr(page, 'surface-detail', 'data-stats')).facets.triangles).toBe(2 * n * n);
    const st = await attr(page, 'surface-detail', 'data-stats');
    expect(st.facets.vertices).toBe((n + 1) * (n + 1));
    expect(st.texture.triangles).toBe(2);
    expect(st.texture.work.texture_samples).toBeGreaterThan(0);
  }
  expect(problems.list).toEqual([]);
});

test('texture chain (105): (s, t) → (u, v) by M_T, then onto the screen by the pinhole camera', async ({ page, problems }) => {
  await open(page, 105, 'texture-principle');
  const check = async (au: number) => {
    const a = await attr(page, 'texture-principle', 'data-probe');
    const p = (await attr(page, 'texture-principle', 'data-state')) as Any;
    const [s, t] = a.texture;
    const m = p.m_t;
    const u = m.a_u * s + m.b_u * t + m.c_u, v = m.a_v * s + m.b_v * t + m.c_v;
    expect(m.a_u).toBe(au);
    expect(a.surface[0]).toBeCloseTo(u, 9);
    expect(a.surface[1]).toBeCloseTo(v, 9);
    const P = [0, 1, 2].map((i) => p.surface.origin[i] + u * p.surface.edge_u[i] + v * p.surface.edge_v[i]);
    for (let i = 0; i < 3; i++) expect(a.point[i]).toBeCloseTo(P[i], 9);
    // Projection: forward f, right r = f × up, up' = r × f; 192² pixels, y down.
    const { eye, look_at, up, fov_deg } = p.look;
    const f = unit(sub(look_at, eye)), r = unit(cross(f, up)), q = cross(r, f);
    const d = sub(P, eye), k = Math.tan((fov_deg * Math.PI) / 360) * dot(d, f);
    expect(a.screen[0]).toBeCloseTo(96 * (1 + dot(d, r) / k), 3);
    expect(a.screen[1]).toBeCloseTo(96 * (1 - dot(d, q) / k), 3);
  };
  await check(1);
  await set(page, 'texture-principle', 'm_t.a_u', 0.5);
  await check(0.5);
  // Probing the screen carries the pixel back; its footprint is marked in texture space.
  await click(page, `${W('texture-principle')} canvas[data-index="2"]`, 0.5, 0.6);
  await expect.poll(async () => (await attr(page, 'texture-principle', 'data-probe')).footprint).not.toBeNull();
  expect(problems.list).toEqual([]);
});

test('texture scanning (107): every texel is accounted for, and finer texels leave fewer holes', async ({ page, problems }) => {
  await open(page, 107, 'texture-scan');
  const holes: number[] = [];
  for (const n of [48, 256]) {
    if (n !== 48) await set(page, 'texture-scan', 'texels', n);
    await expect.poll(async () => (await attr(page, 'texture-scan', 'data-stats')).forward.texels).toBe(n * n);
    const f = (await attr(page, 'texture-scan', 'data-stats')).forward;
    expect(f.splatted + f.off_surface + f.behind_eye + f.off_screen + f.depth_rejected).toBe(n * n);
    // A hole is a covered pixel no texel reached (texels may also land just outside coverage).
    expect(f.holes).toBeGreaterThanOrEqual(Math.max(0, f.pixels_covered - f.pixels_hit));
    expect(f.holes).toBeLessThanOrEqual(f.pixels_covered);
    holes.push(f.holes);
  }
  expect(holes[1]).toBeLessThan(holes[0]);
  expect(problems.list).toEqual([]);
});

test('texture samples (106): nearest reads one texel per sample, bilinear four', async ({ page, problems }) => {
  await open(page, 106, 'texture-samples');
  await expect(page.locator(`${W('texture-samples')} [data-role=status]`)).toContainText('never sampled');
  for (const [filter, reads] of [['nearest', 1], ['bilinear', 4]] as const) {
    await set(page, 'texture-samples', 'material.texture.filter', filter);
    await expect.poll(async () => {
      const w = (await attr(page, 'texture-samples', 'data-stats')).work;
      return w.texel_reads / w.texture_samples;
    }).toBe(reads);
  }
  expect(await distinctColours(page, `${W('texture-samples')} canvas[data-index="0"]`)).toBeGreaterThan(16);
  expect(problems.list).toEqual([]);
});

test('quarter cylinder (110): u = atan2(y, x) = cos⁻¹(x/r), s = 2u/π, t = z/h at the probed pixel', async ({ page, problems }) => {
  await open(page, 110, 'texture-cylinder');
  for (const r of [1, 1.5]) {
    if (r !== 1) await set(page, 'texture-cylinder', 'radius', r);
    await click(page, `${W('texture-cylinder')} canvas[data-index="0"]`, 0.5, 0.55);
    await expect.poll(async () => (await attr(page, 'texture-cylinder', 'data-probe'))?.radius).toBe(r);
    const a = await attr(page, 'texture-cylinder', 'data-probe');
    expect(a.hit).toBe(true);
    const [x, y, z] = a.point;
    expect(Math.hypot(x, y)).toBeCloseTo(r, 9);
    expect(a.u).toBeCloseTo(Math.atan2(y, x), 12);
    expect(a.u_acos).toBeCloseTo(Math.acos(x / r), 6);
    expect(a.s).toBeCloseTo((2 * Math.atan2(y, x)) / Math.PI, 12);
    expect(a.t).toBeCloseTo(z / 1.5, 12);
    expect(a.round_trip).toBeLessThan(1e-9);
    await expect(page.locator(`${W('texture-cylinder')} [data-key="s = 2u / π"] dd`)).toHaveText(a.s.toFixed(4));
  }
  expect(problems.list).toEqual([]);
});

test('anti-aliasing (112): mip-map and SAT beat nearest, skipped mip levels counted, the footprint measured', async ({ page, problems }) => {
  await open(page, 112, 'texture-filter');
  const st = await attr(page, 'texture-filter', 'data-stats');
  const by = Object.fromEntries(st.methods.map((m: Any) => [m.method, m]));
  expect(by.mipmap.rmse).toBeLessThan(by.nearest.rmse / 2);
  expect(by.sat.rmse).toBeLessThan(by.nearest.rmse / 2);
  expect(typeof by.mipmap.levels_never_sampled).toBe('number');
  expect(by.nearest.levels_never_sampled).toBeNull();
  await expect(page.locator(`${W('texture-filter')} [data-role=status]`)).toContainText(`mip levels never sampled: ${by.mipmap.levels_never_sampled}`);
  // The footprint's size is its longer edge, its area the parallelogram dx × dy (in texels).
  const a = await attr(page, 'texture-filter', 'data-probe');
  expect(a.hit).toBe(true);
  expect(a.size).toBeCloseTo(Math.max(Math.hypot(...a.dx), Math.hypot(...a.dy)), 6);
  expect(a.area).toBeCloseTo(Math.abs(a.dx[0] * a.dy[1] - a.dx[1] * a.dy[0]), 3);
  for (const t of a.traces) expect(t.value).toBeGreaterThanOrEqual(0), expect(t.value).toBeLessThanOrEqual(1);
  await expect.poll(async () => await attr(page, 'texture-filter', 'data-curves'), { timeout: 120_000 }).toEqual({
    'texfilter-nearest': 11,
    'texfilter-bilinear': 11,
    'texfilter-mipmap': 11,
    'texfilter-sat': 11,
  });
  expect(problems.list).toEqual([]);
});

test('solid and procedural textures (113–115): T(x, y, z) evaluated per pixel, no 2D lookups', async ({ page, problems }) => {
  await open(page, 113, 'solid-texture');
  const st = await attr(page, 'solid-texture', 'data-stats');
  expect(st.work.solid_evaluations).toBeGreaterThan(1000);
  expect(st.work.texture_samples).toBe(0);
  const wood = await canvasHash(page, `${W('solid-texture')} canvas[data-index="0"]`);
  await set(page, 'solid-texture', 'material.solid.pattern', 'marble');
  await expect.poll(() => canvasHash(page, `${W('solid-texture')} canvas[data-index="0"]`)).not.toBe(wood);
  await open(page, 115, 'procedural');
  const slice = await canvasHash(page, `${W('procedural')} canvas[data-index="0"]`);
  await set(page, 'procedural', 'z', 1.1);
  await expect.poll(() => canvasHash(page, `${W('procedural')} canvas[data-index="0"]`)).not.toBe(slice);
  expect(await distinctColours(page, `${W('procedural')} canvas[data-index="1"]`)).toBeGreaterThan(16);
  // With a = 0, I = sin(f·x) does not depend on y: every column of the slice is one colour,
  // and the columns vary along x.
  await set(page, 'procedural', 'solid.pattern.amount', 0);
  const cols = await page.locator(`${W('procedural')} canvas[data-index="0"]`).evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let worst = 0;
    const top = new Set<number>();
    for (let x = 0; x < c.width; x++) {
      const seen = new Set<number>();
      for (let y = 0; y < c.height; y++) seen.add(d[4 * (y * c.width + x)]);
      worst = Math.max(worst, ...[...seen].map((v) => Math.abs(v - d[4 * x])));
      top.add(d[4 * x]);
    }
    return { worst, distinct: top.size };
  });
  expect(cols.worst).toBeLessThanOrEqual(1);
  expect(cols.distinct).toBeGreaterThan(16);
  expect(problems.list).toEqual([]);
});

test('a link restores the parameters and the probed point', async ({ page, problems }) => {
  const state = JSON.stringify({ radius: 1.25, height: 1.5, probe: [0, 0.5, 0.5] });
  await page.goto(`./#/110?texture-cylinder=${encodeURIComponent(state)}`);
  await expect(page.locator(W('texture-cylinder'))).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  const a = await attr(page, 'texture-cylinder', 'data-probe');
  expect(a.radius).toBe(1.25);
  expect((await attr(page, 'texture-cylinder', 'data-state')).probe).toEqual([0, 0.5, 0.5]);
  expect(problems.list).toEqual([]);
});

test('the German slide (108) names the spaces in German; arrow keys move the probe, not the slide', async ({ page, problems }) => {
  await open(page, 108, 'texture-dt');
  await expect(page.locator(`${W('texture-dt')} figcaption`).first()).toHaveText('Textur-Raum (s, t)');
  await expect(page.locator(`${W('texture-dt')} [data-role=status]`)).toContainText('Strahlen');
  await open(page, 110, 'texture-cylinder');
  const before = (await attr(page, 'texture-cylinder', 'data-probe')).point;
  await page.locator(`${W('texture-cylinder')} canvas[data-index="0"]`).focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await attr(page, 'texture-cylinder', 'data-probe')).point).not.toEqual(before);
  await expect(page.locator('#app')).toHaveAttribute('data-slide', '110');
  expect(problems.list).toEqual([]);
});

test('the German slide (108): every label of its widget is German, the English slide (105) keeps its own', async ({ page, problems }) => {
  await open(page, 108, 'texture-dt');
  const root = page.locator(W('texture-dt'));
  const options = await root.locator('select[data-param=filter] option').allTextContents();
  expect(options).toEqual(['nächster Texel', 'bilinear', 'Mip-Map (trilinear)', 'Summentabelle (SAT)', 'exakter Mittelwert']);
  // The six coefficients of M_T, each named by what it does, on screen and for a screen reader.
  const names = await root.locator('.mp-controls .control-name').allTextContents();
  expect(names).toEqual(['Filter', 'au (Anteil von s an u)', 'bu (Anteil von t an u)', 'cu (Verschiebung von u)', 'av (Anteil von s an v)', 'bv (Anteil von t an v)', 'cv (Verschiebung von v)']);
  const aria = await root.locator('.mp-controls [data-param]').evaluateAll((els) => els.map((e) => e.getAttribute('aria-label')));
  expect(aria).toEqual(['Texturfilter', 'M_T-Koeffizient a u', 'M_T-Koeffizient b u', 'M_T-Koeffizient c u', 'M_T-Koeffizient a v', 'M_T-Koeffizient b v', 'M_T-Koeffizient c v']);
  for (const label of await root.locator('canvas').evaluateAll((els) => els.map((e) => e.getAttribute('aria-label')))) expect(label).toContain('klicken oder ziehen');
  // The kit's own buttons too, and the widget says its language.
  await expect(root).toHaveAttribute('lang', 'de');
  await expect(root.locator('[data-role=export]')).toHaveAttribute('aria-label', 'das Bild des Widgets als PNG-Datei speichern');
  await expect(root.locator('[data-role=cancel]')).toHaveText('abbrechen');
  // The status line, with the core's skipped work in German (the slide's mip-map magnifies
  // near the eye: no second mip level there).
  expect((await attr(page, 'texture-dt', 'data-state')).filter).toBe('mipmap');
  const status = root.locator('[data-role=status]');
  await expect(status).toContainText('ausgelassen: zweite Mip-Stufe');
  await expect(status).toContainText('Bild');
  const text = (await root.locator('.mp').innerText()).toLowerCase();
  for (const english of ['nearest', 'summed-area', 'exact average', 'skipped', 'rays', 'texel reads', 'frame', 'footprint is', 'click or drag']) expect(text).not.toContain(english);
  await open(page, 105, 'texture-principle');
  const en = await page.locator(`${W('texture-principle')} select[data-param=filter] option`).allTextContents();
  expect(en).toContain('nearest');
  await expect(page.locator(`${W('texture-principle')} [data-role=status]`)).toContainText('rays for');
  expect(problems.list).toEqual([]);
});

test('anti-aliasing (112) while dragging: the four filtered pictures first, the exact average after; the view\'s minification ringed', async ({ page, problems }) => {
  await open(page, 112, 'texture-filter');
  const root = page.locator(W('texture-filter'));
  const st = await attr(page, 'texture-filter', 'data-stats');
  expect(st.exact).toBe(true);
  // The ring sits on the ladder's setting nearest (log scale) to the picture centre's footprint.
  const ladder = [1.0, 1.5, 2.5, 3.7, 6.3, 10.0, 15.7, 25.0, 39.7, 63.0, 100.0];
  const m = st.centre_minification;
  const nearest = ladder.reduce((a, b) => (Math.abs(Math.log(b / m)) < Math.abs(Math.log(a / m)) ? b : a));
  await expect(root).toHaveAttribute('data-ringed', String(nearest), { timeout: 120_000 });
  const slider = root.locator('input[data-param=tilt_deg]');
  const fast: number[] = [];
  for (let k = 0; k < 6; k++) {
    await slider.fill(String(40 + 5 * k));
    await expect.poll(async () => Number(await root.getAttribute('data-fast-ms'))).toBeGreaterThan(0);
    fast.push(Number(await root.getAttribute('data-fast-ms')));
    await root.evaluate((r) => delete r.dataset.fastMs);
  }
  // Then the full frame of the last setting, with its reference and differences.
  await expect.poll(async () => (await attr(page, 'texture-filter', 'data-state')).tilt_deg).toBe(65);
  await expect.poll(async () => (await attr(page, 'texture-filter', 'data-stats')).methods[0].rmse).not.toBeNull();
  await expect(root.locator('canvas.mp-stale')).toHaveCount(0);
  console.log(`texture-filter quick frames (ms): ${fast.map((x) => x.toFixed(1)).join(', ')}`);
  expect(problems.list).toEqual([]);
});

test('inverse transformation (109): the pixel footprint is the pixel corners traced back onto the plane', async ({ page, problems }) => {
  await open(page, 109, 'texture-inverse');
  const a = await attr(page, 'texture-inverse', 'data-probe');
  const p = await attr(page, 'texture-inverse', 'data-state');
  const [, fx, fy] = p.probe;
  const { eye, look_at, up, fov_deg } = p.look;
  const f = unit(sub(look_at, eye)), r = unit(cross(f, up)), q = cross(r, f);
  const tan = Math.tan((fov_deg * Math.PI) / 360);
  const [x0, y0] = [Math.floor(fx * 192), Math.floor(fy * 192)];
  const corners = [[0, 0], [1, 0], [1, 1], [0, 1]].map(([dx, dy]) => {
    // The ray through the pixel corner, meeting the plane z = 0 spanned by the surface's edges.
    const sx = ((x0 + dx) / 96 - 1) * tan, sy = (1 - (y0 + dy) / 96) * tan;
    const d = f.map((v, i) => v + sx * r[i] + sy * q[i]);
    const P = eye.map((e: number, i: number) => e + (-eye[2] / d[2]) * d[i]);
    const rel = sub(P, p.surface.origin);
    return [dot(rel, p.surface.edge_u) / dot(p.surface.edge_u, p.surface.edge_u), dot(rel, p.surface.edge_v) / dot(p.surface.edge_v, p.surface.edge_v)];
  });
  // M_T is the identity here, so (s, t) = (u, v).
  expect(p.m_t).toEqual({ a_u: 1, b_u: 0, c_u: 0, a_v: 0, b_v: 1, c_v: 0 });
  for (let k = 0; k < 4; k++) for (let i = 0; i < 2; i++) expect(a.footprint[k][i]).toBeCloseTo(corners[k][i], 6);
  expect(problems.list).toEqual([]);
});

test('environment calculation (99): the reflected pixel area surrounds R, and averaging it changes the picture', async ({ page, problems }) => {
  await open(page, 99, 'envmap-calculation');
  const a = await attr(page, 'envmap-calculation', 'data-probe');
  expect(a.hit).toBe(true);
  const xs = a.area.map((c: number[]) => c[0]), ys = a.area.map((c: number[]) => c[1]);
  expect(a.map[0]).toBeGreaterThanOrEqual(Math.min(...xs) - 1e-6);
  expect(a.map[0]).toBeLessThanOrEqual(Math.max(...xs) + 1e-6);
  expect(a.map[1]).toBeGreaterThanOrEqual(Math.min(...ys) - 1e-6);
  expect(a.map[1]).toBeLessThanOrEqual(Math.max(...ys) + 1e-6);
  const sel = `${W('envmap-calculation')} canvas[data-index="0"]`;
  const averaged = await canvasHash(page, sel);
  await set(page, 'envmap-calculation', 'material.environment.area', false);
  await expect.poll(() => canvasHash(page, sel)).not.toBe(averaged);
  expect(problems.list).toEqual([]);
});

test('every choice a mapping widget offers renders without an error', async ({ page, problems }) => {
  test.setTimeout(240_000);
  const bad: string[] = [];
  for (const [n, id] of [[98, 'envmap-principle'], [99, 'envmap-calculation'], [106, 'texture-samples'], [113, 'solid-texture']] as const) {
    await open(page, n, id);
    const root = page.locator(W(id));
    for (const sel of await root.locator('select').all()) {
      const key = await sel.getAttribute('data-param');
      for (const v of await sel.locator('option').evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value))) {
        if ((await sel.inputValue()) === v) continue;
        const before = await root.getAttribute('data-state');
        await sel.selectOption(v);
        await expect.poll(async () => (await root.getAttribute('data-error')) || (await root.getAttribute('data-state')) !== before).toBeTruthy();
        const err = await root.getAttribute('data-error');
        if (err) bad.push(`${id} ${key}=${v}: ${err}`);
      }
    }
  }
  expect(bad).toEqual([]);
  expect(problems.list).toEqual([]);
});

/** A PNG of `w × h` RGB pixels from `rgb(x, y)` (8 bits, no filter), encoded here with zlib;
 * `claim` overrides the size written into the header (a file that lies about its size). */
async function png(w: number, h: number, rgb: (x: number, y: number) => [number, number, number], claim?: [number, number]): Promise<Buffer> {
  const { deflateSync } = await import('node:zlib');
  const table = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (b: Buffer) => {
    let c = 0xffffffff;
    for (const x of b) c = table[(c ^ x) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  const chunk = (kind: string, data: Buffer) => {
    const body = Buffer.concat([Buffer.from(kind, 'ascii'), data]);
    const out = Buffer.alloc(12 + data.length);
    out.writeUInt32BE(data.length, 0);
    body.copy(out, 4);
    out.writeUInt32BE(crc(body), 8 + data.length);
    return out;
  };
  const head = Buffer.alloc(13);
  head.writeUInt32BE(claim?.[0] ?? w, 0);
  head.writeUInt32BE(claim?.[1] ?? h, 4);
  head.set([8, 2, 0, 0, 0], 8);
  const rows = Buffer.alloc(h * (1 + 3 * w));
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) rows.set(rgb(x, y), y * (1 + 3 * w) + 1 + 3 * x);
  return Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', head), chunk('IDAT', deflateSync(rows)), chunk('IEND', Buffer.alloc(0))]);
}

test('environment example (100): the user’s own panorama surrounds the object; a file the core refuses changes nothing', async ({ page, problems }) => {
  await page.goto('./#/100');
  const id = 'envmap-example';
  const root = page.locator(W(id));
  await expect(root).toHaveAttribute('data-ready', 'true');
  const input = root.locator('input[type=file]');
  const note = root.locator('[data-role=upload-note]');
  const before = await canvasHash(page, `${W(id)} canvas`);
  const state0 = await root.getAttribute('data-state');
  // A header that claims 50,000 × 50,000 pixels: refused by the core's limits, with its reason.
  await input.setInputFiles({ name: 'huge.png', mimeType: 'image/png', buffer: await png(2, 2, () => [255, 0, 0], [50_000, 50_000]) });
  await expect(note).toHaveAttribute('data-bad', 'true');
  await expect(note).toContainText('huge.png');
  await expect(note).toContainText('Nothing was changed');
  // Not an image at all.
  await input.setInputFiles({ name: 'notes.png', mimeType: 'image/png', buffer: Buffer.from('not a picture') });
  await expect(note).toContainText('notes.png');
  await expect(note).toHaveAttribute('data-bad', 'true');
  expect(await canvasHash(page, `${W(id)} canvas`)).toBe(before);
  expect(await root.getAttribute('data-state')).toBe(state0);
  // A uniformly green panorama: every lookup of the map returns green, so the unfolded map (the
  // last picture) is green wherever it is drawn, and the state now holds the upload.
  await input.setInputFiles({ name: 'green.png', mimeType: 'image/png', buffer: await png(16, 8, () => [0, 200, 0]) });
  await expect(note).toHaveAttribute('data-bad', 'false');
  await expect.poll(async () => JSON.parse((await root.getAttribute('data-state')) ?? '{}').material?.environment?.source?.type).toBe('upload');
  await expect.poll(() => canvasHash(page, `${W(id)} canvas`)).not.toBe(before);
  const mean = await page.evaluate((sel) => {
    const cs = [...document.querySelectorAll<HTMLCanvasElement>(sel)];
    const c = cs[cs.length - 1];
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const m = [0, 0, 0];
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i] + d[i + 1] + d[i + 2] === 0) continue;
      m[0] += d[i];
      m[1] += d[i + 1];
      m[2] += d[i + 2];
      n++;
    }
    return { m: m.map((x) => x / Math.max(1, n)), n };
  }, `${W(id)} .mp-fig canvas`);
  expect(mean.n).toBeGreaterThan(100);
  expect(mean.m[1]).toBeGreaterThan(100);
  expect(mean.m[0]).toBeLessThan(30);
  expect(mean.m[2]).toBeLessThan(30);
  expect(problems.list).toEqual([]);
});
