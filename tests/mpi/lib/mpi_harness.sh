# The preamble of the MPI tests (tests/mpi/*.sh, registered only when femxdem
# is built with MPI): the CLI tests' harness (tests/cli/lib/harness.sh) plus
#   ranks N ARGS...   femxdem ARGS under `mpirun -np N` on loopback, never
#                     longer than 120 s (a hang is a failure, exit 124);
#   same_run REF GOT  every output of REF is in GOT with the same bytes, but
#                     what holds measured wall time: macro.csv's wall_s column,
#                     steps.bin, and checkpoint.bin's history section (HIST);
#                     REF's frames/ only if GOT has frames.
. "$(dirname "$0")/../cli/lib/harness.sh"
mpirun=${FEMXDEM_MPIRUN:-mpirun}
# Loopback: more ranks than cores, no core binding (ranks × threads share 2 cores).
# The ranks inherit the environment (the test hooks FEMXDEM_TEST_*).
ranks() {
  local n=$1
  shift
  timeout 120 "$mpirun" --oversubscribe --bind-to none -np "$n" "$bin" "$@"
}

# The checkpoint without its HIST section (the history rows, with their wall_s;
# macro.csv compares them without it): bytes before "HIST" and from "OUTP" on.
checkpoint_without_history() {
  local f=$1 hist outp
  hist=$(grep -abo HIST "$f" | head -1 | cut -d: -f1)
  outp=$(grep -abo OUTP "$f" | head -1 | cut -d: -f1)
  [ -n "$hist" ] && [ -n "$outp" ] || { echo "no HIST/OUTP section in $f" >&2; return 1; }
  head -c "$hist" "$f"
  tail -c +"$((outp + 1))" "$f" | head -c -8  # without the checksum (over HIST too)
}

same_run() {
  local ref=$1 got=$2 bad=0 f
  while IFS= read -r f; do
    # Frames are compared where GOT was asked for them too.
    case "$f" in frames/*) [ -d "$got/frames" ] || continue ;; esac
    if [ ! -f "$got/$f" ]; then echo "  $f missing in $got"; bad=1; continue; fi
    case "$f" in
      steps.bin) [ -s "$got/$f" ] || { echo "  $f empty"; bad=1; } ;;
      macro.csv) cmp -s <(cut -d, -f1-8,10- "$ref/$f") <(cut -d, -f1-8,10- "$got/$f") || { echo "  $f differs"; bad=1; } ;;
      checkpoint.bin) cmp -s <(checkpoint_without_history "$ref/$f") <(checkpoint_without_history "$got/$f") ||
        { echo "  $f differs"; bad=1; } ;;
      *) cmp -s "$ref/$f" "$got/$f" || { echo "  $f differs"; bad=1; } ;;
    esac
  done < <(cd "$ref" && find . -type f | sed 's|^\./||' | sort)
  [ $bad -eq 0 ]
}

# The run really was spread: rank 0 says how many ranks had Gauss points
# (a run that fell back to one process would be identical without proving anything).
spread_over() {
  grep -q "mpi: $2 ranks ($3 with Gauss points" "$1"
}

# over_ranks_as_serial SERIAL WHAT ARGS...: `femxdem run ARGS` on 2 ranks, and
# on 3 ranks with every point moved at every step (FEMXDEM_TEST_REBALANCE=rotate:
# 3 re-partitions of the 64 VEs of femxdem-tiny), into $work/np2 and
# $work/np3-moving; each must be spread over its ranks and write SERIAL's files
# (same_run). WHAT names what the check is about in the ok line.
over_ranks_as_serial() {
  local serial=$1 what=$2 run name n hook
  shift 2
  for run in "np2 2" "np3-moving 3"; do
    name=${run% *} n=${run#* }
    hook=
    [ "$name" = np3-moving ] && hook=rotate
    if ! FEMXDEM_TEST_REBALANCE=$hook ranks "$n" run "$@" --out "$work/$name" --threads 1 \
      >"$work/$name.log" 2>&1; then
      fail "$name: exit $?: $(grep -m3 femxdem "$work/$name.log")"
      continue
    fi
    spread_over "$work/$name.log" "$n" "$n" || { fail "$name: not spread over $n ranks"; continue; }
    if [ "$name" = np3-moving ] && ! grep -q "3 re-partitions (64 VEs moved" "$work/$name.log"; then
      fail "$name: the VEs did not move"
      continue
    fi
    same_run "$serial" "$work/$name" && ok "$name: $what and every file as one process" ||
      fail "$name: differs from the one-process run"
  done
}
