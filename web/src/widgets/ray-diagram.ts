// ray-diagram: the diagrams of slides 42–48 traced by the core in a side view (the plane y = 0):
// a glass ball, an opaque ball and the floor, the eye, a light. Drag the eye, the point it
// aims at or the light; the core traces the ray tree from the eye and answers with, at every
// hit, the unit vectors N, V, L, H, R and T, the angles, the shadow feeler P + s·(L − P) with the
// ranges of s where it runs inside an object, and the local terms. Each slide opens on its own
// vectors; a table lists the numbers, every one of them the core's.

import type { Diagram, DiagramHit, DiagramSlide, RayNode } from '../engine/generated/core';
import { arrowKeys, logicalCanvas, pointerFraction } from '../ui/canvas';
import { select, slider } from '../ui/controls';
import { Kit } from '../ui/kit';
import { LinkState } from '../ui/link-state';
import type { MountFn } from '../ui/registry';
import { slideOf } from '../ui/radiosity-presets';
import './raytrace.css';

const CW = 480;
const CH = 360;
const RAY: Record<string, string> = { primary: '#e0a526', reflected: '#5ec8ff', transmitted: '#7ee08a' };
const SLIDES: Record<number, DiagramSlide> = { 42: 'diffuse', 43: 'shadow', 44: 'shading', 45: 'reflection', 46: 'reflection_ray', 47: 'transparency', 48: 'transparency_ray' };
const ALL: DiagramSlide[] = ['diffuse', 'shadow', 'shading', 'reflection', 'reflection_ray', 'transparency', 'transparency_ray'];
const TEXT: Record<DiagramSlide, string> = {
  diffuse: 'local shading I_d',
  shadow: 'shadow feeler',
  shading: 'N, L, V, H',
  reflection: 'reflection k_r·X_r',
  reflection_ray: 'reflection ray R',
  transparency: 'transparency k_t·X_t',
  transparency_ray: 'transparency ray T',
};
/** The vectors each diagram draws at a hit. */
const VECTORS: Record<DiagramSlide, ('n' | 'v' | 'l' | 'h' | 'r' | 't')[]> = {
  diffuse: ['n', 'l'],
  shadow: ['n', 'l'],
  shading: ['n', 'l', 'v', 'h'],
  reflection: ['n', 'v', 'r'],
  reflection_ray: ['n', 'v', 'r'],
  transparency: ['n', 'v', 't'],
  transparency_ray: ['n', 'v', 't'],
};
const COLOUR = { n: '#e6e8ee', v: '#e0a526', l: '#f3e38a', h: '#c49bff', r: '#5ec8ff', t: '#7ee08a' };

interface State {
  slide: DiagramSlide;
  eye: [number, number] | null;
  aim: [number, number] | null;
  light: [number, number] | null;
  eta: number;
}

const isPoint = (v: unknown): v is [number, number] | null =>
  v === null || (Array.isArray(v) && v.length === 2 && v.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= 10));

const deg = (v: number | null | undefined) => (v === null || v === undefined ? '—' : `${v.toFixed(1)}°`);
const num = (v: number) => v.toFixed(3);

