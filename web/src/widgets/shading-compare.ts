// shading-compare: one mesh shaded flat, Gouraud and Phong side by side under the same light,
// each with its difference against the exact-normal reference, its RMSE and its render time — all
// from one `shading-compare` request to the core. Below, each method's RMSE against milliseconds
// over the tessellation ladder (the core's shading experiments, timed in the worker), with the
// current tessellation ringed. Drag on any image to put the highlight under the pointer.

import { Dropped } from '../engine/client';
import type { Curve } from '../engine/protocol';
import type { RenderResult } from '../engine/client';
import { dragHighlight, lightForHighlight, type Vec3 } from '../ui/light-drag';
import { drawLogLogSeries, type Series } from '../ui/loglog';
import { select, slider } from '../ui/controls';
import {
  CAMERAS,
  RADIUS_FRACTION,
  TESSELLATION,
  putImage,
  sceneParams,
  type CompareStats,
  type Shading,
} from '../ui/polygon-scene';
import { errorShower, showProblems, showEngineCrashes } from '../ui/notices';
import { markFrame, type MountFn } from './widget';
import './shading-compare.css';
import { LinkState } from '../ui/link-state';

type MeshKind = 'sphere' | 'teapot';
const MESHES: MeshKind[] = ['sphere', 'teapot'];
const METHODS: Shading[] = ['flat', 'gouraud', 'phong', 'exact'];
/** The methods with an error curve (the reference has none). */
const MEASURED: Exclude<Shading, 'exact'>[] = ['flat', 'gouraud', 'phong'];
const LABEL: Record<Shading, string> = { flat: 'Flat', gouraud: 'Gouraud', phong: 'Phong', exact: 'Exact' };
const COLOUR: Record<Shading, string> = { flat: '#ef8354', gouraud: '#e0a526', phong: '#7bd88f', exact: '#9aa0ab' };

interface State {
  mesh: MeshKind;
  tessellation: number;
  methods: Shading[];
  light: Vec3;
}

const DEFAULTS: State = {
  mesh: 'sphere',
  tessellation: TESSELLATION.sphere.def,
  methods: ['flat', 'gouraud', 'phong'],
  light: [-0.4, -1.0, 1.2],
};
/** Side of each image at full resolution, and while dragging when a full frame is too slow. */
const FULL = 256;
const PREVIEW = 128;
/** A full frame slower than this (core time) makes dragging use the preview resolution. */
const BUDGET_MS = 25;
/** Scale of the difference images: a difference of 1/GAIN shows at full colour. */
const GAIN = 4;

export function sanitize(raw: unknown): { state: State; problems: string[] } {
  const s: State = { ...DEFAULTS, methods: [...DEFAULTS.methods], light: [...DEFAULTS.light] };
  const link = new LinkState(raw);
  link.oneOf('mesh', MESHES, (v) => {
    s.mesh = v;
    s.tessellation = TESSELLATION[v].def;
  });
  const t = TESSELLATION[s.mesh];
  link.integer('tessellation', t.min, t.max, (v) => (s.tessellation = v), `for the ${s.mesh}`);
  const isMethods = (m: unknown): m is Shading[] => Array.isArray(m) && m.length > 0 && m.every((x) => METHODS.includes(x as Shading));
  link.read('methods', isMethods, (m) => (s.methods = METHODS.filter((x) => m.includes(x))),
    `a non-empty list of ${METHODS.join(', ')}`);
  link.light('light', (v) => (s.light = v));
  return { state: s, problems: link.problems };
}

