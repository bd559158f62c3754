#!/usr/bin/env bash
# macro.regularisation "second_gradient" (docs/second-gradient.md) in the
# FEM×DEM run: femxdem-tiny converges every step with it at two moduli, is
# bit-identical at 1 and 2 threads and after a checkpoint, stop and resume,
# "none" is the classical run byte for byte, the presets' refresh_on_stall
# and accept_unconverged run with it, and a bad modulus is refused naming
# the key.
set -eu
. "$(dirname "$0")/lib/harness.sh"
sg="--set macro.regularisation=second_gradient"
for D in 1e3 1e8; do
  "$bin" run femxdem-tiny $sg --set macro.second_gradient.modulus=$D --out "$work/sg$D" --threads 1 \
    >"$work/sg$D.log" 2>&1 || { cat "$work/sg$D.log"; die "regularised run, D = $D"; }
  rows=$(tail -n +2 "$work/sg$D/macro.csv" | wc -l)
  [ "$rows" -eq 4 ] && ok "D = $D: 4 macro rows" || fail "D = $D: expected 4 macro rows, got $rows"
  awk -F, 'NR>1 && ($7 != 1 || $12 != 0) { print "step " $1 " not converged or cut"; bad=1 } END { exit bad }' \
    "$work/sg$D/macro.csv" && ok "D = $D: every step converged uncut" || fail "D = $D: a step did not converge"
done
"$bin" run femxdem-tiny $sg --set macro.second_gradient.modulus=1e8 --out "$work/sg2" --threads 2 \
  >"$work/sg2.log" 2>&1 || { cat "$work/sg2.log"; die "regularised run at 2 threads"; }
cut -d, -f1-8,10- "$work/sg1e8/macro.csv" >"$work/m1"
cut -d, -f1-8,10- "$work/sg2/macro.csv" >"$work/m2"
cmp "$work/m1" "$work/m2" && cmp "$work/sg1e8/gauss.csv" "$work/sg2/gauss.csv" &&
  ok "regularised: 1 and 2 threads bit-identical" || fail "regularised: 1 and 2 threads differ"
# "none" (the default) is the classical model.
"$bin" run femxdem-tiny --out "$work/fg" >"$work/fg.log" 2>&1 || die "classical run"
"$bin" run femxdem-tiny --set macro.regularisation=none --out "$work/none" >"$work/none.log" 2>&1 ||
  die "run with regularisation none"
cut -d, -f1-8,10- "$work/fg/macro.csv" >"$work/mf"
cut -d, -f1-8,10- "$work/none/macro.csv" >"$work/mn"
cmp "$work/mf" "$work/mn" && cmp "$work/fg/gauss.csv" "$work/none/gauss.csv" &&
  ok "regularisation none: the classical outputs" || fail "regularisation none changes the outputs"
if "$bin" run femxdem-tiny $sg --set macro.second_gradient.modulus=0 --out "$work/bad" >"$work/bad.log" 2>&1; then
  fail "modulus 0 accepted"
else
  grep -q 'macro.second_gradient.modulus.*(0, 1e+*12]' "$work/bad.log" && ok "modulus 0 refused with key and range" ||
    { cat "$work/bad.log"; fail "modulus 0: message lacks the key or range"; }
fi
# The presets' stall refresh runs with it.
"$bin" run femxdem-tiny $sg --set macro.second_gradient.modulus=1e3 --set macro.newton.refresh_on_stall=5 \
  --out "$work/rs" >"$work/rs.log" 2>&1 || { cat "$work/rs.log"; die "regularised run with refresh_on_stall"; }
awk -F, 'NR>1 && $7 != 1 { print "step " $1 " not converged"; bad=1 } END { exit bad }' "$work/rs/macro.csv" &&
  ok "refresh_on_stall with the second gradient: every step converged" ||
  fail "refresh_on_stall with the second gradient: a step did not converge"
# accept_unconverged takes the steps two iterations cannot converge, flags
# them in macro.csv and says so when the run ends.
"$bin" run femxdem-tiny $sg --set macro.newton.accept_unconverged=true --set macro.newton.accept_limit=0 \
  --set macro.newton.max_iterations=2 --set macro.newton.max_cuts=0 --out "$work/acc" >"$work/acc.log" 2>&1 ||
  { cat "$work/acc.log"; die "accept_unconverged with the second gradient"; }
awk -F, 'NR>1 && $1 > 0 && $7 != 0 { bad=1 } NR>1 && $1 > 0 { n++ } END { exit bad || n != 3 }' "$work/acc/macro.csv" &&
  ok "accept_unconverged with the second gradient: 3 steps, each flagged" ||
  { cat "$work/acc/macro.csv"; fail "accept_unconverged with the second gradient: expected 3 flagged rows"; }
"$bin" report "$work/sg1e3" >"$work/rep.log" 2>&1 || { cat "$work/rep.log"; die "report of a regularised run"; }
grep -q '| macro model | 2 x 4 Q8 elements, local second gradient, D = 1000 N' "$work/sg1e3/report.md" &&
  ok "report.md names the model and D" || { grep macro "$work/sg1e3/report.md"; fail "report.md: no model row"; }
grep -q 'warning: 3 of 3 steps were accepted unconverged' "$work/acc.log" &&
  ok "the flagged steps are named when the run ends" || { cat "$work/acc.log"; fail "no warning for flagged steps"; }
# Checkpoint after one step, stop, resume: the files of the uninterrupted run.
"$bin" run femxdem-tiny $sg --set macro.second_gradient.modulus=1e8 --out "$work/ck" --threads 1 \
  --checkpoint-every 1 --stop-after-steps 1 >"$work/ck.log" 2>&1 || : # it stops as abruptly as a kill
[ -s "$work/ck/checkpoint.bin" ] || { cat "$work/ck.log"; die "no checkpoint after one step"; }
"$bin" run femxdem-tiny $sg --set macro.second_gradient.modulus=1e8 --resume "$work/ck/checkpoint.bin" \
  --out "$work/ck" --threads 1 >"$work/ck2.log" 2>&1 || { cat "$work/ck2.log"; die "resume"; }
cut -d, -f1-8,10- "$work/ck/macro.csv" >"$work/mc"
cmp "$work/m1" "$work/mc" && cmp "$work/sg1e8/gauss.csv" "$work/ck/gauss.csv" &&
  ok "regularised: checkpoint, stop and resume give the uninterrupted outputs" ||
  fail "regularised: the resumed run differs"
summary
