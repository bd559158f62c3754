#!/usr/bin/env bash
# The browser build of the explorer (docs/explorer.md, "In a browser"):
# installs what it needs (scripts/setup-web.sh: Debian's emscripten, the
# imgui sources), then configures and builds build-web/ with Emscripten:
#   build-web/femxdem-explorer.html, .js, .wasm, .worker.js
# Open it with scripts/serve-web.sh. FEMXDEM_WEB_BUILD_DIR picks the folder,
# FEMXDEM_WEB_THREADS=OFF builds it without the engine thread.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FEMXDEM_WEB_BUILD_DIR:-build-web}
t0=$(date +%s)
imgui=$(FEMXDEM_WEB_DEPS="$PWD/$build/deps" bash scripts/setup-web.sh | tail -1)
source scripts/web-env.sh "$build"
jobs=$(nproc 2>/dev/null || echo 2)
[ "$jobs" -gt 2 ] || jobs=2
# The run folders bundled with the page (/runs/femxdem-tiny, /runs/femxdem-tiny-sg):
# femxdem-tiny runs by the native build's femxdem (scripts/setup.sh builds it),
# again whenever that binary is newer than the folder; only what --open reads
# is kept (about 70 KB each).
native=${FEMXDEM_BIN:-build/headless/femxdem}
[ -x "$native" ] || { echo "build-web: $native missing (the bundled run is made with it): run bash scripts/setup.sh first" >&2; exit 2; }
runs="$PWD/$build/runs"
bundle() {  # FOLDER [--set KEY=V ...]: a femxdem-tiny run as /runs/FOLDER
  local dir=$runs/$1
  shift
  if [ ! -s "$dir/steps.bin" ] || [ "$native" -nt "$dir/steps.bin" ]; then
    rm -rf "$dir" "$build/runs-work"
    "$native" run femxdem-tiny "$@" --out "$build/runs-work" >/dev/null 2>&1 ||
      { echo "build-web: $native run femxdem-tiny $* failed" >&2; exit 1; }
    mkdir -p "$dir"
    for f in scene.json steps.bin ve_paths.bin ve_start.bin macro.csv; do cp "$build/runs-work/$f" "$dir/"; done
    rm -rf "$build/runs-work"
  fi
}
bundle femxdem-tiny
# ... and the same run regularised (the second gradient, docs/second-gradient.md):
# the browser opens a regularised run folder too (its double stress and
# gradient-gap fields, its VEs replayed).
bundle femxdem-tiny-sg --set macro.regularisation=second_gradient --set macro.second_gradient.modulus=1e3
# FEMXDEM_WEB_THREADS=OFF: the build without an engine thread (gui/web/CMakeLists.txt).
emcmake cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFEMXDEM_IMGUI_SOURCE_DIR="$imgui" \
  -DFEMXDEM_WEB_THREADS="${FEMXDEM_WEB_THREADS:-ON}" -DFEMXDEM_WEB_RUNS_DIR="$runs" >/dev/null
cmake --build "$build" -j "$jobs"
# worker.js: the engine thread's Web Worker (FEMXDEM_WEB_THREADS, on by default).
files=(html js wasm)
grep -q "^FEMXDEM_WEB_THREADS:BOOL=OFF" "$build/CMakeCache.txt" || files+=(worker.js)
for f in "${files[@]}"; do
  [ -s "$build/femxdem-explorer.$f" ] || { echo "build-web: $build/femxdem-explorer.$f missing" >&2; exit 1; }
done
echo "build-web: $(du -k "$build/femxdem-explorer.wasm" | cut -f1) KiB wasm, $(du -k "$build/femxdem-explorer.js" | cut -f1) KiB js, $(( $(date +%s) - t0 )) s"
echo "build-web: open it with: bash scripts/serve-web.sh"
