#!/usr/bin/env bash
# macro.output.bifurcation over ranks: the probes of the committed VEs go to
# the ranks that hold them (the material's distribution, as the solver's
# calls do), and 2 ranks, and 3 ranks with every point moved at every step,
# write the same files as one process, gauss.csv's acoustic_det and
# critical_angle_deg included.
set -u
. "$(dirname "$0")/lib/mpi_harness.sh"
on=(--set macro.output.bifurcation=true)
"$bin" run femxdem-tiny --out "$work/serial" --threads 1 "${on[@]}" >"$work/serial.log" 2>&1 ||
  { cat "$work/serial.log"; die "one-process run"; }
head -1 "$work/serial/gauss.csv" | grep -q ",acoustic_det,critical_angle_deg$" || die "no indicator columns"
over_ranks_as_serial "$work/serial" "the indicator" femxdem-tiny "${on[@]}"
summary
