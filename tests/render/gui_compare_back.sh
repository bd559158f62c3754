#!/usr/bin/env bash
# Issue 35, defect 3: side by side stays side by side when the timeline goes
# back. femxdem-tiny played to its end in the explorer under its own Xvfb
# with point 9 selected (watched from step 0); point 20 right-clicked at the
# last step (watched from step 3 on only), Home, → (step 1): the compared
# point's VE must be replayed to step 1 and shown beside the selected one.
# It used to vanish (one VE shown, nothing said why, while the plots still
# drew the compared point dashed).
#   gui_compare_back.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"
point=20  # element 6, gp 1

"$exe" --scene femxdem-tiny --size 900x600 --select 3:2 --play --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^snapshot step 3 ' 250
wait_for "$log" "^gp $point at " 50
focus_explorer
read -r x y < <(awk -v p=$point '$1 == "gp" && $2 == p {print $4, $5; exit}' "$log")
point_at "$x" "$y"
xdotool click 3
wait_for "$log" "^compare point $point\$" 30
wait_for "$log" "^ve compare step 3 point $point dem step [0-9]* contacts [0-9]*\$" 50
key Home
wait_for "$log" '^timeline step 0 eps11 0.0000$' 30
key Right
wait_for "$log" '^timeline step 1 eps11 0.0500$' 30
wait_for "$log" "^ve selected point 9 step 1: shown\$" 50
wait_for "$log" "^replay point $point step 1\$" 30 || { echo "no replay of the compared point"; exit 1; }
wait_for "$log" "^ve compare step 1 point $point dem step [0-9]* contacts [0-9]*\$" 100 ||
  { echo "the compared point's VE is not shown at step 1"; exit 1; }
wait_for "$log" "^ve compared point $point step 1: shown\$" 30
# Both on the plots too.
wait_for "$log" "^plots [0-9]* point 9 compared $point " 30
[ "$(grep -c "^replay point $point step 1\$" "$log")" -eq 1 ] ||
  { echo "replay requested more than once"; cat "$log"; exit 1; }
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "side by side at a past step:"
grep -E '^(timeline|compare|replay|ve compare|ve selected|ve compared|plots)' "$log"
