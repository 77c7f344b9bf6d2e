#!/usr/bin/env bash
# `npm start`: set up what is missing, build the WASM package and serve the app on localhost.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build-wasm.sh
echo "RatoLab: http://127.0.0.1:5173/ (default maze)"
exec npx vite web --host 127.0.0.1 --port 5173 --strictPort
