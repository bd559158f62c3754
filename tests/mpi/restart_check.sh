#!/usr/bin/env bash
# macro.newton.restart_check over MPI ranks: each worker re-runs its points'
# converged increments from the committed VEs it holds and keeps nothing, so
# femxdem-tiny over 2 ranks, and over 3 ranks x 2 threads with its points moved
# to another rank at every step, leaves the same files, byte for byte (but
# wall_s), as the one-process run with the check on: restart_force_ratio too.
set -u
. "$(dirname "$0")/lib/mpi_harness.sh"
on=(--set macro.newton.restart_check=true)
"$bin" run femxdem-tiny --out "$work/serial" --threads 1 "${on[@]}" >"$work/serial.log" 2>&1 ||
  { cat "$work/serial.log"; die "one-process run"; }
check() {
  local name=$1 n=$2 owners=$3
  shift 3
  if ! ranks "$n" run femxdem-tiny --out "$work/$name" "${on[@]}" "$@" >"$work/$name.log" 2>&1; then
    fail "$name: exit $?: $(grep -m3 femxdem "$work/$name.log")"; return
  fi
  spread_over "$work/$name.log" "$n" "$owners" || { fail "$name: not spread over $n ranks"; return; }
  same_run "$work/serial" "$work/$name" && ok "$name: bit-identical to the one-process run" ||
    fail "$name: differs from the one-process run"
}
check np2 2 2 --threads 1
FEMXDEM_TEST_REBALANCE=rotate check np3-hybrid-moving 3 3 --threads 2
# The ratio was measured (not an empty column that would compare equal).
n=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "restart_force_ratio") c = i; next }
             $1 != 0 && $c != "" { n++ } END { print n + 0 }' "$work/np2/macro.csv")
[ "$n" -eq 3 ] && ok "np2: restart_force_ratio on all 3 steps" || fail "np2: restart_force_ratio on $n of 3 steps"
summary
