// The typed request/response protocol between the engine client and its workers. The payload
// types (stats, traces, curves, catalog) are generated from the core's Rust types.

import type { ExperimentStep } from './generated/core';

export type { Curve } from './generated/core';

/** A band of rows `[begin, end)` of the screen. */
export type Band = [number, number];

export type Request =
  /** `whole`: the band's images come back at the whole frame's size, the band's rows in place,
   * so that the client copies only the other bands into them. */
  | { kind: 'render'; scene: string; params: unknown; width: number; height: number; rows?: Band; whole?: boolean }
  /** Runs an algorithm with its step trace recorded (gouraud, phong-normals, …). */
  | { kind: 'trace'; name: string; params: unknown }
  /** One step of an error-against-run-time experiment (the reference, then one setting). */
  | { kind: 'experiment-step'; name: string; params: unknown }
  /** A link's state restored by the core, field by field. */
  | { kind: 'sanitize'; name: string; raw: unknown }
  /** Test-only: makes the wasm core panic, to exercise the recovery path. */
  | { kind: 'test-panic'; message: string }
  /** Test hook: keeps the worker busy for `ms` (a long computation that only a cancel stops early). */
  | { kind: 'test-busy'; ms: number };

export interface Image {
  width: number;
  height: number;
  pixels: Uint8ClampedArray<ArrayBuffer>;
}

export interface RenderReply {
  kind: 'render';
  images: Image[];
  stats: Record<string, unknown>;
  /** Milliseconds the core spent, measured inside the worker. */
  coreMs: number;
}

export interface Sanitized<T = unknown> {
  value: T;
  problems: string[];
}

export type Reply =
  | RenderReply
  | { kind: 'trace'; data: unknown }
  | { kind: 'experiment-step'; step: ExperimentStep }
  | { kind: 'sanitize'; sanitized: Sanitized }
  | { kind: 'test-panic' }
  | { kind: 'test-busy' };

export interface RequestMessage {
  id: number;
  request: Request;
}

/** Every answer carries the size of the worker's wasm memory in bytes (`npm run bench` reports
 * its growth). */
export type ResponseMessage =
  | { id: number; ok: true; reply: Reply; wasmBytes?: number }
  /** `fatal`: the wasm module trapped (a panic); the client restarts that worker. */
  | { id: number; ok: false; error: string; fatal: boolean; wasmBytes?: number }
  | { id: -1; ok: true; ready: true };
