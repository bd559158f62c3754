#!/usr/bin/env bash
# Closing the explorer while a load step computes: cgm2-teaching playing
# (its steps take seconds on 2 cores, so the close lands inside one), the
# window closed (SIGTERM, as a desktop's close does through GLFW's loop)
# once step 1 is shown and step 2 is under way. The engine gives up the step
# at its next VE call (MacroRun::request_stop), so the program must be gone
# within 1 s, its event log ending with "quit".
#   gui_close.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"
"$exe" --scene cgm2-teaching --size 900x600 --play --event-log "$log" --quit-after 120 &
pid=$!
trap 'kill -9 $pid 2>/dev/null || true' EXIT
wait_for "$log" '^snapshot step 1 ' 600
sleep 0.3  # step 2 is computing
t0=$(date +%s.%N)
kill -TERM $pid
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.01; done
t1=$(date +%s.%N)
wait $pid || true
trap - EXIT
elapsed=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
echo "closed during step 2 in $elapsed s"
grep -q '^snapshot step 2 ' "$log" && { echo "step 2 finished before the close: not a close during a step"; exit 1; }
tail -1 "$log" | grep -q '^quit$' || { echo "no quit line"; tail -3 "$log"; exit 1; }
awk -v e="$elapsed" 'BEGIN { exit !(e < 1.0) }' || { echo "closing took $elapsed s (want < 1 s)"; exit 1; }
