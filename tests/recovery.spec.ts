// A panic in the core recovers every widget, whatever was in flight: on its slide each widget has
// two controls changed (the second one's request still running when the core panics), then
// `illum.testPanic` makes a worker's wasm instance trap. The crash is shown, and the next
// interaction renders a new frame with a fresh worker and clears the error; the deck still turns.
// (Before the worker pool, a crash left 5 of 6 widget kinds frozen until a reload.)

import type { Locator, Page } from '@playwright/test';
import { test, expect, atSlide, canvasHash, settled } from './fixtures';

interface Case {
  widget: string;
  slide: number;
  /** The canvas whose pixels the last interaction changes. */
  canvas: string;
  /** The first change, and the state that shows it landed. */
  first: (root: Locator) => Promise<void>;
  landed: (state: any) => boolean;
  /** The second change: its request is in flight when the core panics. */
  second: (root: Locator) => Promise<void>;
  /** The interaction after the crash, and the state it leads to. */
  after: (root: Locator) => Promise<void>;
  recovered: (state: any) => boolean;
}

const slider = (root: Locator, param: string, value: string) => root.locator(`input[data-param=${param}]`).fill(value);

const cases: Case[] = [
  {
    widget: 'lambert-sphere',
    slide: 10,
    canvas: 'canvas[data-role=image]',
    first: (root) => slider(root, 'kd', '0.3'),
    landed: (s) => s.kd === 0.3,
    second: (root) => slider(root, 'ka', '0.25'),
    after: (root) => slider(root, 'il', '2'),
    recovered: (s) => s.il === 2,
  },
  {
    widget: 'shading-compare',
    slide: 35,
    canvas: 'canvas[data-role=image][data-method=flat]',
    first: (root) => root.locator('button[data-param=method][data-method=exact]').click(),
    landed: (s) => s.methods.includes('exact'),
    second: (root) => slider(root, 'tessellation', '12'),
    after: (root) => slider(root, 'tessellation', '16'),
    recovered: (s) => s.tessellation === 16,
  },
  {
    widget: 'gouraud-highlight',
    slide: 34,
    canvas: 'canvas[data-role=image][data-method=phong]',
    first: (root) => root.locator('button[data-param=playing]').click(),
    landed: (s) => s.playing === false,
    second: (root) => slider(root, 'ns', '60'),
    after: (root) => slider(root, 'tessellation', '12'),
    recovered: (s) => s.tessellation === 12,
  },
  {
    widget: 'mach-bands',
    slide: 29,
    canvas: 'canvas[data-role=image]',
    first: (root) => root.locator('input[data-param=phong]').uncheck(),
    landed: (s) => s.phong === false,
    second: (root) => slider(root, 'tessellation', '8'),
    after: (root) => slider(root, 'tessellation', '6'),
    recovered: (s) => s.tessellation === 6,
  },
  {
    widget: 'phong-normals',
    slide: 32,
    canvas: 'canvas[data-role=image]',
    first: (root) => slider(root, 'tilt1', '20'),
    landed: (s) => s.normals[0][0] === 20,
    second: (root) => slider(root, 'ns', '80'),
    after: (root) => slider(root, 'tilt2', '10'),
    recovered: (s) => s.normals[1][0] === 10,
  },
  {
    widget: 'gouraud-stepper',
    slide: 26,
    canvas: 'canvas[data-role=image]',
    first: (root) => slider(root, 'i1', '0.5'),
    landed: (s) => s.tri[0].i === 0.5,
    second: (root) => root.locator('input[data-param=incremental]').check(),
    after: (root) => slider(root, 'i2', '0.7'),
    recovered: (s) => s.tri[1].i === 0.7,
  },
  {
    widget: 'radiosity-scene',
    slide: 70,
    canvas: 'canvas[data-role=image]',
    first: (root) => root.locator('input[data-param=mesh]').check(),
    landed: (s) => s.mesh === true,
    second: (root) => slider(root, 'exposure', '1.5'),
    after: (root) => slider(root, 'exposure', '0.5'),
    recovered: (s) => s.exposure === 0.5,
  },
  {
    widget: 'form-factor',
    slide: 80,
    canvas: 'canvas[data-role=diagram]',
    first: (root) => slider(root, 'z', '1.3'),
    landed: (s) => s.z === 1.3,
    second: (root) => slider(root, 'tilt', '50'),
    after: (root) => slider(root, 'tilt', '10'),
    recovered: (s) => s.tilt === 10,
  },
  {
    widget: 'hemicube',
    slide: 85,
    canvas: 'canvas[data-role=items]',
    first: async (root) => void (await root.locator('select[data-param=resolution]').selectOption('16')),
    landed: (s) => s.resolution === 16,
    second: (root) => slider(root, 'patch', '30'),
    after: (root) => slider(root, 'patch', '12'),
    recovered: (s) => s.patch === 12,
  },
  {
    widget: 'radiosity-matrix',
    slide: 78,
    canvas: 'canvas[data-role=matrix]',
    first: async (root) => void (await root.locator('select[data-param=channel]').selectOption('1')),
    landed: (s) => s.channel === 1,
    second: (root) => slider(root, 'row', '7'),
    after: (root) => slider(root, 'column', '9'),
    recovered: (s) => s.column === 9,
  },
  {
    widget: 'gather-vs-shoot',
    slide: 90,
    canvas: 'canvas[data-role=image]',
    first: (root) => root.locator('button[data-role=forward]').click(),
    landed: (s) => s.step === 5,
    second: (root) => root.locator('input[data-param=mesh]').uncheck(),
    after: (root) => root.locator('button[data-role=first]').click(),
    recovered: (s) => s.step === 0 && s.mesh === false,
  },
  {
    widget: 'radiosity-aspects',
    slide: 96,
    canvas: 'canvas[data-role=image]',
    first: async (root) => void (await root.locator('select[data-param=rays]').selectOption('4000')),
    landed: (s) => s.rays === 4000,
    second: (root) => root.locator('button[data-param=reroll]').click(),
    after: (root) => slider(root, 'epsilon', '0.1'),
    recovered: (s) => s.epsilon === 0.1,
  },
  ...illuminationCases(),
];

