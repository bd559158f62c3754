#!/usr/bin/env bash
# cgm2-teaching at load steps 2e-3, 1e-3 and 5e-4 (the scene ships 2.5e-4),
# packings 1..N (default 10): issue 32 item 4's load-step study. Resumable (a
# finished run is kept). Usage: bash bench/load-step.sh OUT [N]
# STEPS="2e-3 1e-3 5e-4" picks the load steps. Then
#   python3 bench/relax_table.py OUT ls2e-3 ls1e-3 ls5e-4
# tabulates the mean q/sigma3 curves over the packings every step completes
# (gaps relative to the first), and a twin (tol_force 0.0499, suffix -twin,
# e.g. STEPS="1e-3-twin") gives the floor.
set -u
out=${1:?usage: bench/load-step.sh OUT [N]}
n=${2:-10}
bin=${FEMXDEM_BIN:-$(cd "$(dirname "$0")/.." && pwd)/build/headless/femxdem}
mkdir -p "$out"
cd "$out" || exit 2
for seed in $(seq "${FIRST:-1}" "$n"); do
  for step in ${STEPS:-2e-3 1e-3 5e-4}; do
    extra=()
    ls=$step
    case $step in *-twin) extra=(--set macro.newton.tol_force=0.0499); ls=${step%-twin} ;; esac
    run=s$seed-ls$step
    [ -f "$run/macro.csv" ] && [ ! -f "$run/INCOMPLETE" ] && continue
    rm -rf "$run"
    nice -n 5 "$bin" run cgm2-teaching --set seed="$seed" --set macro.load_step="$ls" "${extra[@]}" \
      --out "$run" --newton-log "$run-newton.csv" >"$run.log" 2>&1
    echo "$run exit $?"
  done
done
