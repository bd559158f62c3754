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
over_ranks_as_serial "$work/serial" "v and λ" femxdem-tiny "${sg[@]}"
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