/** The illumination widgets of slides 0–20. */
function illuminationCases(): Case[] {
  const click = (sel: string) => (root: Locator) => root.locator(sel).click();
  const pick = (param: string, value: string) => async (root: Locator) => void (await root.locator(`select[data-param=${param}]`).selectOption(value));
  return [
    {
      widget: 'illumination-teapot',
      slide: 0,
      canvas: 'canvas[data-role=image]',
      first: click('button[data-param=specular]'),
      landed: (s) => s.specular === false,
      second: click('button[data-param=flat]'),
      // Back on: under ambient light alone the shading method would not change a pixel.
      after: click('button[data-param=specular]'),
      recovered: (s) => s.specular === true && s.scene.shading === 'flat',
    },
    {
      widget: 'ambient-scene',
      slide: 4,
      canvas: 'canvas[data-role=image]',
      first: (root) => slider(root, 'ia', '0.5'),
      landed: (s) => s.ia === 0.5,
      second: (root) => slider(root, 'teapot_ka', '0.3'),
      after: (root) => slider(root, 'cone_ka', '0.7'),
      recovered: (s) => s.cone_ka === 0.7,
    },
    {
      widget: 'incidence',
      slide: 6,
      canvas: 'canvas[data-role=patch]',
      first: (root) => slider(root, 'theta_deg', '20'),
      landed: (s) => s.theta_deg === 20,
      second: (root) => slider(root, 'kd', '0.5'),
      after: (root) => slider(root, 'il', '2'),
      recovered: (s) => s.il === 2,
    },
    {
      widget: 'diffuse-row',
      slide: 9,
      canvas: 'canvas[data-index="3"]',
      first: (root) => slider(root, 'ia', '0.3'),
      landed: (s) => s.lighting.ia === 0.3,
      second: (root) => slider(root, 'il', '2'),
      after: (root) => slider(root, 'ka', '0.5'),
      recovered: (s) => s.ka === 0.5,
    },
    {
      widget: 'highlight',
      slide: 12,
      canvas: 'canvas[data-index="1"]',
      first: (root) => slider(root, 'ks', '0.3'),
      landed: (s) => s.ks === 0.3,
      second: (root) => slider(root, 'kd', '0.2'),
      after: (root) => slider(root, 'ks', '0.8'),
      recovered: (s) => s.ks === 0.8,
    },
    {
      widget: 'fresnel',
      slide: 16,
      canvas: 'canvas[data-index="0"]',
      first: pick('medium', 'water'),
      landed: (s) => s.medium === 'water',
      second: (root) => slider(root, 'ns', '2'),
      after: pick('medium', 'diamond'),
      recovered: (s) => s.medium === 'diamond',
    },
    {
      widget: 'phong-blinn',
      slide: 17,
      canvas: 'canvas[data-role=blinn]',
      first: pick('blinn', 'same'),
      landed: (s) => s.blinn === 'same',
      second: (root) => slider(root, 'ks', '0.3'),
      after: (root) => slider(root, 'ks', '0.9'),
      recovered: (s) => s.ks === 0.9,
    },
    {
      widget: 'specular-table',
      slide: 18,
      canvas: 'canvas[data-index="0"]',
      first: (root) => slider(root, 'kd', '0.6'),
      landed: (s) => s.kd === 0.6,
      second: (root) => slider(root, 'il', '2'),
      after: (root) => slider(root, 'kd', '0.1'),
      recovered: (s) => s.kd === 0.1,
    },
    {
      widget: 'build-up',
      slide: 20,
      canvas: 'canvas[data-index="2"]',
      first: click('button[data-param="1"]'),
      landed: (s) => s.lights[1] === false,
      second: click('button[data-param="2"]'),
      after: click('button[data-param="0"]'),
      recovered: (s) => s.lights[0] === false,
    },
  ];
}

