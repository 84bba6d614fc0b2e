#!/usr/bin/env bash
# Installs what Illum needs and is missing; a no-op run takes a few seconds.
#   scripts/setup.sh            node modules, the wasm target, wasm-bindgen-cli (pinned)
#   scripts/setup.sh --browser  the same, plus Debian's chromium for the Playwright suite
set -euo pipefail
cd "$(dirname "$0")/.."
say() { echo "setup: $*"; }

# Cargo's bin directory is where wasm-bindgen lands; make sure it is on PATH for this run.
export PATH="$HOME/.cargo/bin:$PATH"

# 1. node modules, when missing or older than the lock file.
if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing node modules"
  npm ci --no-audit --no-fund
fi

# 2. the wasm target.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

# 3. wasm-bindgen-cli at exactly the version wasm/Cargo.toml pins.
want=$(sed -n 's/^wasm-bindgen = "=\([0-9.]*\)".*/\1/p' wasm/Cargo.toml)
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [ "$have" != "$want" ]; then
  say "installing wasm-bindgen-cli $want (found '${have:-none}'; takes a minute or two)"
  # An unoptimised build: it installs in half the time (86 s against 178 s on two cores), and
  # writes the same bindings, byte for byte, in the same second.
  cargo install wasm-bindgen-cli --version "$want" --force --debug
fi

# 4. chromium, for the browser tests and the benchmark.
if [ "${1:-}" = "--browser" ] && [ ! -x /usr/bin/chromium ]; then
  say "installing Debian's chromium"
  sudo_=""
  [ "$(id -u)" = 0 ] || sudo_="sudo"
  $sudo_ apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_ apt-get install -y -qq chromium
fi
exit 0
