#!/usr/bin/env bash
# Exit codes (docs/reliability.md): a bad command-line option is bad input
# (2, not CLI11's 104/105), --help is 0, and an output that cannot be
# written once the run has started (a file-size limit) fails the run with 3
# and a message, instead of the process dying of SIGXFSZ. Nothing aborts.
set -u
. "$(dirname "$0")/lib/harness.sh"

# expect CODE NAME REGEX ARGS...: the exit code, and stderr matching REGEX.
expect() {
  local want=$1 name=$2 pattern=$3
  shift 3
  "$bin" "$@" >"$work/$name.out" 2>"$work/$name.err"
  local code=$?
  if [ $code -ne "$want" ]; then fail "$name: exit $code, expected $want: $(head -c 300 "$work/$name.err")"; return; fi
  if ! grep -Eq -- "$pattern" "$work/$name.err" "$work/$name.out"; then
    fail "$name: message does not match /$pattern/: $(head -c 300 "$work/$name.err")"; return
  fi
  ok "$name: $(head -c 160 "$work/$name.err" | tr '\n' ' ')"
}

expect 2 threads_zero "--threads: Value 0 not in range 1 to 1024" run femxdem-tiny --threads 0 --out "$work/o1"
expect 2 checkpoint_every_zero "--checkpoint-every.*not in range" run femxdem-tiny --checkpoint-every 0 --out "$work/o2"
# An int's range, not a double's 309-digit bound (issue 36, defect 12).
expect 2 step_negative "^--step: Value -1 not in range 0 to 2147483647$" render "$work" --step -1
expect 2 frames_not_a_number "--frames" run femxdem-tiny --frames abc --out "$work/o3"
expect 2 unknown_option "--no-such-option" run femxdem-tiny --no-such-option
expect 2 unknown_subcommand "sparkle" sparkle
expect 2 panel_scale "--panel-scale" report "$work" --panel-scale 9
expect 0 help "Usage" run --help
for o in o1 o2 o3; do [ ! -e "$work/$o" ] || fail "$o: an output folder was created for a bad option"; done

# The outputs of cgm2-ve-small (snapshots ~20 KB) exceed an 8 KB file-size limit.
(ulimit -f 8; "$bin" run cgm2-ve-small --out "$work/limited" >"$work/limited.out" 2>"$work/limited.err")
code=$?
if [ $code -eq 3 ] && grep -q "run failed: .*file-size limit" "$work/limited.err" &&
   [ "$(ls -A "$work/limited")" = failed ]; then
  ok "file-size limit: exit 3, $(head -c 200 "$work/limited.err")"
else
  fail "file-size limit: exit $code: $(head -c 300 "$work/limited.err")"
fi

# A macro run whose gauss.csv (~33 KB) or steps.bin (~41 KB) exceeds a 24 KB limit: the
# run fails (3), and what it wrote is in failed/, not left as a result.
(ulimit -f 24; "$bin" run femxdem-tiny --out "$work/macro" >"$work/macro.out" 2>"$work/macro.err")
code=$?
top=$(ls -A "$work/macro" 2>/dev/null)
if [ $code -eq 3 ] && grep -Eq "run failed: .*(gauss\.csv|steps\.bin)" "$work/macro.err" && [ "$top" = failed ] &&
   grep -Eq "gauss\.csv|steps\.bin" "$work/macro/failed/FAILED"; then
  ok "macro run over a file-size limit: exit 3, only failed/ left"
else
  fail "macro run over a file-size limit: exit $code, folder: $top: $(tail -c 300 "$work/macro.err")"
fi

# A write that fails at the start of a macro run (ve_start.bin, ~10 KB, over
# an 8 KB limit, as a disk full would): FAILED's first line says why, and no
# temporary of the atomic writers is left in failed/ (issue 36, defect 10).
(ulimit -f 8; "$bin" run femxdem-tiny --out "$work/vs" >"$work/vs.out" 2>"$work/vs.err")
code=$?
tmps=$(find "$work/vs" -name '*.tmp[0-9]*' 2>/dev/null)
if [ $code -eq 3 ] && head -1 "$work/vs/failed/FAILED" 2>/dev/null | grep -Eq "failed: .*ve_start\.bin.*(File too large|file-size)" &&
   [ -z "$tmps" ]; then
  ok "a failed first write: exit 3, the reason in FAILED, no temporary left"
else
  fail "a failed first write: exit $code, FAILED: $(head -c 200 "$work/vs/failed/FAILED" 2>&1), temporaries: $tmps"
fi

summary
