// The engine client: a pool of workers (one wasm instance of the core each, as many as the
// machine has cores) behind a typed front. Latest-wins per channel: a new request on a channel
// drops whatever of the older ones has not reached a worker yet, and the replies of older ones
// still running are discarded. Renders of scenes that support it are split into bands of rows,
// one per worker, so that the pool shares a frame and a newer request can start between bands;
// experiments run one step per job for the same reason. A worker that crashes is restarted, and
// only the jobs it was running fail.

import listing from './generated/catalog.json';
import type { Curve, Listing } from './generated/core';
import { balancedRows, learnRows, mergeStats, splitRows } from './bands';
import { spawnWorker } from './spawn';
import type { Band, Image, Reply, RenderReply, Request, RequestMessage, ResponseMessage, Sanitized } from './protocol';

/** Rejection reason of a request that a newer one on the same channel replaced. */
export class Dropped extends Error {
  constructor() {
    super('dropped: a newer request replaced it');
    this.name = 'Dropped';
  }
}

/** Rejection reason of a request cancelled by the user (a kind of drop: nothing to show). */
export class Cancelled extends Dropped {
  constructor() {
    super();
    this.message = 'cancelled';
    this.name = 'Cancelled';
  }
}

/** Whether a request on `channel` may go on: nothing when it may at once, else a promise that
 * settles when it may (a widget's view of the engine waits while the widget is hidden). A gate
 * lets a newer request on the same channel release an older one, which then is dropped: no more
 * than one request per channel waits. */
export type Gate = (channel: string) => Promise<void> | void;

export const catalog = listing as unknown as Listing;

interface Job {
  channel: string;
  generation: number;
  request: Request;
  /** Jobs with the same affinity run on the same worker (an experiment's steps share its run). */
  affinity?: string;
  resolve: (r: Reply) => void;
  reject: (e: unknown) => void;
}

interface Slot {
  index: number;
  worker: Worker | null;
  job: Job | null;
  nextId: number;
  /** The worker's wasm memory in bytes, as of its last answer (0 before one). */
  wasmBytes: number;
}

export interface EngineStats {
  /** Messages posted to workers. */
  sent: number;
  /** Jobs dropped before they reached a worker, or whose replies came too late. */
  dropped: number;
  restarts: number;
  /** Requests cancelled by the user (a running one stops its worker). */
  cancelled: number;
}

/** A rendered frame: every image of it (assembled from the bands), the merged stats. */
export interface RenderResult {
  images: Image[];
  /** The first image's fields, for the many scenes that have one. */
  width: number;
  height: number;
  pixels: Uint8ClampedArray<ArrayBuffer>;
  stats: Record<string, unknown>;
  /** The longest time one worker spent on a band (the frame's critical path in the core). */
  coreMs: number;
  bands: number;
  /** The rows of each band, top to bottom, and the time its worker took for it. */
  bandRows: Band[];
  bandMs: number[];
}

export interface RenderOptions {
  /** Bands to split into: 'auto' (one per worker for large frames of scenes that support it). */
  bands?: number | 'auto';
  onProgress?: (done: number, total: number) => void;
  /** Runs every band on the worker of this affinity, whose session holds what the scene needs
   * (a solve advanced by `stepped` calls with the same affinity). */
  affinity?: string;
  /** Awaited before the bands are queued. */
  gate?: Gate;
}

/** Frames smaller than this many pixels are not worth splitting. */
const SPLIT_PIXELS = 128 * 128;
/** Bands per worker of a large frame that took long last time: more bands than workers let a
 * worker that finishes early take another, so a busy core evens out, and latest-wins can stop a
 * long frame between bands. */
const BANDS_PER_WORKER = 2;
/** A frame whose last time shared by the workers (the bands' sum over the pool's size) was less
 * than this (ms) gets one band per worker: each band has a fixed cost (the request, the
 * vertices, every triangle's test against the band), and a worker idles between two of its bands
 * while its reply and the next request cross the main thread; the balanced split already evens
 * out the work. (Judged by the whole frame, not its slowest band, so the choice does not flip with
 * the number of bands.) Ray casting the bunny, about 40 ms of work, took 33 ms in four bands on
 * two workers and 23 ms in two. */
const ONE_BAND_PER_WORKER_MS = 50;

export class Engine {
  readonly size: number;
  /** Per scene and screen size, the work per row learnt from its frames split by the pool, and
   * the bands' total time of the last one (ms). */
  private readonly rowWork = new Map<string, { work: Float64Array; total: number }>();
  readonly stats: EngineStats = { sent: 0, dropped: 0, restarts: 0, cancelled: 0 };
  private slots: Slot[];
  private queue: Job[] = [];
  private generations = new Map<string, number>();
  private pinned = new Map<string, number>();
  private crashListeners = new Set<(message: string) => void>();

