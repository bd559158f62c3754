#!/usr/bin/env bash
# The two screenshots of docs/explorer.md's instruments, made by driving the
# desktop explorer under its own Xvfb with real input (xdotool): the
# committed run docs/runs/cgm2 opened at 1920x1080, element 24, gp 1 (in the
# band) selected at its last step (replayed), the mesh zoomed ×1.95 about
# that point (three wheel notches) and the mouse over the global response
# plot (its read-out shown); then the same at --ui-scale 2 (a projector).
#   bash scripts/explorer-instruments-shots.sh [OUT_DIR]   (default docs/img)
# Writes OUT_DIR/explorer-instruments-1920.png and
# OUT_DIR/explorer-instruments-scale2.png, each reduced to a 256-colour
# palette (scripts/png_palette.py: about 200 KB instead of 600). About a
# minute each (the replay of the point to step 120).
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0" --inner "$@"
shift
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-docs/img}")
mkdir -p "$out"
exe=build/gui/explorer/femxdem-explorer
[ -x "$exe" ] || { echo "explorer-instruments-shots: $exe missing: run bash scripts/setup.sh first" >&2; exit 2; }
pid=
. tests/render/lib/gui_harness.sh
work=$(mktemp -d)
trap 'kill $pid 2>/dev/null || true; rm -rf "$work"' EXIT
shot() {  # shot FILE UI_SCALE
  log=$work/events-$2.log
  rm -f "$log"
  "$exe" --open docs/runs/cgm2 --select 24:1 --size 1920x1080 --ui-scale "$2" --event-log "$log" \
    --screenshot "$1" &
  pid=$!
  wait_for "$log" '^ve selected point 92 step 120: shown' 3000
  wait_for "$log" '^gp 92 at ' 300
  focus_explorer
  read -r x y < <(awk '$1 == "gp" && $2 == 92 {print $4, $5; exit}' "$log")
  point_at "$x" "$y"
  xdotool click 4
  xdotool click 4
  xdotool click 4
  wait_for "$log" '^macro zoom 1.953125 ' 100
  read -r x y w h < <(grep '^plot 0 axes at ' "$log" | tail -1 | awk '{print $5, $6, $8, $9}')
  point_at $((x + w * 2 / 5)) $((y + h / 3))
  wait_for "$log" '^hover plot 0 ' 100
  kill -TERM $pid
  wait $pid || true
  grep -q "^screenshot $1 ok" "$log" || { echo "explorer-instruments-shots: no $1"; exit 1; }
  # A 256-colour palette: the docs' PNGs stay small (scripts/png_palette.py).
  python3 scripts/png_palette.py "$1" "$work/small.png"
  mv "$work/small.png" "$1"
  echo "explorer-instruments-shots: $1 ($(wc -c <"$1") bytes)"
}
shot "$out/explorer-instruments-1920.png" 1
shot "$out/explorer-instruments-scale2.png" 2
