#!/usr/bin/env bash
# Guards the crate boundaries of the house style with `cargo tree` (normal and build
# dependencies, every target): a crate listed on the left must not reach those on the right.
set -euo pipefail
cd "$(dirname "$0")/.."
fail=0
check() {
  local crate=$1
  shift
  local deps
  deps=$(cargo tree -p "$crate" -e normal,build --target all --prefix none --format '{p}' | awk '{print $1}' | sort -u)
  for bad in "$@"; do
    if grep -qx "$bad" <<<"$deps"; then
      echo "boundary: $crate must not depend on $bad" >&2
      fail=1
    fi
  done
}
check rato-agent rato-sim rato-render rato-wasm rato-session wgpu
check rato-sim rato-agent rato-render rato-wasm rato-session wgpu
check rato-render rato-sim rato-agent rato-session rato-wasm
check rato-session rato-render rato-wasm wgpu
[ "$fail" = 0 ] && echo "boundaries: ok"
exit "$fail"
