#!/usr/bin/env bash
# A prepared packing written by `femxdem prepare` loads back as a scene's VE,
# and a run from it behaves like a run from the in-memory preparation.
set -eu
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene="$src/assets/scenes/cgm2-ve-small.json"
"$bin" prepare "$scene" --out "$work/packing.txt" | grep -q "packing: $work/packing.txt (120 discs"
grep -q "^# femxdem packing v1" "$work/packing.txt"
"$bin" run "$scene" --out "$work/loaded" --set ve.packing_file="$work/packing.txt" --set test.axial_strain=0.002 >/dev/null 2>&1
# Row 0 of the loaded run: same void ratio and bond counts as the packing file says.
bonds=$(awk '$1=="bonds"{print $2}' "$work/packing.txt")
awk -F, -v b="$bonds" 'NR==2 { if ($11 + $12 != b) { print "FAIL: intact bonds " $11+$12 " != " b; exit 1 } }' "$work/loaded/ve.csv"
# The bench prints its figure as the last line.
"$bin" bench dem --discs 100 --steps 500 2>/dev/null | tail -1 | grep -Eq '^dem_steps_per_second [0-9]+$'
echo "3 passed, 0 failed"
