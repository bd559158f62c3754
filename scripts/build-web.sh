#!/usr/bin/env bash
# The browser build of the explorer (docs/explorer.md, "In a browser"):
# installs what it needs (scripts/setup-web.sh: Debian's emscripten, the
# imgui sources), then configures and builds build-web/ with Emscripten:
#   build-web/femxdem-explorer.html, .js, .wasm
# Open it with scripts/serve-web.sh. FEMXDEM_WEB_BUILD_DIR picks the folder.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FEMXDEM_WEB_BUILD_DIR:-build-web}
t0=$(date +%s)
imgui=$(FEMXDEM_WEB_DEPS="$PWD/$build/deps" bash scripts/setup-web.sh | tail -1)
source scripts/web-env.sh "$build"
jobs=$(nproc 2>/dev/null || echo 2)
[ "$jobs" -gt 2 ] || jobs=2
emcmake cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFEMXDEM_IMGUI_SOURCE_DIR="$imgui" >/dev/null
cmake --build "$build" -j "$jobs"
for f in html js wasm; do
  [ -s "$build/femxdem-explorer.$f" ] || { echo "build-web: $build/femxdem-explorer.$f missing" >&2; exit 1; }
done
echo "build-web: $(du -k "$build/femxdem-explorer.wasm" | cut -f1) KiB wasm, $(du -k "$build/femxdem-explorer.js" | cut -f1) KiB js, $(( $(date +%s) - t0 )) s"
echo "build-web: open it with: bash scripts/serve-web.sh"
