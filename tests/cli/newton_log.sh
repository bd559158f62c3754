#!/usr/bin/env bash
# --newton-log: every attempt's iterations, and the committed ones agree with
# macro.csv (one committed attempt per sub-step row, same iteration count and
# final FNORM/RNORM). A run forced to cut logs the cut attempts too.
set -eu
. "$(dirname "$0")/lib/harness.sh"
check() {  # $1 = out dir, $2 = log
  head -1 "$2" | grep -qx 'step,attempt,fraction,iteration,operator,force_ratio,disp_ratio,disp_error,outcome' ||
    die "header of $2"
  # Last row of each committed attempt: step, iterations, force ratio.
  awk -F, 'NR>1 && ($9 == "converged" || $9 == "flagged") { print $1, $4, $6 }' "$2" >"$work/committed"
  awk -F, 'NR>2 { print $1, $5, $10 }' "$1/macro.csv" >"$work/macro"
  [ "$(wc -l <"$work/committed")" -eq "$(wc -l <"$work/macro")" ] ||
    die "$(wc -l <"$work/committed") committed attempts for $(wc -l <"$work/macro") sub-steps"
  paste -d' ' "$work/committed" "$work/macro" | awk '{
    if ($1 != $4 || $2 != $5) { print "FAIL: step/iterations " $0; bad = 1 }
    d = $3 - $6; if (d < 0) d = -d
    if (d > 1e-5 * ($6 < 0 ? -$6 : $6) + 1e-12) { print "FAIL: force ratio " $0; bad = 1 }
  } END { exit bad }' || die "$2: committed attempts disagree with macro.csv"
  ok "$(basename "$2"): one committed attempt per macro.csv sub-step, same iterations and force ratio"
}
"$bin" run femxdem-tiny --out "$work/a" --newton-log "$work/a.csv" >"$work/a.log" 2>&1 ||
  { cat "$work/a.log"; die "plain run"; }
check "$work/a" "$work/a.csv"
grep -q ',cut$' "$work/a.csv" && die "the plain tiny run should not cut"
# One iteration allowed with a tolerance it cannot meet: every step is cut
# once, then accepted and flagged (accept_limit off: the norms are far out).
"$bin" run femxdem-tiny --out "$work/b" --newton-log "$work/b.csv" \
  --set macro.newton.max_iterations=1 --set macro.newton.tol_force=1e-12 --set macro.newton.tol_disp=1e-12 \
  --set macro.newton.max_cuts=1 --set macro.newton.accept_unconverged=true --set macro.newton.accept_limit=0 \
  >"$work/b.log" 2>&1 || { cat "$work/b.log"; die "forced-cut run"; }
check "$work/b" "$work/b.csv"
cuts=$(grep -c ',cut$' "$work/b.csv")
[ "$cuts" -eq 3 ] || die "expected 3 cut attempts (one per nominal step), got $cuts"
ok "the forced-cut run logs its 3 cut attempts"
summary
