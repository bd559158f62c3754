#!/usr/bin/env bash
# `femxdem report` on a tiny run with VE snapshots: every figure is written
# and non-trivial, report.md's peak q/σ3 is the maximum of macro.csv's
# q_over_sigma3 column, and a run without snapshots skips Fig. 7/17 with a
# line in report.md instead of failing. Bad report input exits with code 2.
set -eu
. "$(dirname "$0")/lib/harness.sh"
"$bin" run femxdem-tiny --out "$work/run" \
  --set 'macro.output.ve_snapshots={"gauss":"band","eps11":[0.0005,0.0015]}' >"$work/run.log" 2>&1 ||
  { cat "$work/run.log"; die "run"; }
[ -s "$work/run/fabric.csv" ] || die "fabric.csv missing"
[ -s "$work/run/ve/index.csv" ] || die "ve/index.csv missing"
# 4 output steps × 32 Gauss points of histograms, each contact counted twice.
[ "$(tail -n +2 "$work/run/fabric.csv" | wc -l)" -eq 128 ] || die "fabric.csv rows"
awk -F, 'NR>1 { s = 0; for (i = 5; i <= NF; ++i) s += $i; if (s % 2) { print "odd histogram total"; bad = 1 } }
         END { exit bad }' "$work/run/fabric.csv" || die "fabric.csv histograms"
# "band": at each strain, the band's points (whole elements) and one outside reference point.
idx="$work/run/ve/index.csv"
for t in 0.0005 0.0015; do
  inside=$(awk -F, -v t=$t 'NR>1 && $1 == t && $6 == 1' "$idx" | wc -l)
  outside=$(awk -F, -v t=$t 'NR>1 && $1 == t && $6 == 0' "$idx" | wc -l)
  [ "$outside" -eq 1 ] || die "eps $t: $outside outside reference points"
  [ $((inside % 4)) -eq 0 ] || die "eps $t: $inside band points, not whole elements"
done
for f in $(tail -n +2 "$idx" | cut -d, -f7); do
  grep -q '^contacts ' "$work/run/$f" || die "$f: snapshot without contacts"
done
ok "a run with snapshots: fabric.csv, and the band's VEs and one outside at each strain"

