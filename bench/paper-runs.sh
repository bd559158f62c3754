#!/usr/bin/env bash
# The paper-fidelity runs (cgm1, cgm2, cgm3: 5 x 10 mesh, 200 Gauss points x
# 400 discs, to 6 %), one after the other, each resumable: a run whose folder
# holds a checkpoint continues from it (bit-identical to an uninterrupted
# run, docs/checkpoint.md), a finished one is skipped. About an hour each on
# 2 idle cores. Then `femxdem report` on each folder (docs/analysis.md).
#   bash bench/paper-runs.sh [OUT_ROOT] [SCENE ...]    (default: out/paper cgm1 cgm2 cgm3)
# FEMXDEM_RUN_SETS="key=value ..." adds --set overrides (the same on a resume),
# e.g. FEMXDEM_RUN_SETS="macro.tangent.freeze=confirmed".
set -euo pipefail
cd "$(dirname "$0")/.."
root=${1:-out/paper}
shift || true
scenes=("$@")
[ ${#scenes[@]} -eq 0 ] && scenes=(cgm1 cgm2 cgm3)
# FEMXDEM_BIN: run a copy of the binary, so that rebuilding the tree during a
# multi-hour run (and its resumes) cannot change the code under it.
bin=${FEMXDEM_BIN:-build/headless/femxdem}
[ -x "$bin" ] || { echo "paper-runs: $bin missing: run bash scripts/setup.sh first" >&2; exit 2; }
# Every point at each strain (about 70 MB): Fig. 7 and 17 then show the same VE
# (the final band's most strained element, the least strained one) at every strain.
snap='macro.output.ve_snapshots={"gauss": "all", "eps11": [0.003, 0.0115, 0.03, 0.06]}'
extra=()
for kv in ${FEMXDEM_RUN_SETS:-}; do extra+=(--set "$kv"); done
for s in "${scenes[@]}"; do
  dir=$root/$s
  if [ -f "$dir/report.md" ]; then echo "paper-runs: $s done ($dir/report.md)"; continue; fi
  start=$(date +%s)
  if [ -f "$dir/checkpoint.bin" ]; then
    echo "paper-runs: $s: resuming $dir/checkpoint.bin"
    "$bin" run "$s" --set "$snap" "${extra[@]}" --resume "$dir/checkpoint.bin" --checkpoint-every 2 --newton-log "$dir/newton.csv"
  else
    echo "paper-runs: $s: starting in $dir"
    mkdir -p "$dir"  # the newton log is written there from the first step
    "$bin" run "$s" --set "$snap" "${extra[@]}" --out "$dir" --checkpoint-every 2 --newton-log "$dir/newton.csv"
  fi
  echo "paper-runs: $s: $(( $(date +%s) - start )) s this session"
  "$bin" report "$dir" --eps 0.3,1.15,3.0,6.0
done
