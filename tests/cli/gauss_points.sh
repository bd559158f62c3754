#!/usr/bin/env bash
# macro.output.gauss_points: gauss.csv has rows for the listed Gauss points
# only, with the same values as a run writing all of them; the rest of the
# outputs are unchanged; a stopped and resumed run writes the same file; bad
# lists exit with code 2 naming the key and the element range; `femxdem
# report` refuses a run without every point, naming the key.
set -eu
. "$(dirname "$0")/lib/harness.sh"
list='macro.output.gauss_points=["3:2","1:1","8:4","3:2"]'
"$bin" run femxdem-tiny --out "$work/all" >"$work/all.log" 2>&1 || { cat "$work/all.log"; die "run all"; }
"$bin" run femxdem-tiny --out "$work/some" --set "$list" >"$work/some.log" 2>&1 ||
  { cat "$work/some.log"; die "run with a list"; }
# The all-points file filtered to those points (element column 2, gp column 3), header kept.
awk -F, 'NR == 1 || ($2 == 1 && $3 == 1) || ($2 == 3 && $3 == 2) || ($2 == 8 && $3 == 4)' \
  "$work/all/gauss.csv" >"$work/expected.csv"
[ "$(tail -n +2 "$work/expected.csv" | wc -l)" -eq 12 ] || die "expected 4 output steps x 3 points"
cmp "$work/expected.csv" "$work/some/gauss.csv" || die "gauss.csv is not the listed points' rows of the full run"
ok "gauss.csv holds the listed points' rows of the full run"
# Nothing else changes: macro.csv (but wall time, column 9), fabric.csv, the VTK points.
cut -d, -f1-8,10- "$work/all/macro.csv" >"$work/m_all"
cut -d, -f1-8,10- "$work/some/macro.csv" >"$work/m_some"
cmp "$work/m_all" "$work/m_some" || die "macro.csv differs"
cmp "$work/all/fabric.csv" "$work/some/fabric.csv" || die "fabric.csv differs"
cmp "$work/all/vtk/gauss_000003.vtu" "$work/some/vtk/gauss_000003.vtu" || die "VTK Gauss points differ"
ok "macro.csv, fabric.csv and the VTK Gauss points unchanged by the list"
# "all" is the default.
"$bin" run femxdem-tiny --out "$work/all2" --set 'macro.output.gauss_points="all"' >/dev/null 2>&1 || die "run \"all\""
cmp "$work/all/gauss.csv" "$work/all2/gauss.csv" || die "\"all\" is not the default"
ok "\"all\" is the default"

# Stopped after a checkpoint and resumed: the same gauss.csv.
set +e
"$bin" run femxdem-tiny --out "$work/cut" --set "$list" --checkpoint-every 1 --stop-after-steps 2 >/dev/null 2>&1
set -e
"$bin" run femxdem-tiny --out "$work/cut" --set "$list" --checkpoint-every 1 \
  --resume "$work/cut/checkpoint.bin" >"$work/cut.log" 2>&1 || { cat "$work/cut.log"; die "resume"; }
cmp "$work/some/gauss.csv" "$work/cut/gauss.csv" || die "gauss.csv differs after a resume"
ok "stopped and resumed: the same gauss.csv"

# The report needs every point.
set +e
"$bin" report "$work/some" >/dev/null 2>"$work/report.err"; code=$?
set -e
[ $code -eq 2 ] || die "report of a partial run: exit $code"
grep -q "macro.output.gauss_points" "$work/report.err" || { cat "$work/report.err"; die "report message"; }
ok "report refuses a run without every point, naming the key"

bad() {  # value, what the message must say
  set +e
  "$bin" run femxdem-tiny --out "$work/bad" --set "macro.output.gauss_points=$1" >/dev/null 2>"$work/bad.err"
  local code=$?
  set -e
  [ $code -eq 2 ] || die "gauss_points=$1: exit $code"
  grep -q "macro.output.gauss_points" "$work/bad.err" || { cat "$work/bad.err"; die "gauss_points=$1: key not named"; }
  grep -q "$2" "$work/bad.err" || { cat "$work/bad.err"; die "gauss_points=$1: no '$2'"; }
  [ ! -e "$work/bad" ] || die "gauss_points=$1: output folder created"
  ok "gauss_points=$1 refused: $2"
}
bad '["9:1"]' 'element 1 … 8'   # the tiny mesh has 8 elements
bad '["2:5"]' 'gp 1 … 4'
bad '["0:1"]' 'element 1 … 8'
bad '["3"]' 'ELEMENT:GP'
bad '[7]' 'ELEMENT:GP'
bad '[]' 'non-empty'
bad '"band"' '"all"'
summary
