// The single-file build's engine worker: its script (with the wasm inside it) inlined into the
// page and started from a blob, so the page works opened from a file with no network.

import InlineWorker from './worker?worker&inline';

export function spawnWorker(): Worker {
  return new InlineWorker();
}
