#!/usr/bin/env bash
# Issue 35, defect 6: one key press moves the timeline one step, however slow
# the frames. The explorer plays cgm2-teaching under its own Xvfb (its engine
# thread busy computing load steps the whole time); at step 0 (Home) the
# right arrow is held down for 1 s, as a key press on a loaded machine spans
# several slow frames: the timeline must move to step 1 and no further.
# ImGui's own key repeat, counted on frame time (after 0.275 s), used to move
# it two steps or more (and a press and release within one frame moved it
# none); the window system's auto-repeat (X: after 0.66 s) is not a press.
#   gui_key_once.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"

"$exe" --scene cgm2-teaching --size 900x600 --play --event-log "$log" --quit-after 500 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^snapshot step 3 ' 1200  # steps 0..3 on the timeline
focus_explorer
key Home
wait_for "$log" '^timeline step 0 eps11 0.0000$' 30
before=$(grep -c '^timeline step' "$log" || true)
pressed=$(grep -c '^key Right pressed$' "$log" || true)
released=$(grep -c '^key Right released$' "$log" || true)
xdotool keydown Right
wait_count "$log" '^key Right pressed$' $((pressed + 1)) 300 || { xdotool keyup Right; exit 1; }
sleep 1  # the length of the press, not a wait for the program
xdotool keyup Right
wait_count "$log" '^key Right released$' $((released + 1)) 300
# The engine still computing: frames keep coming until its next step is
# drawn; a repeat would have moved the timeline by then.
steps=$(grep -c '^snapshot step' "$log" || true)
wait_count "$log" '^snapshot step' $((steps + 1)) 600
moves=$(grep '^timeline step' "$log" | tail -n +$((before + 1)))
echo "timeline after one press of Right:"
echo "$moves"
[ "$(echo "$moves" | wc -l)" -eq 1 ] && [[ "$moves" =~ ^timeline\ step\ 1\ eps11\ [0-9.]+$ ]] ||
  { echo "one press did not move the timeline exactly one step"; exit 1; }
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "one press, one step"