  constructor(size = Math.max(1, Math.min(8, navigator.hardwareConcurrency || 2))) {
    this.size = size;
    this.slots = Array.from({ length: size }, (_, index) => ({ index, worker: null, job: null, nextId: 1, wasmBytes: 0 }));
  }

  /** Tells `listener` whenever a worker crashed and was restarted; returns the unsubscriber. */
  onCrash(listener: (message: string) => void): () => void {
    this.crashListeners.add(listener);
    return () => this.crashListeners.delete(listener);
  }

  /** Starts a new generation on `channel`: its queued jobs are dropped. */
  private begin(channel: string): number {
    const g = (this.generations.get(channel) ?? 0) + 1;
    this.generations.set(channel, g);
    this.dropQueued((j) => j.channel === channel, () => new Dropped());
    return g;
  }

  private dropQueued(match: (j: Job) => boolean, reason: () => unknown) {
    const keep: Job[] = [];
    for (const j of this.queue) {
      if (match(j)) {
        this.stats.dropped += 1;
        j.reject(reason());
      } else keep.push(j);
    }
    this.queue = keep;
  }

  private current(j: Job): boolean {
    return this.generations.get(j.channel) === j.generation;
  }

  private submit(channel: string, generation: number, request: Request, affinity?: string): Promise<Reply> {
    return new Promise<Reply>((resolve, reject) => {
      this.queue.push({ channel, generation, request, affinity, resolve, reject });
      this.pump();
    });
  }

  /** A single request on `channel` (latest wins). */
  async request(channel: string, request: Request, gate?: Gate): Promise<Reply> {
    const generation = this.begin(channel);
    const held = this.hold(channel, generation, gate);
    if (held) await held;
    return this.submit(channel, generation, request);
  }

  /** Nothing when a request of `generation` on `channel` may go on at once (so that it is queued
   * in the same task), else a promise that waits for `gate` and is rejected with Dropped when a
   * newer request replaced this one meanwhile. */
  private hold(channel: string, generation: number, gate?: Gate): Promise<void> | null {
    const wait = gate?.(channel);
    if (!wait) return null;
    return wait.then(() => {
      if (this.generations.get(channel) !== generation) {
        this.stats.dropped += 1;
        throw new Dropped();
      }
    });
  }

  /** Cancels what runs on `channel`: queued jobs are dropped, a worker running one of its jobs
   * is stopped and starts afresh on demand (its sessions are lost, nothing else). */
  cancel(channel: string) {
    const g = (this.generations.get(channel) ?? 0) + 1;
    this.generations.set(channel, g);
    this.dropQueued((j) => j.channel === channel, () => new Cancelled());
    for (const slot of this.slots) {
      const job = slot.job;
      if (!job || job.channel !== channel) continue;
      slot.job = null;
      slot.worker?.terminate();
      slot.worker = null;
      slot.wasmBytes = 0;
      for (const [key, index] of this.pinned) if (index === slot.index) this.pinned.delete(key);
      this.stats.cancelled += 1;
      job.reject(new Cancelled());
    }
    this.pump();
  }

