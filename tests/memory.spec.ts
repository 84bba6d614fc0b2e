// 10,000 random parameter changes across the widgets of a slide: the JS heap and the workers'
// wasm memory stay within 10% of what they were after a warm-up.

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
    expect(m.wasm_growth_pct).toBeLessThanOrEqual(10);
    expect(problems.list).toEqual([]);
  });
}
