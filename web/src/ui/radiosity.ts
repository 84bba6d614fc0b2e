// What the radiosity widgets share: the core's radiosity scene with its defaults, the solve run
// step by step in one worker (its session keeps the form factors, the solution and the steps,
// so the picture is rendered there too and a camera move never solves again), and dragging the
// camera's orbit. Nothing here computes lecture maths: the pointer only names angles.

import * as catalog from '../engine/catalog';
import type { Orbit, RadiosityProblem, RadiosityView, SolveProgress, SolveSummary } from '../engine/generated/core';
import type { RenderResult } from '../engine/client';
import { arrowKeys, onDrag, pointerLocal } from './canvas';
import type { Kit } from './kit';

export const SCENE = catalog.scene('radiosity-scene');
export const VIEW_DEFAULTS = catalog.defaults<RadiosityView>(SCENE);
export const PROBLEM_DEFAULTS = VIEW_DEFAULTS.solve;
/** The worker whose session holds the radiosity work of these widgets. */
export const AFFINITY = 'radiosity';

export const SOLVER_TEXT: Record<string, string> = {
  direct: 'Gaussian elimination',
  jacobi: 'Jacobi',
  'gauss-seidel': 'Gauss–Seidel (gathering)',
  progressive: 'progressive refinement (shooting)',
  hierarchical: 'hierarchical',
  stochastic: 'stochastic (rays)',
};

export const ms = (s: number) => (s * 1e3 < 10 ? (s * 1e3).toFixed(2) : (s * 1e3).toFixed(0));

/** A solve in words: elements, iterations, residual, times. */
export function summaryText(s: SolveSummary): string {
  const ff = s.form_factors
    ? `form factors (${s.form_factors}) ${ms(s.form_factor_seconds)} ms${s.form_factors_reused ? ' (reused)' : ''} · `
    : '';
  const conv = s.converged ? `residual ${s.residual.toExponential(1)}` : `not converged: ${s.message ?? ''}`;
  return `${s.elements.toLocaleString('en')} elements · ${ff}${SOLVER_TEXT[s.solver] ?? s.solver} ${s.iterations} iterations ${ms(s.solve_seconds)} ms · ${conv}`;
}

/** Advances the solve of `problem` in the radiosity worker until it is done, showing its
 * progress; the summary, or null when a newer solve replaced it (or it failed: then the kit
 * shows the error). */
export async function solve(kit: Kit, channel: string, problem: RadiosityProblem): Promise<SolveSummary | null> {
  const p = await kit.call(
    kit.ctx.engine.stepped<SolveProgress>(channel, 'radiosity-solve', { solve: problem, budget_ms: 40 }, AFFINITY, (s) => {
      kit.progress(s.finished ? 1 : s.done, s.finished ? 1 : s.total, channel);
      if (!s.finished) kit.status(`${s.phase}: ${s.done.toLocaleString('en')} of ${s.total.toLocaleString('en')}…`);
    }),
  );
  return p?.summary ?? null;
}

/** Renders `view` of the radiosity scene in the radiosity worker (where its solve is kept). */
export function render(kit: Kit, channel: string, view: RadiosityView, side: number): Promise<RenderResult | null> {
  return kit.call(kit.ctx.engine.render(channel, SCENE.name, view, side, side, { affinity: AFFINITY }));
}

/** Dragging on `el`, or its arrow keys, turn the camera's orbit: `onOrbit` gets every new orbit (`held` while the
 * pointer is down), within the ranges the core accepts. Returns the detacher. */
export function dragOrbit(el: HTMLElement, orbit: () => Orbit, onOrbit: (o: Orbit, held: boolean) => void, onEnd: () => void = () => {}): () => void {
  const yaw = catalog.range(SCENE, 'view.yaw');
  const pitch = catalog.range(SCENE, 'view.pitch');
  let last: { x: number; y: number } | null = null;
  const clamp = (v: number, r: { min: number; max: number }) => Math.min(r.max, Math.max(r.min, v));
  const drag = onDrag(
    el,
    (ev) => {
      const at = pointerLocal(el, ev);
      if (ev.type === 'pointerdown' || !last) {
        last = at;
        return;
      }
      const o = orbit();
      // Degrees per CSS pixel of the picture: half a turn across a 360-pixel picture.
      const next = { ...o, yaw: clamp(o.yaw - (at.x - last.x) * 0.5, yaw), pitch: clamp(o.pitch + (at.y - last.y) * 0.5, pitch) };
      last = at;
      if (next.yaw !== o.yaw || next.pitch !== o.pitch) onOrbit(next, true);
    },
    () => {
      last = null;
      onEnd();
    },
  );
  // The keyboard turns the orbit 5° (15° with shift) per arrow key, as a drag to the same side.
  const keys = arrowKeys([el], 'focus and turn the view with the arrow keys (shift: larger steps)', (dx, dy, big) => {
    const o = orbit(), d = big ? 15 : 5;
    const next = { ...o, yaw: clamp(o.yaw - dx * d, yaw), pitch: clamp(o.pitch + dy * d, pitch) };
    if (next.yaw !== o.yaw || next.pitch !== o.pitch) onOrbit(next, false);
    onEnd();
  });
  return () => {
    drag();
    keys();
  };
}

/** A small labelled button for a control row (`data-param` names it for tests). */
export function button(param: string, text: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'rad-button';
  b.dataset.param = param;
  b.textContent = text;
  b.addEventListener('click', onClick);
  return b;
}
