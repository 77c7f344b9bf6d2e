#!/usr/bin/env bash
# Lock-step over UDP equals in-process, in full: every PathFinder lab of
# mazes/manifests/ciberrato-data.json (needs ../shared/ciberrato-data) × every agent profile ×
# seeds 1–5, each run to its end through `serve --lockstep` + `connect` (the library, on
# loopback) and compared with the in-process session: statistics, simulator truth digest and
# the agent's final state. Release build; takes minutes. CI runs the capped variant
# (300 cycles per lab and profile) with the other tests.
set -euo pipefail
cd "$(dirname "$0")/.."
exec cargo test --release -p rato-net --test equivalence -- --ignored --nocapture "$@"