export const mount: MountFn = (root, ctx) => {
  const { state, problems } = sanitize(ctx.initialState);
  root.innerHTML = `<div class="sc">
    <div class="sc-grid" data-role="grid"></div>
    <div class="sc-legend">below: − exact normals, ×${GAIN} (<span class="sc-red">brighter</span> /
      <span class="sc-blue">darker</span>) · drag on an image to move the highlight</div>
    <div class="widget-status" data-role="status"></div>
    <div class="widget-error" data-role="error" role="alert" hidden></div>
    <div class="widget-notice" data-role="notice" hidden></div>
    <div class="sc-bottom">
      <div class="widget-controls" data-role="controls">
        <div class="sc-toggles" role="group" aria-label="methods shown" data-role="methods"></div>
      </div>
      <figure class="widget-plot">
        <canvas class="loglog sc-plot" data-role="plot"></canvas>
        <figcaption data-role="plot-caption">measuring RMSE against run time…</figcaption>
      </figure>
    </div></div>`;
  const q = <T extends HTMLElement>(role: string) => root.querySelector<T>(`[data-role=${role}]`)!;
  const grid = q('grid');
  const status = q('status');
  const errorBox = q('error');
  const notice = q('notice');
  const controls = q('controls');
  const toggles = q('methods');
  const plot = q<HTMLCanvasElement>('plot');
  const caption = q('plot-caption');
  let destroyed = false;

  const showError = errorShower(root, errorBox);
  showProblems(notice, problems);

  // One column per method shown: its image, its difference image and its numbers.
  let detachDrag = () => {};
  function buildColumns() {
    grid.style.setProperty('--cols', String(state.methods.length));
    grid.innerHTML = state.methods
      .map(
        (m) => `<figure class="sc-col" data-method="${m}">
        <figcaption class="sc-name" style="--c:${COLOUR[m]}">${LABEL[m]}</figcaption>
        <canvas data-role="image" data-method="${m}" width="${FULL}" height="${FULL}"
          aria-label="${LABEL[m]} shading; drag to move the highlight"></canvas>
        <canvas data-role="difference" data-method="${m}" width="${FULL}" height="${FULL}"
          aria-label="${LABEL[m]} minus the exact-normal reference"></canvas>
        <div class="sc-numbers"><span data-role="rmse" data-method="${m}">RMSE …</span>
          · <span data-role="ms" data-method="${m}">… ms</span></div></figure>`,
      )
      .join('');
    detachDrag();
    detachDrag = dragHighlight(
      [...grid.querySelectorAll<HTMLElement>('canvas')],
      () => RADIUS_FRACTION[state.mesh],
      (s, t) => {
        state.light = lightForHighlight(CAMERAS[state.mesh], s, t);
        dragging = true;
        changed();
      },
      () => {
        dragging = false;
        // The drag may have shown previews: finish with a full frame; then measure the curves.
        if (shownSide !== FULL) changed();
        else scheduleExperiment();
      },
    );
  }

  // Controls: the methods shown, the mesh and its tessellation.
  for (const m of METHODS) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'sc-toggle';
    b.dataset.param = 'method';
    b.dataset.method = m;
    b.textContent = LABEL[m];
    b.style.setProperty('--c', COLOUR[m]);
    b.addEventListener('click', () => {
      const on = state.methods.includes(m);
      if (on && state.methods.length === 1) return; // keep one
      state.methods = METHODS.filter((x) => (x === m ? !on : state.methods.includes(x)));
      syncToggles();
      buildColumns();
      changed();
    });
    toggles.append(b);
  }
  const syncToggles = () =>
    toggles.querySelectorAll<HTMLButtonElement>('button').forEach((b) => b.setAttribute('aria-pressed', String(state.methods.includes(b.dataset.method as Shading))));
  syncToggles();
  controls.append(
    select('mesh', 'mesh', MESHES.map((m) => ({ value: m, text: m === 'sphere' ? 'UV sphere' : 'Utah teapot' })), state.mesh, (v) => {
      state.mesh = v as MeshKind;
      state.tessellation = TESSELLATION[state.mesh].def;
      for (const k of MEASURED) delete curves[k];
      makeTessellation();
      changed();
    }),
  );
  let tessellationEl: HTMLElement | null = null;
  function makeTessellation() {
    const t = TESSELLATION[state.mesh];
    const s = slider(
      { key: 'tessellation', label: `tessellation <small>(${t.unit})</small>`, min: t.min, max: t.max, step: 1, value: state.tessellation, digits: 0 },
      (v) => {
        state.tessellation = v;
        changed();
      },
    );
    if (tessellationEl) tessellationEl.replaceWith(s.el);
    else controls.append(s.el);
    tessellationEl = s.el;
  }
  makeTessellation();

  const params = () => ({ scene: sceneParams(state.mesh, state.tessellation, state.light), methods: state.methods, gain: GAIN });

  // Frames: a newer answer always wins over an older one; while dragging, if a full frame has
  // proved too slow, previews at a quarter of the pixels, and the full frame when the drag ends.
  let dragging = false;
  let requested = 0;
  let shown = 0;
  let shownSide = 0;
  let fullCoreMs = 0;
  let shownFull = 0;
  async function frame(side: number) {
    const id = ++requested;
    const t0 = performance.now();
    let r: RenderResult;
    try {
      r = await ctx.engine.render('shading-compare', 'shading-compare', params(), side, side);
    } catch (e) {
      if (e instanceof Dropped || destroyed) return;
      showError(e instanceof Error ? e.message : String(e));
      root.dataset.ready = 'true';
      return;
    }
    if (destroyed || id < shown) return;
    shown = id;
    shownSide = side;
    // The first frame pays for the engine's warm-up; it does not say how fast frames are.
    if (side === FULL && shownFull++ > 0) fullCoreMs = r.coreMs;
    const st = r.stats as unknown as CompareStats;
    st.methods.forEach((m, k) => {
      const col = grid.querySelector<HTMLElement>(`.sc-col[data-method=${m.shading}]`);
      if (!col) return; // the methods changed since the request
      putImage(col.querySelector<HTMLCanvasElement>('[data-role=image]')!, r.images[2 * k]);
      putImage(col.querySelector<HTMLCanvasElement>('[data-role=difference]')!, r.images[2 * k + 1]);
      const rmse = col.querySelector<HTMLElement>('[data-role=rmse]')!;
      rmse.textContent = `RMSE ${m.rmse.toFixed(4)}`;
      rmse.dataset.value = String(m.rmse);
      const ms = col.querySelector<HTMLElement>('[data-role=ms]')!;
      ms.textContent = `${m.ms.toFixed(2)} ms`;
      ms.dataset.value = String(m.ms);
    });
    const ms = performance.now() - t0;
    status.textContent =
      `${st.triangles.toLocaleString('en')} triangles · ${side}² px${side === FULL ? '' : ' preview'} · ` +
      `exact ${st.reference_ms.toFixed(1)} ms · frame ${ms.toFixed(1)} ms (core ${r.coreMs.toFixed(1)})`;
    root.dataset.stats = JSON.stringify(st);
    root.dataset.side = String(side);
    markFrame(root, ms, snapshot());
    showError(null);
  }

  const snapshot = (): State => ({ ...state, methods: [...state.methods], light: [...state.light] });

  function changed() {
    ctx.onStateChange(snapshot());
    const preview = dragging && fullCoreMs > BUDGET_MS;
    void frame(preview ? PREVIEW : FULL);
    // Measuring occupies the engine for a while: not in the middle of a drag.
    if (dragging) window.clearTimeout(experimentTimer);
    else scheduleExperiment();
  }

  // The curves depend on the mesh, its tessellation (which joins the ladder) and the light:
  // re-measured once the user pauses, each method on its own channel.
  const curves: Partial<Record<Shading, Curve>> = {};
  let experimentTimer = 0;
  let measuring = 0;
  function redrawPlot() {
    const series: Series[] = MEASURED.filter((m) => curves[m]).map((m) => ({
      label: LABEL[m],
      colour: COLOUR[m],
      curve: curves[m]!,
      current: state.tessellation,
    }));
    if (series.length) drawLogLogSeries(plot, series, { milliseconds: true });
    const counts: Record<string, number> = {};
    const marked: string[] = [];
    for (const m of MEASURED) {
      const c = curves[m];
      if (!c) continue;
      counts[m] = c.points.filter((p) => p.seconds > 0 && p.error > 0 && Number.isFinite(p.error)).length;
      if (c.points.some((p) => p.setting === state.tessellation)) marked.push(m);
    }
    root.dataset.curves = JSON.stringify(counts);
    root.dataset.curveMarked = JSON.stringify(marked);
    const now = MEASURED.map((m) => {
      const p = curves[m]?.points.find((x) => x.setting === state.tessellation);
      return p ? `${LABEL[m]} ${p.error.toExponential(1)} in ${(p.seconds * 1e3).toFixed(2)} ms` : null;
    }).filter(Boolean);
    const c0 = curves.flat ?? curves.gouraud ?? curves.phong;
    caption.textContent = !c0
      ? 'measuring RMSE against run time…'
      : `RMSE against ms over the ${c0.knob.replace(/^tessellation \((.*)\)$/, '$1')} ladder, 64×64 px; ` +
        `ringed: now ${state.tessellation}${measuring ? ' · re-measuring…' : ''}`;
    caption.title = c0 ? `${c0.reference}. At ${state.tessellation}: ${now.join(', ')}` : '';
  }
  function scheduleExperiment() {
    redrawPlot();
    window.clearTimeout(experimentTimer);
    experimentTimer = window.setTimeout(() => {
      const mesh = state.mesh;
      const scene = sceneParams(state.mesh, state.tessellation, state.light);
      for (const m of MEASURED) {
        measuring++;
        ctx.engine
          .experiment(`shading-compare:${m}`, `shading-${m}-${mesh}`, scene)
          .then((c) => {
            if (!destroyed && mesh === state.mesh) curves[m] = c;
          })
          .catch((e) => {
            if (!(e instanceof Dropped) && !destroyed) caption.textContent = `curve unavailable: ${e instanceof Error ? e.message : e}`;
          })
          .finally(() => {
            measuring--;
            if (!destroyed) redrawPlot();
          });
      }
    }, MEASURED.some((m) => curves[m]) ? 600 : 50);
  }

  const unsubscribe = showEngineCrashes(ctx.engine, showError);
  const resize = new ResizeObserver(() => redrawPlot());
  resize.observe(plot);

  buildColumns();
  changed();
  return {
    state: snapshot,
    destroy() {
      destroyed = true;
      window.clearTimeout(experimentTimer);
      resize.disconnect();
      detachDrag();
      unsubscribe();
    },
  };
};
