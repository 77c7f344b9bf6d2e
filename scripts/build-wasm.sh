#!/usr/bin/env bash
# Builds the WASM package into web/pkg (wasm-pack, the pinned wasm-bindgen on PATH, no
# downloads), then shrinks it with npm binaryen's wasm-opt (never Debian's: it breaks the
# module). RATO_WASM_OPT=0 skips wasm-opt (faster local builds).
set -euo pipefail
cd "$(dirname "$0")/.."
wasm-pack build crates/wasm --target web --mode no-install --no-opt --profile wasm-release \
  --out-dir ../../web/pkg --out-name rato_wasm --no-pack
wasm=web/pkg/rato_wasm_bg.wasm
if [ "${RATO_WASM_OPT:-1}" != "0" ]; then
  opt=node_modules/.bin/wasm-opt
  [ -x "$opt" ] || { echo "build-wasm: $opt missing (run npm ci)" >&2; exit 1; }
  before=$(stat -c %s "$wasm")
  "$opt" -Os "$wasm" -o "$wasm.opt"
  mv "$wasm.opt" "$wasm"
  echo "build-wasm: wasm-opt -Os $before -> $(stat -c %s "$wasm") bytes"
fi