  async render(
    channel: string,
    scene: string,
    params: unknown,
    width: number,
    height: number,
    options: RenderOptions = {},
  ): Promise<RenderResult> {
    const generation = this.begin(channel);
    const held = this.hold(channel, generation, options.gate);
    if (held) await held;
    const entry = catalog.scenes.find((s) => s.name === scene);
    const want = options.bands ?? 'auto';
    const key = `${scene} ${width}×${height}`;
    const learnt = want === 'auto' && !options.affinity ? this.rowWork.get(key) : undefined;
    const perWorker = learnt && learnt.total / this.size < ONE_BAND_PER_WORKER_MS ? 1 : BANDS_PER_WORKER;
    const count = !entry?.bands ? 1 : want === 'auto' ? (width * height >= SPLIT_PIXELS ? this.size * perWorker : 1) : want;
    const bands = want === 'auto' ? balancedRows(height, count, learnt?.work) : splitRows(height, count);
    let done = 0;
    options.onProgress?.(0, bands.length);
    const replies = await Promise.all(
      bands.map((rows) =>
        this.submit(channel, generation, { kind: 'render', scene, params, width, height, rows: bands.length > 1 ? rows : undefined, whole: bands.length > 1 && rows === bands[0] }, options.affinity).then((r) => {
          options.onProgress?.(++done, bands.length);
          return r as RenderReply;
        }),
      ),
    );
    const bandMs = replies.map((r) => r.coreMs);
    if (bands.length > 1 && !options.affinity) {
      const times = bands.map((band, k) => ({ band, ms: bandMs[k] }));
      const prior = this.rowWork.get(key)?.work;
      // Delete first, so the map's order is the order of use (the oldest goes first).
      this.rowWork.delete(key);
      this.rowWork.set(key, { work: learnRows(height, prior, times), total: bandMs.reduce((a, b) => a + b, 0) });
      if (this.rowWork.size > 64) this.rowWork.delete(this.rowWork.keys().next().value!);
    }
    // The first band's images come at the whole frame's size (`whole`); the others go into them.
    const images = replies[0].images.map((first, i) => {
      if (replies.length === 1) return first;
      const whole = first.pixels.length === width * height * 4;
      const pixels = whole ? first.pixels : new Uint8ClampedArray(width * height * 4);
      replies.forEach((r, k) => (k > 0 || !whole) && pixels.set(r.images[i].pixels, bands[k][0] * width * 4));
      return { width, height, pixels };
    });
    return {
      images,
      width: images[0]?.width ?? 0,
      height: images[0]?.height ?? 0,
      pixels: images[0]?.pixels ?? new Uint8ClampedArray(0),
      stats: mergeStats(replies.map((r) => r.stats)),
      coreMs: Math.max(...replies.map((r) => r.coreMs)),
      bands: bands.length,
      bandRows: bands,
      bandMs,
    };
  }

  /** Runs trace `name`; with an `affinity`, on the worker of that affinity (whose session holds
   * what the trace builds on). */
  async trace<T = unknown>(channel: string, name: string, params: unknown, affinity?: string, gate?: Gate): Promise<T> {
    const generation = this.begin(channel);
    const held = this.hold(channel, generation, gate);
    if (held) await held;
    const r = await this.submit(channel, generation, { kind: 'trace', name, params }, affinity);
    if (r.kind !== 'trace') throw new Error('engine: unexpected reply');
    return r.data as T;
  }

  /** Repeats trace `name` on one worker (the session keeps the work between requests) until a
   * reply says `finished`; `onStep` sees every reply. A newer request on the channel stops it
   * between requests, and the work done so far stays in that worker's session. */
  async stepped<T extends { finished: boolean }>(channel: string, name: string, params: unknown, affinity: string, onStep?: (t: T) => void, gate?: Gate): Promise<T> {
    const generation = this.begin(channel);
    for (;;) {
      const held = this.hold(channel, generation, gate);
      if (held) await held;
      const r = await this.submit(channel, generation, { kind: 'trace', name, params }, affinity);
      if (r.kind !== 'trace') throw new Error('engine: unexpected reply');
      const t = r.data as T;
      onStep?.(t);
      if (t.finished) return t;
    }
  }

  /** Runs an experiment step by step on one worker (its run lives in that worker's session);
   * `onStep` sees the curve grow. A newer experiment on the channel stops it between steps. */
  async experiment(channel: string, name: string, params: unknown, onStep?: (c: Curve) => void, gate?: Gate): Promise<Curve> {
    const generation = this.begin(channel);
    for (;;) {
      const held = this.hold(channel, generation, gate);
      if (held) await held;
      const r = await this.submit(channel, generation, { kind: 'experiment-step', name, params }, channel);
      if (r.kind !== 'experiment-step') throw new Error('engine: unexpected reply');
      onStep?.(r.step.curve);
      if (r.step.done) return r.step.curve;
    }
  }

  /** A link's state for catalog entry `name`, restored by the core field by field. */
  async sanitize<T = Record<string, unknown>>(name: string, raw: unknown): Promise<Sanitized<T>> {
    // Generation 0: never stale, never dropped (a restore must reach its widget).
    const r = await this.submit('sanitize', 0, { kind: 'sanitize', name, raw });
    if (r.kind !== 'sanitize') throw new Error('engine: unexpected reply');
    return r.sanitized as Sanitized<T>;
  }

  private ensureWorker(slot: Slot): Worker {
    if (slot.worker) return slot.worker;
    const w = spawnWorker();
    w.onmessage = (ev: MessageEvent<ResponseMessage>) => this.onResponse(slot, ev.data);
    w.onerror = (ev) => {
      ev.preventDefault();
      this.crash(slot, `the engine failed to start: ${ev.message || 'worker error'}`);
    };
    slot.worker = w;
    return w;
  }

