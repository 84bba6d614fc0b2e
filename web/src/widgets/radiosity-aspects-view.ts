// radiosity-aspects' view: the layout, hierarchical radiosity's links drawn over its picture (the
// core's pixel coordinates), and the words around both pictures.

import type { LinksAnswer } from '../engine/generated/core';
import { hiDpi } from '../ui/canvas';

export const LAYOUT = (side: number) => `<div class="ra">
  <div class="rad-pair">
    <figure><div class="rad-overlay"><canvas class="ra-image" data-role="image" width="${side}" height="${side}"
        aria-label="hierarchical radiosity: its leaves and the links of one surface"></canvas>
      <canvas class="rad-lines" data-role="links" aria-hidden="true"></canvas></div>
      <figcaption data-role="links-caption">hierarchical radiosity</figcaption></figure>
    <figure><canvas class="ra-image" data-role="stochastic" width="${side}" height="${side}"
        aria-label="stochastic radiosity: the solution from random rays"></canvas>
      <figcaption data-role="stochastic-caption">stochastic radiosity</figcaption></figure>
  </div>
  <div class="rad-note" data-role="note"></div>
  <div data-role="chrome"></div>
  <div class="widget-controls" data-role="controls"></div>
  <figure class="widget-plot"><div data-role="plot"></div>
    <figcaption data-role="plot-caption">measuring the noise against rays…</figcaption></figure>
</div>`;

/** Link colours by the deeper node's level: whole patches blue, finer nodes warmer. */
const LEVEL = ['#5ec8ff', '#7bd88f', '#e0a526', '#ef8354', '#ff6b9d'];

/** Draws the links (pixels of a `side × side` picture) over `canvas`. */
export function drawLinks(canvas: HTMLCanvasElement, a: LinksAnswer, side: number) {
  const { g, width, height } = hiDpi(canvas, { width: side, height: side });
  const [sx, sy] = [width / side, height / side];
  const strongest = Math.max(1e-12, ...a.lines.map((l) => l.form_factor));
  g.lineWidth = 0.8;
  for (const l of a.lines) {
    g.strokeStyle = LEVEL[Math.min(l.level, LEVEL.length - 1)];
    g.globalAlpha = 0.25 + 0.75 * Math.sqrt(l.form_factor / strongest);
    g.beginPath();
    g.moveTo(l.from[0] * sx, l.from[1] * sy);
    g.lineTo(l.to[0] * sx, l.to[1] * sy);
    g.stroke();
  }
  g.globalAlpha = 1;
}

export function linksText(a: LinksAnswer, receiver: string): string {
  const who = receiver ? `the ${receiver}’s` : 'all';
  return (
    `${a.links.toLocaleString('en')} links between ${a.leaves.toLocaleString('en')} leaves instead of ${a.uniform_interactions.toLocaleString('en')} form factors ` +
    `of a uniform mesh of the same leaves; ${a.lines.length.toLocaleString('en')} of ${who} ${a.receiver_links.toLocaleString('en')} links drawn ` +
    `(colour: the finer node's level, blue = whole patches).`
  );
}
