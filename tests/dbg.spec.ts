import { test } from './fixtures';
test('dbg bands', async ({ page }) => {
  test.setTimeout(300_000);
  await page.goto('./#/1');
  await page.waitForFunction(() => (window as any).illum?.engine);
  const out = await page.evaluate(async () => {
    const engine = (window as any).illum.engine;
    const params = (a: number) => ({ mesh: 'teapot', tessellation: 10, shading: 'phong',
      illumination: { ia: 1, material: { ka: 0.1, kd: 0.6, ks: 0.4, ns: 40 }, lights: [{ type: 'directional', direction: [Math.cos(a) - 0.4, -1, 1.2 + 0.3 * Math.sin(a)], intensity: 1 }] } });
    const g = Object.assign(document.createElement('canvas'), { width: 512, height: 512 }).getContext('2d')!;
    const res: Record<string, unknown> = {};
    for (const bands of [1, 2, 3, 4, 8, 1, 2, 4]) {
      const fr: number[] = [], core: number[] = [], put: number[] = [];
      for (let i = 0; i < 60; i++) {
        const t0 = performance.now();
        const r = await engine.render('bench', 'polygon-scene', params(i * 0.05), 512, 512, { bands });
        const t1 = performance.now();
        g.putImageData(new ImageData(r.pixels, r.width, r.height), 0, 0);
        const t2 = performance.now();
        if (i >= 10) { fr.push(t2 - t0); core.push(r.coreMs); put.push(t2 - t1); }
      }
      const med = (v: number[]) => [...v].sort((a, b) => a - b)[v.length >> 1].toFixed(2);
      res[`b${bands}-${Object.keys(res).length}`] = `frame ${med(fr)} core ${med(core)} put ${med(put)}`;
    }
    return res;
  });
  console.log(JSON.stringify(out, null, 1));
});
