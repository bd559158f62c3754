#!/usr/bin/env bash
# bench/disp_test_estimate.py on a synthetic Newton log whose answers are
# known by hand (tol_disp 0.05, 30 iterations):
#   step 1  AEO, corrections 0.08, 0.04, 0.02: rho 0.5, estimated error
#           0.02 <= 0.05: passes;
#   step 2  AEO, 0.1, 0.09, 0.081: rho 0.9, estimated 0.729: needs
#           ceil(log(0.05 * 0.1 / (0.9 * 0.081)) / log 0.9) = 26 more, 29 in all;
#   step 3  AEO, 0.2, 0.19, 0.1805: rho 0.95, estimated 3.43: 83 more, past 30;
#   step 4  CTO (not counted); step 5 AEO in two iterations (not counted).
set -eu
. "$(dirname "$0")/lib/harness.sh"
run=$work/run
mkdir -p "$run"
echo '{"macro": {"newton": {"tol_disp": 0.05, "max_iterations": 30}}}' >"$run/scene.json"
log=$run/newton.csv
echo "step,attempt,fraction,iteration,operator,force_ratio,disp_ratio,disp_error,outcome,reason,ve_calls,dem_steps,wall_s" >"$log"
att() {  # STEP OP c1 c2 ...
  local step=$1 op=$2 i=0; shift 2
  for c in "$@"; do
    i=$((i + 1)); out=""; [ $i -eq $# ] && out=converged
    echo "$step,1,1,$i,$op,0.01,$c,$c,$out,,0,0,0" >>"$log"
  done
}
att 1 aeo 0.08 0.04 0.02
att 2 aeo 0.1 0.09 0.081
att 3 aeo 0.2 0.19 0.1805
att 4 cto 0.5 0.3 0.2
att 5 aeo 0.1 0.01
python3 "$src/bench/disp_test_estimate.py" "$run" >"$work/out.md" || die "disp_test_estimate.py"
row=$(grep '^| run |' -A2 "$work/out.md" | tail -1)
[ "$row" = "| run | 3 | 2 (tol 0.05) | 83 | 1 (budget 30) |" ] &&
  ok "3 AEO steps, 2 over the tolerance, median 83 more, 1 past the budget" || fail "row: $row"
summary
