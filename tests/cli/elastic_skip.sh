#!/usr/bin/env bash
# material.elastic_skip (docs/performance.md, "Elastic skip"): on femxdem-tiny
# in steps small enough to be elastic, points are answered by the VE's
# elastic operator (ve_skipped > 0) and checked by the DEM every 2 commits
# (dem_steps > 0); the outputs are bit-identical at 1 and 2 threads, a run
# stopped after a checkpoint and resumed gives the same files, and a bad
# check_every is refused naming the key.
set -u
. "$(dirname "$0")/lib/harness.sh"
skip=(--set material.elastic_skip.enabled=true --set material.elastic_skip.check_every=2
      --set macro.load_step=1e-5 --set macro.axial_strain_target=6e-5)

# sum_column FILE NAME: the sum of macro.csv's column NAME.
sum_column() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i; next }
                        { s += $c } END { print s + 0 }' "$1"
}
# same RUN_A RUN_B: macro.csv (without wall_s, column 9), gauss.csv and ve_paths.bin
same() {
  cmp -s <(cut -d, -f1-8,10- "$1/macro.csv") <(cut -d, -f1-8,10- "$2/macro.csv") &&
    cmp -s "$1/gauss.csv" "$2/gauss.csv" && cmp -s "$1/ve_paths.bin" "$2/ve_paths.bin"
}

"$bin" run femxdem-tiny "${skip[@]}" --threads 1 --out "$work/t1" >"$work/t1.log" 2>&1 || { fail "run at 1 thread"; cat "$work/t1.log"; }
"$bin" run femxdem-tiny "${skip[@]}" --threads 2 --out "$work/t2" >"$work/t2.log" 2>&1 || { fail "run at 2 threads"; cat "$work/t2.log"; }
skipped=$(sum_column "$work/t1/macro.csv" ve_skipped)
steps=$(sum_column "$work/t1/macro.csv" dem_steps)
if [ "$skipped" -gt 0 ] && [ "$steps" -gt 0 ]; then ok "skip on: $skipped trials skipped, $steps DEM steps"
else fail "skip on: ve_skipped $skipped, dem_steps $steps (expected both > 0)"; fi
if same "$work/t1" "$work/t2"; then ok "1 and 2 threads: macro.csv, gauss.csv, ve_paths.bin bit-identical"
else fail "1 and 2 threads differ with the skip on"; fi

"$bin" run femxdem-tiny --set macro.load_step=1e-5 --set macro.axial_strain_target=6e-5 \
  --out "$work/off" >"$work/off.log" 2>&1 || fail "run with the skip off"
off=$(sum_column "$work/off/macro.csv" ve_skipped)
if [ "$off" -eq 0 ]; then ok "skip off: ve_skipped 0"; else fail "skip off: ve_skipped $off"; fi

"$bin" run femxdem-tiny "${skip[@]}" --out "$work/cut" --checkpoint-every 1 --stop-after-steps 3 \
  --threads 2 >"$work/cut.log" 2>&1
if [ -s "$work/cut/checkpoint.bin" ] &&
   "$bin" run femxdem-tiny "${skip[@]}" --resume "$work/cut/checkpoint.bin" --out "$work/cut" \
     --threads 1 >"$work/resume.log" 2>&1 && same "$work/t1" "$work/cut"; then
  ok "stopped after step 3 and resumed: the same files as the uninterrupted run"
else
  fail "checkpoint/resume with the skip on"; cat "$work/cut.log" "$work/resume.log" 2>/dev/null | tail -5
fi

"$bin" run femxdem-tiny --set material.elastic_skip.check_every=0 --out "$work/bad" \
  >"$work/bad.log" 2>&1
code=$?
if [ $code -eq 2 ] && grep -q "material.elastic_skip.check_every" "$work/bad.log"; then
  ok "check_every 0 refused: $(grep -o 'material.elastic_skip.check_every.*' "$work/bad.log" | head -c 160)"
else fail "check_every 0: exit $code"; cat "$work/bad.log"; fi
summary
