#!/usr/bin/env bash
# A step range as a video (issue 35 item 4): `femxdem render DIR --steps A:B
# --video FILE.mp4` writes the frames and FILE, an H.264 MP4 of them through
# ffmpeg. ffprobe (not femxdem) reads the video back: one video frame per
# load step of the range, at the frames' size (an odd size padded to even,
# as yuv420p wants). A video never replaces a file; without ffmpeg on the
# PATH, --video is refused before anything is computed or written, naming
# the option; --video without --steps, or not an .mp4, is refused too.
set -u
. "$(dirname "$0")/lib/harness.sh"

command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null ||
  die "ffmpeg and ffprobe are not installed (Debian's ffmpeg; scripts/setup.sh installs it)"

expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  "$@" >"$work/$name.stdout" 2>"$work/$name.stderr"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit code $code, expected 2"; cat "$work/$name.stderr"; return; fi
  if ! grep -Eq -- "$pattern" "$work/$name.stderr"; then
    fail "$name: message does not match /$pattern/:"; cat "$work/$name.stderr"; return
  fi
  ok "$name: $(head -c 200 "$work/$name.stderr")"
}
# frames WIDTH HEIGHT of the video stream of $1, as ffprobe counts them.
probe() {
  ffprobe -v error -select_streams v:0 -count_frames \
    -show_entries stream=nb_read_frames,width,height,codec_name -of default=noprint_wrappers=1 "$1"
}

run=$work/run
"$bin" run femxdem-tiny --out "$run" >"$work/run.log" 2>&1 || die "run femxdem-tiny"
last=$(tail -n 1 "$run/macro.csv" | cut -d, -f1)
[ "$last" -ge 3 ] || die "femxdem-tiny: last step $last"

# 1. Steps 0..3 at 640x400: four frames, a video of four frames of 640x400.
if "$bin" render "$run" --steps 0:3 --frame-gauss 3:2 --frame-size 640x400 --out "$work/a" \
  --video "$work/a.mp4" >"$work/a.log" 2>&1; then
  ok "render --steps 0:3 --video"
else
  cat "$work/a.log"
  die "render --steps 0:3 --video failed"
fi
frames=$(ls "$work/a/frames" | grep -c '^frame-[0-9]\{5\}\.png$')
[ "$frames" -eq 4 ] && ok "4 frames" || fail "$frames frames, expected 4"
probe "$work/a.mp4" >"$work/a.probe" || fail "ffprobe cannot read the video"
grep -qx 'codec_name=h264' "$work/a.probe" && ok "H.264" || fail "codec: $(cat "$work/a.probe")"
grep -qx 'width=640' "$work/a.probe" && grep -qx 'height=400' "$work/a.probe" &&
  ok "640x400" || fail "size: $(cat "$work/a.probe")"
grep -qx 'nb_read_frames=4' "$work/a.probe" && ok "4 video frames, one per step" ||
  fail "frames: $(cat "$work/a.probe")"
grep -q "^video: $work/a.mp4\$" "$work/a.log" && ok "says where the video is" || fail "no video: line"

# 2. An odd size: padded by one pixel each way; steps 1..2: two frames.
"$bin" render "$run" --steps 1:2 --frame-gauss 3:2 --frame-size 641x401 --out "$work/b" \
  --video "$work/b.mp4" >"$work/b.log" 2>&1 || { cat "$work/b.log"; fail "render 641x401 --video"; }
probe "$work/b.mp4" >"$work/b.probe" 2>&1
grep -qx 'width=642' "$work/b.probe" && grep -qx 'height=402' "$work/b.probe" &&
  grep -qx 'nb_read_frames=2' "$work/b.probe" && ok "641x401, steps 1:2: 2 frames of 642x402" ||
  fail "641x401: $(cat "$work/b.probe")"

# 3. Never over a file: refused before rendering, the file kept.
cp "$work/a.mp4" "$work/a.keep"
expect_refusal "video exists" "--video $work/a.mp4: exists; a video never replaces a file" \
  "$bin" render "$run" --steps 0:1 --out "$work/c" --video "$work/a.mp4"
cmp -s "$work/a.mp4" "$work/a.keep" && ok "the video there kept" || fail "the video there changed"
[ ! -e "$work/c/frames" ] && ok "nothing rendered" || fail "frames rendered before the refusal"

# 4. No ffmpeg on the PATH: refused, naming --video, nothing written.
expect_refusal "no ffmpeg" "--video $work/d.mp4: ffmpeg is not on the PATH" \
  env PATH=/nonexistent "$bin" render "$run" --steps 0:1 --out "$work/d" --video "$work/d.mp4"
[ ! -e "$work/d/frames" ] && [ ! -e "$work/d.mp4" ] && ok "no ffmpeg: nothing written" ||
  fail "no ffmpeg: files written"

# 5. Other refusals.
expect_refusal "without --steps" "--video .*: a video is of a step range, give --steps A:B" \
  "$bin" render "$run" --step 1 --out "$work/e" --video "$work/e.mp4"
expect_refusal "not mp4" "--video $work/f.avi: name an .mp4 file" \
  "$bin" render "$run" --steps 0:1 --out "$work/f" --video "$work/f.avi"
expect_refusal "no folder" "--video $work/nowhere/g.mp4: its folder .* does not exist" \
  "$bin" render "$run" --steps 0:1 --out "$work/g" --video "$work/nowhere/g.mp4"

# 6. Without --video: the frames, no video, and a line saying how.
"$bin" render "$run" --steps 0:1 --frame-size 320x240 --out "$work/h" >"$work/h.log" 2>&1 ||
  fail "render --steps 0:1"
grep -q "2 frames written (a video of them: --video FILE.mp4, with ffmpeg)" "$work/h.log" &&
  ok "no --video: says how" || fail "no --video: nothing said"
[ -z "$(find "$work/h" -name '*.mp4')" ] && ok "no --video: no video" || fail "a video without --video"
summary
