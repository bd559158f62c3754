#!/usr/bin/env bash
# Non-finite numbers in a run's CSV outputs (issue 36, defect 13): a run
# writes none in macro.csv and gauss.csv, so a NaN or inf there is damage,
# and `femxdem report` refuses it (exit 2, the file, line and column named)
# instead of reporting silently changed numbers. A header-only gauss.csv is
# said to be one, not reported as missing.
set -u
. "$(dirname "$0")/lib/harness.sh"
cd "$work"

refused() {  # NAME REGEX ARGS...
  local name=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$name.out" 2>"$name.err"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit $code, expected 2: $(head -c 300 "$name.err")"; return; fi
  if ! grep -Eq -- "$pattern" "$name.err"; then fail "$name: message /$pattern/: $(head -c 300 "$name.err")"; return; fi
  ok "$name: $(head -c 200 "$name.err" | tr '\n' ' ')"
}
# set_cell FILE LINE COLUMN VALUE: one CSV cell replaced.
set_cell() {
  awk -F, -v l="$2" -v c="$3" -v v="$4" 'BEGIN { OFS = "," } NR == l { $c = v } { print }' "$1" >"$1.new" &&
    mv "$1.new" "$1"
}

"$bin" run femxdem-tiny --out run >/dev/null 2>&1 || die "the reference run"
cp -r run m && set_cell m/macro.csv 3 3 nan
refused macro_nan "m/macro.csv:3: q_over_sigma3 = 'nan' is not a finite number" report m --out rm
cp -r run mi && set_cell mi/macro.csv 2 2 -inf
refused macro_inf "mi/macro.csv:2: eps11 = '-inf' is not a finite number" report mi --out rmi
cp -r run g && set_cell g/gauss.csv 5 10 NaN
refused gauss_nan "g/gauss.csv:5: s11 = 'NaN' is not a finite number" report g --out rg
# The operator column is text, not a number: still read.
"$bin" report run --out ok >ok.out 2>ok.err && ok "an undamaged run is reported" ||
  fail "an undamaged run is reported: $(head -c 300 ok.err)"
cp -r run h && head -1 run/gauss.csv >h/gauss.csv
if "$bin" report h --out rh >rh.out 2>rh.err && grep -q "gauss.csv in .*h holds no rows (its header only)" rh/report.md &&
  ! grep -q "no gauss.csv in" rh/report.md; then
  ok "a header-only gauss.csv is said to be one"
else
  fail "a header-only gauss.csv: $(grep -m2 'gauss.csv' rh/report.md 2>&1) $(head -c 200 rh.err)"
fi
summary
