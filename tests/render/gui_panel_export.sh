#!/usr/bin/env bash
# Issue 35 item 4, instruments: export of a panel at a chosen size.
# femxdem-tiny run headless and opened with element 3, gp 1 selected (its
# last step, 3); Home, → show step 1. A real click in the W field, typed
# 640, Tab, and in H, typed 480, Return; then a real click on Export PNG:
# the macro view is drawn again off-screen at 640x480 and written as
# explorer-step00001-macro-640x480.png (named by the step shown), which
# must be the frame `femxdem render RUN --step 1 --frame-views macro
# --frame-size 640x480 --frame-gauss 3:1` draws headless (the same
# tolerance as the reference tests): the same renderer, not the screen
# scaled. A second click writes -2.png and keeps the first; the VE view,
# chosen in the list, exported at that size is the headless --frame-views
# ve frame; a width of 5 is refused, naming W and the range.
#   gui_panel_export.sh EXPLORER FEMXDEM COMPARE WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
femxdem=$2
compare=$3
rm -rf "$4"
gui_work "$1" "$4"
tiny_run_folder "$femxdem"
mkdir -p "$work/shots"
cd "$work/shots"

open_tiny_run 3:1
wait_for "$log" '^export panel combo at ' 100
focus_explorer
key Home
wait_for "$log" '^timeline step 0 ' 100
key Right
wait_for "$log" '^timeline step 1 ' 100
read -r wx wy hx hy < <(widgets | awk '{print $9, $10, $13, $14}')
type_into "$wx" "$wy" 640 Return
type_into "$hx" "$hy" 480 Return
wait_for "$log" '^export panel combo at .* size 640 480$' 100 || { echo "W x H not 640 x 480"; widgets; exit 1; }
first=$(export_png macro)
second=$(export_png macro)
echo "$first"
echo "$second"
[ "$first" = "export panel macro explorer-step00001-macro-640x480.png 640x480 ok" ] || { echo "first: $first"; exit 1; }
[ "$second" = "export panel macro explorer-step00001-macro-640x480-2.png 640x480 ok" ] || { echo "second: $second"; exit 1; }
cmp -s explorer-step00001-macro-640x480.png explorer-step00001-macro-640x480-2.png ||
  { echo "the two exports of one state differ"; exit 1; }

# The VE view chosen in the list: exported at the same size, drawn off-screen.
choose_export_panel ve
export_png ve
grep -q '^export panel ve explorer-step00001-ve-640x480.png 640x480 ok$' "$log" || { echo "no VE export"; exit 1; }

# Out of range: refused, the field and its range named.
read -r wx wy < <(widgets | awk '{print $9, $10}')
type_into "$wx" "$wy" 5 Return
wait_for "$log" '^export panel combo at .* size 5 480$' 100
read -r bx by < <(widgets | awk '{print $17, $18}')
point_at "$bx" "$by"
xdotool click 1
wait_for "$log" '^export panel refused: Export panel: W 5 x H 480: each must be in \[16, 8192\] px$' 100
kill -TERM $pid
wait $pid 2>/dev/null || true
trap - EXIT

"$femxdem" render "$work/run" --step 1 --frame-views macro --frame-size 640x480 --frame-gauss 3:1 \
  --out "$work/headless" >"$work/headless.log" 2>&1 || { cat "$work/headless.log"; exit 1; }
"$compare" "$work/headless/frames/render_step000001.png" explorer-step00001-macro-640x480.png 8 0.005 \
  "$work/diff.png"
"$femxdem" render "$work/run" --step 1 --frame-views ve --frame-size 640x480 --frame-gauss 3:1 \
  --out "$work/headless-ve" >"$work/headless-ve.log" 2>&1 || { cat "$work/headless-ve.log"; exit 1; }
"$compare" "$work/headless-ve/frames/render_step000001.png" explorer-step00001-ve-640x480.png 8 0.005 \
  "$work/diff-ve.png"
echo "the macro and VE views exported at 640x480 are the headless frames of that size"
