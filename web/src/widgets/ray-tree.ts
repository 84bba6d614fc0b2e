// ray-tree: the ray-traced scene of ./raytrace; a click on a pixel (or the arrow keys on the
// focused image) asks the core for that pixel's ray tree as the tracer recorded it. Shown: the
// side view of the rays (the left picture of slide "Rays & Ray Tree"), the binary tree with the
// primary ray at its root, reflected children left and transmitted ones right (the right
// picture), and the steps of the basic algorithm for this pixel with the tracer's numbers.

import type { AlgorithmStep, RayNode, RayTreeAnswer, SideView } from '../engine/generated/core';
import type { MountFn } from '../ui/registry';
import { HEIGHT, mountTracer, params, WIDTH } from './raytrace';
import { TREE_PRESETS, type State } from './raytrace-presets';

const SVG = 'http://www.w3.org/2000/svg';
const KIND_COLOUR: Record<string, string> = { primary: '#e0a526', reflected: '#5ec8ff', transmitted: '#7ee08a' };
const KIND_LETTER: Record<string, string> = { primary: 'P', reflected: 'R', transmitted: 'T' };

function el<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number>, parent?: Element): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

const rgb = (c: number[]) => `(${c.map((v) => v.toFixed(3)).join(', ')})`;

/** The tree laid out by depth (rows) and in-order position (columns). */
function drawTree(svg: SVGSVGElement, root: RayNode) {
  svg.replaceChildren();
  const at = new Map<number, [number, number]>();
  let column = 0;
  let deepest = 0;
  const place = (n: RayNode) => {
    const refl = n.children.filter((c) => c.kind === 'reflected');
    const trans = n.children.filter((c) => c.kind === 'transmitted');
    refl.forEach(place);
    at.set(n.id, [column++, n.depth]);
    deepest = Math.max(deepest, n.depth);
    trans.forEach(place);
  };
  place(root);
  const w = Math.max(1, column) * 46;
  const h = (deepest + 1) * 52;
  svg.setAttribute('viewBox', `-23 -22 ${w} ${h}`);
  const xy = (id: number) => {
    const [c, d] = at.get(id)!;
    return [c * 46, d * 52];
  };
  const walk = (n: RayNode) => {
    const [x, y] = xy(n.id);
    for (const c of n.children) {
      const [cx, cy] = xy(c.id);
      el('line', { x1: x, y1: y, x2: cx, y2: cy, stroke: KIND_COLOUR[c.kind], 'stroke-width': 2 }, svg);
      walk(c);
    }
    const g = el('g', { 'data-node': n.id, 'data-kind': n.kind }, svg);
    el('circle', { cx: x, cy: y, r: 15, fill: n.hit ? '#1d2230' : '#000', stroke: KIND_COLOUR[n.kind], 'stroke-width': 2 }, g);
    const t = el('text', { x, y: y + 4, 'text-anchor': 'middle', 'font-size': 12, fill: '#e6e8ee' }, g);
    t.textContent = `${KIND_LETTER[n.kind]}${n.id}`;
    const title = el('title', {}, g);
    title.textContent = n.hit
      ? `${n.kind} ray ${n.id}, depth ${n.depth}: hits ${n.hit.material} (object ${n.hit.object}) at t = ${n.hit.t.toFixed(3)}; I_d = ${rgb(n.local)}, I = ${rgb(n.radiance)}`
      : `${n.kind} ray ${n.id}, depth ${n.depth}: leaves the scene (background ${rgb(n.radiance)})`;
    for (const s of n.stopped) {
      const label = el('text', { x, y: y + 27, 'text-anchor': 'middle', 'font-size': 8, fill: '#9aa0ad' }, svg);
      label.textContent = `${KIND_LETTER[s.kind]}: ${s.reason.split(' ').slice(0, 3).join(' ')}`;
    }
  };
  walk(root);
}

/** The side view: objects, lights, the tree's rays and its shadow feelers. */
function drawSide(svg: SVGSVGElement, v: SideView) {
  svg.replaceChildren();
  const [x0, y0, x1, y1] = v.bounds;
  const pad = 0.05 * Math.max(x1 - x0, y1 - y0);
  // y up in the view: flip it.
  svg.setAttribute('viewBox', `${x0 - pad} ${-y1 - pad} ${x1 - x0 + 2 * pad} ${y1 - y0 + 2 * pad}`);
  const s = (x1 - x0 + 2 * pad) / 300;
  const g = el('g', { transform: 'scale(1 -1)' }, svg);
  for (const sh of v.shapes) {
    if (sh.radius > 0) el('circle', { cx: sh.centre[0], cy: sh.centre[1], r: sh.radius, fill: 'rgba(150,160,180,0.18)', stroke: '#9aa0ad', 'stroke-width': s }, g);
    else if (sh.outline.length) el('polygon', { points: sh.outline.map((p) => p.join(',')).join(' '), fill: 'rgba(150,160,180,0.12)', stroke: '#9aa0ad', 'stroke-width': s }, g);
  }
  for (const f of v.feelers)
    el('line', { x1: f.from[0], y1: f.from[1], x2: f.to[0], y2: f.to[1], stroke: f.blocked ? '#e05a4f' : '#f3e38a', 'stroke-width': s, 'stroke-dasharray': `${4 * s} ${3 * s}`, 'data-feeler': f.blocked ? 'blocked' : 'free' }, g);
  for (const r of v.rays) el('line', { x1: r.from[0], y1: r.from[1], x2: r.to[0], y2: r.to[1], stroke: KIND_COLOUR[r.kind], 'stroke-width': 2 * s, 'data-ray': r.kind }, g);
  for (const l of v.lights) {
    if (l.at) el('circle', { cx: l.at[0], cy: l.at[1], r: 4 * s, fill: '#f3e38a' }, g);
    if (l.outline.length) el('polyline', { points: l.outline.map((p) => p.join(',')).join(' '), fill: 'none', stroke: '#f3e38a', 'stroke-width': 2 * s }, g);
  }
  el('circle', { cx: v.rays[0]?.from[0] ?? 0, cy: v.rays[0]?.from[1] ?? 0, r: 4 * s, fill: '#e6e8ee' }, g);
}