export const mount: MountFn = (root, ctx) => {
  const kit = new Kit(
    root,
    ctx,
    `<div class="rd">
      <canvas class="rd-canvas" width="${CW}" height="${CH}" data-role="image" tabindex="0" aria-label="side view of the ray diagram: drag the eye (white), the aim point (orange ring) or the light (yellow)"></canvas>
      <div data-role="chrome"></div>
      <div class="widget-controls" data-role="controls"></div>
      <table class="rad-numbers" data-role="numbers"></table>
    </div>`,
  );
  const canvas = kit.q<HTMLCanvasElement>('image');
  const start: State = { slide: SLIDES[slideOf(root) ?? 42] ?? 'diffuse', eye: null, aim: null, light: null, eta: 1.5 };
  let state: State = structuredClone(start);
  let diagram: Diagram | null = null;
  const snapshot = () => structuredClone(state);

  let unproject = (fx: number, fy: number): number[] => [fx, fy];
  function draw(d: Diagram) {
    // Drawn in the canvas's logical CW × CH units, on a backing store as fine as the screen.
    const { g } = logicalCanvas(canvas, CW, CH);
    const [x0, z0, x1, z1] = d.bounds;
    const k = Math.min(CW / (x1 - x0), CH / (z1 - z0));
    const ox = (CW - k * (x1 - x0)) / 2, oz = (CH - k * (z1 - z0)) / 2;
    const px = (p: readonly number[]): [number, number] => [ox + (p[0] - x0) * k, CH - oz - (p[1] - z0) * k];
    unproject = (fx: number, fy: number) => [x0 + (fx * CW - ox) / k, z0 + (CH - oz - fy * CH) / k];
    g.fillStyle = '#0b0d12';
    g.fillRect(0, 0, CW, CH);
    const line = (a: readonly number[], b: readonly number[], colour: string, width: number, dash: number[] = []) => {
      const [ax, ay] = px(a), [bx, by] = px(b);
      g.strokeStyle = colour;
      g.lineWidth = width;
      g.setLineDash(dash);
      g.beginPath();
      g.moveTo(ax, ay);
      g.lineTo(bx, by);
      g.stroke();
      g.setLineDash([]);
    };
    const arrow = (from: readonly number[], v: readonly number[], colour: string, label: string) => {
      const to = [from[0] + v[0] * 1.4, from[1] + v[1] * 1.4];
      line(from, to, colour, 2.5);
      const [ax, ay] = px(from), [bx, by] = px(to);
      const a = Math.atan2(by - ay, bx - ax);
      g.fillStyle = colour;
      g.beginPath();
      g.moveTo(bx, by);
      g.lineTo(bx - 10 * Math.cos(a - 0.4), by - 10 * Math.sin(a - 0.4));
      g.lineTo(bx - 10 * Math.cos(a + 0.4), by - 10 * Math.sin(a + 0.4));
      g.fill();
      g.font = '15px system-ui, sans-serif';
      g.fillText(label, bx + 6 * Math.cos(a) - 5, by + 6 * Math.sin(a) + 5);
    };
    const disc = (c: readonly number[], r: number, fill: string | null, stroke: string | null, width = 1.5) => {
      const [cx, cy] = px(c);
      g.beginPath();
      g.arc(cx, cy, r, 0, 2 * Math.PI);
      if (fill) {
        g.fillStyle = fill;
        g.fill();
      }
      if (stroke) {
        g.strokeStyle = stroke;
        g.lineWidth = width;
        g.stroke();
      }
    };
    for (const sh of d.shapes) {
      if (sh.ends) line(sh.ends[0], sh.ends[1], '#9aa0ad', 3);
      else disc(sh.centre, sh.radius * k, sh.role === 'glass' ? 'rgba(126,224,138,0.18)' : 'rgba(224,90,79,0.3)', sh.role === 'glass' ? '#7ee08a' : '#e05a4f');
    }
    // The rays of the tree, from each origin to its hit (or out of the picture).
    const hitOf = new Map(d.hits.map((h) => [h.node, h]));
    const walk = (n: RayNode) => {
      const from = [n.origin[0], n.origin[2]];
      const h = hitOf.get(n.id);
      const to = h ? h.point : [from[0] + n.direction[0] * 30, from[1] + n.direction[2] * 30];
      line(from, to, RAY[n.kind], 2);
      n.children.forEach(walk);
    };
    walk(d.tree);
    const vectors = VECTORS[d.slide];
    d.hits.forEach((h: DiagramHit, i) => {
      if (vectors.includes('l')) {
        line(h.feeler[0], h.feeler[1], h.light_visible ? '#f3e38a' : '#e05a4f', 1.5, [7, 5]);
        for (const o of h.occluded) {
          const at = (t: number) => [h.feeler[0][0] + t * (h.feeler[1][0] - h.feeler[0][0]), h.feeler[0][1] + t * (h.feeler[1][1] - h.feeler[0][1])];
          line(at(o.s_in), at(o.s_out), '#e05a4f', 5);
        }
      }
      // The vectors at the first hits only, to keep the picture legible.
      if (i > 1) return;
      for (const key of vectors) {
        const v = h[key];
        if (v) arrow(h.point, v, COLOUR[key], key.toUpperCase());
      }
    });
    disc(d.eye, 7, '#e6e8ee', null);
    disc(d.aim, 6, null, '#e0a526', 2);
    disc(d.light, 8, '#f3e38a', null);
  }

  function table(d: Diagram) {
    const rows: [string, string][] = [];
    const h = d.hits[0];
    if (!h) rows.push(['first hit', 'none: the ray leaves the scene']);
    else {
      const mat = d.shapes[d.tree.hit?.object ?? 0]?.role ?? '';
      rows.push(['first hit', `${mat} at (${num(h.point[0])}, ${num(h.point[1])})`]);
      rows.push(['θ_i (N, V)', deg(h.theta_i)]);
      if (d.slide.startsWith('reflection')) rows.push(['θ of R (N, R)', deg(h.theta_reflect)]);
      if (d.slide.startsWith('transparency')) {
        rows.push(['η_i / η_r', h.eta ? `${h.eta[0]} / ${h.eta[1]}` : '— (opaque surface)']);
        rows.push(['θ_r (refraction)', h.total_internal_reflection ? 'none: total internal reflection' : deg(h.theta_t)]);
        if (h.critical !== null) rows.push(['critical angle', deg(h.critical)]);
      }
      rows.push(['light visible', h.light_visible ? 'yes: no object for 0 < s < 1' : `no: blocked for s in ${h.occluded.map((o) => `(${num(o.s_in)}, ${num(o.s_out)})`).join(', ')}`]);
      rows.push(['N·L, H·N', `${num(h.n_dot_l)}, ${num(h.h_dot_n)}`]);
      rows.push(['k_a I_a + k_d (N·L) + k_s (H·N)^n_s', `${num(h.ambient)} + ${num(h.diffuse)} + ${num(h.specular)} = ${num(h.ambient + h.diffuse + h.specular)}`]);
    }
    rows.push(['rays in the tree', String(count(d.tree))]);
    kit.q('numbers').innerHTML = rows.map(([a, b]) => `<tr><td>${a}</td><td>${b}</td></tr>`).join('');
  }
  const count = (n: RayNode): number => 1 + n.children.reduce((a, c) => a + count(c), 0);

  async function changed(report = true) {
    if (report) kit.report(snapshot());
    const t0 = performance.now();
    const d = await kit.call(ctx.engine.trace<Diagram>('ray-diagram', 'ray-diagram', state));
    if (!d) return;
    diagram = d;
    draw(d);
    table(d);
    const h = d.hits[0];
    root.dataset.diagram = JSON.stringify({
      slide: d.slide,
      hits: d.hits.length,
      first: h ? { diffuse: h.diffuse, n_dot_l: h.n_dot_l, theta_i: h.theta_i, theta_reflect: h.theta_reflect, theta_t: h.theta_t, eta: h.eta, tir: h.total_internal_reflection, visible: h.light_visible, n: h.n, v: h.v, r: h.r, t: h.t, l: h.l, h: h.h } : null,
    });
    kit.status(`${TEXT[d.slide]} · ${d.hits.length} hit${d.hits.length === 1 ? '' : 's'} · drag the eye, its aim or the light`);
    kit.frame(performance.now() - t0, snapshot());
  }

  function build() {
    const box = kit.q('controls');
    box.replaceChildren();
    box.append(select('slide', 'diagram', ALL.map((v) => ({ value: v, text: TEXT[v] })), state.slide, (v) => {
      state = { ...state, slide: v as DiagramSlide, eye: null, aim: null, light: null };
      build();
      void changed();
    }));
    if (state.slide.startsWith('transparency'))
      box.append(slider({ key: 'eta', label: 'η of the glass', min: 1, max: 3, step: 0.01, value: state.eta }, (v) => {
        state.eta = v;
        void changed();
      }).el);
  }

  // Dragging: the nearest handle within reach follows the pointer.
  let dragging: 'eye' | 'aim' | 'light' | null = null;
  const toPlane = (ev: PointerEvent): [number, number] | null => {
    if (!diagram) return null;
    const { fx, fy } = pointerFraction(canvas, ev);
    const [x, z] = unproject(fx, fy);
    const clamp = (v: number) => Math.max(-10, Math.min(10, v));
    return [clamp(x), clamp(z)];
  };
  canvas.addEventListener('pointerdown', (ev) => {
    const p = toPlane(ev);
    if (!p || !diagram) return;
    const d = diagram;
    const reach = 0.08 * (d.bounds[2] - d.bounds[0]);
    const near = (['light', 'eye', 'aim'] as const)
      .map((k) => ({ k, dist: Math.hypot(d[k][0] - p[0], d[k][1] - p[1]) }))
      .sort((a, b) => a.dist - b.dist)[0];
    if (near.dist > reach) return;
    dragging = near.k;
    canvas.setPointerCapture(ev.pointerId);
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (!dragging) return;
    const p = toPlane(ev);
    if (!p || !diagram) return;
    state = { ...state, eye: diagram.eye, aim: diagram.aim, light: diagram.light, [dragging]: p.map((v) => Number(v.toFixed(3))) as [number, number] };
    void changed();
  });
  const end = () => (dragging = null);
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  // The keyboard's way to drag: E, A or L picks the eye, the aim point or the light (the light
  // at first), and the arrow keys move it by 0.1 (0.5 with shift).
  type Handle = 'eye' | 'aim' | 'light';
  let keyed: Handle = 'light';
  const picks: Record<string, Handle> = { e: 'eye', a: 'aim', l: 'light' };
  canvas.addEventListener('keydown', (ev) => {
    const pick = picks[ev.key.toLowerCase()];
    if (!pick || ev.altKey || ev.ctrlKey || ev.metaKey) return;
    keyed = pick;
    ev.stopPropagation();
  });
  kit.onDestroy(
    arrowKeys([canvas], 'press E, A or L to pick one and move it with the arrow keys (shift: larger steps)', (dx, dy, big) => {
      if (!diagram) return;
      const step = big ? 0.5 : 0.1;
      const p = diagram[keyed];
      const clamp = (v: number) => Math.max(-10, Math.min(10, v));
      // Up on the screen is +z in the diagram's plane.
      const moved: [number, number] = [Number(clamp(p[0] + dx * step).toFixed(3)), Number(clamp(p[1] - dy * step).toFixed(3))];
      state = { ...state, eye: diagram.eye, aim: diagram.aim, light: diagram.light, [keyed]: moved };
      void changed();
    }),
  );

  void (async () => {
    const link = new LinkState(ctx.initialState, start as unknown as Record<string, unknown>);
    link.oneOf('slide', ALL, (v) => (state.slide = v));
    for (const k of ['eye', 'aim', 'light'] as const) link.read(k, isPoint, (v) => (state[k] = v), 'null or [x, z] within ±10');
    link.number('eta', 1, 3, (v) => (state.eta = v));
    kit.showProblems(link.problems);
    build();
    await changed(false);
  })();

  // A zoom or a move to another screen changes the canvas's device pixels: draw it again.
  const resize = new ResizeObserver(() => diagram && draw(diagram));
  resize.observe(canvas);
  kit.onDestroy(() => resize.disconnect());

  return { state: snapshot, destroy: () => kit.destroy() };
};
