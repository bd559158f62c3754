#!/usr/bin/env bash
# bench/refresh_outcomes.py on a synthetic Newton log whose answer is known:
# an attempt that converged with its refreshed CTO, one whose CTO was taken
# back and then converged, one taken back and cut, one cut by the divergence
# test with the CTO in use, one that ran out of iterations, one taken back on
# its last iteration (its outcome on a row without norms); a resumed run's
# redone attempt is counted once; an attempt without a refresh is not counted.
set -eu
. "$(dirname "$0")/lib/harness.sh"
cat >"$work/newton.csv" <<'CSV'
step,attempt,fraction,iteration,operator,force_ratio,disp_ratio,disp_error,outcome
1,1,1,1,cto,0.01,1,1,converged
2,2,1,1,aeo,0.05,1,1,
2,2,1,2,cto_refresh,0.04,0.1,0.1,
2,2,1,3,cto,0.01,0.01,0.01,converged
3,3,1,1,aeo,0.03,1,1,
3,3,1,2,cto_refresh,0.2,0.1,0.1,
3,3,1,3,cto,2.0,0.5,0.5,taken_back
3,3,1,4,aeo,0.028,0.01,0.01,
3,3,1,5,aeo,0.019,0.01,0.01,converged
4,4,1,1,aeo,0.04,1,1,
4,4,1,2,cto_refresh,0.3,0.1,0.1,
4,4,1,3,cto,3.0,0.5,0.5,taken_back
4,4,1,4,aeo,0.039,0.01,0.01,cut
4,5,0.5,1,aeo,0.03,1,1,
4,5,0.5,2,cto_refresh,0.2,0.1,0.1,
4,5,0.5,3,cto,0.9,0.5,0.5,cut
4,6,0.25,1,aeo,0.03,1,1,
4,6,0.25,2,cto_refresh,0.025,0.1,0.1,
4,6,0.25,3,cto,0.024,0.01,0.01,cut
4,7,0.25,1,aeo,0.03,1,1,
4,7,0.25,2,cto_refresh,0.2,0.1,0.1,
4,7,0.25,3,cto,1.5,0.5,0.5,failed
4,1,1,1,aeo,0.04,1,1,
4,1,1,2,cto_refresh,0.3,0.1,0.1,
4,1,1,3,cto,3.0,0.5,0.5,taken_back
4,1,1,4,aeo,0.039,0.01,0.01,cut
4,2,0.5,1,aeo,0.03,1,1,
4,2,0.5,2,cto_refresh,0.2,0.1,0.1,
4,2,0.5,3,cto,0.9,0.5,0.5,cut
4,3,0.25,1,aeo,0.03,1,1,
4,3,0.25,2,cto_refresh,0.025,0.1,0.1,
4,3,0.25,3,cto,0.024,0.01,0.01,cut
4,4,0.25,1,aeo,0.03,1,1,
4,4,0.25,2,cto_refresh,0.2,0.1,0.1,
4,4,0.25,3,cto,1.5,0.5,0.5,failed
5,5,1,1,aeo,0.03,1,1,
5,5,1,2,cto_refresh,0.2,0.1,0.1,
5,5,1,3,cto,3.0,0.5,0.5,taken_back
5,5,1,3,,,,,cut
CSV
python3 "$src/bench/refresh_outcomes.py" "$work/newton.csv" >"$work/out.txt" || die "refresh_outcomes.py"
# The process died in step 4 and the resumed one (attempt numbers from 1 again)
# redid it from its first attempt: counted once. 4/5: 0.9 is below
# max(1, 10 x 0.03), so not the divergence test: out of iterations; 4/7:
# 1.5 > max(1, 10 x 0.03): diverged.
grep -q "^all: converged 1, dropped, converged 1, dropped 2, diverged 1, exhausted 2, stopped 0$" "$work/out.txt" &&
  ok "counts" || { cat "$work/out.txt"; fail "counts"; }
grep -q "step 3 (fraction 1): dropped, converged: FNORM/RNORM 0.03 at the refresh, 0.028 after the drop, 0.019 at the end (converged)" "$work/out.txt" &&
  ok "taken back, then converged" || fail "taken back, then converged"
grep -q "step 4 (fraction 1): dropped: FNORM/RNORM 0.04 at the refresh, 0.039 after the drop, 0.039 at the end (cut)" "$work/out.txt" &&
  ok "taken back, then cut" || fail "taken back, then cut"
# Step 5: taken back on the last iteration; the outcome is on a row of its own, without norms.
grep -q "step 5 (fraction 1): dropped: FNORM/RNORM 0.03 at the refresh, taken back on its last iteration, 0.03 at the end (cut)" "$work/out.txt" &&
  ok "taken back on the last iteration" || { cat "$work/out.txt"; fail "taken back on the last iteration"; }
# A log that names why each attempt ended (the reason column): the reason
# decides, not the norms. 1: 0.9 is below max(1, 10 x 0.03), yet the divergence
# test ended it; 2: 5.0 is above, yet its iterations ran out; 3: a VE threw.
cat >"$work/reasons.csv" <<'CSV'
step,attempt,fraction,iteration,operator,force_ratio,disp_ratio,disp_error,outcome,reason
1,1,1,1,aeo,0.03,1,1,,
1,1,1,2,cto_refresh,0.2,0.1,0.1,,
1,1,1,3,cto,0.9,0.5,0.5,cut,diverging
1,2,0.5,1,aeo,0.03,1,1,,
1,2,0.5,2,cto_refresh,0.2,0.1,0.1,,
1,2,0.5,3,cto,5.0,0.5,0.5,cut,max_iterations
1,3,0.25,1,aeo,0.03,1,1,,
1,3,0.25,2,cto_refresh,0.2,0.1,0.1,,
1,3,0.25,3,cto,0.1,0.5,0.5,failed,material_error
CSV
python3 "$src/bench/refresh_outcomes.py" "$work/reasons.csv" >"$work/reasons.txt" || die "refresh_outcomes.py (reasons)"
grep -q "^all: converged 0, dropped, converged 0, dropped 0, diverged 1, exhausted 1, stopped 1$" "$work/reasons.txt" &&
  ok "the reason column decides" || { cat "$work/reasons.txt"; fail "the reason column decides"; }
grep -q "step 1 (fraction 0.25): stopped: FNORM/RNORM 0.03 at the refresh, 0.1 at the end (failed: material_error)" "$work/reasons.txt" &&
  ok "the reason is printed" || { cat "$work/reasons.txt"; fail "the reason is printed"; }
summary
