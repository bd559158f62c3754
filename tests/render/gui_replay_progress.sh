#!/usr/bin/env bash
# Replays of an opened run folder (issue 35 item 2, docs/explorer.md): a
# copy of the committed paper run docs/runs/cgm2 opened with element 24 gp 1
# (point 92) selected. Its VE at the last step is replayed to that step, with
# the panel's sub-step progress, and a real click on Cancel ends it
# ("cancelled"). Point 16 (element 5, gp 1) right-clicked, then ← to step 119:
# both points are asked in one request and replayed side by side (both show
# progress before either is done), from the VEs their cancelled replays had
# reached, and Cancel stops both. Then with keyframes
# every 10 load steps (`femxdem keyframes`), the same step is replayed from
# step 110's keyframe: 9 sub-steps, not 119, and both VEs are shown.
#   gui_replay_progress.sh EXPLORER FEMXDEM SOURCE_DIR WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
femxdem=$2
src=$3
gui_work "$1" "$4"
run=$work/cgm2
rm -rf "$run"
mkdir -p "$run"
for f in scene.json steps.bin ve_paths.bin ve_start.bin; do cp "$src/docs/runs/cgm2/$f" "$run/"; done
sel=92 cmp=16

start() {
  rm -f "$log"
  "$exe" --open "$run" --select 24:1 --size 1280x1000 --event-log "$log" --quit-after 600 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wait_for "$log" '^ready scene=.* gauss=200$' 600
}
# click_button NAME: a real left click on the button the log placed last.
click_button() {
  local x y
  wait_for "$log" "^$1 button at " 300
  read -r x y < <(grep "^$1 button at " "$log" | tail -1 | awk '{print $(NF-1), $NF}')
  point_at "$x" "$y"
  xdotool click 1
}

start
# 1. The selected point at the last step: progress, then Cancel.
wait_for "$log" "^replay point $sel step 120\$" 300
wait_for "$log" "^ve selected point $sel step 120: replaying [1-9][0-9]*/120\$" 600
click_button "replay cancel selected"
wait_for "$log" "^replay cancel point $sel step 120\$" 100
wait_for "$log" "^ve selected point $sel step 120: cannot replay: cancelled\$" 300

# 2. Compare point 16, then one step back: one request for both, side by side.
wait_for "$log" "^gp $cmp at " 100
read -r x y < <(awk -v p=$cmp '$1 == "gp" && $2 == p {print $4, $5}' "$log" | tail -1)
point_at "$x" "$y"
xdotool click 3
wait_for "$log" "^replay point $cmp step 120\$" 100
wait_for "$log" "^ve compared point $cmp step 120: replaying [1-9][0-9]*/120\$" 600
click_button "replay cancel compared"
wait_for "$log" "^ve compared point $cmp step 120: cannot replay: cancelled\$" 300
focus_explorer
key Left
wait_for "$log" "^replay point $cmp step 119\$" 100
wait_for "$log" "^replay point $sel step 119\$" 100
# Both in progress before either is shown: replayed at once.
wait_for "$log" "^ve selected point $sel step 119: replaying [1-9][0-9]*/[1-9][0-9]*\$" 600
wait_for "$log" "^ve compared point $cmp step 119: replaying [1-9][0-9]*/[1-9][0-9]*\$" 600
# A cancelled replay keeps the VEs it had reached (at least step 1): step
# 119 goes on from there, in fewer than its 119 sub-steps.
if grep -q "^ve \(selected\|compared\) point [0-9]* step 119: replaying [0-9]*/119\$" "$log"; then
  echo "step 119 was replayed from step 0: the cancelled replays' VEs were not kept"; cat "$log"; exit 1
fi
if grep -Eq "^ve (selected point $sel|compared point $cmp) step 119: shown" "$log"; then
  echo "a point was shown before the other had started: not side by side"; cat "$log"; exit 1
fi
click_button "replay cancel selected"
wait_for "$log" "^ve selected point $sel step 119: cannot replay: cancelled\$" 300
wait_for "$log" "^ve compared point $cmp step 119: cannot replay: cancelled\$" 300
kill -TERM $pid
wait $pid || true
trap - EXIT

# 3. Keyframes every 10 load steps for the two points: step 119 from step 110's.
"$femxdem" keyframes "$run" --every 10 --gauss 24:1,5:1 >"$work/keyframes.log" 2>&1 ||
  { echo "femxdem keyframes failed"; cat "$work/keyframes.log"; exit 1; }
start
t0=$(date +%s.%N)
wait_for "$log" "^replay point $sel step 120\$" 300
wait_for "$log" "^ve selected point $sel step 120: shown" 600
echo "step 120 from the keyframe: shown $(echo "$(date +%s.%N) - $t0" | bc) s after the window was ready"
focus_explorer
t0=$(date +%s.%N)
key Left
wait_for "$log" "^ve selected point $sel step 119: shown" 600
# Said, not checked (no wall-clock assertions): how long the keyframe's replay took here.
echo "step 119 from the keyframe: shown $(echo "$(date +%s.%N) - $t0" | bc) s after the key press"
# Any progress line of step 119 counts at most the 9 sub-steps after the keyframe.
if grep "^ve selected point $sel step 119: replaying" "$log" | grep -Ev '/(0|9)$' | grep -q .; then
  echo "step 119 was not replayed from the keyframe at step 110"; cat "$log"; exit 1
fi
grep -q "keyframe" "$work/keyframes.log" || { cat "$work/keyframes.log"; exit 1; }
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "replays: progress, cancel, side by side, from keyframes:"
grep -E '^(replay|ve (selected|compared) point)' "$log" | head -40
