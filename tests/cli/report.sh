#!/usr/bin/env bash
# `femxdem report` on a tiny run with VE snapshots: every figure is written
# and non-trivial, report.md's peak q/σ3 is the maximum of macro.csv's
# q_over_sigma3 column, and a run without snapshots skips Fig. 7/17 with a
# line in report.md instead of failing. Bad report input exits with code 2.
set -eu
export GALLIUM_DRIVER=llvmpipe
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$bin" run femxdem-tiny --out "$work/run" \
  --set 'macro.output.ve_snapshots={"gauss":"band","eps11":[0.0005,0.0015]}' >"$work/run.log" 2>&1 ||
  { cat "$work/run.log"; fail "run"; }
[ -s "$work/run/fabric.csv" ] || fail "fabric.csv missing"
[ -s "$work/run/ve/index.csv" ] || fail "ve/index.csv missing"
# 4 output steps × 32 Gauss points of histograms, each contact counted twice.
[ "$(tail -n +2 "$work/run/fabric.csv" | wc -l)" -eq 128 ] || fail "fabric.csv rows"
awk -F, 'NR>1 { s = 0; for (i = 5; i <= NF; ++i) s += $i; if (s % 2) { print "odd histogram total"; bad = 1 } }
         END { exit bad }' "$work/run/fabric.csv" || fail "fabric.csv histograms"
# "band": at each strain, the band's points (whole elements) and one outside reference point.
idx="$work/run/ve/index.csv"
for t in 0.0005 0.0015; do
  inside=$(awk -F, -v t=$t 'NR>1 && $1 == t && $6 == 1' "$idx" | wc -l)
  outside=$(awk -F, -v t=$t 'NR>1 && $1 == t && $6 == 0' "$idx" | wc -l)
  [ "$outside" -eq 1 ] || fail "eps $t: $outside outside reference points"
  [ $((inside % 4)) -eq 0 ] || fail "eps $t: $inside band points, not whole elements"
done
for f in $(tail -n +2 "$idx" | cut -d, -f7); do
  grep -q '^contacts ' "$work/run/$f" || fail "$f: snapshot without contacts"
done

