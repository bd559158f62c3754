#!/bin/sh
# The DEM kernel against LAMMPS `pair granular` on the same 400 discs, side
# by side: RUNS pairs of `femxdem bench dem` (its full law, batched kernel,
# one thread) and LAMMPS (bench/lammps/in.granular: Hooke + tangential
# history + SDS rolling, one process), in turn, A B A B ..., on the CGM2 VE
# that `femxdem prepare cgm2-ve` writes. Prints each pair's steps per second
# and ratio, per second of wall time and per second of CPU time (femxdem's
# `dem_cpu_steps_per_second`; LAMMPS's loop time times its "% CPU use"), then
# the median ratios: on a shared machine the processes get a varying share of
# a core, which stretches wall time and much less CPU time; only the ratios
# of one run compare (docs/performance.md). The last two columns are femxdem
# with its stress summed only at the driver's checks (every 50 steps, as a
# relaxation runs: `stress_at_checks_cpu_steps_per_second`), the like of LAMMPS
# with `thermo 0`, which computes its virial only on its first and last steps.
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
echo "# run  femxdem_wall  lammps_wall  ratio_wall  femxdem_cpu  lammps_cpu  ratio_cpu  lammps_cpu_use  femxdem_cpu_checks  ratio_cpu_checks"
for r in $(seq "$runs"); do
  "$femxdem" bench dem >"$work/bench.out" 2>/dev/null
  fw=$(awk '/^dem_steps_per_second/ {print $2}' "$work/bench.out")
  fc=$(awk '/^dem_cpu_steps_per_second/ {print $2}' "$work/bench.out")
  fk=$(awk '/^stress_at_checks_cpu_steps_per_second/ {print $2}' "$work/bench.out")
  (cd "$work" && "$lmp" -in "$here/lammps/in.granular" -var data pack.data -var rmin "$rmin" \
     -log log.lammps -screen none)
  # The last loop is the timed one (the first is the 200-step warm-up).
  awk -v r="$r" -v fw="$fw" -v fc="$fc" -v fk="$fk" '/^Loop time of/ {t = $4; n = $9}
    /% CPU use/ {c = $1 + 0}
    END {lw = n / t; lc = n / (t * c / 100)
         printf "%d %.0f %.0f %.2f %.0f %.0f %.2f %.1f%% %.0f %.2f\n", r, fw, lw, fw / lw, fc, lc, fc / lc, c,
                fk, fk / lc}' \
    "$work/log.lammps"
done | tee "$work/pairs"
median() {
  sort -g | awk -v what="$1" '{v[NR] = $1} END {
    m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
    printf "median femxdem / LAMMPS per second of %s: %.2f (range %.2f-%.2f over %d pairs)\n",
           what, m, v[1], v[NR], NR}'
}
awk '{print $4}' "$work/pairs" | median "wall time"
awk '{print $7}' "$work/pairs" | median "CPU time"
awk '{print $10}' "$work/pairs" | median "CPU time, femxdem's stress at its checks"
