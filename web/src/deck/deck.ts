// The deck: one slide at a time with its widgets, keyboard and swipe navigation, URL state,
// overview, fullscreen, themes, and — with `?presenter` — the presenter view (the next slide, the
// notes, a timer), which follows the audience window and is followed by it.

import { renderMarkdown } from './markdown';
import { buildOverview, inlineMarkdown } from './overview';
import type { Slide } from './slides';
import { recall, remember } from './store';
import { fitToScreen } from './fit';
import { onSwipe } from './swipe';
import { Sync } from './sync';
import { nextTheme } from './theme';
import { formatHash, parseHash } from './url';
import { WidgetHost } from './widget-host';

export type Mode = 'audience' | 'presenter';

const BAR = `
  <header class="bar">
    <button class="bar-btn" data-action="overview" title="Overview (O)" aria-label="overview">☰</button>
    <span class="bar-section" data-role="section"></span>
    <span class="bar-spacer"></span>
    <button class="bar-btn" data-action="theme" title="Theme (T)" aria-label="switch theme">◐</button>
    <button class="bar-btn" data-action="presenter" title="Presenter view (P)" aria-label="presenter view">▣</button>
    <button class="bar-btn" data-action="prev" title="Previous (←)" aria-label="previous slide">‹</button>
    <span class="bar-counter" data-role="counter"></span>
    <button class="bar-btn" data-action="next" title="Next (→)" aria-label="next slide">›</button>
    <button class="bar-btn" data-action="fullscreen" title="Fullscreen (F)" aria-label="fullscreen"><svg viewBox="0 0 16 16" width="14" height="14" aria-hidden="true"><path d="M1 6V1h5M10 1h5v5M15 10v5h-5M6 15H1v-5" fill="none" stroke="currentColor" stroke-width="1.6"/></svg></button>
  </header>
  <div class="notice" data-role="notice" hidden></div>
  <div class="sr-only" data-role="announce" role="status" aria-live="polite"></div>`;

const STAGE = `
  <main class="stage">
    <article class="slide" data-role="slide"></article>
    <aside class="widgets" data-role="widgets"></aside>
  </main>`;

const PRESENTER = `
  <div class="presenter">
    <div class="presenter-current">${STAGE}</div>
    <aside class="presenter-side">
      <section class="presenter-timer"><span data-role="timer">0:00</span>
        <button class="bar-btn" data-action="reset-timer" aria-label="restart the timer">↺</button></section>
      <section class="presenter-next"><h2>Next</h2><div data-role="next"></div></section>
      <section class="presenter-notes"><h2>Notes</h2><div data-role="notes"></div></section>
    </aside>
  </div>`;

export class Deck {
  private index = 0;
  private host: WidgetHost | null = null;
  private widgetState: Record<string, unknown> = {};
  private overview!: HTMLElement;
  private els!: Record<'slide' | 'widgets' | 'counter' | 'section' | 'notice' | 'announce', HTMLElement>;
  private readonly byN = new Map<number, number>();
  private urlTimer = 0;
  private pendingUrl = -1;
  private sync: Sync | null = null;
  /** Set while a slide change that came from the other window is applied (not sent back). */
  private remote = false;
  private timerStart = Date.now();

  constructor(
    private readonly app: HTMLElement,
    private readonly slides: Slide[],
    private readonly mode: Mode = 'audience',
  ) {
    slides.forEach((s, i) => this.byN.set(s.n, i));
  }

  get total() {
    return this.slides.length;
  }

  start() {
    this.app.innerHTML = BAR + (this.mode === 'presenter' ? PRESENTER : STAGE) + `<div class="overview" data-role="overview" hidden></div>`;
    this.app.dataset.mode = this.mode;
    const q = (r: string) => this.app.querySelector<HTMLElement>(`[data-role=${r}]`)!;
    this.els = { slide: q('slide'), widgets: q('widgets'), counter: q('counter'), section: q('section'), notice: q('notice'), announce: q('announce') };
    this.overview = q('overview');
    buildOverview(this.overview, this.slides, (n) => {
      this.toggleOverview(false);
      if (n !== null) this.go(this.byN.get(n) ?? 0);
    });
    this.app.addEventListener('click', (ev) => {
      const btn = (ev.target as HTMLElement).closest<HTMLElement>('[data-action]');
      if (!btn) return;
      const actions: Record<string, () => void> = {
        prev: () => this.go(this.index - 1),
        next: () => this.go(this.index + 1),
        overview: () => this.toggleOverview(),
        fullscreen: () => this.toggleFullscreen(),
        theme: () => nextTheme(),
        presenter: () => this.openPresenter(),
        'reset-timer': () => (this.timerStart = Date.now()),
      };
      actions[btn.dataset.action ?? '']?.();
    });
    document.addEventListener('keydown', (ev) => this.onKey(ev));
    window.addEventListener('hashchange', () => this.fromUrl());
    window.addEventListener('pagehide', () => this.flushUrl());
    onSwipe(this.els.slide, (by) => this.go(this.index + by));
    fitToScreen(this.app.querySelector<HTMLElement>('.stage')!, [this.els.slide, this.els.widgets]);
    this.sync = new Sync(
      (n) => {
        const idx = this.byN.get(n);
        if (idx === undefined || idx === this.index) return;
        this.remote = true;
        this.go(idx);
      },
      (n, id, state) => this.applyRemoteState(n, id, state),
    );
    if (this.mode === 'presenter') window.setInterval(() => this.tick(), 1000);
    resumeAfterReload();
    this.fromUrl();
    this.app.dataset.deckReady = 'true';
  }

