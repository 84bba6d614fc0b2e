// The stepper transport shared by every step-by-step widget: first, back, play/pause, forward,
// last and a scrub bar over the steps of a trace the core recorded. The convention: a trace is
// a list of steps; the widget draws the state after step k and the transport only moves k.

const PLAY_MS = 140;
/** Icons drawn, not typed: the media-control characters (⏮ ⏭ ⏸) are missing from many fonts. */
const icon = (d: string) => `<svg viewBox="0 0 16 16" width="13" height="13" aria-hidden="true"><path d="${d}" fill="currentColor" stroke="currentColor" stroke-width="1.6"/></svg>`;
const FIRST = icon('M3 2v12M13 2 5 8l8 6z');
const LAST = icon('M13 2v12M3 2l8 6-8 6z');
const PLAY = '▶';
const PAUSE = '❚❚';

export interface StepperOptions {
  /** Draws the state after step `k` (0 ..= count − 1). */
  onStep: (k: number) => void;
  /** Milliseconds per step while playing. */
  playMs?: number;
  /** Words for step k, shown beside the transport (e.g. "scanline 3, pixel 5"). */
  label?: (k: number) => string;
  /** Told when playing starts or stops (by the user, or at the last step). */
  onPlaying?: (playing: boolean) => void;
}

export class Stepper {
  readonly el: HTMLElement;
  private k = 0;
  private count = 0;
  private timer = 0;
  private readonly scrub: HTMLInputElement;
  private readonly play: HTMLButtonElement;
  private readonly text: HTMLElement;

  constructor(private readonly opts: StepperOptions) {
    this.el = document.createElement('div');
    this.el.className = 'stepper';
    this.el.setAttribute('role', 'group');
    this.el.setAttribute('aria-label', 'step through the algorithm');
    const button = (role: string, label: string, html: string, go: () => void) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'stepper-btn';
      b.dataset.role = role;
      b.title = label;
      b.setAttribute('aria-label', label);
      b.innerHTML = html;
      b.addEventListener('click', go);
      return b;
    };
    this.scrub = document.createElement('input');
    this.scrub.type = 'range';
    this.scrub.min = '0';
    this.scrub.dataset.role = 'scrub';
    this.scrub.setAttribute('aria-label', 'step');
    this.scrub.addEventListener('input', () => this.go(Number(this.scrub.value), true));
    this.play = button('play', 'play', PLAY, () => this.toggle());
    this.text = document.createElement('span');
    this.text.className = 'stepper-label';
    this.text.dataset.role = 'step-label';
    this.el.append(
      button('first', 'first step', FIRST, () => this.go(0, true)),
      button('back', 'previous step', '◀', () => this.go(this.k - 1, true)),
      this.play,
      button('forward', 'next step', '▶|', () => this.go(this.k + 1, true)),
      button('last', 'last step', LAST, () => this.go(this.count - 1, true)),
      this.scrub,
      this.text,
    );
  }

  get index() {
    return this.k;
  }

  get length() {
    return this.count;
  }

  get playing() {
    return this.timer !== 0;
  }

  /** A new trace of `count` steps; the current step is kept where it still exists. */
  setCount(count: number, at = this.k) {
    this.count = Math.max(0, count);
    this.scrub.max = String(Math.max(0, this.count - 1));
    this.go(at, false);
  }

  /** Shows step `k` (clamped); `byUser` stops playing. */
  go(k: number, byUser = false) {
    if (byUser) this.pause();
    this.k = Math.max(0, Math.min(this.count - 1, Math.round(k)));
    if (this.count === 0) this.k = 0;
    this.scrub.value = String(this.k);
    this.text.textContent = this.count ? (this.opts.label?.(this.k) ?? `step ${this.k + 1} / ${this.count}`) : 'no steps';
    this.el.dataset.step = String(this.k);
    if (this.count) this.opts.onStep(this.k);
  }

  toggle() {
    if (this.playing) this.pause();
    else this.start();
  }

  start() {
    if (this.playing || this.count === 0) return;
    if (this.k >= this.count - 1) this.go(0);
    this.play.textContent = PAUSE;
    this.play.setAttribute('aria-label', 'pause');
    this.el.dataset.playing = 'true';
    this.opts.onPlaying?.(true);
    this.timer = window.setInterval(() => {
      if (this.k >= this.count - 1) this.pause();
      else this.go(this.k + 1);
    }, this.opts.playMs ?? PLAY_MS);
  }

  pause() {
    if (!this.playing) return;
    window.clearInterval(this.timer);
    this.timer = 0;
    this.play.textContent = PLAY;
    this.play.setAttribute('aria-label', 'play');
    this.el.dataset.playing = 'false';
    this.opts.onPlaying?.(false);
  }

  destroy() {
    this.pause();
  }
}
