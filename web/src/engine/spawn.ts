// Starts one engine worker: a module worker loaded from the site, next to this script. The
// single-file build replaces this module by `spawn-single.ts` (see vite.single.config.ts).

export function spawnWorker(): Worker {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}
