#!/usr/bin/env bash
# `femxdem keyframes DIR --every K` (docs/replay.md, "Keyframes"): one file
# per point under DIR/ve_keyframes/, the same files whatever --threads;
# `femxdem render DIR` then replays from the keyframe at or before the step
# and draws the same frame, byte for byte, as the replay from step 0; a
# keyframe file that is not the folder's (another point's) is not used and
# the frame is still the same. Bad options are refused (exit 2). Needs the
# headless renderer (the render half).
set -u
. "$(dirname "$0")/lib/harness.sh"

run=$work/run
"$bin" run femxdem-tiny --out "$run" >"$work/run.log" 2>&1 || die "run femxdem-tiny"

# frame NAME: render step 3 of two points into $work/NAME.png, its log in $work/NAME.log.
frame() {
  "$bin" render "$run" --step 3 --frame-gauss 3:2,6:1 --frame-size 800x400 --out "$work/$1" \
    >"$work/$1.log" 2>&1 || { fail "render $1: $(tail -n 2 "$work/$1.log")"; return 1; }
  cp "$work/$1/frames/render_step000003.png" "$work/$1.png"
}
frame full || die "render without keyframes"
grep -q "keyframe" "$work/full.log" && fail "render without keyframes mentions one"

"$bin" keyframes "$run" --every 2 --threads 1 >"$work/k1.log" 2>&1 || die "keyframes --threads 1"
n=$(ls "$run/ve_keyframes/" | wc -l)
[ "$n" -eq 32 ] && ok "keyframes: one file per point ($n), $(tail -n 1 "$work/k1.log")" ||
  fail "keyframes: $n files in ve_keyframes/, expected 32"
cp -r "$run/ve_keyframes" "$work/one_thread"
"$bin" keyframes "$run" --every 2 --threads 2 >"$work/k2.log" 2>&1 || die "keyframes --threads 2"
diff -r "$work/one_thread" "$run/ve_keyframes" >/dev/null &&
  ok "the keyframe files do not depend on --threads" || fail "keyframe files differ with --threads 2"

frame kf || die "render with keyframes"
if grep -q "element 3, gp 2 replayed from its keyframe at step 2" "$work/kf.log"; then
  ok "render starts from the keyframe at step 2"
else
  fail "render did not say it started from the keyframe"; cat "$work/kf.log"
fi
cmp -s "$work/full.png" "$work/kf.png" && ok "the frame from keyframes is the full replay's, byte for byte" ||
  fail "the frame from keyframes differs from the full replay's"

# Point 9's file (element 3, gp 2) replaced by point 20's: not used, said, same frame.
cp "$run/ve_keyframes/gp00020.bin" "$run/ve_keyframes/gp00009.bin"
frame foreign || die "render with a foreign keyframe file"
grep -q "gp00009.bin: the keyframes of another point; replayed from step 0" "$work/foreign.log" &&
  ok "another point's keyframe file is not used, and render says so" ||
  { fail "no note about the foreign keyframe file"; cat "$work/foreign.log"; }
cmp -s "$work/full.png" "$work/foreign.png" && ok "the frame is still the full replay's" ||
  fail "a foreign keyframe file changed the frame"

# expect2 NAME REGEX ARGS...: exit 2 and a message matching REGEX.
expect2() {
  local name=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$work/$name.out" 2>&1
  local code=$?
  if [ $code -eq 2 ] && grep -Eq -- "$pattern" "$work/$name.out"; then
    ok "$name: $(head -c 160 "$work/$name.out")"
  else
    fail "$name: exit $code"; cat "$work/$name.out"
  fi
}
expect2 every_zero '--every: expected a number of load steps ≥ 1' keyframes "$run" --every 0
expect2 every_beyond '--every 9: .* holds 3 load steps' keyframes "$run" --every 9
expect2 gauss_out '--gauss 99:1: the mesh has 8 elements' keyframes "$run" --every 1 --gauss 99:1
expect2 not_a_run 'scene.json is missing' keyframes "$work" --every 1

summary
