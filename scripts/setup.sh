#!/usr/bin/env bash
# Everything `npm start` / `npm test` need on a fresh machine, each step skipped when already
# done: the wasm32 target, the pinned wasm-pack and wasm-bindgen-cli, and the npm packages.
# (Chromium for the Playwright tests is installed by .ci/run or by hand: apt-get install chromium.)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

WASM_PACK_VERSION=0.15.1
WASM_BINDGEN_VERSION=0.2.130 # must equal the wasm-bindgen pin in crates/wasm/Cargo.toml

if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  rustup target add wasm32-unknown-unknown
fi
if [ "$(wasm-pack --version 2>/dev/null)" != "wasm-pack $WASM_PACK_VERSION" ]; then
  echo "setup: installing wasm-pack $WASM_PACK_VERSION (cargo install, once; about 15 min on 2 cores)"
  cargo install --locked wasm-pack --version "$WASM_PACK_VERSION"
fi
if [ "$(wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
  # No --locked: the registry mirror lags behind the crate's lock file.
  echo "setup: installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (cargo install, once; about 15-20 min on 2 cores)"
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
fi
if [ ! -x node_modules/.bin/vite ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund
fi
