#!/usr/bin/env bash
# The study scripts of bench/ on femxdem-tiny (seconds, not the hours of the
# real studies), so that they keep running as the program changes:
#   speed-ablation.sh: the reference (scalar kernel, tight rest) and the same
#     with the batched kernel give macro.csv bit for bit but wall_s (the two
#     kernels are the same arithmetic), the shipped configuration spends
#     fewer DEM steps than the tight rest, and ensemble_table.py tabulates
#     the three;
#   mesh-study.sh: two meshes, classical and regularised, each run converged
#     and tabulated by mesh_study.py.
set -eu
. "$(dirname "$0")/lib/harness.sh"
export FEMXDEM_BIN=$bin
SCENE=femxdem-tiny VARIANTS="reference batched-rest shipped" \
  bash "$src/bench/speed-ablation.sh" "$work/abl" 1 >"$work/abl.log" 2>&1 || die "speed-ablation.sh: $(cat "$work/abl.log")"
strip() { python3 -c "
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
w = rows[0].index('wall_s')
for r in rows: print(','.join(x for i, x in enumerate(r) if i != w))" "$1"; }
[ "$(strip "$work/abl/s1-reference/macro.csv")" = "$(strip "$work/abl/s1-batched-rest/macro.csv")" ] &&
  ok "scalar and batched kernels: the same macro.csv" || fail "the two kernels' macro.csv differ"
dem() { python3 -c "
import csv, sys
print(sum(int(r['dem_steps']) for r in csv.DictReader(open(sys.argv[1]))))" "$1"; }
[ "$(dem "$work/abl/s1-shipped/macro.csv")" -lt "$(dem "$work/abl/s1-reference/macro.csv")" ] &&
  ok "the shipped relaxation spends fewer DEM steps than the tight rest" ||
  fail "DEM steps: shipped $(dem "$work/abl/s1-shipped/macro.csv"), reference $(dem "$work/abl/s1-reference/macro.csv")"
python3 "$src/bench/ensemble_table.py" "$work/abl" reference batched-rest shipped >"$work/abl.md" ||
  die "ensemble_table.py: $(cat "$work/abl.md")"
grep -q '^1 packings with every variant finished: \[1\]' "$work/abl.md" &&
  [ "$(grep -cE '^\| (reference|batched-rest|shipped) \|' "$work/abl.md")" -eq 3 ] &&
  ok "ensemble_table.py: the three configurations" || fail "ensemble table: $(cat "$work/abl.md")"
SCENE=femxdem-tiny PRESET= MESHES="2x4 4x8" MODULI=1e3 \
  bash "$src/bench/mesh-study.sh" "$work/mesh" 1 >"$work/mesh.log" 2>&1 || die "mesh-study.sh: $(cat "$work/mesh.log")"
python3 "$src/bench/mesh_study.py" "$work"/mesh/*-s*-*x? >"$work/mesh.md" || die "mesh_study.py"
for run in none-s1-2x4 D1e3-s1-2x4 none-s1-4x8 D1e3-s1-4x8; do
  grep -qE "^\| $run \| .* \| [0-9]+, yes \|" "$work/mesh.md" && ok "mesh study: $run converged" ||
    fail "mesh study: $run: $(grep -E "^\| $run " "$work/mesh.md" || echo missing)"
done
summary
