// The widgets of one slide: each mounted into its own root (the element tests and links address
// by `data-widget`), behind tabs when a slide has several, and replaced by a state that arrives
// from elsewhere (the other window of a presentation) without a blank frame: the new instance
// renders hidden beside the old one and takes its place once it is ready. A widget that cannot
// be seen (scrolled off screen, behind another tab, in a hidden browser tab) holds its requests
// until it can, once it has shown its first frame.

import { engine, gated, type Gate } from '../engine/client';
import { registry, type WidgetInstance } from '../ui/registry';

export interface HostOptions {
  /** The state a widget starts with (from the link, or remembered). */
  initialState: (id: string) => unknown;
  /** A widget's state changed by the user. */
  onStateChange: (id: string, state: unknown) => void;
}

interface Slot {
  id: string;
  el: HTMLElement;
  root: HTMLElement;
  instance: WidgetInstance | null;
  pending: { root: HTMLElement; instance: WidgetInstance | null; watch: MutationObserver } | null;
}

export class WidgetHost {
  private slots: Slot[] = [];
  private destroyed = false;
  /** Slot panels near the viewport. */
  private onScreen = new Set<HTMLElement>();
  /** One per widget gate: lets its held requests re-check whether they may go on. */
  private wakers = new Set<() => void>();
  private readonly seen = new IntersectionObserver(
    (entries) => {
      for (const e of entries) (e.isIntersecting ? this.onScreen.add(e.target as HTMLElement) : this.onScreen.delete(e.target as HTMLElement));
      this.visibilityChanged();
    },
    { rootMargin: '64px' },
  );
  private readonly onVisibility = () => this.visibilityChanged();

  constructor(
    private readonly container: HTMLElement,
    ids: string[],
    private readonly opts: HostOptions,
  ) {
    container.innerHTML = '';
    document.addEventListener('visibilitychange', this.onVisibility);
    if (ids.length > 1) container.append(this.tabs(ids));
    ids.forEach((id, k) => {
      const el = document.createElement('div');
      el.className = 'widget-slot';
      el.id = `widget-panel-${k}`;
      el.dataset.slot = id;
      if (ids.length > 1) {
        el.setAttribute('role', 'tabpanel');
        el.setAttribute('aria-labelledby', `widget-tab-${k}`);
        el.hidden = k !== 0;
      }
      const root = this.newRoot(id);
      el.append(root);
      container.append(el);
      const slot: Slot = { id, el, root, instance: null, pending: null };
      this.slots.push(slot);
      this.seen.observe(el);
      this.mount(slot, root, id, opts.initialState(id), (i) => (slot.instance = i));
    });
  }

  private newRoot(id: string): HTMLElement {
    const root = document.createElement('section');
    root.className = 'widget';
    root.dataset.widget = id;
    root.dataset.ready = 'false';
    root.setAttribute('aria-label', `widget ${id}`);
    return root;
  }

