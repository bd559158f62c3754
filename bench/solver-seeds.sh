#!/usr/bin/env bash
# The two-strategy comparison of `femxdem bench solver` over several packings
# (docs/solver.md "Over packings"): for each seed, A = the scene as it is and
# B = the same with half the load step (both converge every step; the CTO at
# every iteration does not on every packing), then one report over all the
# runs, whose ensembles (A, B) give the mean curves and the seed scatter, and
# the strategies' mean-curve gap against that scatter.
#   bash bench/solver-seeds.sh OUT [--scene S] [--seeds 1,2,3,4,5] [--set KEY=V ...] [--b KEY=V ...]
# --set changes both strategies (e.g. driver.fixed_relax_steps=0: relaxation
# to rest), --b only B (default: macro.load_step=0.001). docs/solver.md's table
# was measured on cgm2-teaching at its earlier step 2e-3 (it ships 2.5e-4 now):
# add --set macro.load_step=0.002 to reproduce it.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: bash bench/solver-seeds.sh OUT [--scene S] [--seeds 1,2,3,4,5] [--set KEY=V ...] [--b KEY=V ...]" >&2; exit 2; }
root=$1
shift
scene=cgm2-teaching
seeds=1,2,3,4,5
b=()
both=()
while [ $# -gt 0 ]; do
  case $1 in
    --scene) scene=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --b) b+=(--b "$2"); shift 2 ;;
    --set) both+=(--a "$2" --b "$2"); shift 2 ;;
    *) echo "solver-seeds: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ ${#b[@]} -eq 0 ] && b=(--b macro.load_step=0.001)
bin=${FEMXDEM_BIN:-build/headless/femxdem}
mkdir -p "$root"
IFS=, read -r -a seed_list <<<"$seeds"
dirs_a=()
dirs_b=()
for s in "${seed_list[@]}"; do
  out=$root/s$s
  # done: each strategy has its run, or stopped for good (failed/: a step
  # that cannot converge, whose converged steps still count below).
  done_run() { [ -f "$out/$1/macro.csv" ] || [ -f "$out/$1/failed/FAILED" ]; }
  if ! done_run a || ! done_run b; then
    "$bin" bench solver --scene "$scene" --out "$out" --a "seed=$s" --b "seed=$s" "${both[@]}" "${b[@]}" >"$root/s$s.log" 2>&1 ||
      echo "solver-seeds: seed $s: exit $? (see $root/s$s.log)"
  fi
  # bench solver writes A and B in full; name them for the ensemble report.
  for x in a b; do
    if [ -f "$out/$x/macro.csv" ]; then
      ln -sfn "s$s/$x" "$root/$x-s$s"
    elif [ -f "$out/$x/failed/macro.csv" ]; then
      ln -sfn "s$s/$x/failed" "$root/$x-s$s"
    else
      continue
    fi
    if [ $x = a ]; then dirs_a+=("$root/$x-s$s"); else dirs_b+=("$root/$x-s$s"); fi
  done
done
"$bin" report "${dirs_a[@]}" "${dirs_b[@]}" --out "$root/report" --eps 1,3,6 --allow-incomplete >"$root/report.log" 2>&1
# Packing by packing, as mean curves, and the mean-curve gap against the number
# of packings averaged (the comparison's definitions: bench/pairs.py).
python3 bench/pairs.py "$root/report/observables.json" --a a --b b --subsets
