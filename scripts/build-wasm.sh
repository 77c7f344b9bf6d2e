#!/usr/bin/env bash
# Builds the WASM package into web/pkg (wasm-pack, the pinned wasm-bindgen on PATH, no
# downloads), then shrinks it with npm binaryen's wasm-opt (never Debian's: it breaks the
# module). wasm-opt runs only when its input changed: its output is kept in
# target/wasm-opt-cache/ under the input's SHA-256, so a rebuild with nothing changed takes
# seconds. RATO_WASM_OPT=0 skips wasm-opt (faster local builds).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -d target/wasm32-unknown-unknown/wasm-release ]; then
  echo "build-wasm: first build: compiling the simulator, agent and renderer (wgpu) to WebAssembly;"
  echo "build-wasm: this takes about 10-15 min on 2 cores, later builds only recompile what changed"
fi
wasm-pack build crates/wasm --target web --mode no-install --no-opt --profile wasm-release \
  --out-dir ../../web/pkg --out-name rato_wasm --no-pack
wasm=web/pkg/rato_wasm_bg.wasm
if [ "${RATO_WASM_OPT:-1}" != "0" ]; then
  opt=node_modules/.bin/wasm-opt
  [ -x "$opt" ] || { echo "build-wasm: $opt missing (run npm ci)" >&2; exit 1; }
  flags=(-Os)
  cache=target/wasm-opt-cache
  key=$( { sha256sum "$wasm" | cut -d' ' -f1; echo "${flags[*]} $("$opt" --version)"; } | sha256sum | cut -d' ' -f1)
  before=$(stat -c %s "$wasm")
  if [ -f "$cache/$key.wasm" ]; then
    cp "$cache/$key.wasm" "$wasm"
    echo "build-wasm: wasm-opt skipped (input unchanged), $before -> $(stat -c %s "$wasm") bytes"
  else
    echo "build-wasm: wasm-opt ${flags[*]} (about 1-2 min)"
    "$opt" "${flags[@]}" "$wasm" -o "$wasm.opt"
    mv "$wasm.opt" "$wasm"
    mkdir -p "$cache"
    rm -f "$cache"/*.wasm # keep only the latest
    cp "$wasm" "$cache/$key.wasm"
    echo "build-wasm: wasm-opt ${flags[*]} $before -> $(stat -c %s "$wasm") bytes"
  fi
fi
