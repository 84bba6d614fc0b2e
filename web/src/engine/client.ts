// The engine client: a pool of workers (one wasm instance of the core each, as many as the
// machine has cores) behind a typed front. Latest-wins per channel: a new request on a channel
// drops whatever of the older ones has not reached a worker yet, and the replies of older ones
// still running are discarded. Renders of scenes that support it are split into bands of rows,
// one per worker, so that the pool shares a frame and a newer request can start between bands;
// experiments run one step per job for the same reason. A worker that crashes is restarted, and
// only the jobs it was running fail.

import listing from './generated/catalog.json';
import type { Curve, Listing } from './generated/core';
import { mergeStats, splitRows } from './bands';
import type { Image, Reply, RenderReply, Request, RequestMessage, ResponseMessage, Sanitized } from './protocol';

/** Rejection reason of a request that a newer one on the same channel replaced. */
export class Dropped extends Error {
  constructor() {
    super('dropped: a newer request replaced it');
    this.name = 'Dropped';
  }
}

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
}

export interface EngineStats {
  /** Messages posted to workers. */
  sent: number;
  /** Jobs dropped before they reached a worker, or whose replies came too late. */
  dropped: number;
  restarts: number;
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
}

export interface RenderOptions {
  /** Bands to split into: 'auto' (one per worker for large frames of scenes that support it). */
  bands?: number | 'auto';
  onProgress?: (done: number, total: number) => void;
  /** Runs every band on the worker of this affinity, whose session holds what the scene needs
   * (a solve advanced by `stepped` calls with the same affinity). */
  affinity?: string;
}

/** Frames smaller than this many pixels are not worth splitting. */
const SPLIT_PIXELS = 128 * 128;
/** Bands per worker of a large frame: more bands than workers let a worker that finishes early
 * take another, so uneven bands (a teapot fills the middle rows) and a busy core even out. */
const BANDS_PER_WORKER = 2;

export class Engine {
  readonly size: number;
  readonly stats: EngineStats = { sent: 0, dropped: 0, restarts: 0 };
  private slots: Slot[];
  private queue: Job[] = [];
  private generations = new Map<string, number>();
  private pinned = new Map<string, number>();
  private crashListeners = new Set<(message: string) => void>();

  constructor(size = Math.max(1, Math.min(8, navigator.hardwareConcurrency || 2))) {
    this.size = size;
    this.slots = Array.from({ length: size }, (_, index) => ({ index, worker: null, job: null, nextId: 1 }));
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
  request(channel: string, request: Request): Promise<Reply> {
    return this.submit(channel, this.begin(channel), request);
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
    const entry = catalog.scenes.find((s) => s.name === scene);
    const want = options.bands ?? 'auto';
    const count = !entry?.bands ? 1 : want === 'auto' ? (width * height >= SPLIT_PIXELS ? this.size * BANDS_PER_WORKER : 1) : want;
    const bands = splitRows(height, count);
    let done = 0;
    const replies = await Promise.all(
      bands.map((rows) =>
        this.submit(channel, generation, { kind: 'render', scene, params, width, height, rows: bands.length > 1 ? rows : undefined }, options.affinity).then((r) => {
          options.onProgress?.(++done, bands.length);
          return r as RenderReply;
        }),
      ),
    );
    const images = replies[0].images.map((first, i) => {
      if (replies.length === 1) return first;
      const pixels = new Uint8ClampedArray(width * height * 4);
      replies.forEach((r, k) => pixels.set(r.images[i].pixels, bands[k][0] * width * 4));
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
    };
  }

  /** Runs trace `name`; with an `affinity`, on the worker of that affinity (whose session holds
   * what the trace builds on). */
  async trace<T = unknown>(channel: string, name: string, params: unknown, affinity?: string): Promise<T> {
    const r = await this.submit(channel, this.begin(channel), { kind: 'trace', name, params }, affinity);
    if (r.kind !== 'trace') throw new Error('engine: unexpected reply');
    return r.data as T;
  }

  /** Repeats trace `name` on one worker (the session keeps the work between requests) until a
   * reply says `finished`; `onStep` sees every reply. A newer request on the channel stops it
   * between requests, and the work done so far stays in that worker's session. */
  async stepped<T extends { finished: boolean }>(channel: string, name: string, params: unknown, affinity: string, onStep?: (t: T) => void): Promise<T> {
    const generation = this.begin(channel);
    for (;;) {
      const r = await this.submit(channel, generation, { kind: 'trace', name, params }, affinity);
      if (r.kind !== 'trace') throw new Error('engine: unexpected reply');
      const t = r.data as T;
      onStep?.(t);
      if (t.finished) return t;
    }
  }

  /** Runs an experiment step by step on one worker (its run lives in that worker's session);
   * `onStep` sees the curve grow. A newer experiment on the channel stops it between steps. */
  async experiment(channel: string, name: string, params: unknown, onStep?: (c: Curve) => void): Promise<Curve> {
    const generation = this.begin(channel);
    for (;;) {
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
    const w = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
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

  private restart(slot: Slot, message: string) {
    slot.worker?.terminate();
    slot.worker = null;
    for (const [key, index] of this.pinned) if (index === slot.index) this.pinned.delete(key);
    this.stats.restarts += 1;
    for (const l of this.crashListeners) l(message);
  }
}

export const engine = new Engine();
