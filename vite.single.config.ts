import { defineConfig, mergeConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import base from './vite.config';

// npm run build:single: the whole site in one file, dist-single/index.html — scripts, styles,
// fonts, slides, the worker and the wasm inlined — that works opened from file:// offline.
export default mergeConfig(
  base,
  defineConfig({
    publicDir: false,
    // A classic worker: a module worker from a blob is refused in a page opened from file://.
    worker: { format: 'iife' },
    plugins: [
      viteSingleFile({ removeViteModuleLoader: true }),
      {
        // The favicon too: exactly one file.
        name: 'inline-favicon',
        transformIndexHtml: (html: string) =>
          html.replace(
            './favicon.svg',
            `data:image/svg+xml;base64,${readFileSync(new URL('./web/public/favicon.svg', import.meta.url)).toString('base64')}`,
          ),
      },
    ],
    resolve: {
      alias: [{ find: /^\.\/spawn$/, replacement: fileURLToPath(new URL('./web/src/engine/spawn-single.ts', import.meta.url)) }],
    },
    build: {
      outDir: '../dist-single',
      emptyOutDir: true,
      assetsInlineLimit: Number.MAX_SAFE_INTEGER,
      cssCodeSplit: false,
    },
  }),
);
