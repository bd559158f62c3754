#!/usr/bin/env bash
# Issue 35, defect 2: after "continue from this step" (B) the selected
# point's VE and polar plot are shown while paused. femxdem-tiny played to
# its end in the explorer under its own Xvfb; point 20 (element 6, gp 1)
# clicked at the last step (watched from step 3 on only), Home, → (step 1),
# B: the branch goes back to step 1 and stops there, and the VE panel must
# show point 20's VE at step 1 with the polar plot among the plots. It used
# to say "shown after the current step" for as long as the run stayed paused
# (the state kept at step 1 did not watch a point selected later) and the
# polar plot vanished.
#   gui_branch_ve.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"
point=20  # element 6, gp 1 (4·(6−1) + (1−1))

"$exe" --scene femxdem-tiny --size 900x600 --play --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^snapshot step 3 ' 250
wait_for "$log" "^gp $point at " 50
focus_explorer
read -r x y < <(awk -v p=$point '$1 == "gp" && $2 == p {print $4, $5; exit}' "$log")
point_at "$x" "$y"
xdotool click 1
wait_for "$log" "^select element 6 gp 1 point $point\$" 50
wait_for "$log" "^ve selected point $point step 3: shown live\$" 50
key Home
wait_for "$log" '^timeline step 0 eps11 0.0000$' 30
key Right
wait_for "$log" '^timeline step 1 eps11 0.0500$' 30
key b
wait_for "$log" '^branch from step 1 (settings unchanged)$' 30
wait_for "$log" '^overlays 1$' 50
wait_for "$log" '^timeline step 1 eps11 0.0500 live$' 50
# Paused at the branch's step 1: its VE, not "after the current step".
wait_for "$log" "^ve selected point $point step 1: shown live\$" 100 ||
  { echo "the VE of point $point is not shown after the branch"; exit 1; }
plots=$(grep '^plots ' "$log" | tail -1)
echo "last plots line: $plots"
[[ "$plots" == *"point $point compared -1 polar yes"* ]] ||
  { echo "no polar plot of point $point after the branch"; cat "$log"; exit 1; }
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "branch shows the VE:"
grep -E '^(timeline|branch|overlays|ve selected|plots)' "$log"
