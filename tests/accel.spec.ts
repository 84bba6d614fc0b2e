// The acceleration widgets of issue 10: accel-compare (slides 63–66), octree-view (65) and
// grid-traversal (66–69). What they show is checked against derivations made here, apart from
// the core: the grid's cells from every grid-line crossing of the ray, each s_k from the slide's
// formula, the trial plane's sector from where the ray meets it, the octree's leaves from a slab
// test against every leaf box and its hit from brute force over the octahedra.

import type { Page } from '@playwright/test';
import { test, expect, distinctColours } from './fixtures';

type V3 = [number, number, number];
const link = (n: number, id: string, s: unknown) => `./#/${n}?${id}=${encodeURIComponent(JSON.stringify(s))}`;
const attr = async (page: Page, sel: string, name: string) => (await page.locator(sel).getAttribute(name))!;

async function noNaN(page: Page, sel: string) {
  const text = await page.locator(sel).innerText();
  expect(text).not.toMatch(/NaN|undefined/);
}

// ---------------------------------------------------------------------------------------------
// grid-traversal

const GT = '[data-widget=grid-traversal]';

/** The cells a ray crosses in a grid of unit cells over [0, dims], found from every crossing of
 * a grid plane: between two consecutive crossings the ray lies in one cell (its midpoint's). */
function cellsOf(o: V3, d: V3, dims: V3) {
  let [t0, t1] = [0, Infinity];
  for (let k = 0; k < 3; k++) {
    if (d[k] === 0) {
      if (o[k] < 0 || o[k] > dims[k]) return [];
      continue;
    }
    const [a, b] = [(0 - o[k]) / d[k], (dims[k] - o[k]) / d[k]].sort((x, y) => x - y);
    [t0, t1] = [Math.max(t0, a), Math.min(t1, b)];
  }
  if (!(t0 < t1)) return [];
  const ts = [t0, t1];
  for (let k = 0; k < 3; k++) {
    if (d[k] === 0) continue;
    for (let x = 0; x <= dims[k]; x++) {
      const t = (x - o[k]) / d[k];
      if (t > t0 && t < t1) ts.push(t);
    }
  }
  ts.sort((a, b) => a - b);
  const cuts = ts.filter((t, i) => i === 0 || t - ts[i - 1] > 1e-9);
  const at = (t: number) => o.map((v, k) => v + t * d[k]) as V3;
  return cuts.slice(0, -1).map((t, i) => {
    const mid = at((t + cuts[i + 1]) / 2);
    return { cell: mid.map((v, k) => Math.min(dims[k] - 1, Math.floor(v))) as V3, tIn: t, tOut: cuts[i + 1], pIn: at(t) };
  });
}

async function gridState(page: Page) {
  const [o, d] = JSON.parse(await attr(page, GT, 'data-ray')) as [V3, V3];
  return { o, d, steps: Number(await attr(page, GT, 'data-steps')) };
}

/** Steps through every cell, checking the cell, the s_k of every potential face and the exit.
 * Where the ray passes (within rounding) through an edge or corner, the core may step through a
 * sliver of a neighbour first (its t interval shorter than 1e-9): such a cell must touch the
 * cells before and after it, and is otherwise left out of the comparison. */
