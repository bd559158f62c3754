#!/usr/bin/env bash
# Issue 35 item 4: a step range as numbered frames from the GUI.
# femxdem-tiny run headless and opened with element 3, gp 1 selected; W x H
# typed 320 x 240 and steps 0 to 3 typed in "Frames" (real clicks and keys),
# a real click on Export frames: the timeline steps through 0..3 and the
# macro view of each is written as
# explorer-frames-macro-step00000-00003/frame-00001.png ... frame-00004.png,
# each the frame `femxdem render RUN --step K --frame-views macro
# --frame-size 320x240 --frame-gauss 3:1` draws (reference tolerance);
# with ffmpeg frames.mp4 too, without it the panel says there is no video
# (gui_frames_video.sh tests the video's tick box). Then docs/runs/cgm2
# (120 steps), element 24, gp 1 clicked at step 0, the VE panel chosen in
# the list, Export frames 0..120 (each step's VE replayed before its
# frame) and a real click on Cancel after the first frames: the export stops ("frames cancelled after N of 121", N <
# 121) and no frame is written after it.
#   gui_frames.sh EXPLORER FEMXDEM COMPARE SOURCE_DIR WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
femxdem=$2
compare=$3
src=$4
rm -rf "$5"
gui_work "$1" "$5"
tiny_run_folder "$femxdem"
mkdir -p "$work/shots"
cd "$work/shots"

set_range() {  # set_range W H A B
  export_size "$1" "$2"
  start_frames "$3" "$4"
  wait_for "$log" "^frames start steps $3 to $4\( video\)\?\$" 100
}

open_tiny_run 3:1
wait_for "$log" '^frames from at ' 100
wait_for "$log" '^export panel combo at ' 100
focus_explorer
set_range 320 240 0 3
wait_for "$log" '^frames done ' 300
grep '^export frame \|^frames done ' "$log"
kill -TERM $pid
wait $pid 2>/dev/null || true
trap - EXIT
dir=explorer-frames-macro-step00000-00003
[ "$(ls "$dir" | grep -c '^frame-0000[1-4]\.png$')" = 4 ] || { echo "not 4 frames in $dir"; ls "$dir"; exit 1; }
if command -v ffmpeg >/dev/null 2>&1; then  # the video box ticked by default (gui_frames_video.sh)
  [ -s "$dir/frames.mp4" ] || { echo "ffmpeg installed, no frames.mp4"; exit 1; }
else
  grep -q "^frames done $dir 4: ffmpeg is not installed, so no video" "$log" || { echo "no word on the video"; exit 1; }
fi
for k in 0 1 2 3; do
  "$femxdem" render "$work/run" --step "$k" --frame-views macro --frame-size 320x240 --frame-gauss 3:1 \
    --out "$work/h$k" >"$work/h$k.log" 2>&1 || { cat "$work/h$k.log"; exit 1; }
  "$compare" "$(printf '%s/h%d/frames/render_step%06d.png' "$work" "$k" "$k")" \
    "$(printf '%s/frame-%05d.png' "$dir" $((k + 1)))" 8 0.005 "$work/diff$k.png"
done
echo "frames 1-4 are the headless frames of steps 0-3"

# Cancel, on a run long enough to be cancelled mid-way.
run=$src/docs/runs/cgm2
[ -s "$run/steps.bin" ] || { echo "no $run/steps.bin"; exit 1; }
: >"$log"
"$exe" --open "$run" --size 1280x1000 --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^ready scene=.* gauss=200$' 600
wait_for "$log" '^gp 199 at ' 300
wait_for "$log" '^frames from at ' 100
wait_for "$log" '^export panel combo at ' 100
focus_explorer
# Element 24, gp 1 (point 92) selected at step 0: each step's VE is then
# replayed from step 0 before its frame, seconds a step by the tenth.
key Home
wait_for "$log" '^timeline step 0 ' 100
read -r x y < <(awk '$1 == "gp" && $2 == 92 {print $4, $5; exit}' "$log")
point_at "$x" "$y"
xdotool click 1
wait_for "$log" '^ve selected point 92 step 0: shown' 300
choose_export_panel ve
set_range 400 300 0 120
wait_for "$log" '^frames cancel button at ' 100
read -r x y < <(grep '^frames cancel button at ' "$log" | tail -1 | awk '{print $5, $6}')
wait_for "$log" '^export frame 2/121 ' 300
point_at "$x" "$y"
xdotool click 1
wait_for "$log" '^frames cancelled after [0-9]* of 121$' 100
n=$(grep '^frames cancelled after ' "$log" | awk '{print $4}')
# Frames handed over before the click are written (a frame or two later).
wait_count "$log" '^export frame ' "$n" 100
key Right  # a few more frames drawn: nothing more is exported
key Left
kill -TERM $pid
wait $pid 2>/dev/null || true
trap - EXIT
files=$(ls explorer-frames-ve-step00000-00120 | grep -c '^frame-' || true)
echo "cancelled after $n of 121; $files frames written"
[ "$n" -lt 121 ] && [ "$files" -eq "$n" ] || { echo "cancel did not stop the export"; exit 1; }
! grep -q '^frames done explorer-frames-ve-step00000-00120' "$log" || { echo "a cancelled export finished"; exit 1; }
echo "Export frames writes the range, and Cancel stops it"
