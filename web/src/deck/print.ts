// The print view (`?print`): every slide on a page of its own, each widget mounted once with its
// remembered state, and its canvases replaced by their pictures once its first frame is ready —
// so a printout or a PDF has no blank canvases. Widgets are mounted one slide at a time, so the
// engine renders one slide's widgets at a time.

import { engine } from '../engine/client';
import { registry } from '../ui/registry';
import { renderMarkdown } from './markdown';
import { inlineMarkdown } from './overview';
import type { Slide } from './slides';
import { recall } from './store';

/** How long one widget may take to show its first frame before the page goes on without it. */
const WIDGET_TIMEOUT_MS = 15_000;

function ready(root: HTMLElement): Promise<void> {
  return new Promise((resolve) => {
    if (root.dataset.ready === 'true') return resolve();
    const timer = window.setTimeout(done, WIDGET_TIMEOUT_MS);
    const watch = new MutationObserver(() => root.dataset.ready === 'true' && done());
    watch.observe(root, { attributes: true, attributeFilter: ['data-ready'] });
    function done() {
      window.clearTimeout(timer);
      watch.disconnect();
      resolve();
    }
  });
}

/** Replaces every canvas of `root` by an image of what it shows. */
function freeze(root: HTMLElement) {
  for (const c of root.querySelectorAll('canvas')) {
    const img = document.createElement('img');
    img.src = c.toDataURL('image/png');
    img.alt = c.getAttribute('aria-label') ?? 'widget image';
    img.className = c.className;
    img.style.width = `${c.clientWidth || c.width}px`;
    c.replaceWith(img);
  }
}

export async function printView(app: HTMLElement, slides: Slide[]) {
  app.dataset.mode = 'print';
  app.innerHTML = '';
  const total = slides.length;
  for (const [k, s] of slides.entries()) {
    const page = document.createElement('section');
    page.className = 'print-slide';
    page.dataset.slide = String(s.n);
    page.innerHTML = `<div class="print-text"><h1 class="slide-title">${inlineMarkdown(s.title)}</h1>
      <div class="slide-body">${renderMarkdown(s.body)}</div>
      <p class="slide-number">${k + 1} / ${total}</p></div><div class="print-widgets"></div>`;
    app.append(page);
    const holder = page.querySelector<HTMLElement>('.print-widgets')!;
    for (const id of s.widgets) {
      const root = document.createElement('section');
      root.className = 'widget';
      root.dataset.widget = id;
      holder.append(root);
      const load = registry[id];
      if (!load) continue;
      try {
        const mod = await load();
        const instance = mod.mount(root, { engine, initialState: recall(s.n, id), onStateChange: () => {} });
        await ready(root);
        freeze(root);
        instance.destroy();
        // A plot that was still being laid out may have put its canvas in after the first freeze.
        freeze(root);
      } catch (e) {
        root.textContent = `The widget could not be shown: ${e instanceof Error ? e.message : e}`;
      }
      // Controls do not print; the pictures and the numbers do.
      root.querySelectorAll('input, select, button').forEach((el) => el.remove());
    }
    app.dataset.printed = String(k + 1);
  }
  // A last look for any canvas a widget added late (after its own freeze).
  freeze(app);
  app.dataset.printReady = 'true';
}
