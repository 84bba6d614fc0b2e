// octree-view (slide 65): the octree the core builds over a scene of objects, shown level by
// level, and the leaves one ray visits front to back (the stepper replays them), with the objects
// tested in each and the hit that ends the walk. Drag the picture to turn it; the sliders aim
// the ray and shape the tree.

import * as catalog from '../engine/catalog';
import type { OctreeView, OctreeViewRequest } from '../engine/generated/core';
import { arrowKeys, onDrag, pointerLocal } from '../ui/canvas';
import { offered, slider, toggle } from '../ui/controls';
import { Kit } from '../ui/kit';
import { startFromLink, type CoreParams, type LinkState } from '../ui/link-state';
import type { MountFn } from '../ui/registry';
import { Stepper } from '../ui/stepper';
import { drawOctree } from './octree-view-draw';
import './octree-view.css';

const TRACE = catalog.trace('octree-view');
const BASE = catalog.defaults<OctreeViewRequest>(TRACE);
const OBJECTS = offered(TRACE, 'objects', { min: 10, max: 600 });
const LEAF = offered(TRACE, 'leaf', { min: 1, max: 16 });
const DEPTH = catalog.range(TRACE, 'depth');
const DEG = 180 / Math.PI;

interface State {
  objects: number;
  clustered: boolean;
  leaf: number;
  depth: number;
  direction: [number, number, number];
  level: number;
  step: number;
  yaw: number;
  pitch: number;
}

const DEFAULTS: State = {
  objects: BASE.objects,
  clustered: BASE.clustered,
  leaf: BASE.leaf,
  depth: BASE.depth,
  direction: BASE.direction,
  level: 2,
  step: 0,
  yaw: -0.5,
  pitch: 0.35,
};
const CORE: CoreParams<State> = {
  entry: TRACE.name,
  params: (s): OctreeViewRequest => ({ ...BASE, objects: s.objects, clustered: s.clustered, leaf: s.leaf, depth: s.depth, direction: s.direction }),
  fields: { objects: 'objects', clustered: 'clustered', leaf: 'leaf', depth: 'depth', direction: 'direction' },
};

