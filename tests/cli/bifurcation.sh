#!/usr/bin/env bash
# macro.output.bifurcation: gauss.csv gains acoustic_det (finite at every
# point and step, 1 at step 0: normalised by itself) and critical_angle_deg
# (in [0, 180)); every other column of gauss.csv and macro.csv (but the wall
# time), fabric.csv and ve_paths.bin (but its header's fingerprint) are byte-identical to a run without it
# (the probes of the committed VEs change nothing the run computes); one
# thread writes the same indicator as several; a stopped and resumed run
# writes the same gauss.csv; the report compares the prediction with the
# band; a bad value exits 2 naming the key.
set -eu
. "$(dirname "$0")/lib/harness.sh"
"$bin" run femxdem-tiny --out "$work/off" >"$work/off.log" 2>&1 || { cat "$work/off.log"; die "run without"; }
"$bin" run femxdem-tiny --out "$work/on" --set macro.output.bifurcation=true >"$work/on.log" 2>&1 ||
  { cat "$work/on.log"; die "run with bifurcation"; }

n=$(head -1 "$work/off/gauss.csv" | awk -F, '{print NF}')
[ "$(head -1 "$work/on/gauss.csv")" = "$(head -1 "$work/off/gauss.csv"),acoustic_det,critical_angle_deg" ] ||
  die "gauss.csv header: $(head -1 "$work/on/gauss.csv")"
ok "gauss.csv ends with acoustic_det,critical_angle_deg"
cut -d, -f1-"$n" "$work/on/gauss.csv" >"$work/g_on"
cmp "$work/off/gauss.csv" "$work/g_on" || die "the other gauss.csv columns differ"
cut -d, -f1-8,10- "$work/off/macro.csv" >"$work/m_off"
cut -d, -f1-8,10- "$work/on/macro.csv" >"$work/m_on"
cmp "$work/m_off" "$work/m_on" || die "macro.csv differs (ve_calls included)"
cmp "$work/off/fabric.csv" "$work/on/fabric.csv" || die "fabric.csv differs"
# ve_paths.bin past its header (bytes 29-44: the scene fingerprint, which the key changes, and
# the header's checksum).
cmp -i 44 "$work/off/ve_paths.bin" "$work/on/ve_paths.bin" || die "ve_paths.bin differs"
ok "every other column of gauss.csv and macro.csv, fabric.csv and ve_paths.bin unchanged"

rows=$(tail -n +2 "$work/on/gauss.csv" | wc -l)
[ "$rows" -eq $((4 * 32)) ] || die "expected 4 output steps x 32 points, got $rows rows"
bad_rows=$(awk -F, -v d=$((n + 1)) -v a=$((n + 2)) 'NR > 1 {
    det = $d; ang = $a
    if (det !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ || ang !~ /^[0-9.]+(e[-+]?[0-9]+)?$/ || ang + 0 >= 180) print NR
    else if ($1 == 0 && det != 1) print NR }' "$work/on/gauss.csv" | wc -l)
[ "$bad_rows" -eq 0 ] || die "$bad_rows rows with a non-finite acoustic_det, an angle outside [0, 180) or step 0 != 1"
ok "a finite acoustic_det (1 at step 0) and an angle in [0, 180) at every point and step"

OMP_NUM_THREADS=1 "$bin" run femxdem-tiny --out "$work/one" --set macro.output.bifurcation=true \
  >"$work/one.log" 2>&1 || { cat "$work/one.log"; die "run on one thread"; }
cmp "$work/on/gauss.csv" "$work/one/gauss.csv" || die "one thread writes another gauss.csv"
ok "one thread: the same gauss.csv"

set +e
"$bin" run femxdem-tiny --out "$work/cut" --set macro.output.bifurcation=true --checkpoint-every 1 \
  --stop-after-steps 2 >/dev/null 2>&1
set -e
"$bin" run femxdem-tiny --out "$work/cut" --set macro.output.bifurcation=true --checkpoint-every 1 \
  --resume "$work/cut/checkpoint.bin" >"$work/cut.log" 2>&1 || { cat "$work/cut.log"; die "resume"; }
cmp "$work/on/gauss.csv" "$work/cut/gauss.csv" || die "gauss.csv differs after a resume"
ok "stopped and resumed: the same gauss.csv (the normalisation kept in the checkpoint)"

"$bin" report "$work/on" --out "$work/rep" >"$work/rep.log" 2>&1 || { cat "$work/rep.log"; die "report"; }
grep -q "predicted band onset" "$work/rep/report.md" || die "report.md has no predicted band onset"
grep -q "predicted vs measured band angle" "$work/rep/report.md" || die "report.md has no angle comparison"
"$bin" report "$work/off" --out "$work/rep_off" >/dev/null 2>&1 || die "report without"
! grep -q "predicted band" "$work/rep_off/report.md" || die "report.md of a run without the indicator mentions it"
ok "report.md compares the predicted band with the measured one (only with the indicator)"

set +e
"$bin" run femxdem-tiny --out "$work/bad" --set 'macro.output.bifurcation="yes"' >/dev/null 2>"$work/bad.err"
code=$?
set -e
[ $code -eq 2 ] || die "bifurcation=\"yes\": exit $code"
grep -q "bifurcation" "$work/bad.err" || { cat "$work/bad.err"; die "key not named"; }
ok "bifurcation=\"yes\" refused naming the key"
summary
