#!/usr/bin/env bash
# A step range as numbered frames (issue 35, instruments): `femxdem render
# DIR --steps A:B` writes one PNG per committed load step from A to B,
# OUT/frames/frame-00001.png, ... in step order; each must be, byte for
# byte, the frame `femxdem render DIR --step N` writes for its step (the
# one-step route, an independent run of the same drawing). Without --video
# the command says how to make a video (render_video.sh tests --video).
# Bad ranges, and --steps with --step, are refused (exit 2),
# naming --steps and the allowed range.
set -u
. "$(dirname "$0")/lib/harness.sh"

expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$work/$name.stdout" 2>"$work/$name.stderr"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit code $code, expected 2"; cat "$work/$name.stderr"; return; fi
  if ! grep -Eq -- "$pattern" "$work/$name.stderr"; then
    fail "$name: message does not match /$pattern/:"; cat "$work/$name.stderr"; return
  fi
  ok "$name: $(head -c 200 "$work/$name.stderr")"
}

run=$work/run
"$bin" run femxdem-tiny --out "$run" >"$work/run.log" 2>&1 || die "run femxdem-tiny"
last=$(tail -n 1 "$run/macro.csv" | cut -d, -f1)
[ "$last" -ge 2 ] || die "femxdem-tiny: last step $last"
opts=(--frame-gauss 3:2 --frame-size 640x400)

# 1. Steps 0..last as frames 1..last+1.
if "$bin" render "$run" --steps "0:$last" "${opts[@]}" --out "$work/range" >"$work/range.log" 2>&1; then
  ok "render --steps 0:$last: $(grep -c '^frame: ' "$work/range.log") frames"
else
  cat "$work/range.log"
  die "render --steps 0:$last failed"
fi
n=$(ls "$work/range/frames" | grep -c '^frame-[0-9]\{5\}\.png$')
[ "$n" -eq $((last + 1)) ] && ok "$n numbered frames" || fail "$n frames, expected $((last + 1))"
grep -q "frame $((last + 1))/$((last + 1)) written" "$work/range.log" && ok "progress to $((last + 1))/$((last + 1))" ||
  fail "no progress line"
for k in $(seq 0 "$last"); do
  "$bin" render "$run" --step "$k" "${opts[@]}" --out "$work/one$k" >"$work/one$k.log" 2>&1 ||
    { fail "render --step $k"; continue; }
  f=$(printf '%s/range/frames/frame-%05d.png' "$work" $((k + 1)))
  if cmp -s "$f" "$(printf '%s/one%d/frames/render_step%06d.png' "$work" "$k" "$k")"; then
    ok "frame-$(printf %05d $((k + 1))).png = render --step $k"
  else
    fail "frame $((k + 1)) differs from render --step $k"
  fi
done
# The frames differ from step to step (the run moves).
cmp -s "$work/range/frames/frame-00001.png" "$work/range/frames/frame-00002.png" &&
  fail "frames 1 and 2 are the same picture" || ok "frames 1 and 2 differ"

# 2. A range inside: its first frame is its first step's.
"$bin" render "$run" --steps "1:2" "${opts[@]}" --out "$work/inner" >"$work/inner.log" 2>&1 ||
  fail "render --steps 1:2"
cmp -s "$work/inner/frames/frame-00001.png" "$work/one1/frames/render_step000001.png" &&
  ok "--steps 1:2: frame 1 is step 1's" || fail "--steps 1:2: frame 1 is not step 1's"
[ ! -e "$work/inner/frames/frame-00003.png" ] && ok "--steps 1:2: two frames" || fail "--steps 1:2: a third frame"

# 3. No video without --video (tests/cli/render_video.sh tests --video), and a line saying how.
[ -z "$(find "$work/range" -name '*.mp4')" ] && ok "no video without --video" || fail "a video without --video"
grep -q "frames written (a video of them: --video FILE.mp4, with ffmpeg)" "$work/range.log" &&
  ok "says how to make a video" || fail "nothing said about a video"

# 4. Refused.
expect_refusal "reversed range" "--steps '2:1': wants A:B, committed steps with 0 <= A <= B <= $last" \
  render "$run" --steps 2:1 --out "$work/bad1"
expect_refusal "past the run" "--steps '0:99': wants A:B.*<= $last" render "$run" --steps 0:99 --out "$work/bad2"
expect_refusal "not a range" "--steps 'x': wants A:B" render "$run" --steps x --out "$work/bad3"
expect_refusal "with --step" "--steps 0:1 and --step: give one" render "$run" --steps 0:1 --step 1 --out "$work/bad4"
summary
