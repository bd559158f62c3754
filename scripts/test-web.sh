#!/usr/bin/env bash
# The browser build's test, for .ci/run or by hand: builds build-web/
# (scripts/build-web.sh, incremental), installs chromium if missing, serves
# the build on a free localhost port and runs tests/web/web_check.py in
# headless Chromium (WebGL2 on SwiftShader): the engine steps femxdem-tiny in
# WebAssembly, a real click selects a Gauss point, the screenshot shows the
# mesh and the VE's force chains; then the run folder bundled with the page
# is opened, its timeline dragged back and a point clicked at a past step,
# the mesh zoomed, a plot read, and Export PNG, Screenshot, Export CSV and
# Export frames clicked: each download (Chromium's download folder,
# build-web/test-web/downloads/) is checked.
# Exit status non-zero on any failure.
# Output (screenshot, Chromium's log): build-web/test-web/.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FEMXDEM_WEB_BUILD_DIR:-build-web}
t0=$(date +%s)
bash scripts/build-web.sh
if ! command -v chromium >/dev/null; then
  echo "test-web: installing chromium" >&2
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=300 install -y -qq \
    --no-install-recommends chromium
fi
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 scripts/web_server.py "$port" "$build" >"$build/http.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 50); do  # until the server answers
  python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/femxdem-explorer.html')" \
    2>/dev/null && break
  sleep 0.1
done
status=0
python3 tests/web/web_check.py "http://127.0.0.1:$port/femxdem-explorer.html?scene=femxdem-tiny&steps=3" \
  "$build/test-web" --bundled "http://127.0.0.1:$port/femxdem-explorer.html?open=/runs/femxdem-tiny&select=3:2" \
  --bundled-run "$build/runs/femxdem-tiny" \
  --bundled-sg "http://127.0.0.1:$port/femxdem-explorer.html?open=/runs/femxdem-tiny-sg&select=3:2" ||
  status=$?
echo "test-web: $([ $status -eq 0 ] && echo passed || echo FAILED) in $(( $(date +%s) - t0 )) s (build included)"
exit $status
