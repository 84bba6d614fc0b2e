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
    const q = (v: number[], f: number) => [...v].sort((a, b) => a - b)[Math.floor(v.length * f)].toFixed(2);
    for (const [w, bands] of [[8, 1], [512, 1], [512, 2], [512, 4], [8, 1], [512, 1], [512, 2], [512, 4]]) {
      const fr: number[] = [], core: number[] = [];
      for (let i = 0; i < 80; i++) {
        const t0 = performance.now();
        const r = await engine.render('bench', 'polygon-scene', params(i * 0.05), w, w, { bands });
        g.putImageData(new ImageData(r.pixels, r.width, r.height), 0, 0);
        const t2 = performance.now();
        if (i >= 10) { fr.push(t2 - t0); core.push(r.coreMs); }
      }
      res[`${w}px b${bands} #${Object.keys(res).length}`] = `frame p10 ${q(fr, 0.1)} med ${q(fr, 0.5)} | core p10 ${q(core, 0.1)} med ${q(core, 0.5)}`;
    }
    return res;
  });
  console.log(JSON.stringify(out, null, 1));
});
