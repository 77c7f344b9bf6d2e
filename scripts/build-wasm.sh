#!/usr/bin/env bash
# Builds the WASM packages web/pkg/webgpu/rato_webgpu* and web/pkg/webgl/rato_webgl*: one build per browser
# backend (the page loads the one it can use; the WebGPU build has no wgpu-core, wgpu-hal or
# naga, so it is about half the size). wasm-pack with the pinned wasm-bindgen on PATH, no
# downloads; then each is shrunk with npm binaryen's wasm-opt (never Debian's: it breaks the
# module). wasm-opt runs only when its input changed: its output is kept in
# target/wasm-opt-cache/BACKEND/ under the input's SHA-256, so a rebuild with nothing changed
# takes seconds. RATO_WASM_OPT=0 skips wasm-opt (faster local builds); RATO_BACKENDS="webgpu"
# builds only the listed backends (local builds; the app needs both).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -d target/wasm32-unknown-unknown/wasm-release ]; then
  echo "build-wasm: first build: compiling the simulator, agent and renderer (wgpu) to WebAssembly;"
  echo "build-wasm: this takes about 10-15 min on 2 cores, later builds only recompile what changed"
fi
rm -f web/pkg/rato_wasm* # the single build of earlier versions
for backend in ${RATO_BACKENDS:-webgpu webgl}; do
  echo "build-wasm: the $backend build"
  wasm-pack build crates/wasm --target web --mode no-install --no-opt --profile wasm-release \
    --out-dir "../../web/pkg/$backend" --out-name "rato_$backend" --no-pack \
    -- --no-default-features --features "$backend"
  wasm="web/pkg/$backend/rato_${backend}_bg.wasm"
  if [ "${RATO_WASM_OPT:-1}" != "0" ]; then
    opt=node_modules/.bin/wasm-opt
    [ -x "$opt" ] || { echo "build-wasm: $opt missing (run npm ci)" >&2; exit 1; }
    flags=(-Oz)
    cache="target/wasm-opt-cache/$backend"
    key=$( { sha256sum "$wasm" | cut -d' ' -f1; echo "${flags[*]} $("$opt" --version)"; } | sha256sum | cut -d' ' -f1)
    before=$(stat -c %s "$wasm")
    if [ -f "$cache/$key.wasm" ]; then
      cp "$cache/$key.wasm" "$wasm"
      echo "build-wasm: $backend: wasm-opt skipped (input unchanged), $before -> $(stat -c %s "$wasm") bytes"
    else
      echo "build-wasm: $backend: wasm-opt ${flags[*]} (about 1-2 min)"
      "$opt" "${flags[@]}" "$wasm" -o "$wasm.opt"
      mv "$wasm.opt" "$wasm"
      mkdir -p "$cache"
      rm -f "$cache"/*.wasm # keep only the latest
      cp "$wasm" "$cache/$key.wasm"
      echo "build-wasm: $backend: wasm-opt ${flags[*]} $before -> $(stat -c %s "$wasm") bytes"
    fi
  fi
done