async function walk(page: Page, dims: V3, check?: (k: number, c: ReturnType<typeof cellsOf>[number], d: V3) => Promise<void>) {
  const { o, d, steps } = await gridState(page);
  const want = cellsOf(o, d, dims);
  const canvas = page.locator(`${GT} canvas[data-role=image]`);
  const adjacent = (p: number[], q: number[]) => p.every((v, a) => Math.abs(v - q[a]) <= 1);
  let j = 0;
  for (let k = 0; k < steps; k++) {
    if (k > 0) {
      await canvas.focus();
      await page.keyboard.press('ArrowRight');
    }
    await expect(page.locator(GT)).toHaveAttribute('data-step', String(k));
    const cell = (await attr(page, GT, 'data-cell')).split(',').map(Number);
    const [tIn, tOut] = (await attr(page, GT, 'data-t')).split(',').map(Number);
    if (tOut - tIn < 1e-9 && k < steps - 1) {
      expect(j > 0 && j < want.length && adjacent(cell, want[j - 1].cell) && adjacent(cell, want[j].cell)).toBe(true);
      continue;
    }
    expect(j).toBeLessThan(want.length);
    const c = want[j++];
    expect(cell).toEqual(c.cell);
    expect(tIn).toBeCloseTo(c.tIn, 9);
    // Slide 68: for each potential face, s_k = (x_k − x_0)/u_x with x_0 the entry point's.
    const lines = page.locator(`${GT} [data-role=s]`);
    const n = await lines.count();
    const potential = [0, 1, 2].filter((a) => d[a] !== 0);
    expect(n).toBe(potential.length);
    let smallest = Infinity;
    for (let i = 0; i < n; i++) {
      const axis = Number(await lines.nth(i).getAttribute('data-axis'));
      const upper = (await lines.nth(i).getAttribute('data-upper')) === 'true';
      expect(upper).toBe(d[axis] > 0);
      const xk = c.cell[axis] + (upper ? 1 : 0);
      const s = (xk - c.pIn[axis]) / d[axis];
      expect(Number(await lines.nth(i).getAttribute('data-value'))).toBeCloseTo(s, 9);
      smallest = Math.min(smallest, s);
    }
    // The smallest s_k is the step to the next crossing (or to the grid's far side).
    expect(smallest).toBeGreaterThanOrEqual(c.tOut - c.tIn - 1e-9);
    if (j < want.length) expect(smallest).toBeCloseTo(c.tOut - c.tIn, 9);
    if (check) await check(k, c, d);
  }
  expect(j).toBe(want.length);
  await noNaN(page, GT);
}

test('grid traversal: a custom 2D ray visits the cells of every grid-line crossing, with the slide-68 s_k', async ({ page, problems }) => {
  await page.goto(link(68, 'grid-traversal', { mode: '2d', case: 'custom', origin: [0.4, 1.3, 0.5], direction: [1, 0.55, 0], step: 0 }));
  await expect(page.locator(GT)).toHaveAttribute('data-ready', 'true');
  expect(await distinctColours(page, `${GT} canvas[data-role=image]`)).toBeGreaterThan(3);
  await walk(page, [8, 6, 1]);
  await expect(page.locator(GT)).toHaveAttribute('data-agree', 'true');
  expect(problems.list).toEqual([]);
});

