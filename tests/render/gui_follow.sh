#!/usr/bin/env bash
# `femxdem-explorer --open DIR --play` on a run folder that femxdem run is
# still writing (issue 36, defect 6): Play follows the run to its last step.
# It used to stop at the first re-read of steps.bin that found nothing new
# (the view frozen at step 5-7 of 8, still labelled live, the message for it
# never shown). The test waits on the explorer's own event log, not on time.
#   gui_follow.sh EXPLORER FEMXDEM WORKDIR
set -uo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
exe=$1
femxdem=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
# femxdem-tiny over 8 load steps (0.0005 each), about 0.3 s a step.
"$femxdem" run femxdem-tiny --set macro.axial_strain_target=0.004 --out "$work/run" >"$work/run.log" 2>&1 &
run_pid=$!
# The explorer opens once step 0 is in steps.bin (its header record and one step).
for _ in $(seq 600); do
  [ "$(grep -ao RECD "$work/run/steps.bin" 2>/dev/null | wc -l)" -ge 2 ] && break
  sleep 0.05
done
"$exe" --open "$work/run" --play --event-log "$work/events.log" --quit-after 120 >/dev/null 2>&1 &
pid=$!
wait $run_pid || { echo "FAIL the run: $(tail -3 "$work/run.log")"; kill -TERM $pid; exit 1; }
last=$(tail -1 "$work/run/macro.csv" | cut -d, -f1)
status=0
if wait_for "$work/events.log" "^snapshot step $last " 1200; then
  echo "ok   Play followed the run to its last step ($last)"
else
  echo "FAIL Play stopped before the run's last step ($last): $(grep '^snapshot step' "$work/events.log" | tail -1)"
  status=1
fi
first=$(awk '$1 == "snapshot" && $2 == "step" { print $3; exit }' "$work/events.log")
[ -n "$first" ] && [ "$first" -lt "$last" ] && echo "ok   opened while it ran (first shown: step $first)" ||
  { echo "FAIL the run was not opened while it ran (first shown: step ${first:-none})"; status=1; }
kill -TERM $pid 2>/dev/null
wait $pid 2>/dev/null
exit $status
