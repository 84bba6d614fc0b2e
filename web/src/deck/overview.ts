// The overview: every slide by section, a click (or Tab and Enter) jumps to one.

import { renderMarkdown } from './markdown';
import type { Slide } from './slides';

export const inlineMarkdown = (s: string) => renderMarkdown(s).replace(/^<p>|<\/p>\s*$/g, '');

export function buildOverview(el: HTMLElement, slides: Slide[], pick: (n: number | null) => void) {
  const sections: { name: string; slides: Slide[] }[] = [];
  for (const s of slides) {
    const last = sections[sections.length - 1];
    if (last && last.name === s.section) last.slides.push(s);
    else sections.push({ name: s.section, slides: [s] });
  }
  el.innerHTML = `<div class="overview-inner"><h2>All slides</h2></div>`;
  const inner = el.firstElementChild as HTMLElement;
  for (const sec of sections) {
    const box = document.createElement('section');
    box.className = 'overview-section';
    const h = document.createElement('h3');
    h.textContent = sec.name;
    const list = document.createElement('ol');
    for (const s of sec.slides) {
      const li = document.createElement('li');
      const b = document.createElement('button');
      b.dataset.goto = String(s.n);
      b.className = 'overview-item';
      b.innerHTML = `<span class="overview-n">${s.n + 1}</span> `;
      const t = document.createElement('span');
      t.innerHTML = inlineMarkdown(s.title);
      b.append(t);
      if (s.widgets.length) b.classList.add('has-widget');
      li.append(b);
      list.append(li);
    }
    box.append(h, list);
    inner.append(box);
  }
  el.addEventListener('click', (ev) => {
    const b = (ev.target as HTMLElement).closest<HTMLElement>('[data-goto]');
    if (b) pick(Number(b.dataset.goto));
    else if (ev.target === el) pick(null);
  });
}
