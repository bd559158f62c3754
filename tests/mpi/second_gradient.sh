#!/usr/bin/env bash
# macro.regularisation "second_gradient" over ranks: v and λ are the
# solver's (rank 0's), the VEs are distributed as in a classical run, so 2
# ranks, and 3 ranks with every point moved at every step, write the same
# files as one process; a checkpoint written by 2 ranks resumes in one
# process to the same files.
set -u
. "$(dirname "$0")/lib/mpi_harness.sh"
sg=(--set macro.regularisation=second_gradient --set macro.second_gradient.modulus=1e3)
"$bin" run femxdem-tiny --out "$work/serial" --threads 1 "${sg[@]}" >"$work/serial.log" 2>&1 ||
  { cat "$work/serial.log"; die "one-process run"; }
for run in "np2 2 2" "np3-moving 3 3"; do
  set -- $run
  name=$1 n=$2 owners=$3
  hook=
  [ "$name" = np3-moving ] && hook=rotate
  if ! FEMXDEM_TEST_REBALANCE=$hook ranks "$n" run femxdem-tiny --out "$work/$name" --threads 1 "${sg[@]}" \
    >"$work/$name.log" 2>&1; then
    fail "$name: exit $?: $(grep -m3 femxdem "$work/$name.log")"
    continue
  fi
  spread_over "$work/$name.log" "$n" "$owners" || { fail "$name: not spread over $n ranks"; continue; }
  if [ "$name" = np3-moving ] && ! grep -q "3 re-partitions (64 VEs moved" "$work/$name.log"; then
    fail "$name: the VEs did not move"
    continue
  fi
  same_run "$work/serial" "$work/$name" && ok "$name: every file as one process" ||
    fail "$name: differs from the one-process run"
done
# Two ranks stop after one step with a checkpoint; one process resumes it.
ranks 2 run femxdem-tiny --out "$work/ck" --threads 1 "${sg[@]}" --checkpoint-every 1 \
  --stop-after-steps 1 >"$work/ck.log" 2>&1 || :
if [ -s "$work/ck/checkpoint.bin" ]; then
  if "$bin" run femxdem-tiny "${sg[@]}" --resume "$work/ck/checkpoint.bin" --out "$work/ck" --threads 1 \
    >"$work/ck2.log" 2>&1; then
    same_run "$work/serial" "$work/ck" && ok "2 ranks' checkpoint resumed in one process: the same files" ||
      fail "the resumed run differs from the one-process run"
  else
    fail "resume of the 2 ranks' checkpoint: $(grep -m3 femxdem "$work/ck2.log")"
  fi
else
  fail "no checkpoint from 2 ranks: $(grep -m3 femxdem "$work/ck.log")"
fi
summary