  /** Keys a focused control keeps for itself: the deck never steals them. */
  private static ownsKeys(el: Element | null): boolean {
    if (!el || el === document.body) return false;
    return el.matches('input, select, textarea, [contenteditable=""], [contenteditable=true], [data-keys=own]');
  }

  private onKey(ev: KeyboardEvent) {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const target = ev.target as Element | null;
    if (Deck.ownsKeys(target)) return;
    const overviewOpen = !this.overview.hidden;
    // With the overview open, the keys belong to it: Tab/Enter pick a slide, O or Esc close it.
    if (overviewOpen && !['o', 'O', 'Escape', 'f', 'F'].includes(ev.key)) return;
    const keys: Record<string, () => void> = {
      ArrowRight: () => this.go(this.index + 1),
      PageDown: () => this.go(this.index + 1),
      ArrowLeft: () => this.go(this.index - 1),
      PageUp: () => this.go(this.index - 1),
      Home: () => this.go(0),
      End: () => this.go(this.total - 1),
      f: () => this.toggleFullscreen(),
      o: () => this.toggleOverview(),
      t: () => nextTheme(),
      p: () => this.openPresenter(),
    };
    const key = ev.key.length === 1 ? ev.key.toLowerCase() : ev.key;
    if (ev.key === ' ') {
      // Space on a focused button presses it; elsewhere it turns the slide.
      if (target instanceof HTMLButtonElement) return;
      this.go(this.index + (ev.shiftKey ? -1 : 1));
    } else if (ev.key === 'Escape') {
      if (!overviewOpen) return;
      this.toggleOverview(false);
    } else if (keys[key]) keys[key]();
    else return;
    ev.preventDefault();
  }

  private openPresenter() {
    if (this.mode === 'presenter') return;
    const url = `${location.pathname}?presenter${location.hash}`;
    window.open(url, 'illum-presenter');
  }

  private toggleFullscreen() {
    if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
    else void document.documentElement.requestFullscreen?.().catch(() => undefined);
  }

  private toggleOverview(open = this.overview.hidden) {
    this.overview.hidden = !open;
    document.body.classList.toggle('overview-open', open);
    if (!open) return;
    const current = this.overview.querySelector<HTMLElement>(`[data-goto="${this.slides[this.index].n}"]`);
    this.overview.querySelectorAll('.current').forEach((e) => e.classList.remove('current'));
    current?.classList.add('current');
    current?.scrollIntoView({ block: 'center' });
    current?.focus({ preventScroll: true });
  }

  /** Moves to slide `i` (clamped) through the URL, so back/forward and reload work. */
  go(i: number) {
    const target = Math.max(0, Math.min(this.total - 1, i));
    if (target === this.index && this.app.dataset.slide !== undefined) {
      this.remote = false;
      return;
    }
    location.hash = formatHash({ n: this.slides[target].n, widgets: {} });
  }

  private fromUrl() {
    const loc = parseHash(location.hash);
    let n = 0;
    const notices: string[] = [];
    let linked: Record<string, unknown> = {};
    if ('error' in loc) notices.push(loc.error);
    else {
      n = loc.n;
      linked = loc.widgets;
    }
    let idx = this.byN.get(n);
    if (idx === undefined) {
      notices.push(`There is no slide ${n}; showing the title slide.`);
      idx = 0;
      linked = {};
    }
    // Only the widgets of this slide take state from the link: anything else is named and
    // dropped (never written back into the URL).
    const ids = this.slides[idx].widgets;
    const unknown = Object.keys(linked).filter((k) => !ids.includes(k));
    if (unknown.length) notices.push(`Ignored in the link: ${unknown.map((k) => `'${k.slice(0, 40)}'`).join(', ')} (no such widget on this slide).`);
    this.widgetState = Object.fromEntries(ids.filter((k) => Object.hasOwn(linked, k)).map((k) => [k, linked[k]]));
    this.showNotice(notices.length ? notices.join(' ') : null);
    this.show(idx);
  }

  private showNotice(msg: string | null) {
    this.els.notice.hidden = msg === null;
    this.els.notice.textContent = msg ?? '';
  }

