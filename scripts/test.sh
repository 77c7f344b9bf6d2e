#!/usr/bin/env bash
# `npm test`: set up what is missing, run every Rust test, build the app, run Playwright
# (Debian Chromium, WebGL2 and WebGPU projects) against `vite preview`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
command -v "${CHROMIUM_PATH:-/usr/bin/chromium}" >/dev/null || {
  echo "npm test: Chromium missing; install it with: apt-get install chromium (or set CHROMIUM_PATH)" >&2
  exit 1
}
cargo test --workspace
bash scripts/build-web.sh
npx playwright test
