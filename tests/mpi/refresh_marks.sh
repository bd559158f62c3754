#!/usr/bin/env bash
# A frozen operator that stalls gets a CTO computed at its iterate, and every
# VE's iterate is marked there (refresh_on_stall, Material::mark_iterate):
# over 3 ranks × 1 thread, every point moved to the next rank at every step,
# the marks travel as iterate changes in the message headers (wire.hpp) and
# the run leaves the same files, byte for byte, as the one-process run, and
# the same Newton log. The elastic operator with a window of one refreshes at
# most iterations of femxdem-tiny (checked: a test whose run never refreshed
# would prove nothing).
set -u
. "$(dirname "$0")/lib/mpi_harness.sh"
args=(--set macro.tangent.operator=elastic --set macro.newton.refresh_on_stall=1
  --set macro.newton.max_iterations=30 --checkpoint-every 3)
"$bin" run femxdem-tiny --out "$work/serial" --threads 1 "${args[@]}" --newton-log "$work/serial.csv" \
  >"$work/serial.log" 2>&1 || { cat "$work/serial.log"; die "one-process run"; }
refreshes=$(grep -c cto_refresh "$work/serial.csv")
[ "$refreshes" -ge 3 ] && ok "the one-process run refreshed its CTO $refreshes times" ||
  die "the one-process run refreshed $refreshes times: the test would prove nothing"
if FEMXDEM_TEST_REBALANCE=rotate ranks 3 run femxdem-tiny --out "$work/np3" --threads 1 "${args[@]}" \
  --newton-log "$work/np3.csv" >"$work/np3.log" 2>&1; then
  spread_over "$work/np3.log" 3 3 && same_run "$work/serial" "$work/np3" &&
    ok "np3, VEs moving: bit-identical to the one-process run" || fail "np3 differs from the one-process run"
  # The same log but its measured wall_s (the last column).
  cmp -s <(cut -d, -f1-12 "$work/serial.csv") <(cut -d, -f1-12 "$work/np3.csv") &&
    ok "np3: the same Newton log" || fail "np3: another Newton log"
else
  fail "np3: exit $?: $(grep -m3 femxdem "$work/np3.log")"
fi
summary