  private show(idx: number) {
    window.clearTimeout(this.urlTimer);
    this.urlTimer = 0;
    this.pendingUrl = -1;
    keepLatest(null);
    this.index = idx;
    const s = this.slides[idx];
    this.app.dataset.slide = String(s.n);
    this.els.slide.dataset.title = s.title;
    document.title = `${s.title.replace(/\$/g, '')} · Illum`;
    this.els.counter.textContent = `${idx + 1} / ${this.total}`;
    this.els.section.textContent = s.section;
    this.els.announce.textContent = `Slide ${idx + 1} of ${this.total}: ${s.title.replace(/\$/g, '')}`;
    const printed = s.number !== undefined ? `<span class="slide-number">slide ${s.number}</span>` : '';
    this.els.slide.innerHTML = `<h1 class="slide-title">${inlineMarkdown(s.title)}</h1><div class="slide-body">${renderMarkdown(s.body)}</div>${printed}`;
    // A formula wider than the slide scrolls; the keyboard must be able to reach it.
    this.els.slide.querySelectorAll<HTMLElement>('.katex-display').forEach((el) => {
      el.tabIndex = 0;
      el.setAttribute('role', 'math');
    });
    this.mountWidgets(s);
    if (this.mode === 'presenter') this.showPresenterPanels(idx);
    if (this.remote) this.remote = false;
    else this.sync?.slide(s.n);
  }

  private mountWidgets(s: Slide) {
    this.host?.destroy();
    this.app.classList.toggle('has-widgets', s.widgets.length > 0);
    this.host = new WidgetHost(this.els.widgets, s.widgets, {
      initialState: (id) => (Object.hasOwn(this.widgetState, id) ? this.widgetState[id] : recall(s.n, id)),
      onStateChange: (id, state) => {
        this.saveWidgetState(s.n, id, state);
        this.sync?.state(s.n, id, state);
      },
    });
  }

  /** A widget state from the other window: shown here and written into this window's URL. */
  private applyRemoteState(n: number, id: string, state: unknown) {
    if (this.slides[this.index]?.n !== n || !this.slides[this.index].widgets.includes(id)) return;
    this.host?.apply(id, state);
    this.saveWidgetState(n, id, state);
  }

  private showPresenterPanels(idx: number) {
    const next = this.slides[idx + 1];
    const q = (r: string) => this.app.querySelector<HTMLElement>(`[data-role=${r}]`)!;
    q('next').innerHTML = next ? `<h3>${inlineMarkdown(next.title)}</h3><div class="slide-body">${renderMarkdown(next.body)}</div>` : '<p>The end.</p>';
    q('notes').innerHTML = this.slides[idx].notes ? renderMarkdown(this.slides[idx].notes) : '<p class="muted">No notes for this slide.</p>';
  }

  private tick() {
    const s = Math.floor((Date.now() - this.timerStart) / 1000);
    const el = this.app.querySelector<HTMLElement>('[data-role=timer]');
    if (el) el.textContent = `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
  }

  /** Writes a widget's state into the URL without adding a history entry per drag step; writes
   * are coalesced (at most one per 200 ms, the latest state wins), since browsers throttle
   * history updates made on every pointer move. */
  private saveWidgetState(n: number, id: string, state: unknown) {
    if (this.slides[this.index].n !== n) return;
    this.widgetState[id] = state;
    remember(n, id, state);
    keepLatest(formatHash({ n, widgets: this.widgetState }));
    if (this.urlTimer) return;
    this.pendingUrl = n;
    this.urlTimer = window.setTimeout(() => this.flushUrl(), 200);
  }

  /** Writes the coalesced widget state into the URL now (also when the page is left, so a reload
   * right after a change still finds it). */
  private flushUrl() {
    window.clearTimeout(this.urlTimer);
    this.urlTimer = 0;
    const n = this.pendingUrl;
    this.pendingUrl = -1;
    if (n < 0) return;
    // A key may already have moved the URL to another slide whose hashchange is not handled
    // yet: writing this slide's state now would undo the move.
    const now = parseHash(location.hash);
    if (this.slides[this.index].n !== n || ('error' in now ? n !== 0 : now.n !== n)) return;
    history.replaceState(history.state, '', formatHash({ n, widgets: this.widgetState }));
  }
}

/** This tab's latest URL, kept synchronously on every widget change: the URL itself is written
 * at most every 200 ms, and a write made while the page is being left does not reach the URL a
 * reload opens. */
const LATEST = 'illum-latest-hash';

function keepLatest(hash: string | null) {
  try {
    if (hash === null) sessionStorage.removeItem(LATEST);
    else sessionStorage.setItem(LATEST, hash);
  } catch {
    /* storage unavailable: a reload finds the URL's coalesced state */
  }
}

/** On a reload, the latest state of the slide in the URL, if the coalesced write missed it. */
function resumeAfterReload() {
  try {
    const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming | undefined;
    const latest = sessionStorage.getItem(LATEST);
    if (nav?.type !== 'reload' || !latest) return;
    const now = parseHash(location.hash);
    const kept = parseHash(latest);
    if (!('error' in now) && !('error' in kept) && now.n === kept.n) history.replaceState(history.state, '', latest);
  } catch {
    /* nothing kept: the URL stands */
  }
}
