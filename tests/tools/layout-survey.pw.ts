// Which widgets still move their controls after data-ready: each slide (SLIDES=1,2,… for some)
// is loaded afresh, the widget's controls and the height of every element in it are read at
// data-ready and WAIT ms later (1500), and the slides where a control moved are listed with the
// elements that grew or shrank (the deepest ones, plots' insides left out). A control that moves
// after ready can move away from under a click aimed at it.
import { test, expect } from '@playwright/test';
import { slides } from '../fixtures';

test('controls that move after data-ready', async ({ page }) => {
  const out: string[] = [];
  const only = (process.env.SLIDES ?? '').split(',').filter(Boolean).map(Number);
  const list = only.length ? only : slides.filter((s) => s.widgets.length > 0).map((s) => s.n);
  for (const n of list) {
    await page.goto(`./#/${n}`);
    await page.reload();
    await expect(page.locator('[data-widget]').first()).toHaveAttribute('data-ready', 'true');
    const snap = () =>
      page.evaluate(() => {
        const w = document.querySelector('[data-widget]') as HTMLElement;
        const heights: Record<string, number> = {};
        const walk = (e: Element, path: string) => {
          heights[path] = (e as HTMLElement).offsetHeight;
          [...e.children].forEach((c, i) => {
            const h = c as HTMLElement;
            const cls = typeof h.className === 'string' && h.className ? '.' + h.className.split(' ')[0] : '';
            walk(c, `${path}/${c.tagName.toLowerCase()}${cls}${h.dataset?.role ? `[${h.dataset.role}]` : ''}#${i}`);
          });
        };
        walk(w, '');
        const controls = [...w.querySelectorAll<HTMLElement>('button, input, select')].filter((e) => e.offsetParent && e.dataset.role !== 'cancel').slice(0, 3);
        const at = controls.map((e) => { const b = e.getBoundingClientRect(); return `${b.x.toFixed(0)},${b.y.toFixed(0)}`; }).join(' ');
        return { heights, key: `${w.offsetHeight} px high, controls at ${at}` };
      });
    const a = await snap();
    await page.waitForTimeout(Number(process.env.WAIT ?? 1500));
    const b = await snap();
    if (a.key === b.key) continue;
    const changed = Object.keys(b.heights).filter((k) => !k.includes('uplot') && Math.abs((a.heights[k] ?? 0) - b.heights[k]) > 2);
    const deepest = changed.filter((k) => !changed.some((o) => o !== k && o.startsWith(k + '/')));
    out.push(`${n}: ${a.key}  →  ${b.key}` + deepest.slice(0, 8).map((k) => `\n    ${k.split('/').slice(-2).join('/')} ${a.heights[k] ?? 'new'} → ${b.heights[k]}`).join(''));
  }
  console.log(out.length ? out.join('\n') : 'no controls moved');
});
