#!/usr/bin/env bash
# Desktop end-to-end test of the timeline: run femxdem-tiny to its end in the
# explorer under its own Xvfb with point 9 selected, then go back with real
# key presses (xdotool): Home shows step 0, → step 1, End the live step again;
# then a real drag of the slider from its right end to its left end shows step 0.
# The event log must show each step and the VE panel showing that step's VE
# (its DEM step changes with it); a right click on another point then shows
# its VE beside the selected one's (side by side).
#   gui_timeline.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"

"$exe" --scene femxdem-tiny --size 900x600 --select 3:2 --play --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
count() { grep -c "$1" "$log" || true; }

wait_for "$log" '^snapshot step 3 ' 250
wait_for "$log" '^ve panel step 3 point 9 ' 50
focus_explorer
key Home
wait_for "$log" '^timeline step 0 eps11 0.0000$' 30
wait_for "$log" '^ve panel step 0 point 9 ' 30
key Right
wait_for "$log" '^timeline step 1 eps11 0.0500$' 30
wait_for "$log" '^ve panel step 1 point 9 ' 30
key End
wait_for "$log" '^timeline step 3 eps11 0.1500 live$' 30
# Back at the live step: the VE panel shows the step-3 VE again (a second line).
wait_count "$log" '^ve panel step 3 point 9 ' 2 30 || { echo "live VE not shown again"; exit 1; }
# The DEM steps of the VEs shown differ (three different VEs, not one redrawn).
steps=$(awk '$1 == "ve" && $3 == "step" {print $9}' "$log" | sort -u | wc -l)
[ "$steps" -ge 3 ] || { echo "expected 3 distinct VEs, got $steps"; cat "$log"; exit 1; }
# A real drag of the slider, from its right end (the live step) to its left
# end: back at step 0, the step-0 VE shown again.
read -r x0 x1 ys < <(grep '^timeline slider at ' "$log" | tail -1 | awk '{print $4, $5, $6}')
wid=$(xdotool search --sync --name '^femxdem-explorer$' | head -1)
before=$(count '^ve panel step 0 point 9 ')
at0=$(count '^timeline step 0 eps11 0.0000$')
point_at $((x1 - 4)) "$ys"
xdotool mousedown 1
for k in 1 2 3 4 5 6 7 8 9 10; do  # each position seen by a frame, the button held
  point_at $((x1 - 4 - (x1 - x0) * k / 10)) "$ys"
done
xdotool mouseup 1
wait_count "$log" '^timeline step 0 eps11 0.0000$' $((at0 + 1)) 30 || { echo "the drag did not reach step 0"; exit 1; }
wait_count "$log" '^ve panel step 0 point 9 ' $((before + 1)) 30 || { echo "the drag did not show the step-0 VE"; exit 1; }
at3=$(count '^timeline step 3 eps11 0.1500 live$')
key End
wait_count "$log" '^timeline step 3 eps11 0.1500 live$' $((at3 + 1)) 30
# Side by side: a right click on point 20 compares it with the selected one.
read -r x y < <(awk '$1 == "gp" && $2 == 20 {print $4, $5; exit}' "$log")
point_at "$x" "$y"
xdotool click 3
wait_for "$log" '^compare point 20$' 30
wait_for "$log" '^ve compare step 3 point 20 dem step [0-9]* contacts [0-9]*$' 50
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "timeline confirmed:"
grep -E '^(timeline|ve panel step|compare|ve compare)' "$log"
