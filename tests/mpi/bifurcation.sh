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
for run in "np2 2 2" "np3-moving 3 3"; do
  set -- $run
  name=$1 n=$2 owners=$3
  hook=
  [ "$name" = np3-moving ] && hook=rotate
  if ! FEMXDEM_TEST_REBALANCE=$hook ranks "$n" run femxdem-tiny --out "$work/$name" --threads 1 "${on[@]}" \
    >"$work/$name.log" 2>&1; then
    fail "$name: exit $?: $(grep -m3 femxdem "$work/$name.log")"
    continue
  fi
  spread_over "$work/$name.log" "$n" "$owners" || { fail "$name: not spread over $n ranks"; continue; }
  if [ "$name" = np3-moving ] && ! grep -q "3 re-partitions (64 VEs moved" "$work/$name.log"; then
    fail "$name: the VEs did not move"
    continue
  fi
  same_run "$work/serial" "$work/$name" && ok "$name: the indicator and every file as one process" ||
    fail "$name: differs from the one-process run"
done
summary