"$bin" report "$work/run" --eps 0.05,0.15 >"$work/report.log" 2>&1 || { cat "$work/report.log"; fail "report"; }
md="$work/run/report.md"
[ -s "$md" ] || fail "report.md missing"
peak=$(awk -F, 'NR==1 { for (i = 1; i <= NF; ++i) if ($i == "q_over_sigma3") c = i; next }
                NR==2 || $c > m { m = $c } END { printf "%.6g", m }' "$work/run/macro.csv")
grep -q "^| peak q/sigma3 | $peak |" "$md" || { grep peak "$md"; fail "peak q/sigma3 is not $peak"; }
# The flagged count is the macro.csv rows (after step 0) with converged = 0.
flagged=$(awk -F, 'NR==1 { for (i = 1; i <= NF; ++i) if ($i == "converged") c = i; next }
                   NR>2 && $c == 0 { ++f } END { printf "%d / %d", f, NR - 2 }' "$work/run/macro.csv")
grep -q "^| steps accepted unconverged (flagged) / all steps | $flagged |" "$md" ||
  { grep flagged "$md"; fail "flagged steps are not $flagged"; }
# A window mean can never exceed the largest value it averages.
smoothed=$(sed -n 's/^| peak of the mean q\/sigma3 over e11 +\/- 0.1 % .* | \([-0-9.e+]*\); .*/\1/p' "$md")
[ -n "$smoothed" ] || fail "smoothed peak row missing"
awk -v s="$smoothed" -v p="$peak" 'BEGIN { exit !(s <= p + 1e-12) }' ||
  fail "smoothed peak $smoothed above the peak $peak"
figures="fig05_response fig06_strain_invariant fig07_ve fig09_principal_stress fig10_beta_in_out
         fig11_beta_band fig12_void_ratio fig13_fabric fig14_contacts fig16_cracking fig17_fragments"
if grep -q "built without the renderer" "$md"; then
  echo "renderer not built: figures not checked"
else
  for f in $figures; do
    png="$work/run/$f.png"
    [ -s "$png" ] || fail "$f.png missing"
    # Non-trivial: a real PNG, and not a blank canvas (compresses to more than 4 KB).
    [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$f.png is not a PNG"
    [ "$(stat -c %s "$png")" -gt 4000 ] || fail "$f.png is nearly empty"
    grep -q "($f.png)" "$md" || fail "$f.png not linked from report.md"
  done
  grep -q "Skipped" "$md" && { grep Skipped "$md"; fail "a figure was skipped with snapshots present"; }
fi

# gauss "all": Fig. 7 shows the same two VEs at every strain, the final band's
# most strained element and the least strained one (report.md's representative elements).
"$bin" run femxdem-tiny --out "$work/all" \
  --set 'macro.output.ve_snapshots={"gauss":"all","eps11":[0.0005,0.0015]}' >"$work/all.log" 2>&1 ||
  { cat "$work/all.log"; fail "run with gauss all"; }
[ "$(tail -n +2 "$work/all/ve/index.csv" | wc -l)" -eq 64 ] || fail "gauss all: 2 x 32 snapshots expected"
"$bin" report "$work/all" --eps 0.05,0.15 >"$work/all-report.log" 2>&1 || { cat "$work/all-report.log"; fail "report (all)"; }
if ! grep -q "built without the renderer" "$work/all/report.md"; then
  reps=$(grep "^| representative elements" "$work/all/report.md" | grep -o 'EL[0-9]*' | tr '\n' ' ')
  set -- $reps
  panels=$(grep -m1 "^Panels: " "$work/all/report.md")
  for t in "0.05 %" "0.15 %"; do
    echo "$panels" | grep -q "$1 gp1 band $t" || fail "Fig. 7 at $t: not $1 inside ($panels)"
    echo "$panels" | grep -q "$2 gp1 outside $t" || fail "Fig. 7 at $t: not $2 outside ($panels)"
  done
fi

# Without snapshots and fabric: Fig. 7, 13 and 17 are skipped, clearly, not a crash.
"$bin" run femxdem-tiny --out "$work/bare" --set macro.output.fabric=false >"$work/bare.log" 2>&1 || fail "bare run"
"$bin" report "$work/bare" "$work/run" --out "$work/cmp" --eps 0.1 >"$work/cmp.log" 2>&1 || { cat "$work/cmp.log"; fail "report of a bare run"; }
for f in fig07_ve fig13_fabric fig17_fragments; do
  [ ! -e "$work/cmp/$f.png" ] || fail "$f.png drawn without its data"
done
[ "$(grep -c '^Skipped: no ' "$work/cmp/report.md")" -eq 3 ] || { cat "$work/cmp/report.md"; fail "skip lines"; }
grep -q "## All runs" "$work/cmp/report.md" || fail "two runs not compared"

# Stopped after a checkpoint and resumed: fabric.csv and the snapshots come out the same.
snap='macro.output.ve_snapshots={"gauss":"band","eps11":[0.0005,0.0015]}'
set +e
"$bin" run femxdem-tiny --out "$work/cut" --set "$snap" --checkpoint-every 1 --stop-after-steps 2 >/dev/null 2>&1
set -e
"$bin" run femxdem-tiny --out "$work/cut" --set "$snap" --checkpoint-every 1 --resume "$work/cut/checkpoint.bin" \
  >"$work/cut.log" 2>&1 || { cat "$work/cut.log"; fail "resume"; }
cmp "$work/run/fabric.csv" "$work/cut/fabric.csv" || fail "fabric.csv differs after a resume"
cmp "$work/run/ve/index.csv" "$work/cut/ve/index.csv" || fail "ve/index.csv differs after a resume"
for f in $(tail -n +2 "$idx" | cut -d, -f7); do cmp "$work/run/$f" "$work/cut/$f" || fail "$f differs after a resume"; done

set +e
"$bin" report "$work/nothing" >/dev/null 2>"$work/err"; code=$?
set -e
[ $code -eq 2 ] || fail "missing folder: exit $code"
grep -q "macro.csv" "$work/err" || fail "missing folder: message"
"$bin" run femxdem-tiny --out "$work/bad" --set 'macro.output.ve_snapshots={"gauss":["9:1"],"eps11":[0.001]}' \
  >/dev/null 2>"$work/err2" && fail "bad gauss accepted"
grep -q "macro.output.ve_snapshots.gauss" "$work/err2" || { cat "$work/err2"; fail "bad gauss: message"; }
echo "report: all passed"
