#!/usr/bin/env bash
# bench/ve-calibration/identify.py on synthetic single-VE rows whose misfits
# are known by hand from docs/calibration.md "Fitting procedure":
#   A  (the defaults): the three cases alike, both peaks at 1.15 %, 20 % of
#      the weak bonds intact, weak bonds first: every row met, M = 0;
#   B  (kappa 300): q/sigma3 at 0.3 % 1.8 / 2.0 / 2.2 -> spread 20 %, d1 = 1;
#      CGM3 peak at 0.72 % -> 0.23 / 1.15 halved, d5 = 0.1; 60 % intact,
#      d29 = 0.2; eps_weak10 0.6 against eps_strong10 0.4, d30 = 0.5: M = 1.8;
#   G  (kappa 300, geometry 3 x 30 / 0, CGM2 only): CGM1 and CGM3 are B's of
#      the same seed, CGM2 meets rows 5, 29, 30 -> M = 1 + 0.1 = 1.1.
# A run of a knob that is not identified (local damping) is no candidate.
set -eu
. "$(dirname "$0")/lib/harness.sh"
id="$src/bench/ve-calibration/identify.py"
csv=$work/rows.csv
echo "case,preset,seed,group,param,value,q_0.3,eps_peak,broken_weak_pct_peak,eps_weak10,eps_strong10,n_weak0,n_strong0,rc,run" >"$csv"
row() { echo "$1,standard,$2,$3,$4,$5,$6,$7,$8,$9,${10},300,100,0,$3__$4=$5__$1__standard__s$2" >>"$csv"; }
for s in 1 2 3 4; do
  row cgm1 $s base default 0 2.0 1.50 90 0.20 ""
  row cgm2 $s base default 0 2.0 1.15 80 0.20 0.50
  row cgm3 $s base default 0 2.0 1.15 "" "" 0.50
  row cgm1 $s kappa kappa 300 1.8 1.50 90 0.20 ""
  row cgm2 $s kappa kappa 300 2.0 1.15 40 0.60 0.40
  row cgm3 $s kappa kappa 300 2.2 0.72 "" "" 0.50
  row cgm2 $s geom k300 c3s30w0 2.0 1.15 60 0.20 0.50
  row cgm1 $s damping local_damping 0.7 2.0 1.15 80 0.20 0.50
  row cgm2 $s damping local_damping 0.7 2.0 1.15 80 0.20 0.50
  row cgm3 $s damping local_damping 0.7 2.0 1.15 80 0.20 0.50
done
python3 "$id" "$csv" >"$work/out.md" || die "identify.py on synthetic rows"
grep -q "3 candidate points" "$work/out.md" && ok "three candidates (the damping run is none)" ||
  fail "candidate count: $(grep -o '[0-9]* candidate points' "$work/out.md")"
grep -q '^\*\*Winner: κ 1000, α 1, λ 2, μ 0.5, f 0.1; 6 × 15 / w 2\*\* .*misfit M = 0.000 ± 0.000' "$work/out.md" &&
  ok "winner A, M = 0" || fail "winner: $(grep '^\*\*Winner' "$work/out.md")"
m() { grep -E "^\| $1 \| " "$work/out.md" | awk -F'|' '{print $3 "|" $9}'; }
[ "$(m 2)" = " κ 300, α 1, λ 2, μ 0.5, f 0.1; 3 × 30 / w 0 | 1.100 ± 0.000 " ] && ok "G second, M = 1.1 (CGM1, CGM3 from B)" ||
  fail "rank 2: $(m 2)"
[ "$(m 3)" = " κ 300, α 1, λ 2, μ 0.5, f 0.1; 6 × 15 / w 2 | 1.800 ± 0.000 " ] && ok "B third, M = 1.8" ||
  fail "rank 3: $(m 3)"
grep -E '^\| 3 \| ' "$work/out.md" | grep -q '20.0 (1.00; 0/4)' && ok "B row 1: spread 20 %, d1 = 1" || fail "B row 1"
grep -E '^\| 3 \| ' "$work/out.md" | grep -q '(0.50; 0/4)' && ok "B row 30: d30 = 0.5" || fail "B row 30"
# Packing scatter is carried: B missing row 29 in one packing only (seed 4,
# 100 % intact: d29 = 1 there, 0.2 elsewhere) -> M_k 1.8, 1.8, 1.8, 2.6.
sed -i 's/^cgm2,standard,4,kappa,kappa,300,2.0,1.15,40,/cgm2,standard,4,kappa,kappa,300,2.0,1.15,0,/' "$csv"
python3 "$id" "$csv" >"$work/out2.md" || die "identify.py on synthetic rows (2)"
grep -E '^\| 3 \| ' "$work/out2.md" | grep -q '| 2.000 ± 0.200 |' && ok "scatter: M = 2.0 ± 0.2" ||
  fail "scatter: $(grep -E '^\| 3 \| ' "$work/out2.md")"
# A point with a failed run (rc 3) is not ranked, and the table says why.
for s in 1 2 3 4; do
  rc=0; [ $s = 2 ] && rc=3
  for c in cgm1 cgm2 cgm3; do
    echo "$c,standard,$s,kappa,kappa,700,2.0,1.15,40,0.20,0.50,300,100,$rc,kappa__kappa=700__${c}__standard__s$s" >>"$csv"
  done
done
python3 "$id" "$csv" >"$work/out3.md" || die "identify.py with a failed run"
grep -q "3 candidate points" "$work/out3.md" && ok "a point with a failed run is no candidate" ||
  fail "candidates: $(grep -o '[0-9]* candidate points' "$work/out3.md")"
grep -q '^Not ranked .*1 point: κ 700, α 1, λ 2, μ 0.5, f 0.1; 6 × 15 / w 2 (missing cgm1 seed 2, cgm2 seed 2, cgm3 seed 2; failed: cgm1 seed 2 (rc 3), cgm2 seed 2 (rc 3), cgm3 seed 2 (rc 3))' "$work/out3.md" &&
  ok "the unranked point and its failed runs are named" || fail "not ranked: $(grep '^Not ranked' "$work/out3.md")"
grep -q '^Not ranked .*: none\.' "$work/out2.md" && ok "none unranked without failures" || fail "out2: $(grep '^Not ranked' "$work/out2.md")"
# Same point and seed twice with different numbers: refused.
echo "cgm2,standard,1,combo,k300,1,2.5,1.15,40,0.60,0.40,300,100,0,combo__k300=1__cgm2__standard__s1" >>"$csv"
if python3 "$id" "$csv" >/dev/null 2>"$work/err.txt"; then fail "a conflicting duplicate accepted"; else
  grep -q "same point and seed" "$work/err.txt" && ok "conflicting duplicate refused" || fail "duplicate message: $(cat "$work/err.txt")"; fi
summary
