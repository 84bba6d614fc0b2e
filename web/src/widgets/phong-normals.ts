// phong-normals: one screen triangle with three vertex normals; along a chosen scanline the
// normals Phong shading interpolates (slide 33), before and after renormalisation, and the
// intensity each pixel gets. Everything drawn comes from the core's `phong-normals` trace, the
// lengths too; the UI only draws it. Drag a normal's tip (or use its tilt slider) to edit it;
// click a row of the triangle to choose the scanline.

import * as catalog from '../engine/catalog';
import type { NormalScanline, NormalsRequest } from '../engine/generated/core';
import { arrowKeys, onDrag, pointerLocal } from '../ui/canvas';
import { offered, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import { Plot } from '../ui/plot';
import type { MountFn } from '../ui/registry';
import { drawEdgeOn, drawScreen, fit, LAYOUT, lengthSeries, pixelAt, readout, span, type Screen, type Vec3 } from './phong-normals-view';
import './phong-normals.css';

const TRACE = catalog.trace('phong-normals');
const BASE = catalog.defaults<NormalsRequest>(TRACE);
/** The screen of the trace and the fixed triangle on it: large enough to see the normals turn. */
const SCREEN: Screen = { w: 40, h: 30, margin: 2, arrow: 6, vertices: [[6.5, 5.5], [34.5, 9.5], [14.5, 26.5]] };
const MAX_TILT = 80;
const NS = offered(TRACE, 'illumination.material.ns', { min: 1, max: 200 });

interface State {
  /** Each vertex normal as [tilt from the viewing axis, azimuth on the screen], in degrees
   * (azimuth 0 = right, 90 = down, as screen y grows downwards). */
  normals: [number, number][];
  row: number;
  ns: number;
}

/** Normals that diverge: their interpolation is visibly shorter than 1 in between. */
const DEFAULTS: State = { normals: [[55, 205], [55, -15], [45, 95]], row: 15, ns: BASE.illumination.material.ns };

const rad = (d: number) => (d * Math.PI) / 180;
/** The unit normal of a [tilt, azimuth] pair: +z towards the viewer, x right, y down. */
function normalOf([tilt, az]: [number, number]): Vec3 {
  return [Math.sin(rad(tilt)) * Math.cos(rad(az)), Math.sin(rad(tilt)) * Math.sin(rad(az)), Math.cos(rad(tilt))];
}

const CORE: CoreParams<State> = {
  entry: TRACE.name,
  params: (s): NormalsRequest => ({
    ...BASE,
    tri: SCREEN.vertices.map(([x, y], k) => ({ x, y, n: normalOf(s.normals[k]) })) as NormalsRequest['tri'],
    width: SCREEN.w,
    height: SCREEN.h,
    illumination: { ...BASE.illumination, material: { ...BASE.illumination.material, ns: s.ns } },
  }),
  fields: { tri: 'normals', 'illumination.material': 'ns' },
};

function read(link: LinkState, s: State) {
  const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
  const isNormals = (n: unknown): n is [number, number][] =>
    Array.isArray(n) && n.length === 3 && n.every((a) => Array.isArray(a) && a.length === 2 && a.every(finite) && a[0] >= 0 && a[0] <= MAX_TILT);
  const rule = `three [tilt in [0, ${MAX_TILT}], azimuth] pairs in degrees`;
  link.read('normals', isNormals, (n) => (s.normals = n.map((a) => [a[0], a[1]] as [number, number])), rule);
  link.integer('row', 0, SCREEN.h - 1, (v) => (s.row = v));
  link.number('ns', NS.min, NS.max, (v) => (s.ns = v));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(root, ctx, LAYOUT);
  const screen = kit.q<HTMLCanvasElement>('image');
  const side = kit.q<HTMLCanvasElement>('scanline');
  /** The plot spans the x range of the edge-on view above it. */
  let xs: [number, number] = [0, SCREEN.w];
  const plot = new Plot(kit.q('plot'), { x: { label: 'xₚ', range: () => xs }, y: { label: 'length, I', range: (_, max) => [0, Math.max(1.05, max)] }, height: 120 });
  kit.onDestroy(() => plot.destroy());
  let state = structuredClone(DEFAULTS);
  const snapshot = (): State => structuredClone(state);
  let rows: NormalScanline[] = [];
  /** Pixel of the chosen scanline read out (its x), or null for the middle one. */
  let hoverX: number | null = null;
  let lastMs = 0;
  let rowSlider: ReturnType<typeof slider> | null = null;
  const tiltSliders: ReturnType<typeof slider>[] = [];

  function buildControls() {
    rowSlider = slider({ key: 'row', label: 'scanline y', min: 0, max: SCREEN.h - 1, step: 1, value: state.row, digits: 0 }, (v) => {
      state.row = v;
      hoverX = null;
      rowChanged();
    });
    const ns = slider({ key: 'ns', label: 'exponent n<sub>s</sub>', ...NS, step: 1, value: state.ns, digits: 0 }, (v) => {
      state.ns = v;
      changed();
    });
    state.normals.forEach((n, k) =>
      tiltSliders.push(
        slider({ key: `tilt${k + 1}`, label: `tilt of N<sub>${k + 1}</sub> °`, min: 0, max: MAX_TILT, step: 1, value: n[0], digits: 0 }, (v) => {
          state.normals[k][0] = v;
          changed();
        }),
      ),
    );
    kit.q('controls').append(rowSlider.el, ns.el, ...tiltSliders.map((s) => s.el));
  }

  function draw() {
    const tips = drawScreen(screen, SCREEN, rows, state.row, state.normals.map(normalOf));
    // Where the draggable tips are, in CSS pixels of the canvas (for tests and tools).
    screen.dataset.tips = JSON.stringify(tips);
    const r = rows.find((s) => s.row === state.row);
    const p = r?.pixels.find((q) => q.x === hoverX) ?? r?.pixels[Math.floor((r?.pixels.length ?? 0) / 2)];
    drawEdgeOn(side, r, p);
    const readoutEl = kit.q('readout');
    if (!r || !p) {
      readoutEl.textContent = '';
      root.dataset.lengths = root.dataset.unitLengths = '[]';
      return;
    }
    const { series, rules } = lengthSeries(r);
    xs = span(r);
    plot.set(series, rules);
    root.dataset.row = String(r.row);
    root.dataset.lengths = JSON.stringify(r.pixels.map((q) => q.length));
    root.dataset.unitLengths = JSON.stringify(r.pixels.map((q) => q.unit_length));
    readoutEl.innerHTML = readout(r, p);
  }

  /** A new scanline needs no new trace: the one at hand has every row. */
  function rowChanged() {
    kit.report(snapshot());
    draw();
    kit.frame(lastMs, snapshot());
  }

  async function changed(report = true) {
    if (report) kit.report(snapshot());
    const t0 = performance.now();
    const data = await kit.call(ctx.engine.trace<NormalScanline[]>('phong-normals', TRACE.name, CORE.params(state)));
    if (!data) return;
    rows = data;
    const rowNumbers = rows.map((r) => r.row);
    if (rowNumbers.length && !rowNumbers.includes(state.row)) {
      state.row = Math.min(Math.max(state.row, rowNumbers[0]), rowNumbers[rowNumbers.length - 1]);
      rowSlider?.set(state.row);
    }
    draw();
    lastMs = performance.now() - t0;
    const pixels = rows.reduce((a, r) => a + r.pixels.length, 0);
    kit.status(`${rows.length} scanlines, ${pixels} pixels traced · ${lastMs.toFixed(1)} ms`);
    kit.frame(lastMs, snapshot());
  }

  // Pointer: near a normal's tip drags it; elsewhere on the screen view picks the scanline.
  function toGrid(ev: PointerEvent) {
    const { cell, ox, oy } = fit({ width: screen.clientWidth, height: screen.clientHeight }, SCREEN.w, SCREEN.h, SCREEN.margin);
    const p = pointerLocal(screen, ev);
    return { x: (p.x - ox) / cell, y: (p.y - oy) / cell, cell };
  }
  let dragging: number | null = null;
  function setNormalFrom(k: number, x: number, y: number) {
    const [vx, vy] = SCREEN.vertices[k];
    const dx = (x - vx) / SCREEN.arrow, dy = (y - vy) / SCREEN.arrow;
    const s = Math.min(Math.hypot(dx, dy), Math.sin(rad(MAX_TILT)));
    const tilt = Math.round((Math.asin(s) * 180) / Math.PI);
    const az = Math.round((Math.atan2(dy, dx) * 180) / Math.PI);
    state.normals[k] = [tilt, s > 0 ? az : state.normals[k][1]];
    tiltSliders[k]?.set(tilt);
    void changed();
  }
  screen.addEventListener('pointerdown', (ev) => {
    const { x, y, cell } = toGrid(ev);
    const tips = SCREEN.vertices.map(([vx, vy], k) => {
      const n = normalOf(state.normals[k]);
      return Math.hypot(x - (vx + SCREEN.arrow * n[0]), y - (vy + SCREEN.arrow * n[1])) * cell;
    });
    const k = tips.indexOf(Math.min(...tips));
    if (tips[k] < 14) {
      dragging = k;
      return;
    }
    const row = Math.floor(y);
    if (row >= 0 && row < SCREEN.h && row !== state.row) {
      state.row = row;
      rowSlider?.set(row);
      hoverX = Math.floor(x);
      rowChanged();
    }
  });
  kit.onDestroy(
    onDrag(
      screen,
      (ev) => {
        if (dragging === null) return;
        const { x, y } = toGrid(ev);
        setNormalFrom(dragging, x, y);
      },
      () => (dragging = null),
    ),
  );
  // The keyboard's way to drag a normal's tip: 1, 2 or 3 picks the normal, ←/→ turn it about
  // the screen's normal by 5° (15° with shift), ↑/↓ tilt it by 1° (5°).
  let picked = 0;
  screen.addEventListener('keydown', (ev) => {
    if (ev.key >= '1' && ev.key <= '3' && !ev.altKey && !ev.ctrlKey && !ev.metaKey) picked = Number(ev.key) - 1;
  });
  kit.onDestroy(
    arrowKeys([screen], 'focus, pick a normal with 1, 2 or 3, then turn it with the arrow keys ← and → and tilt it with ↑ and ↓ (shift: larger steps)', (dx, dy, big) => {
      const [tilt, az] = state.normals[picked];
      const t = Math.min(MAX_TILT, Math.max(0, tilt - dy * (big ? 5 : 1)));
      state.normals[picked] = [t, ((az + dx * (big ? 15 : 5) + 540) % 360) - 180];
      tiltSliders[picked]?.set(t);
      void changed();
    }),
  );
  side.addEventListener('pointermove', (ev) => {
    const r = rows.find((s) => s.row === state.row);
    if (!r || r.pixels.length === 0) return;
    const nearest = pixelAt(r, pointerLocal(side, ev).x, side.clientWidth);
    if (nearest.x !== hoverX) {
      hoverX = nearest.x;
      draw();
    }
  });
  const resize = new ResizeObserver(() => rows.length && draw());
  resize.observe(screen);
  resize.observe(side);
  kit.onDestroy(() => resize.disconnect());

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    buildControls();
    void changed(false);
  });

  return {
    state: snapshot,
    destroy: () => kit.destroy(),
  };
};
