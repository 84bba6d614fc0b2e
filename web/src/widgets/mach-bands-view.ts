// mach-bands' view: the image with the scanline and the slope jumps of its profile marked, and,
// aligned with the image's columns, the profile's intensity and derivative as plot series.

import type { Profile } from '../engine/generated/core';
import type { Image } from '../engine/protocol';
import { putImage } from '../ui/canvas';
import type { PlotOptions, Rule, Series } from '../ui/plot';

const GOURAUD = '#e0a526';
const PHONG = '#5ec8ff';
const KINK = '#ff5fa2';

export function layout(width: number, height: number): string {
  return `<div class="widget-mach">
    <div class="mb-figure">
      <canvas class="mb-image" width="${width}" height="${height}" data-role="image" tabindex="0"
        aria-label="Gouraud-shaded mesh; drag up or down to move the scanline; when focused, ↑ ↓ move it"></canvas>
      <div class="mb-plot" data-role="plot" aria-label="intensity along the scanline"></div>
      <div class="mb-plot" data-role="plot-derivative" aria-label="the derivative of the intensity along the scanline"></div>
      <div class="mb-legend"><span class="mb-key mb-kink">slope jump (polygon edge)</span></div>
      <div data-role="chrome"></div>
    </div>
    <div class="widget-controls mb-controls" data-role="controls"></div>
  </div>`;
}

/** The two plots' options: both span the image's columns, so they line up with it. */
export function plotOptions(width: number, derivativeRange: () => number): [PlotOptions, PlotOptions] {
  const x = { label: 'x (pixels)', range: [0, width] as [number, number] };
  return [
    { x, y: { label: 'I(x)' }, height: 124 },
    { x, y: { label: 'dI/dx', range: () => [-derivativeRange(), derivativeRange()] }, height: 110 },
  ];
}

/** The image with the scanline at `row` across it and a mark over each of `kinks`. */
export function drawImage(canvas: HTMLCanvasElement, image: Image | null, row: number, kinks: Profile['kinks']) {
  const g = canvas.getContext('2d')!;
  if (image) putImage(canvas, image);
  else {
    g.fillStyle = '#000';
    g.fillRect(0, 0, canvas.width, canvas.height);
  }
  const y = row + 0.5;
  g.strokeStyle = 'rgba(94, 200, 255, 0.9)';
  g.lineWidth = 1;
  g.beginPath();
  g.moveTo(0, y);
  g.lineTo(canvas.width, y);
  g.stroke();
  g.fillStyle = KINK;
  for (const k of kinks) {
    g.beginPath();
    g.moveTo(k.x, y - 2);
    g.lineTo(k.x - 3.5, y - 8);
    g.lineTo(k.x + 3.5, y - 8);
    g.closePath();
    g.fill();
  }
}

/** The profiles (Phong first, so that the Gouraud curves are drawn over it) as the intensity
 * series (at the column centres) and the derivative series (a step per column), and the slope
 * jumps of the Gouraud profile as rules. */
export function profileSeries(gouraud: Profile, phong: Profile | null): { intensity: Series[]; derivative: Series[]; rules: Rule[] } {
  const profiles: [string, string, Profile][] = phong ? [['Phong', PHONG, phong], ['Gouraud', GOURAUD, gouraud]] : [['Gouraud', GOURAUD, gouraud]];
  const columns = gouraud.intensity.map((_, x) => x);
  const series = (values: (p: Profile) => (number | null)[], at: number, stepped: boolean): Series[] =>
    profiles.map(([label, colour, p]) => ({ label, colour, x: columns.map((x) => x + at), y: values(p), stepped, points: false, gaps: true }));
  return {
    intensity: series((p) => p.intensity, 0.5, false),
    derivative: series((p) => p.derivative, 0, true),
    rules: gouraud.kinks.map((k) => ({ x: k.x, colour: 'rgba(255, 95, 162, 0.6)' })),
  };
}

/** The derivative's scale follows the bulk of the pixels, not the few steep ones at the silhouette,
 * which would flatten the staircase that matters; values beyond are clipped. */
export function derivativeScale(profiles: Profile[]): number {
  const slopes = profiles.flatMap((p) => p.derivative.filter((v): v is number => v !== null).map(Math.abs)).sort((a, b) => a - b);
  return 1.6 * Math.max(1e-3, slopes[Math.floor(slopes.length * 0.85)] ?? 0);
}
