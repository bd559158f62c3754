#!/usr/bin/env bash
# macro.tangent.reuse_base: with continuing trials (femxdem-tiny's DEM VEs,
# trial_start last_iterate), a CTO at an evaluated iterate runs 4 VE calls per
# point instead of 5 (the iterate's own stress is the base), so an iteration
# with it costs 5 calls per point (4 + its evaluation), not 6. The first
# iteration of step 1 has no evaluated iterate yet: 6 either way. Counted in
# the Newton log's ve_calls column; femxdem-tiny has 32 Gauss points.
set -eu
. "$(dirname "$0")/lib/harness.sh"
"$bin" run femxdem-tiny --out "$work/a" --newton-log "$work/a.csv" >"$work/a.log" 2>&1 ||
  { cat "$work/a.log"; die "default run"; }
"$bin" run femxdem-tiny --out "$work/b" --newton-log "$work/b.csv" \
  --set macro.tangent.reuse_base=true >"$work/b.log" 2>&1 || { cat "$work/b.log"; die "reuse_base run"; }
# CTO rows past the first iteration of an attempt: their VE calls.
calls() { awk -F, 'NR > 1 && $5 == "cto" && $4 > 1 { print $11 }' "$1" | sort -u | tr '\n' ' '; }
[ "$(calls "$work/a.csv")" = "192 " ] && ok "default: a CTO iteration costs 6 calls per point (192)" ||
  fail "default CTO iterations cost $(calls "$work/a.csv")"
[ "$(calls "$work/b.csv")" = "160 " ] && ok "reuse_base: a CTO iteration costs 5 calls per point (160)" ||
  fail "reuse_base CTO iterations cost $(calls "$work/b.csv")"
first=$(awk -F, 'NR == 2 { print $11 }' "$work/b.csv")
[ "$first" = 192 ] && ok "reuse_base: the first iteration, with no evaluated iterate, runs its base (192)" ||
  fail "reuse_base: the first iteration cost $first"
# The run's macro.csv counts what the log does.
for r in a b; do
  log=$(awk -F, 'NR > 1 { s += $11 } END { print s }' "$work/$r.csv")
  csv=$(awk -F, 'NR > 1 { s += $15 } END { print s }' "$work/$r/macro.csv")
  [ "$log" = "$csv" ] && ok "$r: the log's VE calls ($log) are macro.csv's ve_calls" ||
    fail "$r: log $log VE calls, macro.csv $csv"
done
summary
