#!/usr/bin/env bash
# `npm test`: set up what is missing, run every Rust test, build the app, run Playwright
# (Debian Chromium, WebGL2 and WebGPU projects) against `vite preview`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if ! command -v "${CHROMIUM_PATH:-/usr/bin/chromium}" >/dev/null; then
  # Debian's Chromium (never `npx playwright install`); as root we can install it ourselves.
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y chromium mesa-vulkan-drivers
  else
    echo "npm test: Chromium missing; install it with: sudo apt-get install chromium (or set CHROMIUM_PATH)" >&2
    exit 1
  fi
fi
cargo test --workspace
# The parity test runs the native `digest` example: build it first, so the test times the run,
# not the compile.
cargo build -q -p rato-wasm --example digest
bash scripts/build-web.sh
npx playwright test
