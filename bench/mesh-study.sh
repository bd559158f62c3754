#!/usr/bin/env bash
# The mesh study (issue 32 item 6, issue 34 item 4): a scene on two or more
# meshes over packings 1..N (default 3), classical and with the second
# gradient, each run followed by its report; then bench/mesh_study.py tables
# them. Resumable: a finished or failed run is kept; FIRST=K starts at packing K.
#   bash bench/mesh-study.sh OUT [N]
# SCENE (default cgm2), PRESET (default standard; empty: the scene's own), MESHES (default "5x10
# 10x20"), MODULI (the second gradient's D [N], default "1e3"; "none" alone
# for the classical runs only) pick the runs: OUT/{none,D<D>}-s<K>-<NX>x<NY>.
# Then: python3 bench/mesh_study.py OUT/*-s*-*x*
set -u
out=${1:?usage: bench/mesh-study.sh OUT [N]}
n=${2:-3}
bin=${FEMXDEM_BIN:-$(cd "$(dirname "$0")/.." && pwd)/build/headless/femxdem}
mkdir -p "$out"
cd "$out" || exit 2
preset=()
[ -n "${PRESET-standard}" ] && preset=(--preset "${PRESET-standard}")
for seed in $(seq "${FIRST:-1}" "$n"); do
  for mesh in ${MESHES:-5x10 10x20}; do
    nx=${mesh%x*} ny=${mesh#*x}
    for d in none ${MODULI:-1e3}; do
      [ "$d" = none ] && [ "${seen_none:-}" = "$seed-$mesh" ] && continue
      if [ "$d" = none ]; then seen_none=$seed-$mesh; sets=(); run=none-s$seed-$mesh
      else sets=(--set macro.regularisation=second_gradient --set macro.second_gradient.modulus="$d")
        run=D$d-s$seed-$mesh; fi
      [ -f "$run/macro.csv" ] && [ ! -f "$run/INCOMPLETE" ] && continue
      [ -f "$run/failed/FAILED" ] && continue  # a run that stopped is a result too
      rm -rf "$run"
      nice -n 5 "$bin" run "${SCENE:-cgm2}" "${preset[@]}" --set seed="$seed" \
        --set macro.nx="$nx" --set macro.ny="$ny" "${sets[@]}" --out "$run" \
        --newton-log "$run-newton.csv" >"$run.log" 2>&1
      echo "$run exit $?"
      [ -d "$run" ] && nice -n 5 "$bin" report "$run" >"$run-report.log" 2>&1
    done
  done
done
