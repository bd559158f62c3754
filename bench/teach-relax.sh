#!/usr/bin/env bash
# cgm2-teaching over packings 1..N (default 3) with the shipped fixed
# 400-step relaxation, a fixed 1000-step one, and relaxation to rest
# (unbalanced <= 1e-2, |dsigma|/sigma3 <= 1e-3 per check): the macro table of
# docs/performance.md, "Relaxation: a count or rest". Resumable: a finished
# run is kept. Usage: bash bench/teach-relax.sh OUT [N]
# RULES="..." picks the rules (default: fixed400 fixed1000 rest1e-2; rest1e-3
# is the tighter rest, unbalanced <= 1e-3, |dsigma|/sigma3 <= 1e-4, rest1e-4
# the tight one, 1e-4 / 1e-5, capped at 30 000 steps), each with
# optional suffixes (below: -it60, -t400, -twin). FIRST=K starts at packing K
# (two queues on packings 1..10 and 11..N do not touch each other's runs).
# LOAD_STEP (default 0.002, the step the docs' tables were measured at; the
# scene ships 2.5e-4) is the load step of every run.
set -u
out=${1:?usage: bench/teach-relax.sh OUT [N]}
n=${2:-3}
bin=${FEMXDEM_BIN:-$(cd "$(dirname "$0")/.." && pwd)/build/headless/femxdem}
mkdir -p "$out"
cd "$out" || exit 2
for seed in $(seq "${FIRST:-1}" "$n"); do
  for rule in ${RULES:-fixed400 fixed1000 rest1e-2}; do
    # The suffixes, last first: -twin (the two-run floor: tol_force 0.0499
    # for 0.05, a solver detail far below any physical scale), -t400
    # (driver.tangent_relax_steps=400), -it60 (max_iterations 60).
    base=$rule extra=()
    while :; do
      case $base in
        *-twin) extra+=(--set macro.newton.tol_force=0.0499); base=${base%-twin} ;;
        *-t400) extra+=(--set driver.tangent_relax_steps=400); base=${base%-t400} ;;
        *-it60) extra+=(--set macro.newton.max_iterations=60); base=${base%-it60} ;;
        *) break ;;
      esac
    done
    case $base in
      fixed400) sets=() ;;
      fixed1000) sets=(--set driver.fixed_relax_steps=1000) ;;
      rest1e-2) sets=(--set driver.fixed_relax_steps=0 --set driver.max_unbalanced=0.01
                      --set driver.max_stress_change=0.001) ;;
      rest1e-3) sets=(--set driver.fixed_relax_steps=0 --set driver.max_unbalanced=0.001
                      --set driver.max_stress_change=0.0001) ;;
      rest1e-4) sets=(--set driver.fixed_relax_steps=0 --set driver.max_unbalanced=0.0001
                      --set driver.max_stress_change=0.00001 --set driver.max_relax_steps=30000) ;;
      *) echo "teach-relax: unknown rule $rule" >&2; exit 2 ;;
    esac
    sets+=("${extra[@]}")
    run=s$seed-$rule
    [ -f "$run/macro.csv" ] && [ ! -f "$run/INCOMPLETE" ] && continue
    rm -rf "$run"
    nice -n 5 "$bin" run cgm2-teaching --set seed="$seed" --set macro.load_step="${LOAD_STEP:-0.002}" \
      "${sets[@]}" --out "$run" \
      --newton-log "$run-newton.csv" >"$run.log" 2>&1
    echo "$run exit $?"
  done
done