/** One step of the basic algorithm in the slide's words. */
function stepText(s: AlgorithmStep): string {
  switch (s.step) {
    case 'ray':
      return `1. trace ${s.kind} ray ${s.node} (depth ${s.depth}): ${s.hit ? 'closest intersection found' : 'hits nothing — background'}`;
    case 'feeler':
      return `2. shadow feeler of ray ${s.node} to light ${s.light}: ${s.blocked ? 'blocked — the light adds nothing' : `free — adds ${rgb(s.term)}`}, shading now ${rgb(s.shading)}`;
    case 'reflection':
      return `3. reflective (k_r = ${rgb(s.k_r)}): ${s.child !== null ? `secondary ray ${s.child}` : `not traced (${s.stopped})`}`;
    case 'transparency':
      return `4. transparent (k_t = ${rgb(s.k_t)}): ${s.child !== null ? `secondary ray ${s.child}${s.total_internal_reflection ? ' along the mirror direction (total internal reflection)' : ''}` : `not traced (${s.stopped})`}`;
    case 'sum':
      return `ray ${s.node}: I = I_d + k_r·X_r + k_t·X_t = ${rgb(s.radiance)} (I_d = ${rgb(s.local)})`;
  }
}

/** Every node of the tree, flat, for the tests and the state attributes. */
function flat(n: RayNode): { id: number; kind: string; depth: number; material: string | null; children: number[]; stopped: string[] }[] {
  return [
    { id: n.id, kind: n.kind, depth: n.depth, material: n.hit?.material ?? null, children: n.children.map((c) => c.id), stopped: n.stopped.map((s) => `${s.kind}: ${s.reason}`) },
    ...n.children.flatMap(flat),
  ];
}

export const mount: MountFn = (root, ctx) => {
  const extra = `<div class="rt-tree">
      <div class="rt-pair">
        <figure><svg data-role="side" class="rt-svg" role="img" aria-label="side view of the pixel's rays"></svg><figcaption>side view: rays (P primary, R reflected, T transmitted) and shadow feelers (red: blocked)</figcaption></figure>
        <figure><svg data-role="tree" class="rt-svg" role="img" aria-label="the binary ray tree of the pixel"></svg><figcaption data-role="tree-caption">the ray tree</figcaption></figure>
      </div>
      <ol class="rt-steps" data-role="steps" tabindex="0" aria-label="the basic algorithm's steps for this pixel"></ol>
    </div>
    <div class="rt-marker" data-role="marker"></div>`;
  let lastKey = '';
  const t = mountTracer(root, ctx, TREE_PRESETS, extra, {
    onFrame: () => void query(),
    onPick: () => void query(),
  });
  const { kit } = t;
  const sideSvg = kit.q('side') as unknown as SVGSVGElement;
  const treeSvg = kit.q('tree') as unknown as SVGSVGElement;
  const marker = kit.q('marker');
  marker.classList.add('rt-marker');
  t.canvas.parentElement!.append(marker);

  async function query() {
    const s: State = t.state();
    marker.style.left = `${((s.x + 0.5) / WIDTH) * 100}%`;
    marker.style.top = `${((s.y + 0.5) / HEIGHT) * 100}%`;
    const p = params(s);
    const key = JSON.stringify([p, s.x, s.y]);
    if (key === lastKey) return;
    const a = await kit.call(ctx.engine.trace<RayTreeAnswer>('ray-tree', 'ray-tree', { ...p, width: WIDTH, height: HEIGHT, x: s.x, y: s.y }));
    if (!a) return;
    lastKey = key;
    drawSide(sideSvg, a.side);
    drawTree(treeSvg, a.tree);
    const steps = kit.q('steps');
    // The lights each node needed no feeler for (step 2 skipped), after that node's ray.
    const byId = new Map<number, RayNode>();
    const index = (n: RayNode) => (byId.set(n.id, n), n.children.forEach(index));
    index(a.tree);
    let skippedFeelers = 0;
    steps.replaceChildren(
      ...a.steps.map((x) => {
        const li = document.createElement('li');
        li.dataset.step = x.step;
        li.textContent = stepText(x);
        const light = x.step === 'feeler' ? x.light : -1;
        const seen = byId.get(x.node)?.lights.find((l) => l.light === light);
        if (seen && seen.feelers === 0 && seen.note) {
          skippedFeelers++;
          li.dataset.skipped = 'true';
          li.textContent = `2. shadow feeler of ray ${x.node} to light ${light}: skipped, 0 cast — ${seen.note}`;
        }
        return li;
      }),
    );
    root.dataset.feelersSkipped = String(skippedFeelers);
    kit.q('tree-caption').textContent = `pixel (${a.pixel[0]}, ${a.pixel[1]}): ${a.nodes} rays, depth ${a.depth}, ${a.work.shadow} shadow feelers cast, ${skippedFeelers} skipped`;
    root.dataset.tree = JSON.stringify(flat(a.tree));
    root.dataset.pixel = JSON.stringify(a.pixel);
    root.dataset.treeWork = JSON.stringify(a.work);
    root.dataset.radiance = JSON.stringify(a.tree.radiance);
  }

  return t.instance;
};
