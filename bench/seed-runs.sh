#!/usr/bin/env bash
# An ensemble: each scene run over several packings (seeds) at one preset,
# every run resumable (a folder with a checkpoint continues from it,
# bit-identical to an uninterrupted run; one with report.md is skipped), then
# `femxdem report` over the whole ensemble (mean ± std per scene,
# docs/analysis.md) and the fidelity table (docs/fidelity.md).
#   bash bench/seed-runs.sh OUT_ROOT [--preset P] [--seeds 1,2,3] [--tag T --set K=V ...] [--no-ensemble] [SCENE ...]
#   (default: --preset standard --seeds 1,2,3 cgm1 cgm2 cgm3)
# --set changes every run's scene (e.g. a trigger study); --tag names those
# runs (folders SCENE-PRESET-TAG-sSEED, the ensemble report OUT_ROOT/ensemble-TAG).
# Runs are ordered seed by seed, so that an interrupted ensemble has whole
# seeds (all scenes) done first. --no-ensemble: only the runs (and their own
# reports), not the ensemble report (bench/trigger-runs.sh, whose runs of the
# shipped scene belong to the ensemble of all three cases). FEMXDEM_BIN as in
# bench/paper-runs.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: bash bench/seed-runs.sh OUT_ROOT [--preset P] [--seeds 1,2,3] [SCENE ...]" >&2; exit 2; }
root=$1
shift
preset=standard
seeds=1,2,3
scenes=()
sets=()
tag=
ensemble=1
while [ $# -gt 0 ]; do
  case $1 in
    --preset) preset=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --tag) tag=$2; shift 2 ;;
    --no-ensemble) ensemble=0; shift ;;
    *) scenes+=("$1"); shift ;;
  esac
done
[ ${#scenes[@]} -eq 0 ] && scenes=(cgm1 cgm2 cgm3)
bin=${FEMXDEM_BIN:-build/headless/femxdem}
[ -x "$bin" ] || { echo "seed-runs: $bin missing: run bash scripts/setup.sh first" >&2; exit 2; }
# Every point's VE at the strains the paper's figures show (Fig. 7, 17).
snap='macro.output.ve_snapshots={"gauss": "all", "eps11": [0.003, 0.0115, 0.03, 0.06]}'
IFS=, read -r -a seed_list <<<"$seeds"
dirs=()
for seed in "${seed_list[@]}"; do
  for s in "${scenes[@]}"; do
    dir=$root/$s-$preset${tag:+-$tag}-s$seed
    if [ -f "$dir/failed/FAILED" ]; then  # stopped for good (a step that cannot converge)
      echo "seed-runs: $dir failed: $(head -c 300 "$dir/failed/FAILED")"
      dirs+=("$dir/failed")
      continue
    fi
    if [ -f "$dir/report.md" ]; then echo "seed-runs: $dir done"; dirs+=("$dir"); continue; fi
    args=(run "$s" --preset "$preset" --set "seed=$seed" --set "$snap" "${sets[@]}" --checkpoint-every 2
      --newton-log "$dir/newton.csv")
    start=$(date +%s)
    if [ -f "$dir/checkpoint.bin" ]; then
      echo "seed-runs: $dir: resuming"
      "$bin" "${args[@]}" --resume "$dir/checkpoint.bin" || echo "seed-runs: $dir: exit $?"
    else
      echo "seed-runs: $dir: starting"
      mkdir -p "$dir"
      "$bin" "${args[@]}" --out "$dir" || echo "seed-runs: $dir: exit $?"
    fi
    echo "seed-runs: $dir: $(($(date +%s) - start)) s this session"
    if [ -f "$dir/failed/FAILED" ]; then
      # A run that stopped (a step that cannot converge, exit 3) moved its
      # outputs to failed/: the ensemble reports it as far as it went,
      # marked as incomplete (its FAILED file says where and why).
      dirs+=("$dir/failed")
    else
      dirs+=("$dir")
      "$bin" report "$dir" --eps 0.3,1.15,3.0,6.0
    fi
  done
done
[ $ensemble = 1 ] || exit 0
"$bin" report "${dirs[@]}" --out "$root/ensemble${tag:+-$tag}" --eps 0.3,1.15,3.0,6.0 --allow-incomplete
