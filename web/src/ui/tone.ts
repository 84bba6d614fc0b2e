// Intensities above 1: how a widget shows them — the core's tone mapping, clamped (over-exposed
// pixels saturate) or Reinhard's c/(1 + c) (every intensity stays distinguishable) — and how many
// pixels clamping clips, as the core counted them.

import type { Tone } from '../engine/generated/core';
import { toggle } from './controls';

/** The tone switch: checked is Reinhard. */
export function toneToggle(tone: Tone, onChange: (t: Tone) => void) {
  return toggle('tone', 'show I &gt; 1 by c/(1 + c) instead of clamping', tone === 'reinhard', (on) => onChange(on ? 'reinhard' : 'clamp'));
}

/** The clipped-pixel note for a status line. */
export function clippedNote(tone: Tone, clipped: number): string {
  const n = clipped.toLocaleString('en');
  if (tone === 'reinhard') return `${n} px above 1, shown by c/(1 + c)`;
  return clipped ? `${n} px above 1 clipped to white` : 'no pixel above 1';
}
