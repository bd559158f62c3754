#!/usr/bin/env bash
# `femxdem-explorer --open DIR` on a run folder: femxdem-tiny run headless by
# `femxdem run`, opened with element 3, gp 2 selected. Nothing is recomputed,
# yet the timeline must show the same steps, and the VE panel the same VE at
# each step (its DEM step and contact count), as the live explorer running
# the same scene: the opened run's VEs are replayed from ve_paths.bin. The
# same through the GUI's Open... dialog (a real click, the folder typed).
#   gui_open.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
exe=$1
femxdem=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
tiny_run_folder "$femxdem"

# explore LOG [--dialog] ARGS...: Home then End; the VE panel lines of
# steps 0 and 3. --dialog: the run folder is opened with Open... first.
explore() {
  local log=$1
  shift
  local dialog=0
  [ "$1" = --dialog ] && { dialog=1; shift; }
  "$exe" --size 900x600 --select 3:2 --event-log "$log" --quit-after 280 "$@" &
  pid=$!
  if [ $dialog = 1 ]; then
    wait_for "$log" '^open button at ' 250
    wait_for "$log" '^ve panel step 0 point 9 ' 250  # the live scene is up
    read -r x y < <(awk '$1 == "open" && $2 == "button" {print $4, $5; exit}' "$log")
    wid=$(xdotool search --sync --name '^femxdem-explorer$' | head -1)
    point_at "$x" "$y"
    xdotool click 1
    wait_for "$log" '^open dialog shown$' 300  # its text field has the keyboard
    xdotool type --delay 20 "$work/run"
    key Return
    wait_for "$log" "^open $work/run\$" 50
    wait_for "$log" '^opened femxdem-tiny$' 100
  fi
  wait_for "$log" '^ve panel step 3 point 9 ' 250
  focus_explorer
  key Home
  wait_for "$log" '^ve panel step 0 point 9 ' 40
  kill -TERM $pid
  wait $pid || true
}
explore "$work/live.log" --scene femxdem-tiny --play
explore "$work/open.log" --open "$work/run"
explore "$work/dialog.log" --dialog --scene femxdem-tiny
grep -q '^ready scene=femxdem-tiny gauss=32$' "$work/open.log" || { echo "open: no ready line"; cat "$work/open.log"; exit 1; }
for s in 0 3; do
  a=$(grep "^ve panel step $s point 9 " "$work/live.log" | head -1)
  b=$(grep "^ve panel step $s point 9 " "$work/open.log" | head -1)
  # After the dialog: the lines logged once the folder was opened.
  c=$(sed -n '/^opened femxdem-tiny$/,$p' "$work/dialog.log" | grep "^ve panel step $s point 9 " | head -1)
  echo "live:   $a"
  echo "opened: $b"
  echo "dialog: $c"
  [ -n "$a" ] && [ "$a" = "$b" ] || { echo "step $s: the opened run's VE differs from the live one"; exit 1; }
  [ "$a" = "$c" ] || { echo "step $s: the run opened with Open... differs from the live one"; exit 1; }
done
# The solver's line of the last step is the live one's but for the wall time.
sa=$(grep '^solver step 3:' "$work/live.log" | head -1 | sed 's/[0-9.]* s,.*//')
sb=$(grep '^solver step 3:' "$work/open.log" | head -1 | sed 's/[0-9.]* s,.*//')
[ -n "$sa" ] && [ "$sa" = "$sb" ] || { echo "solver lines differ: '$sa' / '$sb'"; exit 1; }
echo "opened run shows the live run's steps and VEs"
