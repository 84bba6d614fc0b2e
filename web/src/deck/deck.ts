// The deck: one slide at a time with its widgets, keyboard navigation, URL state, overview and
// fullscreen.

import { engine } from '../engine/client';
import { registry, type WidgetInstance } from '../ui/registry';
import { renderMarkdown } from './markdown';
import type { Slide } from './slides';
import { formatHash, parseHash, type Location } from './url';

interface Mounted {
  id: string;
  root: HTMLElement;
  instance: WidgetInstance | null;
}

export class Deck {
  private index = 0;
  private mounted: Mounted[] = [];
  private widgetState: Record<string, unknown> = {};
  private overview!: HTMLElement;
  private els!: {
    slide: HTMLElement;
    widgets: HTMLElement;
    counter: HTMLElement;
    section: HTMLElement;
    notice: HTMLElement;
  };
  private readonly byN = new Map<number, number>();
  private urlTimer = 0;

  constructor(
    private readonly app: HTMLElement,
    private readonly slides: Slide[],
  ) {
    slides.forEach((s, i) => this.byN.set(s.n, i));
  }

  get total() {
    return this.slides.length;
  }

  start() {
    this.app.innerHTML = `
      <header class="bar">
        <button class="bar-btn" data-action="overview" title="Overview (O)" aria-label="overview">☰</button>
        <span class="bar-section" data-role="section"></span>
        <span class="bar-spacer"></span>
        <button class="bar-btn" data-action="prev" title="Previous (←)" aria-label="previous slide">‹</button>
        <span class="bar-counter" data-role="counter"></span>
        <button class="bar-btn" data-action="next" title="Next (→)" aria-label="next slide">›</button>
        <button class="bar-btn" data-action="fullscreen" title="Fullscreen (F)" aria-label="fullscreen"><svg viewBox="0 0 16 16" width="14" height="14" aria-hidden="true"><path d="M1 6V1h5M10 1h5v5M15 10v5h-5M6 15H1v-5" fill="none" stroke="currentColor" stroke-width="1.6"/></svg></button>
      </header>
      <div class="notice" data-role="notice" hidden></div>
      <main class="stage">
        <article class="slide" data-role="slide"></article>
        <aside class="widgets" data-role="widgets"></aside>
      </main>
      <div class="overview" data-role="overview" hidden></div>`;
    const q = (r: string) => this.app.querySelector<HTMLElement>(`[data-role=${r}]`)!;
    this.els = {
      slide: q('slide'),
      widgets: q('widgets'),
      counter: q('counter'),
      section: q('section'),
      notice: q('notice'),
    };
    this.overview = q('overview');
    this.buildOverview();
    this.app.addEventListener('click', (ev) => {
      const btn = (ev.target as HTMLElement).closest<HTMLElement>('[data-action]');
      if (!btn) return;
      const a = btn.dataset.action;
      if (a === 'prev') this.go(this.index - 1);
      else if (a === 'next') this.go(this.index + 1);
      else if (a === 'overview') this.toggleOverview();
      else if (a === 'fullscreen') this.toggleFullscreen();
    });
    document.addEventListener('keydown', (ev) => this.onKey(ev));
    window.addEventListener('hashchange', () => this.fromUrl());
    this.fromUrl();
    this.app.dataset.deckReady = 'true';
  }

  /** Keys a focused control keeps for itself: the deck never steals them. */
  private static ownsKeys(el: Element | null): boolean {
    if (!el || el === document.body) return false;
    return el.matches('input, select, textarea, [contenteditable=""], [contenteditable=true]');
  }

  private onKey(ev: KeyboardEvent) {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const target = ev.target as Element | null;
    if (Deck.ownsKeys(target)) return;
    const overviewOpen = !this.overview.hidden;
    // With the overview open, the keys belong to it: Tab/Enter pick a slide, O or Esc close it.
    if (overviewOpen && !['o', 'O', 'Escape', 'f', 'F'].includes(ev.key)) return;
    switch (ev.key) {
      case 'ArrowRight':
      case 'PageDown':
        this.go(this.index + 1);
        break;
      case ' ':
        // Space on a focused button presses it; elsewhere it turns the slide.
        if (target instanceof HTMLButtonElement) return;
        this.go(this.index + (ev.shiftKey ? -1 : 1));
        break;
      case 'ArrowLeft':
      case 'PageUp':
        this.go(this.index - 1);
        break;
      case 'Home':
        this.go(0);
        break;
      case 'End':
        this.go(this.total - 1);
        break;
      case 'f':
      case 'F':
        this.toggleFullscreen();
        break;
      case 'o':
      case 'O':
        this.toggleOverview();
        break;
      case 'Escape':
        if (!overviewOpen) return;
        this.toggleOverview(false);
        break;
      default:
        return;
    }
    ev.preventDefault();
  }

  private toggleFullscreen() {
    if (document.fullscreenElement) {
      void document.exitFullscreen().catch(() => undefined);
    } else {
      void document.documentElement.requestFullscreen?.().catch(() => undefined);
    }
  }

