#!/usr/bin/env bash
# Issue 35, legibility: the colour bar's "lock range" checkbox. femxdem-tiny
# runs live in the explorer to its last (third) step; unlocked, the colour
# bar's tick labels follow the field as it grows step by step (the event
# log's "colour bar step K ticks ..." lines change). A real click on "lock
# range", then the timeline back to step 0 and forward (Home, Right, Right,
# real key presses): the labels must stay those of the step locked at.
#   gui_color_lock.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"

"$exe" --scene femxdem-tiny --size 1280x800 --play --event-log "$log" --quit-after 100000 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^ready scene=femxdem-tiny' 100
# Unlocked: the labels change with the steps (the test's premise).
wait_count "$log" '^colour bar step ' 3 600
wait_for "$log" '^snapshot step 3 ' 600
sleep 1  # a few frames: the Controls panel laid out for the finished run
wait_for "$log" '^colour range lock at ' 100
# The Controls panel grows as the solver summary does, moving the checkbox:
# click where the log last put it, and again if it moved under the pointer.
focus_explorer
for attempt in 1 2 3 4 5 6; do
  read -r x y < <(grep '^colour range lock at ' "$log" | tail -1 | awk '{print $5, $6}')
  point_at "$x" "$y"
  xdotool click 1
  for _ in $(seq 50); do
    grep -q '^colour range lock 1 min ' "$log" && break 2
    sleep 0.1
  done
  echo "click $attempt at ($x, $y) missed the checkbox (it moved); again"
done
wait_for "$log" '^colour range lock 1 min ' 10
locked_at=$(grep -n '^colour range lock 1 min ' "$log" | head -1 | cut -d: -f1)
key Home
wait_for "$log" '^timeline step 0 ' 100
key Right
wait_for "$log" '^timeline step 1 ' 100
key Right
wait_for "$log" '^timeline step 2 ' 100
kill -TERM $pid
wait $pid || true
trap - EXIT
ticks_before=$(head -n "$locked_at" "$log" | grep '^colour bar step ' | tail -1 | sed 's/^colour bar step [0-9]* //')
after=$(tail -n +"$locked_at" "$log" | grep '^colour bar step ' || true)
echo "locked with:$ticks_before"
echo "colour bar lines after the lock:"
echo "${after:-(none)}"
# A locked bar keeps the labels it had: no other tick line after the lock.
if [ -n "$after" ] && echo "$after" | sed 's/^colour bar step [0-9]* //' | grep -vqxF "$ticks_before"; then
  echo "the locked colour bar changed its labels"; exit 1
fi
grep '^timeline step ' "$log" | tail -3
echo "the locked colour bar kept its labels over steps 0, 1 and 2"
