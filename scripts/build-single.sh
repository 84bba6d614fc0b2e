#!/usr/bin/env bash
# npm run build:single: one self-contained file, dist-single/index.html, for offline use.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build-wasm.sh
npx vite build --config vite.single.config.ts --logLevel warn
node scripts/single-csp.mjs dist-single/index.html
ls -l dist-single
