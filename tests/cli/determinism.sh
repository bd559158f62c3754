#!/usr/bin/env bash
# Same scene and seed give bit-identical output whatever the thread count;
# another seed gives a different packing.
set -eu
. "$(dirname "$0")/lib/harness.sh"
scene="$src/assets/scenes/cgm2-ve-small.json"
"$bin" run "$scene" --out "$work/a" --threads 1 >/dev/null 2>&1 || die "run at 1 thread"
"$bin" run "$scene" --out "$work/b" --threads 2 >/dev/null 2>&1 || die "run at 2 threads"
"$bin" run "$scene" --out "$work/c" --set seed=7 >/dev/null 2>&1 || die "run with seed 7"
same=1
cmp "$work/a/ve.csv" "$work/b/ve.csv" || same=0
for f in "$work"/a/snapshots/*; do cmp "$f" "$work/b/snapshots/$(basename "$f")" || same=0; done
if [ $same -eq 1 ]; then ok "1 and 2 threads: ve.csv and snapshots bit-identical"
else fail "1 and 2 threads give different outputs"; fi
if cmp -s "$work/a/ve.csv" "$work/c/ve.csv"; then fail "seed 7 gave the same output"
else ok "seed 7 gives another output"; fi
rows=$(wc -l <"$work/a/ve.csv")
if [ "$rows" -eq 52 ]; then ok "ve.csv: header + increments 0..50"
else fail "expected 52 lines (header + increments 0..50), got $rows"; fi
summary
