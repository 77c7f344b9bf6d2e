#!/usr/bin/env bash
# Builds the WASM package and the Vite app into web/dist (type-checked).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build-wasm.sh
npx tsc -p web --noEmit
npx tsc -p tests --noEmit
npx vite build web --logLevel warn
node scripts/size.mjs
