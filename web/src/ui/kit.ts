// The widget kit: what every widget needs besides its own picture — the chrome (status line,
// error box, notice of ignored link parts), engine calls that handle dropped requests, a
// destroyed widget and crashes, the ready/frame attributes tests and the URL rely on, state
// restored from a link by the core, and cleanup on destroy.

import { Dropped } from '../engine/client';
import { withDefaultAt } from './link-state';
import type { WidgetContext } from './registry';

// The progress bar lies over the status row's top margin and the cancel button sits in that row:
// a computation that starts or ends moves nothing below them.
const CHROME = `<div class="widget-progress-row"><progress class="widget-progress" data-role="progress" max="1" value="0" hidden></progress></div>
  <div class="widget-status-row"><div class="widget-status" data-role="status"></div>
  <button type="button" class="widget-action" data-role="cancel" hidden aria-label="cancel the computation">cancel</button>
  <button type="button" class="widget-action" data-role="export" title="save the picture as PNG" aria-label="save the widget's picture as a PNG file">PNG</button></div>
  <div class="widget-error" data-role="error" role="alert" hidden></div>
  <div class="widget-notice" data-role="notice" hidden></div>`;

/** The chrome's own words, for a widget shown in another language. */
export interface ChromeWords {
  lang: string;
  cancel: string;
  cancelAria: string;
  exportTitle: string;
  exportAria: string;
}

/** How long a computation runs before its progress bar (and cancel button) appear. */
const REVEAL_MS = 250;

export class Kit {
  destroyed = false;
  private cleanups: (() => void)[] = [];
  private readonly errorBox: HTMLElement;
  private readonly noticeBox: HTMLElement;
  private readonly statusBox: HTMLElement;

  /** Fills `root` with `html`; the chrome goes where `html` has `<div data-role="chrome">`, or
   * at the end. */
  constructor(
    readonly root: HTMLElement,
    readonly ctx: WidgetContext,
    html: string,
  ) {
    root.innerHTML = html.includes('data-role="chrome"')
      ? html.replace(/<div data-role="chrome"><\/div>/, `<div class="widget-chrome">${CHROME}</div>`)
      : `${html}<div class="widget-chrome">${CHROME}</div>`;
    this.errorBox = this.q('error');
    this.noticeBox = this.q('notice');
    this.statusBox = this.q('status');
    this.q('cancel').addEventListener('click', () => this.cancel());
    this.q('export').addEventListener('click', () => void this.exportPng());
    this.onDestroy(ctx.engine.onCrash((msg) => this.showError(`${msg} — the engine was restarted; change any control to continue.`)));
  }

  /** The chrome's words in another language (`lang` is set on the widget for screen readers). */
  localize(w: ChromeWords) {
    this.root.lang = w.lang;
    const cancel = this.q('cancel');
    cancel.textContent = w.cancel;
    cancel.setAttribute('aria-label', w.cancelAria);
    const png = this.q('export');
    png.title = w.exportTitle;
    png.setAttribute('aria-label', w.exportAria);
  }

  q<T extends HTMLElement = HTMLElement>(role: string): T {
    const el = this.root.querySelector<T>(`[data-role="${role}"]`);
    if (!el) throw new Error(`widget ${this.root.dataset.widget}: no element [data-role=${role}]`);
    return el;
  }

  status(text: string) {
    this.statusBox.textContent = text;
  }

  /** Shows how much of a long computation is done (bands of a frame, steps of an experiment);
   * hidden again once `done` reaches `total`. With the engine `channel` it runs on, the
   * computation can be cancelled meanwhile. */
  progress(done: number, total: number, channel?: string) {
    const bar = this.q<HTMLProgressElement>('progress');
    bar.max = Math.max(1, total);
    bar.value = done;
    this.root.dataset.progress = `${done}/${total}`;
    this.busy = done < total;
    this.running = this.busy ? channel ?? null : null;
    if (done >= total) {
      window.clearTimeout(this.reveal);
      this.reveal = 0;
      bar.hidden = true;
      this.q('cancel').hidden = true;
    } else if (bar.hidden && !this.reveal) {
      // Only a computation still running after a moment shows its bar: frames while dragging
      // come and go without the layout jumping.
      this.reveal = window.setTimeout(() => {
        this.reveal = 0;
        if (this.destroyed || !this.busy) return;
        bar.hidden = false;
        this.q('cancel').hidden = this.running === null;
      }, REVEAL_MS);
    } else if (!bar.hidden) this.q('cancel').hidden = this.running === null;
  }

  private running: string | null = null;
  private busy = false;
  private reveal = 0;

