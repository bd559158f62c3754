#!/usr/bin/env bash
# What places the band (docs/fidelity.md "Triggers and boundaries"): cgm2 at
# one preset over a few packings with the shipped trigger (p* halved in
# element 1, smooth top), no imperfection, a trigger that also halves μ
# there, a different packing in element 1 (material.weak_packing_seed, the
# same p* and μ: Shahin et al. 2016's trigger), and a rough top platen. Resumable like bench/seed-runs.sh, seed by
# seed across the variants; then one report over all of them (each variant
# an ensemble of its own).
#   bash bench/trigger-runs.sh OUT_ROOT [--preset P] [--seeds 1,2] [--variants shipped,none,...]
# --variants: a subset of shipped, none, mu, packing, rough (default: all).
set -euo pipefail
cd "$(dirname "$0")/.."
usage="usage: bash bench/trigger-runs.sh OUT_ROOT [--preset P] [--seeds 1,2] [--variants shipped,none,mu,packing,rough]"
[ $# -ge 1 ] || { echo "$usage" >&2; exit 2; }
root=$1
shift
preset=standard
seeds=1,2
only=""
while [ $# -gt 0 ]; do
  case $1 in
    --preset) preset=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --variants) only=$2; shift 2 ;;
    *) echo "trigger-runs: unknown argument $1" >&2; exit 2 ;;
  esac
done
bin=${FEMXDEM_BIN:-build/headless/femxdem}
# The shipped one is the ensemble's cgm2 run; the tagged variants change one thing each.
all_variants=("shipped" "none macro.weak_element=0" "mu material.weak_friction_factor=0.5"
  "packing material.weak_packing_seed=1000 material.weak_pstar_factor=1" "rough macro.top_platen=rough")
variants=()
for v in "${all_variants[@]}"; do
  if [ -z "$only" ] || [[ ",$only," == *",${v%% *},"* ]]; then variants+=("$v"); fi
done
if [ -n "$only" ]; then
  IFS=, read -r -a wanted <<<"$only"
  for w in "${wanted[@]}"; do
    found=0
    for v in "${all_variants[@]}"; do [ "${v%% *}" = "$w" ] && found=1; done
    [ $found = 1 ] || { echo "trigger-runs: --variants: unknown variant '$w' (allowed: shipped, none, mu, packing, rough)" >&2; exit 2; }
  done
fi
IFS=, read -r -a seed_list <<<"$seeds"
for seed in "${seed_list[@]}"; do
  for v in "${variants[@]}"; do
    set -- $v
    tag=$1
    shift
    args=(--preset "$preset" --seeds "$seed" --no-ensemble)
    [ "$tag" = shipped ] || args+=(--tag "$tag")
    for kv in "$@"; do args+=(--set "$kv"); done
    bash bench/seed-runs.sh "$root" "${args[@]}" cgm2
  done
done
dirs=()
for v in "${variants[@]}"; do
  set -- $v
  tag=$1
  for seed in "${seed_list[@]}"; do
    if [ "$tag" = shipped ]; then dirs+=("$root/cgm2-$preset-s$seed"); else dirs+=("$root/cgm2-$preset-$tag-s$seed"); fi
  done
done
"$bin" report "${dirs[@]}" --out "$root/triggers" --eps 0.3,1.15,3.0,6.0
