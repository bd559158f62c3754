#!/bin/sh
# The DEM kernel against LAMMPS `pair granular` on the same 400 discs, side
# by side: RUNS pairs of `femxdem bench dem` (its full law, batched kernel,
# one thread) and LAMMPS (bench/lammps/in.granular: Hooke + tangential
# history + SDS rolling, one process), in turn, A B A B ..., on the CGM2 VE
# that `femxdem prepare cgm2-ve` writes. Prints each pair's steps per second
# and ratio, then the median ratio: on a loaded machine only the ratios of
# one run compare (docs/performance.md).
#   bench/kernel-vs-lammps.sh [FEMXDEM] [RUNS]     (LMP=path/to/lmp to choose
#   the LAMMPS binary; Debian's package `lammps` installs `lmp`)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
femxdem=${1:-build/headless/femxdem}
runs=${2:-5}
lmp=${LMP:-lmp}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$femxdem" prepare cgm2-ve --out "$work/pack.txt" >/dev/null
rmin=$(python3 "$here/lammps/packing_to_data.py" "$work/pack.txt" "$work/pack.data")
echo "# run  femxdem_steps_per_s  lammps_steps_per_s  ratio  lammps_cpu_use"
for r in $(seq "$runs"); do
  f=$("$femxdem" bench dem 2>/dev/null | awk '/^dem_steps_per_second/ {print $2}')
  (cd "$work" && "$lmp" -in "$here/lammps/in.granular" -var data pack.data -var rmin "$rmin" \
     -log log.lammps -screen none)
  # The last loop is the timed one (the first is the 200-step warm-up).
  l=$(awk '/^Loop time of/ {t = $4; n = $9} END {printf "%.0f", n / t}' "$work/log.lammps")
  cpu=$(awk '/% CPU use/ {c = $1} END {print c}' "$work/log.lammps")
  echo "$r $f $l $(awk -v f="$f" -v l="$l" 'BEGIN {printf "%.2f", f / l}') $cpu"
done | tee "$work/pairs"
sort -k4 -g "$work/pairs" | awk '{v[NR] = $4} END {
  m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
  printf "median femxdem / LAMMPS: %.2f (range %.2f-%.2f over %d pairs)\n", m, v[1], v[NR], NR}'
