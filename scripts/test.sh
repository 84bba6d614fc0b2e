#!/usr/bin/env bash
# npm test: every check CI runs, in order of cost.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each step prints how long the one before it took, so a slow CI run shows where its time went.
last=0
step() { echo "   ($((SECONDS - last)) s)"; last=$SECONDS; echo; echo "== $*"; }

# The installs (node modules, the wasm target, wasm-bindgen-cli, chromium) run beside the slide
# check and the cargo steps, which need none of them: on a fresh machine most of their minutes
# are downloads and unpacking. The wasm build waits for them.
setup_log=$(mktemp)
bash scripts/setup.sh --browser > "$setup_log" 2>&1 &
setup=$!
trap 'kill $setup 2>/dev/null || true; rm -f "$setup_log"' EXIT

step "slides"
python3 scripts/slides_check.py

step "cargo fmt --check"
(cd wasm && cargo fmt --all -- --check)
step "cargo clippy"
(cd wasm && cargo clippy --workspace --all-targets -- -D warnings)
step "cargo test"
(cd wasm && cargo test --workspace)

step "setup (begun beside the cargo steps)"
status=0
wait $setup || status=$?
cat "$setup_log"
[ $status = 0 ] || { echo "setup failed ($status)"; exit $status; }

step "wasm build"
bash scripts/build-wasm.sh
step "tsc --noEmit"
npx tsc --noEmit -p .
step "vite build"
npx vite build --logLevel warn
step "single-file build"
npx vite build --config vite.single.config.ts --logLevel warn
node scripts/single-csp.mjs dist-single/index.html
step "playwright"
npx playwright test
step "done, $SECONDS s in all"
