#!/usr/bin/env bash
# Checkpoint and restart (docs/checkpoint.md): a femxdem-tiny run killed after
# a checkpoint and resumed leaves the same files, byte for byte, as one that
# never stopped (macro.csv without its measured wall_s column); corrupt,
# truncated and other-scene checkpoints are refused with exit code 2.
set -u
. "$(dirname "$0")/lib/harness.sh"

# Every file of the reference folder $1 is in $2 with the same bytes (macro.csv
# without column 9, wall_s); $2 holds nothing else but checkpoint.bin.
same_outputs() {
  local ref=$1 got=$2 name=$3 bad=0 f
  while IFS= read -r f; do
    if [ ! -f "$got/$f" ]; then echo "  $name: $f missing"; bad=1; continue; fi
    # steps.bin holds each step's measured wall time too: the unit test
    # "step journal: a resumed run's journal is the uninterrupted run's" compares the rest.
    if [ "$f" = steps.bin ]; then
      [ -s "$got/$f" ] || { echo "  $name: $f empty"; bad=1; }
    elif [ "$f" = macro.csv ]; then
      cmp -s <(cut -d, -f1-8,10- "$ref/$f") <(cut -d, -f1-8,10- "$got/$f") || { echo "  $name: $f differs"; bad=1; }
    else
      cmp -s "$ref/$f" "$got/$f" || { echo "  $name: $f differs"; bad=1; }
    fi
  done < <(cd "$ref" && find . -type f | sed 's|^\./||' | sort)
  local extra
  extra=$(cd "$got" && find . -type f | sed 's|^\./||' | sort | comm -13 <(cd "$ref" && find . -type f | sed 's|^\./||' | sort) - | grep -vx checkpoint.bin)
  if [ -n "$extra" ]; then echo "  $name: extra files: $extra"; bad=1; fi
  [ $bad -eq 0 ]
}

# expect_refusal NAME REGEX ARGS...: exit code 2, message matching, no output folder.
expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  local out="$work/refused-$name"
  "$bin" "$@" --out "$out" >"$work/$name.stdout" 2>"$work/$name.stderr"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit code $code, expected 2"; cat "$work/$name.stderr"; return; fi
  if ! grep -Eq "$pattern" "$work/$name.stderr"; then
    fail "$name: message does not match /$pattern/:"; cat "$work/$name.stderr"; return
  fi
  if [ -e "$out" ]; then fail "$name: output folder was created"; return; fi
  ok "$name: $(head -c 240 "$work/$name.stderr")"
}

# 1. The uninterrupted reference.
if "$bin" run femxdem-tiny --out "$work/ref" --threads 2 >"$work/ref.log" 2>&1; then
  ok "uninterrupted run"
else
  fail "uninterrupted run"; cat "$work/ref.log"
fi

# 2. kill -9 as soon as the first checkpoint exists, then resume. If the run
#    finishes before it can be killed (a very fast machine), fall back to the
#    hidden --stop-after-steps, which exits as abruptly as a kill.
"$bin" run femxdem-tiny --out "$work/killed" --checkpoint-every 1 --threads 2 >"$work/killed.log" 2>&1 &
pid=$!
for _ in $(seq 1 6000); do
  [ -e "$work/killed/checkpoint.bin" ] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.005
done
kill -9 $pid 2>/dev/null
{ wait $pid; } 2>/dev/null
code=$?
how="kill -9"
if [ $code -eq 0 ]; then
  how="--stop-after-steps 1 (the run ended before the kill)"
  rm -rf "$work/killed"
  "$bin" run femxdem-tiny --out "$work/killed" --checkpoint-every 1 --stop-after-steps 1 --threads 2 \
    >"$work/killed.log" 2>&1
  code=$?
fi
if [ $code -ne 0 ] && [ -s "$work/killed/checkpoint.bin" ]; then
  ok "interrupted by $how (exit $code) with a checkpoint"
else
  fail "interrupted by $how: exit $code, checkpoint $(ls -l "$work/killed/checkpoint.bin" 2>&1)"
