#!/usr/bin/env bash
# Issue 32 item 2, the bias study: cgm2 at the `standard` preset over packings
# 1..N (default 10) with the Newton update as shipped (iterates continue from
# the last iterate's VE) against committed-state updates, at the preset's load
# step and at half of it. Resumable: a finished or failed run is kept; FIRST=K starts at
# packing K. Usage: bash bench/bias-study.sh OUT [N]
# VARIANTS="..." picks the variants (default: all below, cheapest first):
#   continued          the preset as shipped (trial_start last_iterate, fixed 600 steps)
#   continued-twin     the same with tol_force 0.0499 for 0.05: the two-run floor
#   restart            continued, each converged ΔF re-run once from the committed
#                      VEs (macro.newton.final_restarts 1)
#   committed-rest     every iterate from the committed VE (the paper's update), VEs
#                      relaxed to rest (unbalanced <= 1e-3, |dsigma|/sigma3 <= 1e-4)
#   continued-half     continued at half the load step (5e-4)
#   committed-rest-half  committed-state trials at rest, half step
#   committed-rest-it60, committed-rest-half-it60  the same with up to 60 Newton
#                      iterations (30 in the preset): on packing 1 both committed
#                      variants stop after the peak (e11 = 3.1-3.2 %, FNORM/RNORM
#                      0.03-0.07 after 3 cuts), and committed-rest-it60 at 4.04 %
#                      (docs/solver-studies.md), so the reference is
#                      committed-rest-half-it60, up to where it stops
# Any variant takes the suffix -it60 (max_iterations 60).
# Then, for the ensemble mean curves (gaps relative to the reference):
#   python3 bench/ensemble_table.py OUT committed-rest-half-it60 continued continued-twin \
#     restart committed-rest-it60 continued-half
# (mean curves, band angle, width and overlap, strong bonds intact outside the band);
# with --upto-stop before OUT, a stopped run counts too, every figure on the strains
# every run reached.
set -u
out=${1:?usage: bench/bias-study.sh OUT [N]}
n=${2:-10}
bin=${FEMXDEM_BIN:-$(cd "$(dirname "$0")/.." && pwd)/build/headless/femxdem}
mkdir -p "$out"
cd "$out" || exit 2
rest=(--set driver.fixed_relax_steps=0 --set driver.max_unbalanced=0.001
      --set driver.max_stress_change=0.0001 --set driver.max_relax_steps=30000)
for seed in $(seq "${FIRST:-1}" "$n"); do
  for v in ${VARIANTS:-continued continued-twin restart continued-half committed-rest committed-rest-half committed-rest-it60 committed-rest-half-it60}; do
    base=$v extra=()
    case $base in *-it60) extra=(--set macro.newton.max_iterations=60); base=${base%-it60} ;; esac
    case $base in
      continued) sets=() ;;
      continued-twin) sets=(--set macro.newton.tol_force=0.0499) ;;
      restart) sets=(--set macro.newton.final_restarts=1) ;;
      committed-rest) sets=(--set material.trial_start=committed "${rest[@]}") ;;
      continued-half) sets=(--set macro.load_step=0.0005) ;;
      committed-rest-half) sets=(--set material.trial_start=committed "${rest[@]}" --set macro.load_step=0.0005) ;;
      *) echo "bias-study: unknown variant $v" >&2; exit 2 ;;
    esac
    run=s$seed-$v
    [ -f "$run/macro.csv" ] && [ ! -f "$run/INCOMPLETE" ] && continue
    [ -f "$run/failed/FAILED" ] && continue  # a run that stopped is a result too (its log says why)
    rm -rf "$run"
    nice -n 5 "$bin" run cgm2 --preset standard --set seed="$seed" "${sets[@]}" "${extra[@]}" --out "$run" \
      --newton-log "$run-newton.csv" >"$run.log" 2>&1
    echo "$run exit $?"
    [ -d "$run" ] && nice -n 5 "$bin" report "$run" >"$run-report.log" 2>&1
  done
done
