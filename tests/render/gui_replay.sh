#!/usr/bin/env bash
# Desktop end-to-end test of a replayed VE: run femxdem-tiny to its end in
# the explorer under its own Xvfb with point 9 selected, go back to step 1
# with real key presses (xdotool), then click point 20 (element 6, gp 1),
# never watched: the VE panel must ask for a replay of point 20 to step 1 and
# then show its VE at that step (event log "replay point 20 step 1", "ve
# panel step 1 point 20 ..."), while the timeline stays at step 1.
#   gui_replay.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"
point=20  # element 6, gp 1 (4·(6−1) + (1−1))

"$exe" --scene femxdem-tiny --size 900x600 --select 3:2 --play --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT


wait_for "$log" '^snapshot step 3 ' 250
wait_for "$log" "^gp $point at " 50
wid=$(xdotool search --sync --name '^femxdem-explorer$' | head -1)
xdotool windowfocus --sync "$wid" 2>/dev/null || true
last_step() { grep '^timeline step' "$log" | tail -1; }
# Step 1, by Home then one → (held only until ImGui has seen it, but a frame
# slower than ImGui's key-repeat delay, 0.275 s, can still repeat it): tried
# again until the timeline sits at step 1.
at1=0
for _ in 1 2 3 4 5 6; do
  key Home
  wait_for "$log" '^timeline step 0 eps11 0.0000$' 30
  shown=$(grep -c '^timeline step' "$log" || true)
  key Right
  wait_count "$log" '^timeline step' $((shown + 1)) 50 || true
  if [ "$(last_step)" = "timeline step 1 eps11 0.0500" ]; then at1=1; break; fi
done
[ $at1 = 1 ] || { echo "the timeline did not stop at step 1"; cat "$log"; exit 1; }
wait_for "$log" '^ve panel step 1 point 9 ' 30
# The Gauss points' pixels were logged at step 0; at step 1 (ε11 = 0.05 %)
# they have moved by far less than a pixel.
read -r x y < <(awk -v p=$point '$1 == "gp" && $2 == p {print $4, $5; exit}' "$log")
echo "clicking point $point at window pixel ($x, $y) of window $wid"
point_at "$x" "$y"
xdotool click 1
wait_for "$log" "^select element 6 gp 1 point $point\$" 50
wait_for "$log" "^replay point $point step 1\$" 30
wait_for "$log" "^ve panel step 1 point $point dem step [0-9]* contacts [0-9]*\$" 100
# Asked once, not every frame.
[ "$(grep -c "^replay point $point step 1\$" "$log")" -eq 1 ] ||
  { echo "replay requested more than once"; cat "$log"; exit 1; }
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "replay confirmed:"
grep -E '^(timeline|select|replay|ve panel step)' "$log"
