// A module worker hosting one wasm instance of the core and its session (meshes and experiment
// runs are kept between requests). One request at a time; the pool decides what reaches it.

import init, * as core from './pkg/illum_web.js';
import wasmUrl from './pkg/illum_web_bg.wasm?url';
import type { Image, Reply, RequestMessage, ResponseMessage } from './protocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;
let engine: core.Engine | null = null;
let memory: WebAssembly.Memory | null = null;
const wasmBytes = () => {
  try {
    return memory?.buffer.byteLength;
  } catch {
    return undefined;
  }
};
const ready = init({ module_or_path: wasmUrl }).then((out) => {
  memory = out.memory;
  engine = new core.Engine();
  scope.postMessage({ id: -1, ok: true, ready: true } satisfies ResponseMessage);
});

function handle(msg: RequestMessage): { reply: Reply; transfer: Transferable[] } {
  const r = msg.request;
  const e = engine!;
  switch (r.kind) {
    case 'render': {
      const t0 = performance.now();
      const [b, end] = r.rows ?? [0, 0];
      const frame = e.render(r.scene, JSON.stringify(r.params), r.width, r.height, b, end);
      const images: Image[] = [];
      for (let i = 0; i < frame.image_count(); i++) {
        const bytes = frame.take_pixels(i);
        const [w, h] = [frame.width(i), frame.height(i)];
        if (r.whole && r.rows && h === r.rows[1] - r.rows[0]) {
          // The frame's buffer made here, in parallel with the other bands, not on the page.
          const pixels = new Uint8ClampedArray(w * r.height * 4);
          pixels.set(bytes, r.rows[0] * w * 4);
          images.push({ width: w, height: r.height, pixels });
          continue;
        }
        const pixels = new Uint8ClampedArray(bytes.buffer as ArrayBuffer, bytes.byteOffset, bytes.byteLength);
        images.push({ width: w, height: h, pixels });
      }
      const stats = JSON.parse(frame.stats_json()) as Record<string, unknown>;
      frame.free();
      const coreMs = performance.now() - t0;
      return { reply: { kind: 'render', images, stats, coreMs }, transfer: images.map((m) => m.pixels.buffer) };
    }
    case 'trace':
      return { reply: { kind: 'trace', data: JSON.parse(e.trace(r.name, JSON.stringify(r.params))) }, transfer: [] };
    case 'experiment-step':
      return { reply: { kind: 'experiment-step', step: JSON.parse(e.experiment_step(r.name, JSON.stringify(r.params))) }, transfer: [] };
    case 'sanitize':
      return { reply: { kind: 'sanitize', sanitized: JSON.parse(e.sanitize(r.name, JSON.stringify(r.raw ?? null))) }, transfer: [] };
    case 'test-panic':
      core.test_panic(r.message);
      return { reply: { kind: 'test-panic' }, transfer: [] };
    case 'test-busy': {
      const end = performance.now() + Math.min(Math.max(r.ms, 0), 60_000);
      while (performance.now() < end);
      return { reply: { kind: 'test-busy' }, transfer: [] };
    }
  }
}

scope.onmessage = async (ev: MessageEvent<RequestMessage>) => {
  await ready;
  const msg = ev.data;
  try {
    const { reply, transfer } = handle(msg);
    scope.postMessage({ id: msg.id, ok: true, reply, wasmBytes: wasmBytes() } satisfies ResponseMessage, transfer);
  } catch (err) {
    // A wasm trap (RuntimeError) means a Rust panic: the module's state is no longer trusted.
    const trapped = err instanceof WebAssembly.RuntimeError;
    let error = err instanceof Error ? err.message : String(err);
    if (trapped) {
      let panic = '';
      try {
        panic = core.take_panic_message();
      } catch {
        /* the module may be unusable; the trap message is all we have */
      }
      error = `the engine crashed: ${panic || error}`;
    }
    scope.postMessage({ id: msg.id, ok: false, error, fatal: trapped, wasmBytes: wasmBytes() } satisfies ResponseMessage);
  }
};
