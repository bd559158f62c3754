#!/usr/bin/env bash
# bench/ve-calibration/mesomap.py on synthetic single-VE rows whose verdicts on
# CGM2 > CGM3 are known by hand from the strict rule (docs/fidelity.md "How a
# verdict is taken"), 5 packings, so 80 % is 4 of 5:
#   ratio 2 (CGM3 peaks 3.0): 4 grains 3.2 x 5 -> +0.2 in 5/5: reproduced;
#     8 grains 3.1 x 4, 2.9 -> mean +0.06, 4/5 = 80 %: reproduced;
#     12 grains 3.1 x 3, 2.9 x 2 -> mean +0.02, 3/5, 2/5 missed: within scatter;
#   ratio 4 (CGM3 peaks 4.0): 4 grains 3.9 x 5 -> -0.1 in all: not reproduced;
#     8 grains 4.4 x 2, 3.9 x 3 -> mean +0.1 but 3/5 miss: not reproduced;
#     12 grains 4.2 x 5 with seed 5 failed (rc 3) -> 4/4: reproduced, the
#     failed run named.
# Shares (discs in grains / 200): 40 -> 20.0 %; 110..118 -> 57.0 ± 0.7 %.
# CGM1 peaks 2.0, below every CGM2: CGM2 > CGM1 reproduced in all 6 cells.
# Strong bonds 100 of 400 -> 25.0 %. Onset: the earlier kind (0.4 < 0.6).
set -eu
. "$(dirname "$0")/lib/harness.sh"
mm="$src/bench/ve-calibration/mesomap.py"
csv=$work/runs.csv
sh=$work/shares.csv
echo "case,seed,grains,ratio,peak,eps_peak,eps_weak10,eps_strong10,broken_weak_pct_peak,broken_strong_pct_peak,broken_pct_peak,n_weak0,n_strong0,relax_capped,rc" >"$csv"
# row CASE SEED GRAINS RATIO PEAK [RC] [EPS_WEAK10 EPS_STRONG10]
row() { echo "$1,$2,$3,$4,$5,1.10,${7-0.20},${8-0.50},90.0,40.0,60.0,300,100,0,${6:-0}" >>"$csv"; }
for s in 1 2 3 4 5; do
  row cgm1 $s 0 1 2.0 0 0.20 ""
  row cgm3 $s "" 2 3.0 0 "" 0.50
  row cgm3 $s "" 4 4.0 0 "" 0.50
  row cgm2 $s 4 2 3.2 0 0.60 0.40
  p=3.1; [ $s = 5 ] && p=2.9
  row cgm2 $s 8 2 $p
  p=3.1; [ $s -ge 4 ] && p=2.9
  row cgm2 $s 12 2 $p
  row cgm2 $s 4 4 3.9
  p=3.9; [ $s -le 2 ] && p=4.4
  row cgm2 $s 8 4 $p
  rc=0; [ $s = 5 ] && rc=3
  row cgm2 $s 12 4 4.2 $rc
done
row cgm2 1 0 4 2.0 0 0.20 ""   # the check: 0 grains is CGM1
echo "seed,grains_asked,cluster_size,discs,discs_in_grains,grains" >"$sh"
for s in 1 2 3 4 5; do
  echo "$s,4,10,200,40,4" >>"$sh"
  echo "$s,8,10,200,78,8" >>"$sh"
  echo "$s,12,10,200,$((108 + 2 * s)),12" >>"$sh"
done
python3 "$mm" "$csv" --svg "$work/map.svg" >"$work/out.md" || die "mesomap.py on synthetic rows"
grep -q '^\*\*CGM2 > CGM3 over 6 cells (share > 0, ratio > 1): 3 reproduced, 1 within scatter, 2 not reproduced\.\*\*' "$work/out.md" &&
  ok "summary: 3 reproduced, 1 within scatter, 2 not" || fail "summary: $(grep '^\*\*CGM2' "$work/out.md")"
