#!/usr/bin/env bash
# Same scene and seed give bit-identical output whatever the thread count;
# another seed gives a different packing.
set -eu
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene="$src/assets/scenes/cgm2-ve-small.json"
"$bin" run "$scene" --out "$work/a" --threads 1 >/dev/null 2>&1
"$bin" run "$scene" --out "$work/b" --threads 2 >/dev/null 2>&1
"$bin" run "$scene" --out "$work/c" --set seed=7 >/dev/null 2>&1
cmp "$work/a/ve.csv" "$work/b/ve.csv"
for f in "$work"/a/snapshots/*; do cmp "$f" "$work/b/snapshots/$(basename "$f")"; done
if cmp -s "$work/a/ve.csv" "$work/c/ve.csv"; then echo "FAIL: seed 7 gave the same output"; exit 1; fi
rows=$(wc -l <"$work/a/ve.csv")
[ "$rows" -eq 52 ] || { echo "FAIL: expected 52 lines (header + increments 0..50), got $rows"; exit 1; }
echo "3 passed, 0 failed"
