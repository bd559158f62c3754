#!/usr/bin/env bash
# bench/ensemble_table.py on synthetic run folders whose figures are known by hand:
# variants ref and var over packings 1-2 (and a packing 3 that only ref has
# finished, left out of the means). ref: q/s3 3 at e11 = 0.2 %, then 2 to
# 6 % (wall_s 1 a step; var's 3); var: the same peak, then 2.2 (packing 1) and 2.0 (packing 2): mean 2.1,
# 5.0 % from ref's mean after its peak. var's DEM steps are twice ref's. Bands
# at the end: ref {1,2,3,4} on both packings, var {3,4,5,6} on packing 1
# (overlap 2 / 6) and {1,2,3,4} on packing 2 (1): mean 0.667 ± 0.33. var's
# angles 40 and 50 (45 ± 5), intact strong bonds outside the band at the end
# 20 and 30 % (25 ± 5), the weak element in one of its two bands.
set -eu
. "$(dirname "$0")/lib/harness.sh"
mk() {  # NAME POSTPEAK DEMSTEPS BAND ANGLE STRONG_END THROUGH [WALL]
  local d=$work/out/$1
  mkdir -p "$d"
  {
    echo "step,eps11,q_over_sigma3,newton_iterations,dem_steps,wall_s"
    echo "0,0,0,0,0"
    for k in $(seq 1 30); do
      q=$2; [ "$k" -eq 1 ] && q=3
      echo "$k,$(awk -v k="$k" 'BEGIN { printf "%.3f", 0.002 * k }'),$q,3,$3,${8:-1}"
    done
  } >"$d/macro.csv"
  echo "{\"runs\": [{\"band_at_end\": {\"main_segment\": [$4]}, \"observables\": {\"band_angle\": $5, \"band_width_cells\": 1.0, \"band_through_weak\": $7, \"strong_out_peak_pct\": 50, \"strong_out_end_pct\": $6}}]}" >"$d/observables.json"
}
mk s1-ref 2 100 1,2,3,4 60 40 1
mk s2-ref 2 100 1,2,3,4 60 40 1
mk s3-ref 2 100 1,2,3,4 60 40 1
mk s1-var 2.2 200 3,4,5,6 40 20 0 3
mk s2-var 2.0 200 1,2,3,4 50 30 1 3
# ref's twin: 2.1 after the peak on both packings, 5.0 % from ref: the floor.
mk s1-ref-twin 2.1 100 1,2,3,4 60 40 1
mk s2-ref-twin 2.1 100 1,2,3,4 60 40 1
# A run that stopped (its outputs in failed/) is named, and left out.
mkdir -p "$work/out/s3-var/failed" && echo "macro step 7: no convergence" >"$work/out/s3-var/failed/FAILED"
python3 "$src/bench/ensemble_table.py" "$work/out" ref var >"$work/table.md" || die "ensemble_table.py"
grep -q '^stopped before the end (a step that did not converge; not in the table): var on packings \[3\]$' \
  "$work/table.md" && ok "a stopped run is named" || fail "stopped: $(head -2 "$work/table.md")"
python3 "$src/bench/ensemble_table.py" "$work/out" ref ref-twin >"$work/floor.md" || die "ensemble_table.py (floor)"
grep -q "^two-run floor of ref (ref-twin against ref): 5.0 %$" "$work/floor.md" && ok "the twin floor" || fail "floor: $(cat "$work/floor.md")"
cat "$work/table.md"
grep -q '^2 packings with every variant finished: \[1, 2\] (finished per variant: ref 3, var 2)' \
  "$work/table.md" && ok "the packings every variant finished" || fail "packings"
row() { grep -E "^\| $1 \|" "$work/table.md"; }
row var | grep -q '^| var | 5.0 % | 2.00 | 3.00 | 90 | 3.00 | 2.10 / 2.10 / 2.10 |' &&
  ok "var: mean-curve gap, DEM steps, wall time, iterations, mean curve" || fail "var: $(row var)"
row var | grep -q '| 45 ± 5 | 1 ± 0 | 1 of 2 | 0.667 ± 0.33 | 50 ± 0 / 25 ± 5 |$' &&
  ok "var: band angle, width, weak element, overlap, damage outside the band" || fail "var: $(row var)"
row ref | grep -q '^| ref | — | 1.00 | 1.00 |.*| 2 of 2 | 1 ± 0 |' && ok "ref against itself" || fail "ref: $(row ref)"
# --upto-stop: the stopped run counts with the rows it committed (q/s3 2.3 after
# the peak, to e11 = 2 %), every figure on the strains every run reached: 3
# packings to 2 %, var's mean (2.2 + 2.0 + 2.3) / 3 = 2.1667, 8.3 % from ref's 2;
# the stopped run has no report, so the band figures are packings 1-2's.
{
  echo "step,eps11,q_over_sigma3,newton_iterations,dem_steps,wall_s"
  echo "0,0,0,0,0"
  for k in $(seq 1 10); do
    q=2.3; [ "$k" -eq 1 ] && q=3
    echo "$k,$(awk -v k="$k" 'BEGIN { printf "%.3f", 0.002 * k }'),$q,3,200,3"
  done
} >"$work/out/s3-var/failed/macro.csv"
python3 "$src/bench/ensemble_table.py" --upto-stop "$work/out" ref var >"$work/upto.md" || die "ensemble_table.py --upto-stop"
grep -q '^up to eps11 = 2 % (the largest strain every run reached)$' "$work/upto.md" &&
  grep -q '^3 packings with every variant finished: \[1, 2, 3\]' "$work/upto.md" &&
  ok "--upto-stop: the stopped run counts, to the strain it reached" || fail "upto: $(cat "$work/upto.md")"
grep -E '^\| var \| 8.3 % \|' "$work/upto.md" | grep -q '| 2.17 / 2.17 / 2.17 | 45 ± 5 | 1 ± 0 | 1 of 2 | 0.667 ± 0.33 |' &&
  ok "--upto-stop: the gap over that window; bands from the finished runs only" || fail "upto var: $(cat "$work/upto.md")"
# A packing with a run that did not reach 6 % is left out.
sed -i '$d' "$work/out/s2-var/macro.csv"
python3 "$src/bench/ensemble_table.py" "$work/out" ref var >"$work/table2.md" || die "ensemble_table.py (2)"
grep -q '^1 packings with every variant finished: \[1\]' "$work/table2.md" &&
  ok "a run short of 6 % is not finished" || fail "short run: $(head -1 "$work/table2.md")"
summary
