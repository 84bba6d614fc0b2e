// Frames in bands: how a frame is split into bands of rows for the pool, and how the bands'
// stats are put together again (pure functions, tested on their own).

import type { Band } from './protocol';

/** Sums the `work` and `cache` counts of the bands' stats; everything else is the same in every
 * band (the core's convention for scenes that render in bands). */
export function mergeStats(parts: Record<string, unknown>[]): Record<string, unknown> {
  const out: Record<string, unknown> = { ...parts[0] };
  for (const key of ['work', 'cache']) {
    if (typeof parts[0]?.[key] !== 'object' || parts[0][key] === null) continue;
    // Counts add up; a list of counts (reads per mip level) adds up element by element.
    const sum: Record<string, number | number[]> = {};
    for (const p of parts) {
      for (const [k, v] of Object.entries(p[key] as Record<string, number | number[]>)) {
        const prev = sum[k];
        if (Array.isArray(v)) sum[k] = v.map((x, i) => x + (Array.isArray(prev) ? prev[i] ?? 0 : 0));
        else sum[k] = (typeof prev === 'number' ? prev : 0) + v;
      }
    }
    out[key] = sum;
  }
  return out;
}

/** `count` bands of `height` rows, as equal as can be, top to bottom. */
export function splitRows(height: number, count: number): Band[] {
  const n = Math.max(1, Math.min(count, height));
  return Array.from({ length: n }, (_, k) => [Math.round((k * height) / n), Math.round(((k + 1) * height) / n)] as Band);
}

