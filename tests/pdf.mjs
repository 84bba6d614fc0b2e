// npm run pdf: the lecture as a PDF, one page per slide, every widget as the picture it shows —
// the print view (`?print`) of the production build printed by Debian's chromium.
// Usage: node tests/pdf.mjs [out.pdf]
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';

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
  await page.waitForFunction(() => document.getElementById('app')?.dataset.printReady === 'true', null, { timeout: 600_000 });
  await page.emulateMedia({ media: 'print' });
  await page.pdf({ path: out, format: 'A4', landscape: true, printBackground: true, preferCSSPageSize: true });
  const slides = await page.locator('.print-slide').count();
  console.log(`pdf: ${slides} slides → ${out}`);
} finally {
  await browser.close();
  server.kill();
}
