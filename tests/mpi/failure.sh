#!/usr/bin/env bash
# A rank that fails ends the whole MPI job, within seconds, never a hang
# (docs/reliability.md): a VE call that throws on a worker or on rank 0 (the test hook
# FEMXDEM_TEST_FAIL_POINT) ends the run with exit 3 and a message naming the
# rank and the Gauss point, its outputs moved to failed/; a worker killed by
# SIGKILL (FEMXDEM_TEST_KILL_RANK) ends the job with a non-zero exit; bad
# input ends it with exit 2.
set -u
. "$(dirname "$0")/lib/mpi_harness.sh"

start=$(date +%s)
FEMXDEM_TEST_FAIL_POINT=5 ranks 3 run femxdem-tiny --out "$work/f" >"$work/f.log" 2>&1
code=$?
took=$(($(date +%s) - start))
if [ $code -eq 3 ] && grep -q "error: rank 2, Gauss point 5 (element 2, gp 1): injected failure" "$work/f.log" &&
  [ -f "$work/f/failed/FAILED" ] && [ $took -lt 60 ]; then
  ok "a VE failure on rank 2: exit 3 in ${took} s, named: $(grep -m1 'rank 2' "$work/f.log")"
else
  fail "a VE failure on rank 2: exit $code after ${took} s: $(grep -m3 femxdem "$work/f.log")"
fi

# The same on rank 0's own share (point 0 is rank 0's): named as rank 0.
FEMXDEM_TEST_FAIL_POINT=0 ranks 2 run femxdem-tiny --out "$work/f0" >"$work/f0.log" 2>&1
code=$?
if [ $code -eq 3 ] && grep -q "error: rank 0, Gauss point 0 (element 1, gp 0): injected failure" "$work/f0.log"; then
  ok "a VE failure on rank 0: exit 3, named"
else
  fail "a VE failure on rank 0: exit $code: $(grep -m3 femxdem "$work/f0.log")"
fi

start=$(date +%s)
FEMXDEM_TEST_KILL_RANK=1 ranks 2 run femxdem-tiny --out "$work/k" >"$work/k.log" 2>&1
code=$?
took=$(($(date +%s) - start))
if [ $code -ne 0 ] && [ $code -ne 124 ] && [ $took -lt 60 ] && grep -q "rank 1 .*signal 9" "$work/k.log"; then
  ok "a killed worker: the job ended in ${took} s, exit $code"
else
  fail "a killed worker: exit $code after ${took} s: $(tail -5 "$work/k.log")"
fi
# What docs/reliability.md says a user sees: mpirun's 128 + signal (SIGKILL:
# 137), and the folder of a killed run (INCOMPLETE, no failed/).
if [ $code -eq 137 ] && [ -e "$work/k/INCOMPLETE" ] && [ ! -e "$work/k/failed" ]; then
  ok "a killed worker: exit 137, the folder left as a killed run's"
else
  fail "a killed worker: exit $code, folder: $(ls -A "$work/k" 2>&1 | tr '\n' ' ')"
fi

# Bad input on rank 0 (before any VE is spread): exit 2, and the idle workers end too.
start=$(date +%s)
ranks 2 run femxdem-tiny --set macro.nx=0 --out "$work/bad" >"$work/bad.log" 2>&1
code=$?
took=$(($(date +%s) - start))
if [ $code -eq 2 ] && grep -q "macro.nx" "$work/bad.log" && [ ! -e "$work/bad" ] && [ $took -lt 60 ]; then
  ok "bad input under mpirun: exit 2 in ${took} s, nothing written"
else
  fail "bad input under mpirun: exit $code after ${took} s: $(head -3 "$work/bad.log")"
fi
summary
