#!/usr/bin/env bash
# A VE call on a worker that fails with a SimulationError (a runaway overlap:
# femxdem-tiny loaded 20 % in one ramp step) is what it is on one process: the
# attempt is unusable and Newton cuts the step (docs/solver.md). Over 3 ranks
# the run goes on from the cut exactly as the one-process run does (every
# output byte for byte), and with newton.max_cuts = 0 it ends as that run
# does: exit 3, the same message, the same failed/ folder.
set -u
. "$(dirname "$0")/lib/mpi_harness.sh"

fast=(--set driver.inertial_number=1 --set driver.min_ramp_steps=1 --set dem.time_step_factor=0.5
  --set macro.load_step=0.2 --set macro.axial_strain_target=0.2 --set macro.newton.max_iterations=4)
cut=(--set macro.newton.max_cuts=2 --set macro.newton.accept_unconverged=true
  --set macro.newton.accept_limit=0)

"$bin" run femxdem-tiny "${fast[@]}" "${cut[@]}" --threads 1 --out "$work/serial" \
  --newton-log "$work/serial.newton.csv" >"$work/serial.log" 2>&1 ||
  { cat "$work/serial.log"; die "one-process run"; }
# The premise: the first attempt ended in a VE's failure (no iteration), and was cut.
grep -q "^1,1,1,0,,,,,cut,material_error,,,$" "$work/serial.newton.csv" ||
  die "the one-process run's first attempt did not fail in a VE: $(sed -n 2p "$work/serial.newton.csv")"

if ranks 3 run femxdem-tiny "${fast[@]}" "${cut[@]}" --threads 1 --out "$work/np3" \
  >"$work/np3.log" 2>&1; then
  spread_over "$work/np3.log" 3 3 || fail "np3: not spread over 3 ranks"
  grep -Eq "mpi: VE batches: .*; [1-9][0-9]* VE calls on workers ended in a SimulationError" "$work/np3.log" &&
    ok "np3: the workers' VE calls failed with a SimulationError" ||
    fail "np3: no SimulationError came from a worker: $(grep -m1 'mpi: VE batches' "$work/np3.log")"
  same_run "$work/serial" "$work/np3" && ok "np3: cut and went on, bit-identical to the one-process run" ||
    fail "np3: differs from the one-process run"
else
  fail "np3: exit $?: $(grep -m3 femxdem "$work/np3.log")"
fi

# No cut allowed: the VE's message ends the run, word for word, with exit 3.
# (Each run in a folder of its own, --out the same relative name: failed/FAILED names it.)
mkdir -p "$work/one" "$work/two"
(cd "$work/one" && "$bin" run femxdem-tiny "${fast[@]}" --set macro.newton.max_cuts=0 --threads 1 \
  --out run >log 2>&1)
want=$?
[ $want -eq 3 ] && grep -q "simulation failed: .*runaway overlap" "$work/one/log" ||
  die "one-process run without cuts: exit $want: $(grep -m2 femxdem "$work/one/log")"
(cd "$work/two" && ranks 2 run femxdem-tiny "${fast[@]}" --set macro.newton.max_cuts=0 --threads 1 \
  --out run >log 2>&1)
code=$?
if [ $code -eq $want ] &&
  cmp -s <(grep "simulation failed" "$work/one/log") <(grep "simulation failed" "$work/two/log") &&
  [ -f "$work/two/run/failed/FAILED" ] && same_run "$work/one/run" "$work/two/run"; then
  ok "np2 without cuts: exit 3 with the one-process message and failed/ folder"
else
  fail "np2 without cuts: exit $code: $(grep -m2 -E "femxdem: (simulation|error)" "$work/two/log")"
fi
summary
