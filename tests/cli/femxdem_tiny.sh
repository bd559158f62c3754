#!/usr/bin/env bash
# The tiny FEM×DEM run completes, converges every step, writes its outputs,
# and is bit-identical at 1 and 2 threads (all columns but wall time).
set -eu
. "$(dirname "$0")/lib/harness.sh"
"$bin" run femxdem-tiny --out "$work/t1" --threads 1 >"$work/t1.log" 2>&1 || { cat "$work/t1.log"; die "run at 1 thread"; }
"$bin" run femxdem-tiny --out "$work/t2" --threads 2 >"$work/t2.log" 2>&1 || { cat "$work/t2.log"; die "run at 2 threads"; }
for d in t1 t2; do
  for f in macro.csv gauss.csv mesh.pvd gauss_points.pvd scene.json; do
    [ -s "$work/$d/$f" ] || die "$d/$f missing"
  done
done
ok "outputs written at 1 and 2 threads"
# 3 steps + step 0, all converged.
rows=$(tail -n +2 "$work/t1/macro.csv" | wc -l)
[ "$rows" -eq 4 ] && ok "4 macro rows (step 0 and 3 load steps)" || fail "expected 4 macro rows, got $rows"
awk -F, 'NR>1 && $7 != 1 { print "step " $1 " not converged"; bad=1 } END { exit bad }' "$work/t1/macro.csv" &&
  ok "every step converged" || fail "a step did not converge"
# q/σ3 grows in the elastic range of the tiny test.
awk -F, 'NR>2 { if ($3 <= prev) { print "q/s3 not increasing at step " $1; bad=1 } } NR>1 { prev=$3 } END { exit bad }' \
  "$work/t1/macro.csv" && ok "q/sigma3 increases" || fail "q/sigma3 does not increase"
# Thread count changes nothing (wall_s is column 9).
cut -d, -f1-8,10- "$work/t1/macro.csv" >"$work/m1"
cut -d, -f1-8,10- "$work/t2/macro.csv" >"$work/m2"
cmp "$work/m1" "$work/m2" && cmp "$work/t1/gauss.csv" "$work/t2/gauss.csv" &&
  ok "1 and 2 threads: macro.csv (but wall_s) and gauss.csv bit-identical" || fail "1 and 2 threads differ"
summary
