#!/usr/bin/env bash
# macro.output.keyframes_every K (docs/replay.md, "Keyframes written by the
# run"): the run writes, as it goes, the keyframe files `femxdem keyframes
# DIR --every K` writes after it: the same bytes, so `render DIR --step S`
# replays from them and draws the same frame; only the points of
# macro.output.gauss_points when it lists some; a run killed after a
# checkpoint and resumed (in its folder or another) ends with the
# uninterrupted run's files; off (0, the default) nothing is written; a bad
# value is refused naming the key. Needs the headless renderer.
set -u
. "$(dirname "$0")/lib/harness.sh"

kf="macro.output.keyframes_every=1"

# 1. A run with keyframes every load step, and the same run's keyframes made afterwards.
"$bin" run femxdem-tiny --set "$kf" --out "$work/live" >"$work/live.log" 2>&1 || die "run with $kf"
n=$(ls "$work/live/ve_keyframes/" 2>/dev/null | wc -l)
[ "$n" -eq 32 ] && ok "the run wrote one keyframe file per point ($n)" ||
  fail "the run wrote $n files in ve_keyframes/, expected 32"
cp -r "$work/live" "$work/after"
rm -r "$work/after/ve_keyframes"
"$bin" keyframes "$work/after" --every 1 >"$work/after.log" 2>&1 || die "femxdem keyframes"
diff -r "$work/live/ve_keyframes" "$work/after/ve_keyframes" >/dev/null &&
  ok "the run's keyframe files are femxdem keyframes' files, byte for byte" ||
  fail "the run's keyframe files differ from those femxdem keyframes writes"

# frame DIR NAME: render step 2 of element 3 gp 2 (point 9) into $work/NAME.png.
frame() {
  "$bin" render "$1" --step 2 --frame-gauss 3:2 --frame-views ve --frame-size 400x400 \
    --out "$work/$2" >"$work/$2.log" 2>&1 || { fail "render $2: $(tail -n 2 "$work/$2.log")"; return 1; }
  cp "$work/$2/frames/render_step000002.png" "$work/$2.png"
}
frame "$work/live" live_frame && frame "$work/after" after_frame || die "render from keyframes"
grep -q "element 3, gp 2 replayed from its keyframe at step 2" "$work/live_frame.log" &&
  ok "render replays from the run's keyframe at step 2" ||
  { fail "render did not start from the run's keyframe"; cat "$work/live_frame.log"; }
cmp -s "$work/live_frame.png" "$work/after_frame.png" &&
  ok "the frame from the run's keyframes is the one from femxdem keyframes', byte for byte" ||
  fail "the frames from the two keyframe sets differ"
rm -r "$work/after/ve_keyframes"
frame "$work/after" full_frame || die "render without keyframes"
cmp -s "$work/live_frame.png" "$work/full_frame.png" &&
  ok "and the full replay's from step 0" || fail "the frame from keyframes differs from the full replay's"

# 2. Only the listed points.
"$bin" run femxdem-tiny --set "$kf" --set 'macro.output.gauss_points=["3:2","6:1"]' \
  --out "$work/listed" >"$work/listed.log" 2>&1 || die "run with gauss_points"
files=$(cd "$work/listed/ve_keyframes" && ls | tr '\n' ' ')
[ "$files" = "gp00009.bin gp00020.bin " ] && ok "gauss_points [3:2, 6:1]: keyframes of points 9 and 20 only" ||
  fail "gauss_points [3:2, 6:1]: ve_keyframes/ holds: $files"
cp -r "$work/listed" "$work/listed_after"
rm -r "$work/listed_after/ve_keyframes"
"$bin" keyframes "$work/listed_after" --every 1 --gauss 3:2,6:1 >"$work/listed_after.log" 2>&1 ||
  die "femxdem keyframes --gauss"
diff -r "$work/listed/ve_keyframes" "$work/listed_after/ve_keyframes" >/dev/null &&
  ok "the listed points' files are femxdem keyframes --gauss 3:2,6:1's" ||
  fail "the listed points' files differ from femxdem keyframes --gauss 3:2,6:1's"

