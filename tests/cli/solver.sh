#!/usr/bin/env bash
# The solver benches and the no-silent-compromise rule on femxdem-tiny:
#  - bench solver compares two strategies that both converge: the band of a
#    run against itself is 100 % in common, 0° apart, 0 % in q; its table is
#    written; two strategies' runs are complete run directories; when one
#    strategy stops, the other still runs;
#  - bench floor reports finite, non-negative noise on a small VE;
#  - a step that cannot converge stops the run with exit 3 and a message
#    naming the step, the norms and the knobs, and nothing flagged.
set -eu
. "$(dirname "$0")/lib/harness.sh"

# A against itself: the comparison must find no difference at all.
"$bin" bench solver --scene femxdem-tiny --out "$work/same" --b macro.output_every=1 >"$work/same.log" 2>&1 ||
  { cat "$work/same.log"; die "bench solver (same strategy)"; }
grep -qx 'band_common 1.0000' "$work/same.log" || { cat "$work/same.log"; die "band of a run against itself"; }
ok "a run against itself: the same band"
grep -qx 'max_q_difference 0.0000' "$work/same.log" || die "q of a run against itself"
ok "a run against itself: the same q"
grep -qx 'flagged 0 0' "$work/same.log" || die "flagged steps in femxdem-tiny"
ok "a run against itself: nothing flagged"
[ -f "$work/same/solver.md" ] && [ -f "$work/same/a/macro.csv" ] && [ -f "$work/same/b/gauss.csv" ] ||
  die "bench solver outputs"
ok "bench solver writes solver.md and both runs"
# Two strategies (the default B: the CTO at every iteration): both converge.
"$bin" bench solver --scene femxdem-tiny --out "$work/two" >"$work/two.log" 2>&1 ||
  { cat "$work/two.log"; die "bench solver (two strategies)"; }
grep -qx 'flagged 0 0' "$work/two.log" || die "two strategies: flagged steps"
awk '$1 == "max_q_difference" { exit !($2 >= 0 && $2 < 1) }' "$work/two.log" || die "q difference out of [0, 1)"
ok "two strategies: both converge, q difference in [0, 1)"
# A strategy that stops: the other one still runs (the twin a study over
# packings needs), solver.md says which stopped, the exit is the stop's (3).
set +e
"$bin" bench solver --scene femxdem-tiny --out "$work/stop" --a macro.newton.max_iterations=1 \
  --a macro.newton.max_cuts=0 >"$work/stop.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 3 ] || { cat "$work/stop.log"; die "bench solver with a stopping A: exit $rc, expected 3"; }
[ -f "$work/stop/b/macro.csv" ] || { cat "$work/stop.log"; die "B not run after A stopped"; }
[ -f "$work/stop/a/failed/FAILED" ] || die "A's stopped run has no failed/ folder"
grep -q "strategy A (--set macro.newton.max_iterations=1 --set macro.newton.max_cuts=0) failed" "$work/stop/solver.md" &&
  grep -q "no comparison" "$work/stop/solver.md" || { cat "$work/stop/solver.md"; die "solver.md of a stopped A"; }
grep -q "strategy B" "$work/stop/solver.md" && die "solver.md says B failed"
ok "a strategy that stops: the other one still runs, solver.md names the stopped one, exit 3"

# bench floor on a small VE, one strain: three finite numbers per mode.
"$bin" bench floor --scene cgm2-ve-small --eps 0.2 --samples 2 --eta 1e-2 >"$work/floor.txt" 2>/dev/null ||
  die "bench floor"
awk '!/^#/ && NF >= 8 && $1 == "0.200" {
       for (i = 4; i <= 8; ++i) if (!($i >= 0 && $i < 10)) exit 1; ok = 1 }
     END { exit !ok }' "$work/floor.txt" || { cat "$work/floor.txt"; die "bench floor row"; }
ok "bench floor: finite, non-negative noise"
"$bin" bench floor --scene cgm2-ve-small --eta 0.9 >/dev/null 2>"$work/bad.txt" && die "eta 0.9 accepted"
grep -q -- "--eta" "$work/bad.txt" || die "the eta error does not name --eta"
ok "bench floor --eta 0.9 refused, naming --eta"

# A step that cannot converge: exit 3, the message, nothing committed as flagged.
set +e
"$bin" run femxdem-tiny --out "$work/stuck" --set macro.newton.max_iterations=1 \
  --set macro.newton.max_cuts=0 >"$work/stuck.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 3 ] || { cat "$work/stuck.log"; die "unconverged step: exit $rc, expected 3"; }
for word in "macro step 1" "FNORM/RNORM" "newton.max_iterations (now 1)" "trial_start" "accept_unconverged"; do
  grep -qF "$word" "$work/stuck.log" || { cat "$work/stuck.log"; die "message lacks '$word'"; }
done
ok "a step that cannot converge: exit 3, the step, norms and knobs named"
summary