function read(link: LinkState, s: State) {
  link.integer('objects', OBJECTS.min, OBJECTS.max, (v) => (s.objects = v));
  link.boolean('clustered', (v) => (s.clustered = v));
  link.integer('leaf', LEAF.min, LEAF.max, (v) => (s.leaf = v));
  link.raw('depth', (v) => (s.depth = v as number));
  link.raw('direction', (v) => (s.direction = v as State['direction']));
  link.integer('level', 0, DEPTH.max, (v) => (s.level = v));
  link.integer('step', 0, 10_000, (v) => (s.step = v));
  link.number('yaw', -Math.PI, Math.PI, (v) => (s.yaw = v));
  link.number('pitch', -1.5, 1.5, (v) => (s.pitch = v));
}

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="ov">
      <canvas class="ov-canvas" data-role="image" aria-label="the octree of the scene with the ray's leaves; drag to turn"></canvas>
      <div data-role="transport"></div>
      <div class="widget-controls" data-role="controls"></div>
      <div data-role="chrome"></div>
    </div>`,
  );
  const canvas = kit.q<HTMLCanvasElement>('image');
  let state = structuredClone(DEFAULTS);
  const copy = (): State => structuredClone(state);
  let view: OctreeView | null = null;
  let traceMs = 0;
  let levelSlider: ReturnType<typeof slider> | null = null;

  const stepper = new Stepper({
    onStep: (k) => {
      if (k !== state.step) {
        state.step = k;
        kit.report(copy());
      }
      draw();
    },
    label: (k) => {
      const x = view?.visits[k];
      return x ? `leaf ${k + 1} / ${view!.visits.length} · depth ${view!.nodes[x.node].depth} · ${x.tested.length} tested${x.found ? ' · hit' : ''}` : 'the ray misses the octree';
    },
    playMs: 500,
  });
  kit.onDestroy(() => stepper.destroy());
  kit.q('transport').replaceWith(stepper.el);

  function draw() {
    if (!view) return;
    const t0 = performance.now();
    const k = Math.min(state.step, view.visits.length - 1);
    drawOctree(canvas, view, state, Math.min(state.level, view.stats.depth), k);
    root.dataset.step = String(k);
    root.dataset.visits = String(view.visits.length);
    kit.frame(performance.now() - t0 + traceMs, state);
  }

  async function request(report = true) {
    if (report) kit.report(copy());
    const t0 = performance.now();
    const r = await kit.call(ctx.engine.trace<OctreeView>('octree-view', TRACE.name, CORE.params(state)));
    if (!r) return;
    view = r;
    traceMs = performance.now() - t0;
    const s = r.stats;
    kit.status(
      `${s.nodes.toLocaleString('en')} nodes, ${s.leaves.toLocaleString('en')} leaves, depth ${s.depth} · the ray visits ${r.visits.length} leaves ` +
        `and tests ${r.tests} of ${r.brute_tests} objects${r.hit ? ` · hit object ${r.hit.object} at t = ${r.hit.t.toFixed(3)}` : ' · no hit'}`,
    );
    root.dataset.tests = String(r.tests);
    root.dataset.hit = r.hit ? `${r.hit.object}:${r.hit.t}` : 'none';
    stepper.setCount(Math.max(1, r.visits.length), state.step);
  }

  function buildControls() {
    const c = kit.q('controls');
    const aim = () => ({ az: Math.atan2(state.direction[1], state.direction[0]) * DEG, el: Math.atan2(state.direction[2], Math.hypot(state.direction[0], state.direction[1])) * DEG });
    const setAim = (az: number, el: number) => {
      const [a, e] = [az / DEG, el / DEG];
      state.direction = [Math.cos(e) * Math.cos(a), Math.cos(e) * Math.sin(a), Math.sin(e)].map((x) => Math.round(x * 1e4) / 1e4) as State['direction'];
      void request();
    };
    const redo = (f: () => void) => {
      f();
      void request();
    };
    levelSlider = slider({ key: 'level', label: 'level shown', min: 0, max: state.depth, step: 1, value: state.level, digits: 0 }, (v) => {
      state.level = v;
      kit.report(copy());
      draw();
    });
    c.append(
      levelSlider.el,
      slider({ key: 'objects', label: 'objects', min: OBJECTS.min, max: OBJECTS.max, step: 10, value: state.objects, digits: 0 }, (v) => redo(() => (state.objects = v))).el,
      slider({ key: 'leaf', label: 'objects per leaf', min: LEAF.min, max: LEAF.max, step: 1, value: state.leaf, digits: 0 }, (v) => redo(() => (state.leaf = v))).el,
      slider({ key: 'depth', label: 'max depth', min: DEPTH.min, max: DEPTH.max, step: 1, value: state.depth, digits: 0 }, (v) => {
        state.depth = v;
        levelSlider?.el.querySelector('input')!.setAttribute('max', String(v));
        redo(() => (state.level = Math.min(state.level, v)));
      }).el,
      slider({ key: 'azimuth', label: 'ray azimuth °', min: -180, max: 180, step: 1, value: Math.round(aim().az), digits: 0 }, (v) => setAim(v, aim().el)).el,
      slider({ key: 'elevation', label: 'ray elevation °', min: -80, max: 80, step: 1, value: Math.round(aim().el), digits: 0 }, (v) => setAim(aim().az, v)).el,
      toggle('clustered', 'objects in clusters', state.clustered, (v) => redo(() => (state.clustered = v))).el,
    );
  }

  // Dragging turns the view (no request: the trace stays).
  let last: { x: number; y: number } | null = null;
  kit.onDestroy(
    onDrag(
      canvas,
      (ev) => {
        const p = pointerLocal(canvas, ev);
        if (last && ev.type !== 'pointerdown') {
          state.yaw = Math.max(-Math.PI, Math.min(Math.PI, state.yaw + (p.x - last.x) * 0.01));
          state.pitch = Math.max(-1.5, Math.min(1.5, state.pitch + (p.y - last.y) * 0.01));
          draw();
        }
        last = p;
      },
      () => {
        last = null;
        kit.report(copy());
      },
    ),
  );
  // The keyboard turns the view 0.1 rad (0.3 with shift) per arrow key, as a drag to the same side.
  kit.onDestroy(
    arrowKeys([canvas], 'focus and turn the view with the arrow keys (shift: larger steps)', (dx, dy, big) => {
      const d = big ? 0.3 : 0.1;
      state.yaw = Math.max(-Math.PI, Math.min(Math.PI, state.yaw + dx * d));
      state.pitch = Math.max(-1.5, Math.min(1.5, state.pitch + dy * d));
      draw();
      kit.report(copy());
    }),
  );
  const resize = new ResizeObserver(() => draw());
  resize.observe(canvas);
  kit.onDestroy(() => resize.disconnect());

  startFromLink(kit, DEFAULTS, read, CORE, (restored) => {
    state = restored;
    buildControls();
    void request(false);
  });

  return { state: copy, destroy: () => kit.destroy() };
};