  private toggleOverview(open = this.overview.hidden) {
    this.overview.hidden = !open;
    document.body.classList.toggle('overview-open', open);
    if (open) {
      const current = this.overview.querySelector<HTMLElement>(`[data-goto="${this.slides[this.index].n}"]`);
      this.overview.querySelectorAll('.current').forEach((e) => e.classList.remove('current'));
      current?.classList.add('current');
      current?.scrollIntoView({ block: 'center' });
      current?.focus({ preventScroll: true });
    }
  }

  private buildOverview() {
    const sections: { name: string; slides: Slide[] }[] = [];
    for (const s of this.slides) {
      const last = sections[sections.length - 1];
      if (last && last.name === s.section) last.slides.push(s);
      else sections.push({ name: s.section, slides: [s] });
    }
    this.overview.innerHTML = `<div class="overview-inner"><h2>All slides</h2></div>`;
    const inner = this.overview.firstElementChild as HTMLElement;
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
        b.innerHTML = `<span class="overview-n">${s.n}</span> `;
        const t = document.createElement('span');
        t.innerHTML = renderMarkdown(s.title).replace(/^<p>|<\/p>\s*$/g, '');
        b.append(t);
        if (s.widgets.length) b.classList.add('has-widget');
        li.append(b);
        list.append(li);
      }
      box.append(h, list);
      inner.append(box);
    }
    this.overview.addEventListener('click', (ev) => {
      const b = (ev.target as HTMLElement).closest<HTMLElement>('[data-goto]');
      if (b) {
        this.toggleOverview(false);
        this.go(this.byN.get(Number(b.dataset.goto)) ?? 0);
      } else if (ev.target === this.overview) {
        this.toggleOverview(false);
      }
    });
  }

  /** Moves to slide `i` (clamped) through the URL, so back/forward and reload work. */
  go(i: number) {
    const target = Math.max(0, Math.min(this.total - 1, i));
    if (target === this.index && this.app.dataset.slide !== undefined) return;
    location.hash = formatHash({ n: this.slides[target].n, widgets: {} });
  }

  private fromUrl() {
    const loc: Location | { error: string } = parseHash(location.hash);
    let n = 0;
    let notice: string | null = null;
    if ('error' in loc) {
      notice = loc.error;
      this.widgetState = {};
    } else {
      n = loc.n;
      this.widgetState = loc.widgets;
    }
    let idx = this.byN.get(n);
    if (idx === undefined) {
      notice = `There is no slide ${n}; showing the title slide.`;
      idx = 0;
    }
    this.showNotice(notice);
    this.show(idx);
  }

  private showNotice(msg: string | null) {
    this.els.notice.hidden = msg === null;
    this.els.notice.textContent = msg ?? '';
  }

  private show(idx: number) {
    window.clearTimeout(this.urlTimer);
    this.urlTimer = 0;
    this.index = idx;
    const s = this.slides[idx];
    this.app.dataset.slide = String(s.n);
    this.els.slide.dataset.title = s.title;
    document.title = `${s.title.replace(/\$/g, '')} · Illum`;
    this.els.counter.textContent = `${s.n} / ${this.slides[this.total - 1].n}`;
    this.els.section.textContent = s.section;
    const printed = s.number !== undefined ? `<span class="slide-number">slide ${s.number}</span>` : '';
    this.els.slide.innerHTML =
      `<h1 class="slide-title">${renderMarkdown(s.title).replace(/^<p>|<\/p>\s*$/g, '')}</h1>` +
      `<div class="slide-body">${renderMarkdown(s.body)}</div>${printed}`;
    this.mountWidgets(s);
  }

  private mountWidgets(s: Slide) {
    for (const m of this.mounted) m.instance?.destroy();
    this.mounted = [];
    this.els.widgets.innerHTML = '';
    this.app.classList.toggle('has-widgets', s.widgets.length > 0);
    for (const id of s.widgets) {
      const root = document.createElement('section');
      root.className = 'widget';
      root.dataset.widget = id;
      root.dataset.ready = 'false';
      this.els.widgets.append(root);
      const m: Mounted = { id, root, instance: null };
      this.mounted.push(m);
      const load = registry[id];
      if (!load) {
        root.textContent = `Unknown widget '${id}'.`;
        continue;
      }
      const slideN = s.n;
      load()
        .then((mod) => {
          if (!this.mounted.includes(m)) return;
          m.instance = mod.mount(root, {
            engine,
            initialState: this.widgetState[id],
            onStateChange: (state) => this.saveWidgetState(slideN, id, state),
          });
        })
        .catch((e) => {
          root.textContent = `The widget could not load: ${e instanceof Error ? e.message : e}`;
        });
    }
  }

  /** Writes a widget's state into the URL without adding a history entry per drag step; writes
   * are coalesced (at most one per 200 ms, the latest state wins), since browsers throttle
   * history updates made on every pointer move. */
  private saveWidgetState(n: number, id: string, state: unknown) {
    if (this.slides[this.index].n !== n) return;
    this.widgetState[id] = state;
    if (this.urlTimer) return;
    this.urlTimer = window.setTimeout(() => {
      this.urlTimer = 0;
      // A key may already have moved the URL to another slide whose hashchange is not handled
      // yet: writing this slide's state now would undo the move.
      const now = parseHash(location.hash);
      if (this.slides[this.index].n !== n || ('error' in now ? n !== 0 : now.n !== n)) return;
      history.replaceState(history.state, '', formatHash({ n, widgets: this.widgetState }));
    }, 200);
  }
}
