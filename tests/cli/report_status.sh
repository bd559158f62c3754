#!/usr/bin/env bash
# `femxdem report` on a run that is no result (issue 16: it printed a full
# report of a failed run): refused with exit 2 naming why; with
# --allow-incomplete it reports, with a warning on stderr and at the top of
# report.md.
set -u
. "$(dirname "$0")/lib/harness.sh"

expect() {  # CODE NAME REGEX ARGS...
  local want=$1 name=$2 pattern=$3
  shift 3
  "$bin" "$@" >"$work/$name.out" 2>"$work/$name.err"
  local code=$?
  if [ $code -ne "$want" ]; then fail "$name: exit $code, expected $want: $(head -c 300 "$work/$name.err")"; return 1; fi
  if ! grep -Eq -- "$pattern" "$work/$name.err"; then fail "$name: message /$pattern/: $(head -c 300 "$work/$name.err")"; return 1; fi
  ok "$name: $(head -c 200 "$work/$name.err")"
}

# A killed run: INCOMPLETE.
"$bin" run femxdem-tiny --out "$work/killed" --checkpoint-every 1 --stop-after-steps 1 >/dev/null 2>&1
expect 2 killed "killed: the run has not finished .*INCOMPLETE.*--allow-incomplete" report "$work/killed"
expect 2 killed_checkpoint "the run has not finished" report "$work/killed/checkpoint.bin"
if expect 0 killed_allowed "WARNING: .*killed: the run has not finished" \
     report "$work/killed" --allow-incomplete --eps 0.05; then
  sed -n 3p "$work/killed/report.md" | grep -q "^> \*\*WARNING: NOT A FINISHED RUN.\*\*" &&
    ok "report.md opens with the warning" || fail "report.md has no warning: $(head -5 "$work/killed/report.md")"
fi
# Compared with a finished run: still refused, whichever comes first.
"$bin" run femxdem-tiny --out "$work/done" >/dev/null 2>&1 || fail "finished run"
expect 2 mixed "killed: the run has not finished" report "$work/done" "$work/killed" --out "$work/cmp"
[ ! -e "$work/cmp" ] && ok "nothing written for a refused report" || fail "$work/cmp written"

# A failed run: its files are in failed/, the folder has no macro.csv.
"$bin" run femxdem-tiny --out "$work/fail" --set macro.newton.max_iterations=1 --set macro.newton.max_cuts=0 \
  --set macro.newton.tol_force=1e-9 >/dev/null 2>&1
expect 2 failed "fail: the run failed \(.*Newton-Raphson failed.*\); its partial outputs are in .*fail/failed \(femxdem report .*fail/failed --allow-incomplete reports them\)" \
  report "$work/fail"
# The advice is to report fail/failed: --allow-incomplete on fail itself was
# advised, then refused by the same check (issue 36, defect 12).
expect 2 failed_allowed_on_parent "femxdem report .*fail/failed --allow-incomplete" report "$work/fail" --allow-incomplete
# A run that failed before its first macro.csv: nothing to report, and said so.
(ulimit -f 40; "$bin" run femxdem-tiny --out "$work/early" >/dev/null 2>&1)
expect 2 failed_early "early: the run failed .*before writing macro.csv, so there is nothing to report" \
  report "$work/early" --allow-incomplete
expect 2 failed_folder "the run failed, these are its partial outputs" report "$work/fail/failed"
expect 0 failed_allowed "WARNING: .*the run failed" report "$work/fail/failed" --allow-incomplete --eps 0.05
# A finished run reports without a warning.
if expect 0 finished "" report "$work/done" --eps 0.05; then
  grep -q "WARNING" "$work/done/report.md" && fail "a finished run's report has a warning" || ok "no warning for a finished run"
fi

summary
