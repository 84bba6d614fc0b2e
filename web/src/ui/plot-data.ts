// The data side of the plots: series as the widgets give them, merged onto the one x axis uPlot
// draws (pure functions, tested on their own).

export interface Series {
  label: string;
  colour: string;
  x: number[];
  y: (number | null)[];
  /** Draw as a staircase (a derivative, a piecewise-constant profile). */
  stepped?: boolean;
  /** Draw dashed (a second form of the same curve: an approximation beside the exact one). */
  dash?: boolean;
  /** Show a dot at every point. */
  points?: boolean;
  /** Index (into x/y) of the point to ring. */
  mark?: number;
  /** Leave a gap where y is null (a profile with holes) instead of spanning it; for series that
   * share their x values (elsewhere every x of another series would be a gap too). */
  gaps?: boolean;
}

/** Merges the series onto one sorted x axis: `[xs, ys₀, ys₁, …]` with null where a series has no
 * point (uPlot's aligned data). Non-finite values, and values ≤ 0 on a log axis, become null. */
export function align(series: Series[], logX = false, logY = false): (number | null)[][] {
  const ok = (v: number | null, log: boolean): v is number => v !== null && Number.isFinite(v) && (!log || v > 0);
  const xs = [...new Set(series.flatMap((s) => s.x.filter((x) => ok(x, logX))))].sort((a, b) => a - b);
  const at = new Map(xs.map((x, i) => [x, i]));
  const out: (number | null)[][] = [xs];
  for (const s of series) {
    const ys: (number | null)[] = new Array(xs.length).fill(null);
    s.x.forEach((x, i) => {
      const k = at.get(x);
      const y = s.y[i];
      if (k !== undefined && ok(y, logY)) ys[k] = y;
    });
    out.push(ys);
  }
  return out;
}