# 3. Killed after the checkpoint of step 1, resumed here and in another folder.
"$bin" run femxdem-tiny --set "$kf" --out "$work/killed" --checkpoint-every 1 --stop-after-steps 1 \
  >"$work/killed.log" 2>&1
[ $? -eq 137 ] || die "--stop-after-steps 1 did not stop the run"
cp -r "$work/killed" "$work/killed_copy"
"$bin" run femxdem-tiny --set "$kf" --resume "$work/killed/checkpoint.bin" --out "$work/killed" \
  --checkpoint-every 1 >"$work/resume_here.log" 2>&1 || die "resume in the folder"
diff -r "$work/live/ve_keyframes" "$work/killed/ve_keyframes" >/dev/null &&
  ok "resumed in its folder: the uninterrupted run's keyframe files" ||
  fail "resumed in its folder: the keyframe files differ from the uninterrupted run's"
"$bin" run femxdem-tiny --set "$kf" --resume "$work/killed_copy/checkpoint.bin" --out "$work/elsewhere" \
  >"$work/resume_elsewhere.log" 2>&1 || die "resume in another folder"
diff -r "$work/live/ve_keyframes" "$work/elsewhere/ve_keyframes" >/dev/null &&
  ok "resumed in another folder: the uninterrupted run's keyframe files" ||
  fail "resumed in another folder: the keyframe files differ from the uninterrupted run's"
frame "$work/elsewhere" resumed_frame &&
  cmp -s "$work/live_frame.png" "$work/resumed_frame.png" &&
  ok "the resumed run's keyframes draw the same frame" || fail "the resumed run's frame differs"

# A branch from that checkpoint (another tol_force: another scene) keeps the
# parent's keyframe of step 1 (the paths up to it are the parent's) and
# writes its own after; render uses both.
"$bin" run femxdem-tiny --set "$kf" --set macro.newton.tol_force=0.01 \
  --resume "$work/killed_copy/checkpoint.bin" --branch --out "$work/branch" >"$work/branch.log" 2>&1 ||
  die "branch from the checkpoint"
for s in 1 3; do
  "$bin" render "$work/branch" --step $s --frame-gauss 3:2 --frame-views ve --out "$work/branch_$s" \
    >"$work/branch_$s.log" 2>&1 || fail "render the branch at step $s"
  grep -q "element 3, gp 2 replayed from its keyframe at step $s" "$work/branch_$s.log" &&
    ok "the branch's step $s replays from its keyframe" ||
    { fail "the branch's step $s did not start from a keyframe"; cat "$work/branch_$s.log"; }
done

# 4. Off by default; a fresh run clears an earlier run's keyframes.
"$bin" run femxdem-tiny --out "$work/live" >"$work/off.log" 2>&1 || die "run without the key"
[ ! -e "$work/live/ve_keyframes" ] && ok "without the key no keyframes (an earlier run's removed)" ||
  fail "a run without the key left ve_keyframes/: $(ls "$work/live/ve_keyframes" | head -3)"

# 5. Bad values, refused before the folder is touched.
expect2() {
  local name=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$work/$name.out" 2>&1
  local code=$?
  if [ $code -eq 2 ] && grep -Eq -- "$pattern" "$work/$name.out"; then
    ok "$name: $(head -c 200 "$work/$name.out")"
  else
    fail "$name: exit $code"; cat "$work/$name.out"
  fi
}
expect2 negative 'macro.output.keyframes_every' run femxdem-tiny --set macro.output.keyframes_every=-1 \
  --out "$work/bad1"
expect2 without_paths 'macro.output.keyframes_every.*needs ve_paths: true' run femxdem-tiny \
  --set macro.output.keyframes_every=2 --set macro.output.ve_paths=false --out "$work/bad2"
[ ! -e "$work/bad1" ] && [ ! -e "$work/bad2" ] && ok "nothing written for a bad value" ||
  fail "a refused run left its folder"

summary
