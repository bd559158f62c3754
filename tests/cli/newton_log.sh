#!/usr/bin/env bash
# --newton-log: every attempt's iterations, and the committed ones agree with
# macro.csv (one committed attempt per sub-step row, same iteration count and
# final FNORM/RNORM). A run forced to cut logs the cut attempts too. A resume
# continues the log as the uninterrupted run would have written it.
set -eu
. "$(dirname "$0")/lib/harness.sh"
check() {  # $1 = out dir, $2 = log
  head -1 "$2" | grep -qx 'step,attempt,fraction,iteration,operator,force_ratio,disp_ratio,disp_error,outcome,reason,ve_calls,dem_steps,wall_s' ||
    die "header of $2"
  # Last row of each committed attempt: step, iterations, force ratio.
  awk -F, 'NR>1 && ($9 == "converged" || $9 == "flagged") { print $1, $4, $6 }' "$2" >"$work/committed"
  awk -F, 'NR>2 { print $1, $5, $10 }' "$1/macro.csv" >"$work/macro"
  [ "$(wc -l <"$work/committed")" -eq "$(wc -l <"$work/macro")" ] ||
    die "$(wc -l <"$work/committed") committed attempts for $(wc -l <"$work/macro") sub-steps"
  paste -d' ' "$work/committed" "$work/macro" | awk '{
    if ($1 != $4 || $2 != $5) { print "FAIL: step/iterations " $0; bad = 1 }
    d = $3 - $6; if (d < 0) d = -d
    if (d > 1e-5 * ($6 < 0 ? -$6 : $6) + 1e-12) { print "FAIL: force ratio " $0; bad = 1 }
  } END { exit bad }' || die "$2: committed attempts disagree with macro.csv"
  ok "$(basename "$2"): one committed attempt per macro.csv sub-step, same iterations and force ratio"
}
"$bin" run femxdem-tiny --out "$work/a" --newton-log "$work/a.csv" >"$work/a.log" 2>&1 ||
  { cat "$work/a.log"; die "plain run"; }
check "$work/a" "$work/a.csv"
grep -q ',cut,' "$work/a.csv" && die "the plain tiny run should not cut"
# A converged attempt names no reason.
awk -F, 'NR>1 && $9 == "converged" && $10 != "" { bad = 1 } END { exit bad }' "$work/a.csv" ||
  die "a converged attempt with a reason"
# One iteration allowed with a tolerance it cannot meet: every step is cut
# once, then accepted and flagged (accept_limit off: the norms are far out).
"$bin" run femxdem-tiny --out "$work/b" --newton-log "$work/b.csv" \
  --set macro.newton.max_iterations=1 --set macro.newton.tol_force=1e-12 --set macro.newton.tol_disp=1e-12 \
  --set macro.newton.max_cuts=1 --set macro.newton.accept_unconverged=true --set macro.newton.accept_limit=0 \
  >"$work/b.log" 2>&1 || { cat "$work/b.log"; die "forced-cut run"; }
check "$work/b" "$work/b.csv"
cuts=$(grep -c ',cut,max_iterations,' "$work/b.csv")
[ "$cuts" -eq 3 ] || die "expected 3 cut attempts (one per nominal step) that ran out of iterations, got $cuts"
flagged=$(grep -c ',flagged,max_iterations,' "$work/b.csv")
# Each nominal step cut once: two flagged half steps each.
[ "$flagged" -eq 6 ] || die "expected 6 flagged attempts that ran out of iterations, got $flagged"
ok "the forced-cut run logs its 3 cut attempts, and why each ended (max_iterations)"
# A resumed run appends; to a log of another layout (an older femxdem's) it
# refuses before touching the folder, and names the file.
# (--stop-after-steps exits as abruptly as a kill: non-zero on purpose.)
"$bin" run femxdem-tiny --out "$work/c" --checkpoint-every 1 --stop-after-steps 1 --newton-log "$work/c.csv" \
  >"$work/c.log" 2>&1 || true
[ -f "$work/c/checkpoint.bin" ] || { cat "$work/c.log"; die "first part of the resumed run: no checkpoint"; }
sed -i '1s/,reason,ve_calls,dem_steps,wall_s$//' "$work/c.csv"
before=$(cat "$work/c.csv" "$work/c/macro.csv" | md5sum)
if "$bin" run femxdem-tiny --out "$work/c" --resume "$work/c/checkpoint.bin" --newton-log "$work/c.csv" \
  >"$work/c2.log" 2>&1; then
  die "resuming into a log of another layout should fail"
fi
grep -q -- "--newton-log .*c.csv: its columns are those of another femxdem version" "$work/c2.log" ||
  { cat "$work/c2.log"; die "the message should name the log"; }
[ "$before" = "$(cat "$work/c.csv" "$work/c/macro.csv" | md5sum)" ] || die "the refused resume changed the log or macro.csv"
sed -i '1s/$/,reason,ve_calls,dem_steps,wall_s/' "$work/c.csv"
"$bin" run femxdem-tiny --out "$work/c" --resume "$work/c/checkpoint.bin" --newton-log "$work/c.csv" \
  >"$work/c3.log" 2>&1 || { cat "$work/c3.log"; die "resume"; }
check "$work/c" "$work/c.csv"
ok "a log of another layout is refused before the resume; the same log resumes"
# Killed after step 3 with the checkpoint at step 2: the log holds step 3's
# rows, which the resume computes again. It drops them and numbers the
# attempts on, so the log is the uninterrupted run's, row for row.
"$bin" run femxdem-tiny --out "$work/d" --checkpoint-every 2 --stop-after-steps 3 --newton-log "$work/d.csv" \
  >"$work/d.log" 2>&1 || true
[ -f "$work/d/checkpoint.bin" ] || { cat "$work/d.log"; die "first part of the killed run: no checkpoint"; }
grep -q '^3,' "$work/d.csv" || die "the killed run should have logged step 3 past its checkpoint"
"$bin" run femxdem-tiny --out "$work/d" --resume "$work/d/checkpoint.bin" --newton-log "$work/d.csv" \
  >"$work/d2.log" 2>&1 || { cat "$work/d2.log"; die "resume after the kill"; }
check "$work/d" "$work/d.csv"
# (but the measured wall_s, the last column)
nowall() { cut -d, -f1-12 "$1"; }
cmp -s <(nowall "$work/a.csv") <(nowall "$work/d.csv") ||
  { diff <(nowall "$work/a.csv") <(nowall "$work/d.csv") | head; die "the resumed log differs from the uninterrupted run's"; }
ok "a run killed past its checkpoint: the resumed log is the uninterrupted run's, row for row"
summary
