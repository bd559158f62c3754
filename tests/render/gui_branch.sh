#!/usr/bin/env bash
# Desktop end-to-end test of "continue from this step": run femxdem-tiny to
# its end in the explorer under its own Xvfb, go back to step 1 with real key
# presses (xdotool), press B (continue from the step shown, settings
# unchanged): the run must go back to step 1 with the first run's curve as
# an overlay ("overlays 1"), the timeline following it; Space plays it to
# its end again. (That the branch then repeats the run bit for bit is the
# unit test "explorer: continuing from a past step ...".)
#   gui_branch.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"

"$exe" --scene femxdem-tiny --size 900x600 --select 3:2 --play --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT

wait_for "$log" '^snapshot step 3 ' 250
focus_explorer
last_step() { grep '^timeline step' "$log" | tail -1; }
at1=0
for _ in 1 2 3 4 5 6; do  # as gui_replay.sh: Home, then one →
  key Home
  wait_for "$log" '^timeline step 0 eps11 0.0000$' 30
  shown=$(grep -c '^timeline step' "$log" || true)
  key Right
  wait_count "$log" '^timeline step' $((shown + 1)) 50 || true
  if [ "$(last_step)" = "timeline step 1 eps11 0.0500" ]; then at1=1; break; fi
done
[ $at1 = 1 ] || { echo "the timeline did not stop at step 1"; cat "$log"; exit 1; }
# The first run may have drawn step 1 or not (a fast step is computed before
# a frame shows it): the branch's own step-1 snapshot is one more than before.
before1=$(grep -c '^snapshot step 1 ' "$log" || true)
key b
wait_for "$log" '^branch from step 1 (settings unchanged)$' 30
wait_for "$log" '^overlays 1$' 50
wait_count "$log" '^snapshot step 1 ' $((before1 + 1)) 50  # the run is back at step 1 ...
wait_for "$log" '^timeline step 1 eps11 0.0500 live$' 30  # ... and the timeline follows it
[ "$(grep -c '^branch from step' "$log")" -eq 1 ] || { echo "more than one branch"; cat "$log"; exit 1; }
before3=$(grep -c '^snapshot step 3 ' "$log" || true)
key space
wait_count "$log" '^snapshot step 3 ' $((before3 + 1)) 250  # played to the end again
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "branch confirmed:"
grep -E '^(timeline|branch|overlays|snapshot step)' "$log"