"$bin" report "$work/run" --eps 0.05,0.15 >"$work/report.log" 2>&1 || { cat "$work/report.log"; die "report"; }
md="$work/run/report.md"
[ -s "$md" ] || die "report.md missing"
peak=$(awk -F, 'NR==1 { for (i = 1; i <= NF; ++i) if ($i == "q_over_sigma3") c = i; next }
                NR==2 || $c > m { m = $c } END { printf "%.6g", m }' "$work/run/macro.csv")
grep -q "^| peak q/sigma3 | $peak |" "$md" || { grep peak "$md"; die "peak q/sigma3 is not $peak"; }
# The flagged count is the macro.csv rows (after step 0) with converged = 0.
flagged=$(awk -F, 'NR==1 { for (i = 1; i <= NF; ++i) if ($i == "converged") c = i; next }
                   NR>2 && $c == 0 { ++f } END { printf "%d / %d", f, NR - 2 }' "$work/run/macro.csv")
grep -q "^| steps accepted unconverged (flagged) / all steps | $flagged |" "$md" ||
  { grep flagged "$md"; die "flagged steps are not $flagged"; }
# A window mean can never exceed the largest value it averages.
smoothed=$(sed -n 's/^| peak of the mean q\/sigma3 over e11 +\/- 0.1 % .* | \([-0-9.e+]*\); .*/\1/p' "$md")
[ -n "$smoothed" ] || die "smoothed peak row missing"
awk -v s="$smoothed" -v p="$peak" 'BEGIN { exit !(s <= p + 1e-12) }' ||
  die "smoothed peak $smoothed above the peak $peak"
ok "report.md: peak $peak, flagged steps $flagged, smoothed peak $smoothed as macro.csv says"
# band.csv gains columns only at the end (readers of older files keep
# theirs): width_fwhm and fwhm_lines after segment_elements, one row per
# output step; report.md has the width_fwhm row (a value or why there is none).
head -1 "$work/run/band.csv" | grep -q '^step,eps11,band_elements,angle_deg,width,length,threshold,segments,segment_elements,width_fwhm,fwhm_lines$' ||
  { head -1 "$work/run/band.csv"; die "band.csv header"; }
awk -F, 'NR > 1 && NF != 11 { bad = 1 } END { exit bad }' "$work/run/band.csv" || die "band.csv: a row without 11 fields"
grep -q '^| band width_fwhm \[m\] .* | \(none: .*\|[0-9.e+-]* (.* elements; median of [0-9]* of [0-9]* lines)\) |$' "$md" ||
  { grep width "$md"; die "report.md: no width_fwhm row"; }
ok "band.csv ends with width_fwhm, fwhm_lines; report.md has width_fwhm"
figures="fig05_response fig06_strain_invariant fig07_ve fig09_principal_stress fig10_beta_in_out
         fig11_beta_band fig12_void_ratio fig13_fabric fig14_contacts fig16_cracking fig17_fragments"
if grep -q "built without the renderer" "$md"; then
  echo "renderer not built: figures not checked"
else
  for f in $figures; do
    png="$work/run/$f.png"
    [ -s "$png" ] || die "$f.png missing"
    # Non-trivial: a real PNG, and not a blank canvas (compresses to more than 4 KB).
    [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || die "$f.png is not a PNG"
    [ "$(stat -c %s "$png")" -gt 4000 ] || die "$f.png is nearly empty"
    grep -q "($f.png)" "$md" || die "$f.png not linked from report.md"
  done
  grep -q "Skipped" "$md" && { grep Skipped "$md"; die "a figure was skipped with snapshots present"; }
  ok "every figure drawn, non-trivial and linked from report.md"
fi

# gauss "all": Fig. 7 shows the same two VEs at every strain, the final band's
# most strained element and the least strained one (report.md's representative elements).
"$bin" run femxdem-tiny --out "$work/all" \
  --set 'macro.output.ve_snapshots={"gauss":"all","eps11":[0.0005,0.0015]}' >"$work/all.log" 2>&1 ||
  { cat "$work/all.log"; die "run with gauss all"; }
[ "$(tail -n +2 "$work/all/ve/index.csv" | wc -l)" -eq 64 ] || die "gauss all: 2 x 32 snapshots expected"
"$bin" report "$work/all" --eps 0.05,0.15 >"$work/all-report.log" 2>&1 || { cat "$work/all-report.log"; die "report (all)"; }
if ! grep -q "built without the renderer" "$work/all/report.md"; then
  reps=$(grep "^| representative elements" "$work/all/report.md" | grep -o 'EL[0-9]*' | tr '\n' ' ')
  set -- $reps
  panels=$(grep -m1 "^Panels: " "$work/all/report.md")
  for t in "0.05 %" "0.15 %"; do
    echo "$panels" | grep -q "$1 gp1 band $t" || die "Fig. 7 at $t: not $1 inside ($panels)"
    echo "$panels" | grep -q "$2 gp1 outside $t" || die "Fig. 7 at $t: not $2 outside ($panels)"
  done
  ok "gauss \"all\": Fig. 7 shows $1 and $2 at every strain"
fi

# Without snapshots and fabric: Fig. 7, 13 and 17 are skipped, clearly, not a crash.
"$bin" run femxdem-tiny --out "$work/bare" --set macro.output.fabric=false >"$work/bare.log" 2>&1 || die "bare run"
"$bin" report "$work/bare" "$work/run" --out "$work/cmp" --eps 0.1 >"$work/cmp.log" 2>&1 || { cat "$work/cmp.log"; die "report of a bare run"; }
for f in fig07_ve fig13_fabric fig17_fragments; do
  [ ! -e "$work/cmp/$f.png" ] || die "$f.png drawn without its data"
done
[ "$(grep -c '^Skipped: no ' "$work/cmp/report.md")" -eq 3 ] || { cat "$work/cmp/report.md"; die "skip lines"; }
grep -q "## All runs" "$work/cmp/report.md" || die "two runs not compared"
ok "without snapshots and fabric: Fig. 7, 13 and 17 skipped with a line each; two runs compared"

# Stopped after a checkpoint and resumed: fabric.csv and the snapshots come out the same.
snap='macro.output.ve_snapshots={"gauss":"band","eps11":[0.0005,0.0015]}'
set +e
"$bin" run femxdem-tiny --out "$work/cut" --set "$snap" --checkpoint-every 1 --stop-after-steps 2 >/dev/null 2>&1
set -e
"$bin" run femxdem-tiny --out "$work/cut" --set "$snap" --checkpoint-every 1 --resume "$work/cut/checkpoint.bin" \
  >"$work/cut.log" 2>&1 || { cat "$work/cut.log"; die "resume"; }
cmp "$work/run/fabric.csv" "$work/cut/fabric.csv" || die "fabric.csv differs after a resume"
cmp "$work/run/ve/index.csv" "$work/cut/ve/index.csv" || die "ve/index.csv differs after a resume"
for f in $(tail -n +2 "$idx" | cut -d, -f7); do cmp "$work/run/$f" "$work/cut/$f" || die "$f differs after a resume"; done
ok "stopped and resumed: the same fabric.csv and snapshots"

set +e
"$bin" report "$work/nothing" >/dev/null 2>"$work/err"; code=$?
set -e
[ $code -eq 2 ] || die "missing folder: exit $code"
grep -q "macro.csv" "$work/err" || die "missing folder: message"
"$bin" run femxdem-tiny --out "$work/bad" --set 'macro.output.ve_snapshots={"gauss":["9:1"],"eps11":[0.001]}' \
  >/dev/null 2>"$work/err2" && die "bad gauss accepted"
grep -q "macro.output.ve_snapshots.gauss" "$work/err2" || { cat "$work/err2"; die "bad gauss: message"; }
ok "bad report input and a bad snapshot list: exit 2, named"
summary