  private pump() {
    for (const slot of this.slots) {
      if (slot.job) continue;
      const k = this.queue.findIndex((j) => {
        if (!j.affinity) return true;
        const pin = this.pinned.get(j.affinity);
        return pin === undefined || pin === slot.index;
      });
      if (k < 0) continue;
      const [job] = this.queue.splice(k, 1);
      if (job.affinity) this.pinned.set(job.affinity, slot.index);
      slot.job = job;
      this.stats.sent += 1;
      this.ensureWorker(slot).postMessage({ id: slot.nextId++, request: job.request } satisfies RequestMessage);
    }
  }

  private onResponse(slot: Slot, msg: ResponseMessage) {
    if ('ready' in msg) return;
    if (msg.wasmBytes !== undefined) slot.wasmBytes = msg.wasmBytes;
    const job = slot.job;
    slot.job = null;
    if (job) {
      if (!msg.ok) {
        if (msg.fatal) this.restart(slot, msg.error);
        this.fail(job, new Error(msg.error));
      } else if (job.generation !== 0 && !this.current(job)) {
        this.stats.dropped += 1;
        job.reject(new Dropped());
      } else {
        job.resolve(msg.reply);
      }
    }
    this.pump();
  }

  /** A job failed: so does the rest of its request. */
  private fail(job: Job, error: Error) {
    job.reject(error);
    if (job.generation === 0) return;
    this.dropQueued((j) => j.channel === job.channel && j.generation === job.generation, () => error);
  }

  /** The worker died without answering: its job fails, the slot starts afresh on demand. */
  private crash(slot: Slot, message: string) {
    const job = slot.job;
    slot.job = null;
    this.restart(slot, message);
    if (job) this.fail(job, new Error(message));
    this.pump();
  }

  /** The wasm memory of each worker in bytes, as of its last answer. */
  wasmMemory(): number[] {
    return this.slots.map((s) => s.wasmBytes);
  }

  /** Test hook: stops worker `index` as if it had died mid-request (its job fails, the worker
   * starts afresh on the next request). */
  kill(index: number) {
    const slot = this.slots[index];
    if (slot?.worker) this.crash(slot, 'the engine was stopped');
  }

  private restart(slot: Slot, message: string) {
    slot.worker?.terminate();
    slot.worker = null;
    slot.wasmBytes = 0;
    for (const [key, index] of this.pinned) if (index === slot.index) this.pinned.delete(key);
    this.stats.restarts += 1;
    for (const l of this.crashListeners) l(message);
  }
}

/** What a widget sees of the engine. */
export interface EngineApi {
  readonly size: number;
  readonly stats: EngineStats;
  onCrash(listener: (message: string) => void): () => void;
  request(channel: string, request: Request): Promise<Reply>;
  render(channel: string, scene: string, params: unknown, width: number, height: number, options?: RenderOptions): Promise<RenderResult>;
  trace<T = unknown>(channel: string, name: string, params: unknown, affinity?: string): Promise<T>;
  stepped<T extends { finished: boolean }>(channel: string, name: string, params: unknown, affinity: string, onStep?: (t: T) => void): Promise<T>;
  experiment(channel: string, name: string, params: unknown, onStep?: (c: Curve) => void): Promise<Curve>;
  sanitize<T = Record<string, unknown>>(name: string, raw: unknown): Promise<Sanitized<T>>;
  cancel(channel: string): void;
}

/** The engine as one widget sees it: every request (and every step of an experiment) first
 * waits for `gate`, which holds it while the widget cannot be seen. Restores are never held. */
export function gated(e: Engine, gate: Gate): EngineApi {
  return {
    size: e.size,
    stats: e.stats,
    onCrash: (l) => e.onCrash(l),
    request: (c, r) => e.request(c, r, gate),
    render: (c, scene, p, w, h, o = {}) => e.render(c, scene, p, w, h, { ...o, gate }),
    trace<T>(c: string, n: string, p: unknown, affinity?: string) {
      return e.trace<T>(c, n, p, affinity, gate);
    },
    stepped<T extends { finished: boolean }>(c: string, n: string, p: unknown, affinity: string, onStep?: (t: T) => void) {
      return e.stepped<T>(c, n, p, affinity, onStep, gate);
    },
    experiment: (c, n, p, onStep) => e.experiment(c, n, p, onStep, gate),
    sanitize<T>(n: string, raw: unknown) {
      return e.sanitize<T>(n, raw);
    },
    cancel: (c) => e.cancel(c),
  };
}

export const engine = new Engine();
