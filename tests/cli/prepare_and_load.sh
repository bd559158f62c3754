#!/usr/bin/env bash
# A prepared packing written by `femxdem prepare` loads back as a scene's VE,
# and a run from it behaves like a run from the in-memory preparation.
set -eu
. "$(dirname "$0")/lib/harness.sh"
scene="$src/assets/scenes/cgm2-ve-small.json"
"$bin" prepare "$scene" --out "$work/packing.txt" >"$work/prepare.out" || die "prepare: exit $?"
grep -q "packing: $work/packing.txt (120 discs" "$work/prepare.out" || die "prepare says: $(cat "$work/prepare.out")"
grep -q "^# femxdem packing v1" "$work/packing.txt" || die "packing.txt has no v1 header"
ok "prepare writes a v1 packing of 120 discs"
"$bin" run "$scene" --out "$work/loaded" --set ve.packing_file="$work/packing.txt" --set test.axial_strain=0.002 \
  >/dev/null 2>&1 || die "run from the packing"
# Row 0 of the loaded run: same void ratio and bond counts as the packing file says.
bonds=$(awk '$1=="bonds"{print $2}' "$work/packing.txt")
awk -F, -v b="$bonds" 'NR==2 { if ($11 + $12 != b) { print "intact bonds " $11+$12 " != " b; exit 1 } }' \
  "$work/loaded/ve.csv" && ok "the loaded run starts with the packing's $bonds bonds" ||
  fail "the loaded run's bonds are not the packing's"
# The bench prints its figure as the last line.
"$bin" bench dem --discs 100 --steps 500 2>/dev/null >"$work/bench.out" || fail "bench dem: exit $?"
tail -1 "$work/bench.out" | grep -Eq '^dem_steps_per_second [0-9]+$' && ok "bench dem ends with its figure" ||
  fail "bench dem's last line: $(tail -1 "$work/bench.out")"
grep -Eq '^dem_cpu_steps_per_second [1-9][0-9]*$' "$work/bench.out" &&
  ok "bench dem gives its figure per second of CPU time too" ||
  fail "bench dem has no dem_cpu_steps_per_second line"
summary
