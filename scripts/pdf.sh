#!/usr/bin/env bash
# npm run pdf: dist/illum-lecture.pdf, one page per slide with every widget's picture.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --browser
bash scripts/build-wasm.sh
npx vite build --logLevel warn
node tests/pdf.mjs dist/illum-lecture.pdf
