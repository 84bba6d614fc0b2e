// npm run pdf: the lecture as a PDF, one page per slide, every widget as the picture it shows —
// the print view (`?print`) of the production build printed by Debian's chromium.
// Usage: node tests/pdf.mjs [out.pdf]. The Playwright suite prints through `writePdf` too.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

/** Waits for the print view open in `page` to be ready and prints it to `path` (or returns the
 * bytes when `path` is left out). */
export async function writePdf(page, path) {
  await page.waitForFunction(() => document.getElementById('app')?.dataset.printReady === 'true', null, { timeout: 600_000 });
  await page.emulateMedia({ media: 'print' });
  return page.pdf({ path, format: 'A4', landscape: true, printBackground: true, preferCSSPageSize: true });
}

/** The number of pages of a PDF file's bytes. */
export function pdfPages(bytes) {
  return (Buffer.from(bytes).toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
}

async function main() {
  const out = process.argv[2] ?? 'dist/illum-lecture.pdf';
  const port = 4175;
  const server = spawn(process.execPath, ['tests/serve.mjs', String(port), '/pdf/'], { stdio: ['ignore', 'pipe', 'inherit'] });
  await new Promise((resolve) => server.stdout.once('data', resolve));
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-background-networking'],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    await page.goto(`http://127.0.0.1:${port}/pdf/?print`);
    const bytes = await writePdf(page, out);
    const slides = await page.locator('.print-slide').count();
    console.log(`pdf: ${slides} slides, ${pdfPages(bytes)} pages → ${out}`);
  } finally {
    await browser.close();
    server.kill();
  }
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) await main();