fi
# The files at the interruption hold a prefix of the reference's steps.
rows=$(($(wc -l <"$work/killed/macro.csv" 2>/dev/null || echo 1) - 1))
if [ "$rows" -ge 2 ] && cmp -s <(cut -d, -f1-8,10- "$work/killed/macro.csv") \
                               <(cut -d, -f1-8,10- "$work/ref/macro.csv" | head -n $((rows + 1))); then
  ok "macro.csv at the interruption: steps 0..$((rows - 1)), as in the reference"
else
  fail "macro.csv at the interruption is not a prefix of the reference ($rows rows)"
fi
cp "$work/killed/checkpoint.bin" "$work/step-checkpoint.bin"
if "$bin" run femxdem-tiny --resume "$work/killed/checkpoint.bin" --out "$work/killed" --checkpoint-every 1 \
     --threads 1 >"$work/resume.log" 2>&1; then
  grep -q "resuming from" "$work/resume.log" && ok "resumed: $(grep -o 'resuming from.*' "$work/resume.log" | sed "s|$work/||")" \
    || fail "resume did not say it resumed"
else
  fail "resume failed"; cat "$work/resume.log"
fi
if same_outputs "$work/ref" "$work/killed" killed; then ok "resumed outputs are byte-identical to the uninterrupted run"
else fail "resumed outputs differ from the uninterrupted run"; fi

# 3. Deterministic interruption after step 2 (--stop-after-steps), resumed
#    with --out defaulting to the checkpoint's folder.
"$bin" run femxdem-tiny --out "$work/stop2" --checkpoint-every 2 --stop-after-steps 2 >"$work/stop2.log" 2>&1
code=$?
if [ $code -eq 137 ]; then ok "--stop-after-steps 2 exits 137"; else fail "--stop-after-steps 2 exit $code"; fi
if "$bin" run femxdem-tiny --resume "$work/stop2/checkpoint.bin" >"$work/resume2.log" 2>&1 &&
   same_outputs "$work/ref" "$work/stop2" stop2; then
  ok "resumed from step 2 (no --out): byte-identical outputs"
else
  fail "resume from step 2"; cat "$work/resume2.log"
fi

# 4. Refusals.
ck="$work/step-checkpoint.bin"
size=$(wc -c <"$ck")
cp "$ck" "$work/flipped.bin"
off=$((size / 2))
byte=$(od -An -tu1 -j $off -N 1 "$work/flipped.bin" | tr -d ' ')
printf "\\$(printf %03o $((byte ^ 0x10)))" | dd of="$work/flipped.bin" bs=1 seek=$off conv=notrunc status=none
expect_refusal flipped_byte "checkpoint .*flipped\.bin: checksum mismatch" run femxdem-tiny --resume "$work/flipped.bin"
head -c $((size - 100)) "$ck" >"$work/truncated.bin"
expect_refusal truncated "checkpoint .*truncated\.bin: truncated" run femxdem-tiny --resume "$work/truncated.bin"
cp "$ck" "$work/version.bin"
printf '\x63' | dd of="$work/version.bin" bs=1 seek=8 conv=notrunc status=none
expect_refusal other_version "version\.bin: checkpoint format version 99 is newer than this femxdem reads \(version 3\)" \
  run femxdem-tiny --resume "$work/version.bin"
expect_refusal not_a_checkpoint "bad magic" run femxdem-tiny --resume "$work/ref/macro.csv"
expect_refusal missing_file "cannot open" run femxdem-tiny --resume "$work/nothing.bin"
expect_refusal other_overrides "written for another scene \('femxdem-tiny'" \
  run femxdem-tiny --set seed=2 --resume "$ck"
if "$bin" run elastic-biaxial --out "$work/elastic" --checkpoint-every 5 >"$work/elastic.log" 2>&1 &&
   [ -s "$work/elastic/checkpoint.bin" ]; then
  ok "elastic-biaxial writes a checkpoint"
else
  fail "elastic-biaxial with --checkpoint-every"; cat "$work/elastic.log"
fi
expect_refusal other_scene "written for another scene \('elastic-biaxial'.*not for this one \('femxdem-tiny'" \
  run femxdem-tiny --resume "$work/elastic/checkpoint.bin"
expect_refusal ve_scene "are for \"fem-biaxial\" scenes" run cgm2-ve-small --checkpoint-every 1

summary
