#!/usr/bin/env bash
# The tiny FEM×DEM run completes, converges every step, writes its outputs,
# and is bit-identical at 1 and 2 threads (all columns but wall time).
set -eu
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" run femxdem-tiny --out "$work/t1" --threads 1 >"$work/t1.log" 2>&1
"$bin" run femxdem-tiny --out "$work/t2" --threads 2 >"$work/t2.log" 2>&1
for d in t1 t2; do
  for f in macro.csv gauss.csv mesh.pvd gauss_points.pvd scene.json; do
    [ -s "$work/$d/$f" ] || { echo "FAIL: $d/$f missing"; exit 1; }
  done
done
# 3 steps + step 0, all converged.
rows=$(tail -n +2 "$work/t1/macro.csv" | wc -l)
[ "$rows" -eq 4 ] || { echo "FAIL: expected 4 macro rows, got $rows"; exit 1; }
awk -F, 'NR>1 && $7 != 1 { print "FAIL: step " $1 " not converged"; bad=1 } END { exit bad }' "$work/t1/macro.csv"
# q/σ3 grows in the elastic range of the tiny test.
awk -F, 'NR>2 { if ($3 <= prev) { print "FAIL: q/s3 not increasing at step " $1; bad=1 } } NR>1 { prev=$3 } END { exit bad }' "$work/t1/macro.csv"
# Thread count changes nothing (wall_s is column 9).
cut -d, -f1-8,10- "$work/t1/macro.csv" >"$work/m1"
cut -d, -f1-8,10- "$work/t2/macro.csv" >"$work/m2"
cmp "$work/m1" "$work/m2"
cmp "$work/t1/gauss.csv" "$work/t2/gauss.csv"
echo "4 passed, 0 failed"