test('grid traversal: the edge cases (zero component, on a boundary, outside, corners) step correctly', async ({ page, problems }) => {
  for (const c of ['zero-component', 'on-boundary', 'outside', 'corner']) {
    await page.goto(link(67, 'grid-traversal', { mode: '2d', case: c, step: 0 }));
    await expect(page.locator(GT)).toHaveAttribute('data-ready', 'true');
    await expect(page.locator(GT)).toHaveAttribute('data-ray', /\[/);
    const { d } = await gridState(page);
    await walk(page, [8, 6, 1], async (k, cell) => {
      if (c === 'zero-component') await expect(page.locator(`${GT} [data-role=math]`)).toContainText('∞');
      // Outside: the first cell is entered where the ray meets the grid's box, on its boundary.
      if (c === 'outside' && k === 0) expect(cell.pIn.some((v, a) => a < 2 && Math.abs(v) < 1e-9)).toBe(true);
      // Through the corners: both s_k tie at every step and the exit names two faces.
      if (c === 'corner') expect(await attr(page, GT, 'data-exit')).toBe('0,1');
    });
    if (c === 'zero-component') expect(d[1]).toBe(0);
    if (c === 'on-boundary') expect(Number.isInteger((await gridState(page)).o[0])).toBe(true);
    await page.goto('about:blank');
  }
  expect(problems.list).toEqual([]);
});

test('grid traversal: the trial exit plane names the sector the ray meets it in (slide 69)', async ({ page, problems }) => {
  await page.goto(link(69, 'grid-traversal', { mode: '3d', case: 'corner-sectors', step: 0 }));
  await expect(page.locator(GT)).toHaveAttribute('data-ready', 'true');
  const SECTORS = [
    [7, 4, 8],
    [3, 0, 1],
    [6, 2, 5],
  ];
  let corners = 0;
  await walk(page, [6, 5, 4], async (_k, c, d) => {
    const m = [0, 1, 2].reduce((a, b) => (Math.abs(d[b]) > Math.abs(d[a]) ? b : a));
    const [a, b] = [0, 1, 2].filter((x) => x !== m);
    const plane = c.cell[m] + (d[m] > 0 ? 1 : 0);
    const s = (plane - c.pIn[m]) / d[m];
    const p = c.pIn.map((v, i) => v + s * d[i]);
    const side = (x: number) => (p[x] < c.cell[x] - 1e-9 ? -1 : p[x] > c.cell[x] + 1 + 1e-9 ? 1 : 0);
    const near = (x: number) => Math.min(Math.abs(p[x] - c.cell[x]), Math.abs(p[x] - c.cell[x] - 1)) < 1e-7;
    if (near(a) || near(b)) return; // on a sector border: either side is right
    const want = SECTORS[1 + side(b)][1 + side(a)];
    expect(Number(await attr(page, GT, 'data-sector'))).toBe(want);
    await expect(page.locator(`${GT} [data-role=trial]`)).toContainText(`sector ${want}`);
    if (want >= 5) corners++;
  });
  // The case is chosen to pass through corner sectors; the count shown is the trace's.
  expect(corners).toBeGreaterThan(0);
  await expect(page.locator(`${GT} [data-role=trial]`)).toContainText(/\d+ of \d+ cells needed the extra calculation/);
  expect(problems.list).toEqual([]);
});

test('grid traversal: dragging on the grid aims the ray and stays finite', async ({ page, problems }) => {
  await page.goto(link(67, 'grid-traversal', { mode: '2d', case: 'custom', step: 0 }));
  const root = page.locator(GT);
  await expect(root).toHaveAttribute('data-ready', 'true');
  const before = await attr(page, GT, 'data-ray');
  const box = (await root.locator('canvas[data-role=image]').boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.8, box.y + box.height * 0.2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.85, box.y + box.height * 0.1, { steps: 4 });
  await page.mouse.up();
  await expect(root).not.toHaveAttribute('data-ray', before);
  const { d } = await gridState(page);
  expect(d[0]).toBeGreaterThan(0);
  expect(d[1]).toBeGreaterThan(0);
  await walk(page, [8, 6, 1]);
  expect(problems.list).toEqual([]);
});

// ---------------------------------------------------------------------------------------------
// octree-view

const OV = '[data-widget=octree-view]';

interface Oct {
  nodes: { min: V3; size: number; depth: number; first: number }[];
  objects: { center: V3; radius: number }[];
  visits: { node: number; t_in: number; t_out: number; tested: number[]; found: boolean }[];
  hit: { t: number; object: number } | null;
  tests: number;
  brute_tests: number;
  origin: V3;
  direction: V3;
}

/** The ray's interval in a box, clipped to t ≥ 0 (null when it misses). */
function slab(o: V3, d: V3, min: V3, size: number): [number, number] | null {
  let [t0, t1] = [0, Infinity];
  for (let k = 0; k < 3; k++) {
    if (d[k] === 0) {
      if (o[k] < min[k] || o[k] > min[k] + size) return null;
      continue;
    }
    const [a, b] = [(min[k] - o[k]) / d[k], (min[k] + size - o[k]) / d[k]].sort((x, y) => x - y);
    [t0, t1] = [Math.max(t0, a), Math.min(t1, b)];
  }
  return t0 <= t1 ? [t0, t1] : null;
}

/** A ray against the octahedron |p − c|₁ ≤ r: the solid bounded by its eight face planes. */
function octahedron(o: V3, d: V3, c: V3, r: number): number | null {
  let [t0, t1] = [-Infinity, Infinity];
  for (const sx of [-1, 1]) for (const sy of [-1, 1]) for (const sz of [-1, 1]) {
    const n = [sx, sy, sz];
    const nd = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    const rest = r - (n[0] * (o[0] - c[0]) + n[1] * (o[1] - c[1]) + n[2] * (o[2] - c[2]));
    if (nd === 0) {
      if (rest < 0) return null;
    } else if (nd > 0) t1 = Math.min(t1, rest / nd);
    else t0 = Math.max(t0, rest / nd);
  }
  if (t0 > t1 || t1 < 0) return null;
  return t0 >= 0 ? t0 : t1;
}

test('octree view: the leaves visited and the hit agree with slab tests and brute force', async ({ page, problems }) => {
  const state = { objects: 200, clustered: true, leaf: 3, depth: 6, direction: [0.8, 0.5, -0.33], level: 3, step: 0, yaw: -0.5, pitch: 0.35 };
  await page.goto(link(65, 'octree-view', state));
  const root = page.locator(OV);
  await expect(root).toHaveAttribute('data-ready', 'true');
  expect(await distinctColours(page, `${OV} canvas[data-role=image]`)).toBeGreaterThan(3);
  // The same trace, asked of the engine directly, gives the tree and the objects to check with.
  const t: Oct = await page.evaluate(
    (s) =>
      (window as unknown as { illum: { engine: { trace(c: string, n: string, p: unknown): Promise<unknown> } } }).illum.engine.trace('test', 'octree-view', {
        seed: 1,
        origin: [-2.4, -0.9, 1.1],
        objects: s.objects,
        clustered: s.clustered,
        leaf: s.leaf,
        depth: s.depth,
        direction: s.direction,
      }),
    state,
  ) as Oct;
  const { origin: o, direction: d } = t;
  // Brute force over every octahedron.
  let best: { t: number; object: number } | null = null;
  t.objects.forEach((ob, i) => {
    const h = octahedron(o, d, ob.center, ob.radius);
    if (h !== null && h > 1e-9 && (!best || h < best.t)) best = { t: h, object: i };
  });
  expect(t.hit === null).toBe(best === null);
  if (best && t.hit) {
    expect(t.hit.object).toBe((best as { object: number }).object);
    expect(t.hit.t).toBeCloseTo((best as { t: number }).t, 9);
  }
  expect(await attr(page, OV, 'data-hit')).toBe(t.hit ? `${t.hit.object}:${t.hit.t}` : 'none');
  // Every leaf the ray crosses before its hit, front to back, by a slab test against each.
  const stop = t.hit ? t.hit.t : Infinity;
  const leaves = t.nodes
    .map((n, i) => ({ i, n, iv: n.first === 0 ? slab(o, d, n.min, n.size) : null }))
    .filter((x) => x.iv && x.iv[1] - x.iv[0] > 1e-9 && x.iv[0] < stop - 1e-9)
    .sort((a, b) => a.iv![0] - b.iv![0]);
  expect(t.visits.map((v) => v.node)).toEqual(leaves.map((x) => x.i));
  t.visits.forEach((v, k) => {
    expect(v.t_in).toBeCloseTo(leaves[k].iv![0], 9);
    expect(v.t_out).toBeCloseTo(leaves[k].iv![1], 9);
  });
  expect(t.tests).toBe(t.visits.reduce((s, v) => s + v.tested.length, 0));
  expect(t.brute_tests).toBe(state.objects);
  expect(t.tests).toBeLessThan(t.brute_tests);
  expect(Number(await attr(page, OV, 'data-tests'))).toBe(t.tests);
  expect(Number(await attr(page, OV, 'data-visits'))).toBe(t.visits.length);
  // Stepping replays the visits; the last one holds the hit.
  await page.locator(`${OV} [data-role=last]`).click();
  await expect(root).toHaveAttribute('data-step', String(t.visits.length - 1));
  if (t.hit) await expect(root.locator('[data-role=step-label]')).toContainText('hit');
  await noNaN(page, OV);
  expect(problems.list).toEqual([]);
});

// ---------------------------------------------------------------------------------------------
// accel-compare

const AC = '[data-widget=accel-compare]';

interface Figures {
  objects: number;
  rays: number;
  plan: { structure: string; crossover: number };
  methods: { method: string; tests_per_ray: number; us_per_ray: number; rays_cast: number; agree: boolean }[];
}

test('accel-compare: brute force tests 8n triangles per ray, every structure finds its hits and tests far fewer', async ({ page, problems }) => {
  test.setTimeout(120_000);
  await page.goto(link(63, 'accel-compare', { objects: 3000, seed: 1 }));
  const root = page.locator(AC);
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  const f: Figures = JSON.parse(await attr(page, AC, 'data-stats'));
  expect(f.objects).toBe(3000);
  const by = Object.fromEntries(f.methods.map((m) => [m.method, m]));
  expect(Object.keys(by).sort()).toEqual(['bounding-volumes', 'brute-force', 'bvh', 'grid', 'octree']);
  // Brute force: all eight faces of every object; bounding volumes: every sphere, then the faces
  // of those the ray hits (at least n, at most 9n).
  expect(by['brute-force'].tests_per_ray).toBe(8 * 3000);
  expect(by['bounding-volumes'].tests_per_ray).toBeGreaterThanOrEqual(3000);
  expect(by['bounding-volumes'].tests_per_ray).toBeLessThanOrEqual(9 * 3000);
  for (const m of ['bvh', 'grid', 'octree']) expect(by[m].tests_per_ray).toBeLessThan(by['bounding-volumes'].tests_per_ray / 10);
  for (const m of f.methods) {
    expect(m.agree).toBe(true);
    expect(Number.isFinite(m.us_per_ray) && m.us_per_ray > 0).toBe(true);
    await expect(root.locator(`[data-role=numbers][data-method=${m.method}]`)).toHaveAttribute('data-agree', 'true');
  }
  // The plan: no structure below the measured crossover, one above.
  expect(f.plan.structure === 'none').toBe(f.objects < f.plan.crossover);
  await expect(root.locator('[data-role=status]')).toContainText('the plan picks');
  // The heat images differ from one another (brute force is uniformly hot).
  expect(await distinctColours(page, `${AC} canvas[data-method=bvh]`)).toBeGreaterThan(3);
  // The sweep fills both log-log plots point by point.
  await expect(root).toHaveAttribute('data-sweep', /^[1-9]/, { timeout: 60_000 });
  await noNaN(page, AC);
  expect(problems.list).toEqual([]);
});

test('accel-compare: the object slider (log scale) re-renders at the count it shows', async ({ page, problems }) => {
  test.setTimeout(90_000);
  await page.goto(link(64, 'accel-compare', { objects: 1000, seed: 1 }));
  const root = page.locator(AC);
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  const input = root.locator('input[data-param=objects]');
  await input.fill('2'); // log10 n = 2
  await expect.poll(async () => (JSON.parse(await attr(page, AC, 'data-stats')) as Figures).objects, { timeout: 30_000 }).toBe(100);
  await expect(root.locator('output').first()).toHaveText('100');
  const f: Figures = JSON.parse(await attr(page, AC, 'data-stats'));
  expect(f.methods.find((m) => m.method === 'brute-force')!.tests_per_ray).toBe(800);
  // A new scatter: same count, other positions, hits still exactly brute force's.
  await root.locator('[data-param=seed]').click();
  await expect.poll(async () => JSON.parse(await attr(page, AC, 'data-state')).seed, { timeout: 30_000 }).toBe(2);
  await expect.poll(async () => (JSON.parse(await attr(page, AC, 'data-stats')) as Figures).methods.every((m) => m.agree)).toBe(true);
  expect(problems.list).toEqual([]);
});

// ---------------------------------------------------------------------------------------------
// ray casting on the worker pool

test('raycast: the bunny under raydef.json hits 110,668 of 262,144 rays; every structure and every band split give the same pixels and the same hits to the last bit', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('./#/1');
  await page.waitForFunction(() => (window as any).illum?.engine);
  const r = await page.evaluate(async () => {
    const engine = (window as any).illum.engine;
    const out = [];
    for (const [structure, bands] of [['bvh', 1], ['bvh', 7], ['none', 3], ['grid', 'auto'], ['octree', 2]] as const) {
      const f = await engine.render('raycast-test', 'raycast', { structure }, 512, 512, { bands });
      out.push({ structure, bands: f.bands, pixels: f.pixels as Uint8ClampedArray, hits: f.stats.work.hits, digest: f.stats.work.hit_digest, built: f.stats.structure });
    }
    const ref = out[0].pixels;
    return out.map((o) => {
      let differ = 0;
      for (let k = 0; k < ref.length; k++) if (o.pixels[k] !== ref[k]) differ++;
      return { structure: o.structure, bands: o.bands, hits: o.hits, digest: o.digest, built: o.built, differ };
    });
  });
  // The count of the definition (raydef.json: 110,668 of the 512 × 512 primary rays hit).
  for (const x of r) {
    expect(x.hits, `${x.structure} in ${x.bands} bands`).toBe(110_668);
    expect(x.differ, `${x.structure} in ${x.bands} bands`).toBe(0);
    // The same primitive at the same t, to the last bit, for every ray: brute force's scalar
    // tests against the structures' (the BVH's packets test two rays per f64x2 in wasm).
    expect(x.digest, `${x.structure} in ${x.bands} bands`).toBe(r[0].digest);
    expect(x.built).toBe(x.structure);
  }
  expect(r.map((x) => x.bands).slice(0, 2)).toEqual([1, 7]);
});
