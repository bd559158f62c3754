#!/usr/bin/env bash
# Serves the browser build (scripts/build-web.sh) on this machine only:
#   bash scripts/serve-web.sh [PORT]      (default 8000)
# then open http://localhost:PORT/femxdem-explorer.html in a browser with
# WebGL2 (e.g. ?scene=cgm2-teaching&select=1:1 for other start options,
# docs/explorer.md). The page is served cross-origin isolated (COOP/COEP
# headers, scripts/web_server.py): its engine thread needs SharedArrayBuffer.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FEMXDEM_WEB_BUILD_DIR:-build-web}
port=${1:-8000}
[ -s "$build/femxdem-explorer.wasm" ] || { echo "serve-web: no $build/femxdem-explorer.wasm: run bash scripts/build-web.sh" >&2; exit 1; }
echo "serve-web: http://localhost:$port/femxdem-explorer.html (Ctrl-C stops)"
exec python3 scripts/web_server.py "$port" "$build"
