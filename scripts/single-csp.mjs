// The single file's scripts are inline, so its Content-Security-Policy allows exactly those
// scripts by their SHA-256 hashes (still no 'unsafe-inline', no 'unsafe-eval'); the worker and
// the wasm come from blob: and data: URLs instead of the site.
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';

const file = process.argv[2];
let html = readFileSync(file, 'utf8');
const hashes = [...html.matchAll(/<script\b[^>]*>([\s\S]*?)<\/script>/g)]
  .map((m) => m[1])
  .filter((body) => body.length > 0)
  .map((body) => `'sha256-${createHash('sha256').update(body, 'utf8').digest('base64')}'`);
const policy = [
  "default-src 'none'",
  `script-src ${hashes.join(' ')} 'wasm-unsafe-eval'`,
  'worker-src blob:',
  'connect-src data:',
  'img-src data: blob:',
  'font-src data:',
  "style-src 'unsafe-inline'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');
const before = html;
html = html.replace(/<meta http-equiv="Content-Security-Policy" content="[^"]*" \/>/, `<meta http-equiv="Content-Security-Policy" content="${policy}" />`);
if (html === before) throw new Error('no Content-Security-Policy meta tag to rewrite');
if (!hashes.length) throw new Error('no inline script found');
writeFileSync(file, html);
console.log(`single-csp: ${hashes.length} script hash(es), ${(html.length / 1e6).toFixed(1)} MB`);
