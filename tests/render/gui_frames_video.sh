#!/usr/bin/env bash
# Issue 35 item 4: Export frames makes a video through ffmpeg, and says so
# when it cannot. femxdem-tiny run headless and opened with element 3, gp 1
# selected; W x H 320 x 240 typed (real clicks and keys). With ffmpeg on the
# PATH the "video (frames.mp4)" tick box is there, ticked: a real click
# unticks it, steps 0 to 1 exported: no video ("no video (not ticked)"); a
# click ticks it again, steps 0 to 3 exported: frames.mp4 in the frames'
# folder, which ffprobe reads as 4 frames of 320x240 (H.264). Then the
# explorer started with a PATH without ffmpeg: no tick box, a line says
# ffmpeg is not installed ("frames video unavailable"), and an export of
# steps 0 to 1 writes its frames and no video, the panel saying why.
#   gui_frames_video.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null ||
  { echo "ffmpeg and ffprobe are not installed (Debian's ffmpeg; scripts/setup.sh installs it)"; exit 1; }
tiny_gui_work "$1" "$2" "$3"
mkdir -p "$work/shots"
cd "$work/shots"

set_size() {  # set_size W H
  export_size "$1" "$2"
}
export_steps() {  # export_steps A B WORD: WORD " video" or ""; until "frames done"
  local done_before
  done_before=$(grep -c '^frames done ' "$log" || true)
  start_frames "$1" "$2"
  wait_for "$log" "^frames start steps $1 to $2$3\$" 100
  wait_count "$log" '^frames done ' $((done_before + 1)) 600
}
click_video_box() {  # until the log says the box is $1 (on/off)
  local x y
  read -r x y < <(grep '^frames video o[nf]* at ' "$log" | tail -1 | awk '{print $5, $6}')
  point_at "$x" "$y"
  xdotool click 1
  wait_for "$log" "^frames video $1 at " 100
}
probe() {
  ffprobe -v error -select_streams v:0 -count_frames \
    -show_entries stream=nb_read_frames,width,height,codec_name -of default=noprint_wrappers=1 "$1"
}

# 1. With ffmpeg: the box, ticked by default.
open_tiny_run 3:1
wait_for "$log" '^frames from at ' 100
wait_for "$log" '^export panel combo at ' 100
wait_for "$log" '^frames video on at ' 100
focus_explorer
set_size 320 240
click_video_box off
export_steps 0 1 ""
grep -q '^frames done explorer-frames-macro-step00000-00001 2: no video (not ticked)$' "$log" ||
  { echo "unticked: $(grep '^frames done ' "$log" | tail -1)"; exit 1; }
[ ! -e explorer-frames-macro-step00000-00001/frames.mp4 ] || { echo "a video though unticked"; exit 1; }
click_video_box on
export_steps 0 3 " video"
dir=explorer-frames-macro-step00000-00003
grep -q "^frames done $dir 4: video $dir/frames.mp4\$" "$log" ||
  { echo "ticked: $(grep '^frames done ' "$log" | tail -1)"; exit 1; }
kill -TERM $pid
wait $pid 2>/dev/null || true
trap - EXIT
[ "$(ls "$dir" | grep -c '^frame-0000[1-4]\.png$')" = 4 ] || { echo "not 4 frames in $dir"; exit 1; }
probe "$dir/frames.mp4" >probe.txt
cat probe.txt
grep -qx 'codec_name=h264' probe.txt && grep -qx 'width=320' probe.txt && grep -qx 'height=240' probe.txt &&
  grep -qx 'nb_read_frames=4' probe.txt || { echo "frames.mp4 is not 4 frames of 320x240"; exit 1; }
echo "ticked: frames.mp4 of the 4 frames; unticked: none"

# 2. No ffmpeg on the PATH: no box, a line saying so, frames without a video.
rm -f "$log"
PATH=/nonexistent "$exe" --open "$work/run" --select 3:1 --size 1200x1000 --event-log "$log" \
  --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^snapshot step 3 ' 250
wait_for "$log" '^frames video unavailable: ffmpeg is not installed$' 100
! grep -q '^frames video o[nf]* at ' "$log" || { echo "a video box without ffmpeg"; exit 1; }
wait_for "$log" '^export panel combo at ' 100
focus_explorer
set_size 320 240
export_steps 0 1 ""
grep -q '^frames done explorer-frames-macro-step00000-00001-2 2: ffmpeg is not installed, so no video (with it: ffmpeg ' "$log" ||
  { echo "no ffmpeg: $(grep '^frames done ' "$log" | tail -1)"; exit 1; }
kill -TERM $pid
wait $pid 2>/dev/null || true
trap - EXIT
[ "$(ls explorer-frames-macro-step00000-00001-2 | grep -c '^frame-')" = 2 ] &&
  [ ! -e explorer-frames-macro-step00000-00001-2/frames.mp4 ] || { echo "no ffmpeg: not 2 frames and no video"; exit 1; }
echo "without ffmpeg: no video box, the frames, and why there is no video"
