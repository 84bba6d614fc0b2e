// Shared by the bump, displacement and multitexturing widgets: a mapping scene drawn by the core
// on a canvas, the light moved by dragging (azimuth with x, elevation with y) or with the arrow
// keys, a click (a press without a drag) reported as a pixel for a probe, and a marker drawn
// where the probe looked. The scene itself — every pixel and every number — comes from the core.

import type { LightAngles, MappingScene, MappingStats } from '../engine/generated/core';
import { onDrag, pointerLocal, putImage } from '../ui/canvas';
import type { RenderResult } from '../engine/client';

export const SIDE = 384;
/** Degrees of light turn per CSS pixel dragged, and per arrow key (shift: three times more). */
const DEG_PER_PX = 0.6;
const DEG_PER_KEY = 5;

export function clampLight(l: LightAngles): LightAngles {
  const az = ((((l.azimuth_deg + 180) % 360) + 360) % 360) - 180;
  return { azimuth_deg: Number(az.toFixed(2)), elevation_deg: Number(Math.max(-90, Math.min(90, l.elevation_deg)).toFixed(2)) };
}

export interface SceneViewHooks {
  /** The light was moved (while dragging: many times). */
  onLight(l: LightAngles): void;
  /** A click at canvas pixel (x, y) of the `SIDE × SIDE` picture. */
  onClick?(x: number, y: number): void;
  light(): LightAngles;
}

/** Wires dragging, keys and clicks on `canvas`; returns the detacher. */
export function attachSceneView(canvas: HTMLCanvasElement, hooks: SceneViewHooks): () => void {
  let start: { x: number; y: number; light: LightAngles } | null = null;
  let moved = false;
  const detach = onDrag(
    canvas,
    (ev) => {
      const p = pointerLocal(canvas, ev);
      if (!start) {
        start = { ...p, light: hooks.light() };
        moved = false;
        return;
      }
      const dx = p.x - start.x, dy = p.y - start.y;
      if (!moved && Math.hypot(dx, dy) < 4) return;
      moved = true;
      hooks.onLight(clampLight({ azimuth_deg: start.light.azimuth_deg + dx * DEG_PER_PX, elevation_deg: start.light.elevation_deg - dy * DEG_PER_PX }));
    },
    () => {
      if (start && !moved && hooks.onClick) {
        const scale = canvas.width / (canvas.clientWidth || canvas.width);
        hooks.onClick(start.x * scale, start.y * scale);
      }
      start = null;
    },
  );
  const key = (ev: KeyboardEvent) => {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const turn: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    const t = turn[ev.key];
    if (!t) return;
    ev.preventDefault();
    ev.stopPropagation();
    const d = DEG_PER_KEY * (ev.shiftKey ? 3 : 1);
    const l = hooks.light();
    hooks.onLight(clampLight({ azimuth_deg: l.azimuth_deg + t[0] * d, elevation_deg: l.elevation_deg + t[1] * d }));
  };
  canvas.addEventListener('keydown', key);
  return () => {
    detach();
    canvas.removeEventListener('keydown', key);
  };
}

/** Puts the frame on the canvas and rings the probed pixel, if any. */
export function showFrame(canvas: HTMLCanvasElement, r: RenderResult, mark: [number, number] | null) {
  putImage(canvas, r.images[0]);
  if (!mark) return;
  const g = canvas.getContext('2d')!;
  g.strokeStyle = '#5ec8ff';
  g.lineWidth = 2;
  g.beginPath();
  g.arc(mark[0], mark[1], 7, 0, Math.PI * 2);
  g.stroke();
}

/** One status line from a mapping frame's stats: triangles, the detail's work, what was left out. */
export function workLine(r: RenderResult, ms: number): string {
  const s = r.stats as unknown as MappingStats;
  const w = s.work;
  const parts = [`${s.triangles.toLocaleString('en')} triangles`, `frame ${ms.toFixed(0)} ms`];
  const counts: [string, number][] = [
    ['bump lookups', w.bump_lookups],
    ['parallax lookups', w.parallax_lookups],
    ['relief marches', w.relief_marches],
    ['bump-shadow marches', w.shadow_marches],
    ['horizon-map lookups', w.horizon_lookups],
    ['texture samples', w.texture_samples],
    ['layer lookups', w.layer_lookups],
    ['environment lookups', w.environment_lookups],
  ];
  for (const [label, n] of counts) if (n > 0) parts.push(`${n.toLocaleString('en')} ${label}`);
  const skipped = s.skipped.map((k) => `${k.pass} skipped (${k.reason})`);
  return [...parts, ...skipped].join(' · ');
}

/** A deep copy of a scene with a change applied. */
export function edited(scene: MappingScene, change: (s: MappingScene) => void): MappingScene {
  const s = structuredClone(scene);
  change(s);
  return s;
}
