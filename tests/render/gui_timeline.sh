#!/usr/bin/env bash
# Desktop end-to-end test of the timeline: run femxdem-tiny to its end in the
# explorer under its own Xvfb with point 9 selected, then go back with real
# key presses (xdotool): Home shows step 0, → step 1, End the live step again.
# The event log must show each step and the VE panel showing that step's VE
# (its DEM step changes with it), and the run's own end state is untouched.
#   gui_timeline.sh EXPLORER WORKDIR
set -euo pipefail
if [ "${1:-}" != "--inner" ]; then
  exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
fi
shift
exe=$1
work=$2
mkdir -p "$work"
log="$work/events.log"
rm -f "$log"
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}

"$exe" --scene femxdem-tiny --size 900x600 --select 3:2 --play --event-log "$log" --quit-after 40 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT

wait_for() {  # PATTERN TENTHS
  for _ in $(seq "$2"); do
    grep -q "$1" "$log" 2>/dev/null && return 0
    kill -0 $pid 2>/dev/null || { echo "explorer exited early"; cat "$log" 2>/dev/null; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for '$1'"; cat "$log" 2>/dev/null; return 1
}
count() { grep -c "$1" "$log" || true; }

wait_for '^snapshot step 3 ' 250
wait_for '^ve panel step 3 point 9 ' 50
wid=$(xdotool search --sync --name '^femxdem-explorer$' | head -1)
xdotool windowfocus --sync "$wid" 2>/dev/null || true
# Held for a while: ImGui 1.86 polls key state once a frame, and a frame
# under Xvfb's software GL can outlast a tap.
key() {
  xdotool keydown "$1"
  sleep 0.5
  xdotool keyup "$1"
  sleep 0.2
}
key Home
wait_for '^timeline step 0 eps11 0.0000$' 30
wait_for '^ve panel step 0 point 9 ' 30
key Right
wait_for '^timeline step 1 eps11 0.0500$' 30
wait_for '^ve panel step 1 point 9 ' 30
key End
wait_for '^timeline step 3 eps11 0.1500 live$' 30
# Back at the live step: the VE panel shows the step-3 VE again (a second line).
for _ in $(seq 30); do [ "$(count '^ve panel step 3 point 9 ')" -ge 2 ] && break; sleep 0.1; done
[ "$(count '^ve panel step 3 point 9 ')" -ge 2 ] || { echo "live VE not shown again"; cat "$log"; exit 1; }
# The DEM steps of the VEs shown differ (three different VEs, not one redrawn).
steps=$(awk '$1 == "ve" && $3 == "step" {print $9}' "$log" | sort -u | wc -l)
[ "$steps" -ge 3 ] || { echo "expected 3 distinct VEs, got $steps"; cat "$log"; exit 1; }
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "timeline confirmed:"
grep -E '^(timeline|ve panel step)' "$log"