  /** Stops the computation in progress: the picture stays as it was, any change starts anew. */
  cancel() {
    if (this.running === null) return;
    window.clearTimeout(this.reveal);
    this.reveal = 0;
    this.ctx.engine.cancel(this.running);
    this.running = null;
    this.busy = false;
    this.q('cancel').hidden = true;
    this.q<HTMLProgressElement>('progress').hidden = true;
    this.root.dataset.cancelled = String(Number(this.root.dataset.cancelled ?? 0) + 1);
    this.status(`Cancelled at ${this.root.dataset.progress} — change any control to compute again.`);
    this.root.dataset.ready = 'true';
  }

  /** The picture the PNG button saves: the canvas marked `data-role="image"`, else the largest
   * canvas that is not a plot's. */
  imageCanvas(): HTMLCanvasElement | null {
    const marked = this.root.querySelector<HTMLCanvasElement>('canvas[data-role="image"]');
    if (marked) return marked;
    const all = [...this.root.querySelectorAll<HTMLCanvasElement>('canvas')].filter((c) => !c.closest('.uplot'));
    return all.sort((a, b) => b.width * b.height - a.width * a.height)[0] ?? null;
  }

  /** Saves the widget's picture as `illum-<widget>.png` (the canvas's own pixels). */
  async exportPng() {
    const canvas = this.imageCanvas();
    if (!canvas || canvas.width === 0 || canvas.height === 0) {
      this.status('Nothing to save: this widget has no picture yet.');
      return;
    }
    const blob = await new Promise<Blob | null>((r) => canvas.toBlob(r, 'image/png'));
    if (!blob) {
      this.status('The picture could not be encoded as PNG.');
      return;
    }
    const url = URL.createObjectURL(blob);
    const a = document.createElement('a');
    a.href = url;
    a.download = `illum-${this.root.dataset.widget ?? this.root.dataset.widgetPending ?? 'widget'}.png`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }

  showError(msg: string | null) {
    this.errorBox.hidden = msg === null;
    this.errorBox.textContent = msg ?? '';
    this.root.dataset.error = msg ?? '';
  }

  /** Shows which parts of the link's state were not accepted (nothing when there were none). */
  showProblems(problems: string[]) {
    this.noticeBox.hidden = problems.length === 0;
    this.noticeBox.textContent = problems.length ? `Ignored part of the link: ${problems.join('; ')}.` : '';
  }

  /** Awaits an engine call of this widget: its value, or null when it was dropped (a newer
   * request replaced it), when the widget is gone, or when it failed — then the error is shown
   * and the widget still counts as ready, so nothing waits for it forever. */
  async call<T>(p: Promise<T>): Promise<T | null> {
    try {
      const v = await p;
      if (this.destroyed) return null;
      this.showError(null);
      return v;
    } catch (e) {
      if (e instanceof Dropped || this.destroyed) return null;
      this.showError(e instanceof Error ? e.message : String(e));
      this.root.dataset.ready = 'true';
      return null;
    }
  }

  /** Marks a frame on screen: its time, the state it shows, and readiness after the first. */
  frame(ms: number, state: unknown) {
    // Milliseconds since navigation when the first frame landed (read by `npm run bench`).
    if (this.root.dataset.ready !== 'true') this.root.dataset.firstReadyMs = performance.now().toFixed(1);
    this.root.dataset.frameMs = ms.toFixed(2);
    this.root.dataset.state = JSON.stringify(state);
    this.root.dataset.ready = 'true';
  }

  /** Reports a state change worth sharing (the deck writes it into the URL). */
  report(state: unknown) {
    this.ctx.onStateChange(state);
  }

  /** Restores the link's state of catalog entry `entry` through the core: the fields the core
   * accepts are kept, the rest fall back to the defaults and are shown as ignored, each with the
   * default kept. Fields named in `own` belong to the widget, not to the entry; they are
   * returned untouched in `own`. (A widget whose state only stands for an entry's parameters
   * restores it with `restoreLink` of ./link-state.) */
  async restore<P = Record<string, unknown>>(
    entry: string,
    own: string[] = [],
  ): Promise<{ params: P; own: Record<string, unknown>; problems: string[] }> {
    const raw = this.ctx.initialState;
    const mine: Record<string, unknown> = {};
    let core: unknown = raw;
    if (raw && typeof raw === 'object' && !Array.isArray(raw)) {
      const rest: Record<string, unknown> = {};
      for (const [k, v] of Object.entries(raw)) (own.includes(k) ? mine : rest)[k] = v;
      core = rest;
    }
    const s = await this.ctx.engine.sanitize<P>(entry, raw === undefined ? null : core);
    return { params: s.value, own: mine, problems: s.problems.map((p) => withDefaultAt(p, s.value)) };
  }

  /** A timer cleared when the widget is destroyed. */
  later(fn: () => void, ms: number): () => void {
    const t = window.setTimeout(fn, ms);
    const cancel = () => window.clearTimeout(t);
    this.onDestroy(cancel);
    return cancel;
  }

  onDestroy(fn: () => void) {
    this.cleanups.push(fn);
  }

  destroy() {
    this.destroyed = true;
    for (const f of this.cleanups.splice(0)) f();
  }
}
