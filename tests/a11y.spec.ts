// axe-core on every slide: no serious or critical accessibility violation, widgets included.

import { test, expect, slides } from './fixtures';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const axe = readFileSync(fileURLToPath(new URL('../node_modules/axe-core/axe.min.js', import.meta.url)), 'utf8');

for (const chunk of [0, 1, 2, 3]) {
  const part = slides.filter((_, i) => i % 4 === chunk);
  test(`axe finds no serious or critical violation on slides ${part.map((s) => s.n).join(', ')}`, async ({ page }) => {
    test.setTimeout(240_000);
    const found: string[] = [];
    for (const s of part) {
      await page.goto(`./#/${s.n}`);
      for (const id of s.widgets) await expect(page.locator(`[data-widget="${id}"]`)).toHaveAttribute('data-ready', 'true');
      if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(axe);
      const violations = await page.evaluate(async () => {
        const r = await (window as any).axe.run(document, { resultTypes: ['violations'] });
        return r.violations
          .filter((v: any) => v.impact === 'serious' || v.impact === 'critical')
          .map((v: any) => `${v.id} (${v.impact}) at ${v.nodes.map((n: any) => n.target.join(' ')).slice(0, 3).join('; ')}`);
      });
      found.push(...violations.map((v: string) => `slide ${s.n}: ${v}`));
    }
    expect(found).toEqual([]);
  });
}