const state = async (root: Locator) => JSON.parse((await root.getAttribute('data-state')) ?? 'null');
const restarts = (page: Page) => page.evaluate(() => (window as any).illum.engine.stats.restarts as number);

for (const c of cases) {
  test(`${c.widget} recovers from a panic in the core (slide ${c.slide})`, async ({ page, problems }) => {
    await page.goto(`./#/${c.slide}`);
    const root = page.locator(`[data-widget=${c.widget}]`);
    await expect(root).toHaveAttribute('data-ready', 'true');
    await settled(root);
    await c.first(root);
    await expect.poll(async () => c.landed(await state(root))).toBe(true);
    const restarts0 = await restarts(page);
    // Every value the error box takes (a frame that lands clears it again).
    await root.evaluate((el) => {
      const seen: string[] = ((window as any).errorsSeen = []);
      const record = (rs: MutationRecord[]) => rs.forEach((r) => seen.push(r.oldValue ?? '', (r.target as HTMLElement).dataset.error ?? ''));
      new MutationObserver(record).observe(el, { attributes: true, attributeFilter: ['data-error'], attributeOldValue: true });
    });

    // The second change and the panic at once: the change's request is queued or running.
    await c.second(root);
    const reply = await page.evaluate(() => (window as any).illum.testPanic('boom'));
    expect(reply).toContain('test panic: boom');
    expect(await restarts(page)).toBeGreaterThan(restarts0);
    await expect.poll(() => page.evaluate(() => (window as any).errorsSeen.some((e: string) => e.includes('boom')))).toBe(true);
    // Let the second change's request settle (it landed on the other worker or failed).
    await page.waitForTimeout(400);

    // The next interaction is answered by the core, renders a new frame and clears the error.
    await page.evaluate(() => {
      const engine = (window as any).illum.engine;
      const w = window as any;
      w.answered = 0;
      for (const k of ['render', 'trace']) {
        const call = engine[k].bind(engine);
        engine[k] = (...args: unknown[]) => call(...args).then((v: unknown) => (w.answered++, v));
      }
    });
    const canvas = `[data-widget=${c.widget}] ${c.canvas}`;
    const before = await canvasHash(page, canvas);
    await c.after(root);
    await expect.poll(() => page.evaluate(() => (window as any).answered)).toBeGreaterThan(0);
    await expect.poll(async () => c.recovered(await state(root))).toBe(true);
    await expect.poll(() => canvasHash(page, canvas)).not.toBe(before);
    await expect(root.locator('[data-role=error]')).toBeHidden();
    await expect(root).toHaveAttribute('data-error', '');
    expect(Number(await root.getAttribute('data-frame-ms'))).toBeGreaterThan(0);

    // The deck never froze.
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('ArrowRight');
    await atSlide(page, c.slide + 1);
    // The only messages are the panic's own.
    expect(problems.list.filter((p) => !p.includes('boom'))).toEqual([]);
  });
}

test('after a panic every widget kind starts afresh on its slide', async ({ page, problems }) => {
  await page.goto('./#/10');
  await expect(page.locator('[data-widget=lambert-sphere]')).toHaveAttribute('data-ready', 'true');
  await page.evaluate(() => (window as any).illum.testPanic('boom'));
  const kinds = [
    [22, 'shading-compare'], [26, 'gouraud-stepper'], [29, 'mach-bands'], [33, 'phong-normals'], [34, 'gouraud-highlight'],
    [70, 'radiosity-scene'], [80, 'form-factor'], [85, 'hemicube'], [78, 'radiosity-matrix'], [90, 'gather-vs-shoot'], [96, 'radiosity-aspects'],
    [0, 'illumination-teapot'], [4, 'ambient-scene'], [6, 'incidence'], [9, 'diffuse-row'], [13, 'highlight'],
    [16, 'fresnel'], [19, 'phong-blinn'], [18, 'specular-table'], [20, 'build-up'],
    [37, 'raytrace'], [50, 'ray-tree'], [46, 'ray-diagram'],
  ] as const;
  for (const [n, id] of kinds) {
    await page.goto(`./#/${n}`);
    const root = page.locator(`[data-widget=${id}]`);
    await expect(root).toHaveAttribute('data-ready', 'true');
    await expect(root.locator('[data-role=error]')).toBeHidden();
  }
  expect(problems.list.filter((p) => !p.includes('boom'))).toEqual([]);
});