  private tabs(ids: string[]): HTMLElement {
    const bar = document.createElement('div');
    bar.className = 'widget-tabs';
    bar.setAttribute('role', 'tablist');
    bar.setAttribute('aria-label', 'widgets of this slide');
    ids.forEach((id, k) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.id = `widget-tab-${k}`;
      b.className = 'widget-tab';
      b.dataset.tab = id;
      b.setAttribute('role', 'tab');
      b.setAttribute('aria-controls', `widget-panel-${k}`);
      b.setAttribute('aria-selected', String(k === 0));
      b.textContent = id.replace(/-/g, ' ');
      b.addEventListener('click', () => this.select(k));
      bar.append(b);
    });
    return bar;
  }

  /** Shows the widget of tab `k`. */
  select(k: number) {
    this.slots.forEach((s, i) => (s.el.hidden = i !== k));
    this.container.querySelectorAll<HTMLElement>('[role=tab]').forEach((b, i) => b.setAttribute('aria-selected', String(i === k)));
    this.visibilityChanged();
  }

  private canSee(slot: Slot): boolean {
    return !document.hidden && !slot.el.hidden && this.onScreen.has(slot.el);
  }

  /** Marks each widget seen or not and lets the held requests of those now seen go on. */
  private visibilityChanged() {
    for (const s of this.slots) s.root.dataset.visible = String(this.canSee(s));
    for (const w of this.wakers) w();
  }

  /** The gate of a widget in `slot` with root `root`: open before its first frame (so every
   * widget gets ready, also a pending one), then only while it can be seen. Of the requests held
   * on one channel only the newest waits; an older one is let go (and dropped by the engine). */
  private gate(slot: Slot, root: HTMLElement): Gate {
    const held = new Map<string, (why: 'wake' | 'newer') => void>();
    this.wakers.add(() => {
      for (const r of held.values()) r('wake');
      held.clear();
    });
    const closed = () => !this.destroyed && root.dataset.ready === 'true' && !this.canSee(slot);
    return (channel) => (closed() ? wait(channel) : undefined);
    async function wait(channel: string) {
      while (closed()) {
        root.dataset.held = 'true';
        const why = await new Promise<'wake' | 'newer'>((r) => {
          held.get(channel)?.('newer');
          held.set(channel, r);
        });
        if (why === 'newer') return;
      }
      if (held.size === 0) delete root.dataset.held;
    }
  }

  private mount(slot: Slot, root: HTMLElement, id: string, state: unknown, done: (i: WidgetInstance) => void) {
    const load = registry[id];
    if (!load) {
      root.textContent = `Unknown widget '${id}'.`;
      return;
    }
    load()
      .then((mod) => {
        if (this.destroyed || !root.isConnected) return;
        const view = gated(engine, this.gate(slot, root));
        done(mod.mount(root, { engine: view, initialState: state, onStateChange: (s) => this.opts.onStateChange(id, s) }));
      })
      .catch((e) => {
        root.textContent = `The widget could not load: ${e instanceof Error ? e.message : e}`;
      });
  }

  /** Shows widget `id` in `state` (a state from the other window): a new instance renders hidden
   * beside the old one and replaces it when its first frame is ready. A newer state replaces a
   * pending one. */
  apply(id: string, state: unknown) {
    const slot = this.slots.find((s) => s.id === id);
    if (!slot || this.destroyed) return;
    this.dropPending(slot);
    const root = this.newRoot(id);
    root.classList.add('widget-pending');
    delete root.dataset.widget;
    root.dataset.widgetPending = id;
    slot.el.append(root);
    const watch = new MutationObserver(() => {
      if (root.dataset.ready !== 'true' || slot.pending?.root !== root) return;
      watch.disconnect();
      slot.instance?.destroy();
      slot.root.remove();
      root.classList.remove('widget-pending');
      delete root.dataset.widgetPending;
      root.dataset.widget = id;
      slot.root = root;
      slot.instance = slot.pending.instance;
      slot.pending = null;
    });
    watch.observe(root, { attributes: true, attributeFilter: ['data-ready'] });
    slot.pending = { root, instance: null, watch };
    this.mount(slot, root, id, state, (i) => {
      if (slot.pending?.root === root) slot.pending.instance = i;
      else i.destroy();
    });
  }

  private dropPending(slot: Slot) {
    if (!slot.pending) return;
    slot.pending.watch.disconnect();
    slot.pending.instance?.destroy();
    slot.pending.root.remove();
    slot.pending = null;
  }

  destroy() {
    this.destroyed = true;
    this.seen.disconnect();
    document.removeEventListener('visibilitychange', this.onVisibility);
    // Held requests of the widgets being destroyed stay held: nothing waits for them.
    this.wakers.clear();
    for (const s of this.slots) {
      this.dropPending(s);
      s.instance?.destroy();
    }
    this.slots = [];
  }
}
