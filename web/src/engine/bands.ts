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


/** One band of a frame and the time its worker took for it. */
export interface BandTime {
  band: Band;
  ms: number;
}

/** The work per row of a frame, learnt from the times its bands took: each band's rows are scaled
 * towards the band's time, keeping the shape within the band that earlier splits taught (rows
 * never measured apart are spread evenly). `prior` is the estimate so far (for the same height),
 * or undefined.
 *
 * Rows already estimated move half the way, in ratio: by `√(ms/sum)`, not `ms/sum`. A band that
 * the machine slowed once (another process, a collection) would otherwise hand its rows to the
 * other worker in full, whose band then took that much longer in the next frame, and so on: the
 * noise of one frame became the imbalance of the next. */
export function learnRows(height: number, prior: Float64Array | undefined, times: BandTime[]): Float64Array {
  const work = prior && prior.length === height ? Float64Array.from(prior) : new Float64Array(height);
  for (const { band, ms } of times) {
    const [a, b] = [Math.max(0, Math.floor(band[0])), Math.min(height, Math.floor(band[1]))];
    if (!(b > a) || !Number.isFinite(ms) || ms < 0) continue;
    let sum = 0;
    for (let y = a; y < b; y++) sum += work[y];
    if (sum > 0 && Number.isFinite(sum)) {
      const scale = Math.sqrt(ms / sum);
      for (let y = a; y < b; y++) work[y] *= scale;
    } else work.fill(ms / (b - a), a, b);
  }
  return work;
}

/** `count` bands of `height` rows whose expected work is equal: the rows are cut where the work
 * per row (see [`learnRows`], plus a small floor so rows where nothing was drawn still count)
 * reaches 1/count, 2/count, … of the whole. While a light or the camera is dragged, frames follow
 * each other closely, so the last ones are a good guess; a teapot in the middle rows no longer
 * leaves the workers of the outer bands idle. Without a usable estimate, equal bands. Every band
 * has at least one row. */
export function balancedRows(height: number, count: number, work: Float64Array | undefined): Band[] {
  const n = Math.max(1, Math.min(count, height));
  if (n === 1 || !work || work.length !== height) return splitRows(height, n);
  let total = 0;
  for (const w of work) total += w;
  if (!(total > 0) || !Number.isFinite(total)) return splitRows(height, n);
  const floor = (0.02 * total) / height;
  total += floor * height;
  const cuts = [0];
  let acc = 0;
  for (let y = 0, k = 1; y < height && k < n; y++) {
    acc += work[y] + floor;
    // Cut after row y once its share is reached, leaving a row for each band still to come.
    while (k < n && acc >= (k * total) / n) {
      cuts.push(Math.min(Math.max(y + 1, cuts[k - 1] + 1), height - (n - k)));
      k++;
    }
  }
  while (cuts.length < n) cuts.push(Math.min(cuts[cuts.length - 1] + 1, height - (n - cuts.length)));
  cuts.push(height);
  return Array.from({ length: n }, (_, k) => [cuts[k], cuts[k + 1]] as Band);
}
