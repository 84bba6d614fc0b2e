// 10,000 random parameter changes across the widgets of a slide: the JS heap stays within 10% of
// what it was after a warm-up, and the workers' wasm memory levels off (a further run of 5,000
// changes grows it by nothing). That is the leak test: a leak grows in every run. Where it levels
// off is bounded too, at 50% above the warm-up: the session caches hold a bounded number of meshes
// whose sizes depend on the settings, and which random settings come together (and which requests
// the latest-wins engine drops) differs from run to run, so the high-water mark does too. On
// slide 28 it has been seen from below 30% up to 36.9%.

import { test, expect } from './fixtures';
import { memoryStress } from './bench/memory.mjs';

for (const n of [10, 28]) {
  test(`memory stays bounded under 10,000 random changes on slide #/${n}`, async ({ page, problems }) => {
    test.setTimeout(240_000);
    await page.goto(`./#/${n}`);
    const m = await memoryStress(page, { count: 10_000 });
    console.log(`#/${n}: ${JSON.stringify(m)}`);
    expect(m.wasm_bytes_before).toBeGreaterThan(0);
    expect(m.js_heap_growth_pct).toBeLessThanOrEqual(10);
    expect(m.wasm_levelled).toBe(true);
    expect(m.wasm_ceiling_growth_pct).toBeLessThanOrEqual(50);
    expect(problems.list).toEqual([]);
  });
}
