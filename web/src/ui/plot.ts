// Plots through uPlot, behind one small interface: several series on shared axes (linear or
// logarithmic), lines or steps, a ring around a marked point (the current setting of an
// error-against-run-time curve), dashed vertical rules at chosen x (events along the curve: a
// kink, an edge crossing), dashed series (an approximation beside the exact curve), and uPlot's
// cursor readout. Series may have different x values:
// they are merged onto one x axis and each series spans the gaps between its own points.

import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './plot.css';
import { align, type Series } from './plot-data';

export type { Series };

export interface Axis {
  label: string;
  log?: boolean;
  /** Fixed range, or one made from the data's `[min, max]`; otherwise the data's. */
  range?: [number, number] | ((min: number, max: number) => [number, number]);
}

/** A dashed vertical line across the plot at `x`. */
export interface Rule {
  x: number;
  colour: string;
}

export interface PlotOptions {
  x: Axis;
  y: Axis;
  height?: number;
  /** uPlot's legend with the cursor readout (default shown); many series may name themselves
   * elsewhere. */
  legend?: boolean;
  /** The rows of legend to keep room for before the data come (default 1): a plot of many series
   * whose legend wraps says so, and its widget does not grow when they arrive. */
  legendRows?: number;
}

const INK = '#c9ccd3';
/** The height of one row of uPlot's legend as our styles draw it (px). */
const LEGEND_ROW_PX = 30;
/** The plot's height when its options give none (px). */
const HEIGHT_PX = 150;
const GRID = 'rgba(201, 204, 211, 0.15)';

export class Plot {
  private u: uPlot | null = null;
  private series: Series[] = [];
  private rules: Rule[] = [];
  private shape = '';
  private readonly resize: ResizeObserver;

  constructor(
    private readonly container: HTMLElement,
    private readonly options: PlotOptions,
  ) {
    this.resize = new ResizeObserver(() => this.u?.setSize(this.size()));
    this.resize.observe(container);
    // The plot's place is kept from the start: most plots get their data after the widget's first
    // frame, and a plot that then pushed the controls down (and the deck's fit to the screen
    // shrank the whole column) would move a button away from under a pointer on its way to it.
    const legend = this.options.legend === false ? 0 : LEGEND_ROW_PX * (this.options.legendRows ?? 1);
    container.style.minHeight = `${(this.options.height ?? HEIGHT_PX) + legend}px`;
  }

  private size() {
    return { width: Math.max(160, this.container.clientWidth || 260), height: this.options.height ?? HEIGHT_PX };
  }

  /** Shows `series` (and `rules`); the plot is rebuilt only when the set of series changes. */
  set(series: Series[], rules: Rule[] = []) {
    this.series = series;
    this.rules = rules;
    const { x, y } = this.options;
    const data = align(series, x.log, y.log) as uPlot.AlignedData;
    const shape = series.map((s) => `${s.label}|${s.colour}|${s.stepped}|${s.points}|${s.gaps}|${s.dash}`).join(';');
    if (this.u && shape === this.shape) {
      this.u.setData(data);
      return;
    }
    this.shape = shape;
    this.u?.destroy();
    const scale = (a: Axis): uPlot.Scale => {
      const r = a.range;
      const range = typeof r === 'function' ? (_: uPlot, min: number, max: number) => r(min, max) : r;
      return { time: false, distr: a.log ? 3 : 1, ...(range ? { range } : {}) };
    };
    // A log axis spanning many decades labels its small and large ticks as powers of ten (uPlot's
    // fixed decimals would show 10⁻⁵ as 0).
    const logLabel = (v: number | null) => (v === null ? '' : v !== 0 && (Math.abs(v) < 0.01 || Math.abs(v) >= 1e5) ? v.toExponential(0) : String(v));
    const axis = (a: Axis): uPlot.Axis => ({
      label: a.label,
      stroke: INK,
      grid: { stroke: GRID },
      ticks: { stroke: GRID },
      size: 40,
      labelSize: 14,
      ...(a.log ? { values: (_u: uPlot, splits: (number | null)[]) => splits.map(logLabel) } : {}),
    });
    this.u = new uPlot(
      {
        ...this.size(),
        scales: { x: scale(x), y: scale(y) },
        axes: [axis(x), axis(y)],
        legend: { show: this.options.legend ?? true, live: true },
        cursor: { drag: { x: false, y: false } },
        series: [
          { label: x.label },
          ...series.map((s) => ({
            label: s.label,
            stroke: s.colour,
            width: 1.5,
            spanGaps: !s.gaps,
            ...(s.dash ? { dash: [5, 4] } : {}),
            points: { show: s.points ?? !s.stepped, size: 5, fill: s.colour },
            ...(s.stepped ? { paths: uPlot.paths.stepped!({ align: 1 }) } : {}),
          })),
        ],
        hooks: { draw: [(u) => this.drawRules(u), (u) => this.drawMarks(u)] },
      },
      data,
      this.container,
    );
  }

  private drawRules(u: uPlot) {
    const g = u.ctx;
    const dpr = uPlot.pxRatio;
    const { top, height } = u.bbox;
    g.save();
    g.lineWidth = dpr;
    g.setLineDash([3 * dpr, 3 * dpr]);
    for (const r of this.rules) {
      const px = u.valToPos(r.x, 'x', true);
      if (!Number.isFinite(px)) continue;
      g.strokeStyle = r.colour;
      g.beginPath();
      g.moveTo(px, top);
      g.lineTo(px, top + height);
      g.stroke();
    }
    g.restore();
  }

  /** Rings the marked point of each series. */
  private drawMarks(u: uPlot) {
    const g = u.ctx;
    const dpr = uPlot.pxRatio;
    for (const s of this.series) {
      if (s.mark === undefined) continue;
      const x = s.x[s.mark], y = s.y[s.mark];
      if (x === undefined || y === null || y === undefined) continue;
      const px = u.valToPos(x, 'x', true), py = u.valToPos(y, 'y', true);
      if (!Number.isFinite(px) || !Number.isFinite(py)) continue;
      g.save();
      g.strokeStyle = '#5ec8ff';
      g.lineWidth = 2 * dpr;
      g.beginPath();
      g.arc(px, py, 6 * dpr, 0, Math.PI * 2);
      g.stroke();
      g.restore();
    }
  }

  destroy() {
    this.resize.disconnect();
    this.u?.destroy();
    this.u = null;
  }
}
