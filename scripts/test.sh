#!/usr/bin/env bash
# The whole test suite (the README's test command, after scripts/setup.sh):
# the native suite through ctest (unit, CLI, GL pixel and desktop-GUI tests),
# then the browser build's end-to-end test (scripts/test-web.sh: builds
# build-web/ with Debian's emscripten, about 10 minutes the first time).
# FEMXDEM_SKIP_WEB=1 runs the native suite only.
set -euo pipefail
cd "$(dirname "$0")/.."
ctest --test-dir build --no-tests=error --output-on-failure -j 2
if [ "${FEMXDEM_SKIP_WEB:-0}" = 1 ]; then
  echo "test: browser test skipped (FEMXDEM_SKIP_WEB=1)"
else
  bash scripts/test-web.sh
fi
