#!/usr/bin/env bash
# bench/mesh_study.py on two synthetic run folders whose figures are known by
# hand (sigma3 = 100 kPa):
#   A (4x8, classical, seed 1): q/s3 0, 1, 2, 3 at eps11 0, 0.5, 1, 1.5 %, then
#     2.5, 2 at 2, 2.5 %: peak 3 at 1.5 %, slope over the next 1 % (2 - 3) / 0.01
#     = -100, work after the peak 100 kPa * (0.005 * (3 + 2.5) / 2 + 0.005 *
#     (2.5 + 2) / 2) = 2.5 kPa plus the confining work 100 kPa * (0.004 - 0.003)
#     = 0.1 kPa: 2.6; band width_fwhm 0.5 m = 2 elements of h = 0.25 m.
#   B (8x16, second gradient D = 1000, seed 1): the same curve, width_fwhm
#     0.6 m (4.8 elements): 1.2 times A's in the summary.
set -eu
. "$(dirname "$0")/lib/harness.sh"
mk() {  # DIR NX NY REG FWHM
  local d=$work/$1
  mkdir -p "$d"
  if [ "$4" = none ]; then reg='"regularisation": "none"'; else
    reg='"regularisation": "second_gradient", "second_gradient": {"modulus": 1000}'; fi
  echo "{\"seed\": 1, \"sigma3\": 100000, \"macro\": {\"nx\": $2, \"ny\": $3, \"width\": 1.0, \"height\": 2.0, $reg}}" >"$d/scene.json"
  {
    echo "step,eps11,q_over_sigma3,eps_v,converged"
    echo "0,0,0,0,1"
    echo "1,0.005,1,0.001,1"
    echo "2,0.01,2,0.002,1"
    echo "3,0.015,3,0.003,1"
    echo "4,0.02,2.5,0.0035,1"
    echo "5,0.025,2,0.004,1"
  } >"$d/macro.csv"
  echo "step,eps11,band_elements,angle_deg,width,length,threshold,segments,segment_elements,width_fwhm,fwhm_lines" >"$d/band.csv"
  echo "5,0.025,4,60,0.25,2.0,0.1,1,4,$5,4" >>"$d/band.csv"
}
mk A 4 8 none 0.5
mk B 8 16 sg 0.6
python3 "$src/bench/mesh_study.py" "$work/A" "$work/B" >"$work/out.md" || die "mesh_study.py"
row() { grep -E "^\| $1 \|" "$work/out.md"; }
row A | grep -q '| 5, yes | 3.00 at 1.50 | 2.00 | -100 | 2.6 | 60 | 0.250 (1.00) | 0.500 (2.00) |' &&
  ok "A: peak, end, slope, work after the peak, band" || fail "A: $(row A)"
row B | grep -q '| 8×16 | 1000 | 1 |.*| 0.600 (4.80) |' && ok "B: D and width in elements" || fail "B: $(row B)"
grep -E '^\| second_gradient, 1000 \| 8×16 ' "$work/out.md" | grep -q '| 1.00 |$' &&
  ok "B alone is its own coarsest mesh" || fail "summary B: $(grep -E '^\| second_gradient' "$work/out.md")"
# A second classical mesh: 8x16 with width_fwhm 0.25 m is 0.5 of A's.
mk C 8 16 none 0.25
python3 "$src/bench/mesh_study.py" "$work/A" "$work/C" >"$work/out2.md" || die "mesh_study.py (2)"
grep -E '^\| none \| 8×16 ' "$work/out2.md" | grep -q '| 0.50 |$' && ok "ratio to the coarsest mesh" ||
  fail "ratio: $(grep -E '^\| none' "$work/out2.md")"
summary
