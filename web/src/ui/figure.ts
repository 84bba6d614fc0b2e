// Figures drawn by the core (tiny-skia draws no text): the image, then its labels written where
// the core placed them, in the colours it chose.

import type { Label } from '../engine/generated/core';
import type { Image } from '../engine/protocol';
import { putImage } from './canvas';

/** Puts `img` on `canvas` and writes `labels` over it (centred on their positions). */
export function putFigure(canvas: HTMLCanvasElement, img: Image, labels: Label[]) {
  putImage(canvas, img);
  const g = canvas.getContext('2d')!;
  g.font = `${Math.max(11, Math.round(img.height / 17))}px system-ui, sans-serif`;
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  for (const l of labels) {
    g.fillStyle = l.colour;
    g.fillText(l.text, l.x, l.y);
  }
}
