#!/usr/bin/env bash
# Issue 38 item 5, the speed levers against the most accurate configuration:
# cgm2-teaching (or SCENE) over packings 1..N (default 10), each lever added to
# the reference on its own and the shipped configuration with and without the
# opt-in levers, every run followed by its report. Resumable: a finished or
# failed run is kept; FIRST=K starts at packing K. Usage:
#   bash bench/speed-ablation.sh OUT [N]
# VARIANTS="..." picks the variants (default: all below):
#   reference       the scalar DEM kernel (FEMXDEM_DEM_KERNEL=scalar), every VE
#                   call relaxed to tight rest (unbalanced <= 1e-4, |dsigma|/sigma3
#                   <= 1e-5, capped at 30 000 steps), no point spared, the CTO's
#                   base call run: nothing spared
#   reference-twin  the same with tol_force 0.0499 for 0.05: its two-run floor
#   batched-rest    the reference with the batched kernel (bit for bit the same
#                   answer: its time is the kernel's lever alone)
#   rest-skip       batched-rest with the elastic skip (tolerance 1e-2)
#   shipped         the scene as shipped (fixed-length relaxations, batched)
#   shipped-skip    shipped with the elastic skip (tolerance 1e-2)
#   shipped-reuse   shipped with macro.tangent.reuse_base (the CTO without its
#                   base call)
# SCENE (default cgm2-teaching) and SETS (extra --set KEY=V words for every run,
# e.g. "macro.axial_strain_target=0.03") change every variant alike. Then:
#   python3 bench/ensemble_table.py OUT reference reference-twin batched-rest \
#     rest-skip shipped shipped-skip shipped-reuse
# (mean-curve gaps to the reference and its floor, DEM steps and wall time per
# lever, band overlap, damage outside the band). The wall times are only
# comparable run against run on a quiet machine; DEM steps always are.
set -u
out=${1:?usage: bench/speed-ablation.sh OUT [N]}
n=${2:-10}
scene=${SCENE:-cgm2-teaching}
bin=${FEMXDEM_BIN:-$(cd "$(dirname "$0")/.." && pwd)/build/headless/femxdem}
mkdir -p "$out"
cd "$out" || exit 2
rest=(--set driver.fixed_relax_steps=0 --set driver.max_unbalanced=0.0001
      --set driver.max_stress_change=0.00001 --set driver.max_relax_steps=30000)
skip=(--set material.elastic_skip.enabled=true --set material.elastic_skip.tolerance=0.01)
common=()
for kv in ${SETS:-}; do common+=(--set "$kv"); done
for seed in $(seq "${FIRST:-1}" "$n"); do
  for v in ${VARIANTS:-reference reference-twin batched-rest rest-skip shipped shipped-skip shipped-reuse}; do
    kernel=batched
    case $v in
      reference) kernel=scalar; sets=("${rest[@]}") ;;
      reference-twin) kernel=scalar; sets=("${rest[@]}" --set macro.newton.tol_force=0.0499) ;;
      batched-rest) sets=("${rest[@]}") ;;
      rest-skip) sets=("${rest[@]}" "${skip[@]}") ;;
      shipped) sets=() ;;
      shipped-skip) sets=("${skip[@]}") ;;
      shipped-reuse) sets=(--set macro.tangent.reuse_base=true) ;;
      *) echo "speed-ablation: unknown variant $v" >&2; exit 2 ;;
    esac
    run=s$seed-$v
    [ -f "$run/macro.csv" ] && [ ! -f "$run/INCOMPLETE" ] && continue
    [ -f "$run/failed/FAILED" ] && continue  # a run that stopped is a result too (its log says why)
    rm -rf "$run"
    FEMXDEM_DEM_KERNEL=$kernel nice -n 5 "$bin" run "$scene" --set seed="$seed" "${common[@]}" \
      "${sets[@]}" --out "$run" --newton-log "$run-newton.csv" >"$run.log" 2>&1
    echo "$run exit $?"
    [ -d "$run" ] && nice -n 5 "$bin" report "$run" >"$run-report.log" 2>&1
  done
done