grep -q 'Reproduced at: share 20 %, ratio 2 (met in 5 of 5); share 40 %, ratio 2 (met in 4 of 5); share 60 %, ratio 4 (met in 4 of 4)\.' "$work/out.md" &&
  ok "the reproduced cells and their packings" || fail "reproduced cells: $(grep -o 'Reproduced at.*' "$work/out.md")"
# The delta table is the second table with ratio rows 2 and 4 (the peak table is the first).
grep -q '^For comparison, CGM2 > CGM1 (paired likewise): 6 reproduced, 0 within scatter, 0 not reproduced\.' "$work/out.md" &&
  ok "CGM2 > CGM1 in every cell (CGM1 peaks 2.0)" || fail "CGM2 > CGM1: $(grep '^For comparison' "$work/out.md")"
delta=$(awk '/^CGM2 − CGM3/{f=1} f && /^\| 2 \|/{print; exit}' "$work/out.md")
delta4=$(awk '/^CGM2 − CGM3/{f=1} f && /^\| 4 \|/{print; exit}' "$work/out.md")
case "$delta" in *"(5/5) ✓ | "*"(4/5) ✓ | "*"(3/5) ~ |") ok "ratio 2: ✓ ✓ ~" ;; *) fail "ratio 2 row: $delta" ;; esac
case "$delta4" in *"(0/5) ✗ | "*"(2/5) ✗ | "*"(4/4) ✓ |") ok "ratio 4: ✗ ✗ (majority misses) ✓ (4 of 4)" ;; *) fail "ratio 4 row: $delta4" ;; esac
grep -q '^Failed runs, left out: cgm2 grains 12 ratio 4 seed 5 (rc 3)\.' "$work/out.md" && ok "the failed run named" ||
  fail "failed runs: $(grep '^Failed' "$work/out.md")"
grep -q '^| 4 | 20 % | 20.0 ± 0.0 % | 4.0 ± 0.0 | 25.0 ± 0.0 % |' "$work/out.md" && ok "share 20 %, strong bonds 25 %" ||
  fail "share row 4: $(grep '^| 4 | 20 %' "$work/out.md")"
grep -q '^| 12 | 60 % | 57.0 ± 0.7 % |' "$work/out.md" && ok "share reached 57.0 ± 0.7 % of 60 % asked" ||
  fail "share row 12: $(grep '^| 12 | 60 %' "$work/out.md")"
onset=$(awk '/^Bond-breaking onset/{f=1} f && /^\| 2 \|/{print; exit}' "$work/out.md")
[ "$(echo "$onset" | cut -d'|' -f3,4,7)" = " 0.20 ± 0.00 | 0.40 ± 0.00 | 0.50 ± 0.00 " ] &&
  ok "onset: CGM1 weak 0.20, CGM2 the earlier kind 0.40, CGM3 strong 0.50" || fail "onset row: $onset"
grep -q '^Check (mesomap.sh stage check): CGM2 of 0 grains at ratio 4, seed 1: the same peak' "$work/out.md" &&
  ok "the check run equals CGM1" || fail "check: $(grep '^Check' "$work/out.md")"
python3 -c "import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])" "$work/map.svg" && ok "the figure is well-formed SVG" ||
  fail "map.svg does not parse"
[ "$(grep -c '✓' "$work/map.svg")" -ge 3 ] && ok "the figure marks the verdicts" || fail "no verdict marks in the figure"
# A check run that differs from CGM1 is said so.
sed -i 's/^cgm2,1,0,4,2.0,/cgm2,1,0,4,2.1,/' "$csv"
python3 "$mm" "$csv" >"$work/out2.md" || die "mesomap.py (2)"
grep -q '^Check .*: NOT the same peak' "$work/out2.md" && ok "a check run unlike CGM1 flagged" || fail "check (2): $(grep '^Check' "$work/out2.md")"
# The same run twice with different numbers: refused.
row cgm2 1 4 2 3.5
if python3 "$mm" "$csv" >/dev/null 2>"$work/err.txt"; then fail "a conflicting duplicate accepted"; else
  grep -q "the same run twice" "$work/err.txt" && ok "conflicting duplicate refused" || fail "duplicate message: $(cat "$work/err.txt")"; fi
summary
