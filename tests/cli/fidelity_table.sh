#!/usr/bin/env bash
# bench/fidelity.py on synthetic ensembles whose verdict is known by
# construction from the strict, symmetric rule (docs/fidelity.md "How a
# verdict is taken"): reproduced = the mean meets the observation and >= 80 %
# of the packings do; not reproduced = the mean misses by > 2 standard errors
# or > 50 % of the packings miss; within scatter otherwise. Every branch, for
# a bound (row 20, beta < 2 deg), for orderings paired by packing (row 3,
# CGM2's peak the highest), for a claim on three cases (row 17) and for the
# rows the old lenient rule got wrong (rows 17, 20, 22 of the committed
# standard ensemble). Also: a run's missing observable gives "n/a"; the rows
# used for identification are marked and the held-out summary counts them
# out; writing into an existing docs page replaces only the text between its
# markers.
set -eu
. "$(dirname "$0")/lib/harness.sh"
# make_obs FILE SPEC: n packings (seeds 1..n) of CGM1, CGM2, CGM3; SPEC is a
# Python dict {"n": N, "CGM2": {"key": [one value per packing] or a value}}
# over base observables that meet nothing in particular.
make_obs() {
  python3 - "$1" "$2" <<'PY'
import json, sys
out, spec = sys.argv[1], eval(sys.argv[2])  # the test's own spec: lists may be built with * and comprehensions
n = spec["n"]
runs = []
for case, layout in (("CGM1", "uniform-weak"), ("CGM2", "meso-grains"), ("CGM3", "uniform-strong")):
    for k in range(n):
        seed = k + 1
        o = {"peak": 2.5, "q_0.3": 1.9, "eps_v_end": -2.0, "flagged_steps": 0, "eps11_end": 6.0}
        for key, v in spec.get(case, {}).items():
            o[key] = v[k] if isinstance(v, list) else v
        eps = [0.001 * j for j in range(61)]
        runs.append({"label": f"{layout}-s{seed}", "dir": "/nowhere", "group": layout, "layout": layout,
                     "preset": "standard", "seed": seed, "observables": o,
                     "curve": {"eps11": eps, "q_over_sigma3": [1.5] * 61, "eps_v": [0.0] * 61}})
json.dump({"runs": runs}, open(out, "w"))
PY
}
verdict() {  # verdict FILE ROW_NUMBER: the bold verdict of a table row
  awk -F' [|] ' -v n="$2" '$1 == "| " n { print $8 }' "$1" | sed 's/^\*\*//; s/\*\*$//'
}
# expect NAME ROW WANT SPEC: the table of SPEC gives row ROW the verdict WANT
expect() {
  make_obs "$work/obs.json" "$4"
  python3 "$src/bench/fidelity.py" "$work/obs.json" >"$work/table.md" || die "fidelity.py ($1)"
  local got
  got=$(verdict "$work/table.md" "$2")
  if [ "$got" = "$3" ]; then
    ok "$1: row $2 $3"
  else
    grep "^| $2 |" "$work/table.md"
    fail "$1: row $2 '$got', not '$3'"
  fi
}
b=beta_band_pre_absmax  # row 20: CGM2's largest beta in the band before the peak, bound < 2 deg
# A bound, every branch.
expect "mean meets, 80 % of packings meet" 20 "reproduced" "{'n': 5, 'CGM2': {'$b': [1.0, 1.0, 1.0, 1.0, 2.5]}}"
expect "mean meets, only 70 % of packings meet" 20 "within scatter" \
  "{'n': 10, 'CGM2': {'$b': [1.0] * 7 + [2.5] * 3}}"
expect "mean meets, 60 % of packings miss" 20 "not reproduced" \
  "{'n': 5, 'CGM2': {'$b': [2.5, 2.5, 2.5, 0.1, 0.1]}}"
# 40 % miss, mean 2.39 misses by 0.39 > 2 SE = 0.33: the standard-error branch alone.
expect "mean misses by > 2 SE, most packings meet" 20 "not reproduced" \
  "{'n': 10, 'CGM2': {'$b': [1.99] * 6 + [3.0] * 4}}"
# mean 2.2 misses by 0.2 < 2 SE = 1.6, 40 % miss.
expect "mean misses within 2 SE, 40 % miss" 20 "within scatter" \
  "{'n': 5, 'CGM2': {'$b': [1.0, 1.0, 1.0, 3.0, 5.0]}}"
# The committed standard ensemble's row 20: 2.6 / 5.7 / 2.5 deg, every packing above 2 deg
# (the lenient rule said "within scatter").
expect "row 20 as committed (every packing misses)" 20 "not reproduced" \
  "{'n': 3, 'CGM2': {'$b': [2.585, 5.659, 2.466]}}"
expect "one packing that meets" 20 "one packing: reproduced" "{'n': 1, 'CGM2': {'$b': 1.5}}"
expect "one packing that misses" 20 "one packing: not reproduced" "{'n': 1, 'CGM2': {'$b': 2.5}}"
# Row 22, the band's void-ratio change to the peak < 2 %: as committed 1.57 / 3.19 / 0.60 %
# (mean 1.79 %, one packing at 3.2 %; the lenient rule said "reproduced").
expect "row 22 as committed (one packing of three at 3.2 %)" 22 "within scatter" \
  "{'n': 3, 'CGM2': {'void_band_0': 1.0, 'void_band_peak': [1.0157, 1.0319, 0.9940]}}"
# Row 17, every case's bonds left in the band at the end <= 1 %: CGM3 1.57 / 1.11 / 1.01 %
# as committed (the lenient rule said "within scatter"); below 1 % everywhere it holds.
expect "row 17 as committed (CGM3 above 1 % in every packing)" 17 "not reproduced" \
  "{'n': 3, 'CGM1': {'bonds_band_end_pct': [0.0, 0.0, 0.009]},
    'CGM2': {'bonds_band_end_pct': [0.591, 0.125, 0.221]},
    'CGM3': {'bonds_band_end_pct': [1.573, 1.110, 1.010]}}"
expect "row 17, every case below 1 %" 17 "reproduced" \
  "{'n': 3, 'CGM1': {'bonds_band_end_pct': 0.0}, 'CGM2': {'bonds_band_end_pct': 0.5},
    'CGM3': {'bonds_band_end_pct': [0.8, 0.9, 0.7]}}"
# Orderings, paired by packing (row 3: CGM2's peak > CGM1's and > CGM3's). CGM2 above
# CGM3 by 0.1 in every packing while the packings scatter by 0.8: reproduced
# (unpaired, the difference would be within the scatter).
p3="[2.0, 2.5, 3.0, 3.5, 4.0]"
expect "CGM2 above in every pair, packings scattered" 3 "reproduced" \
  "{'n': 5, 'CGM1': {'peak': [x - 0.5 for x in $p3]}, 'CGM2': {'peak': [x + 0.1 for x in $p3]},
    'CGM3': {'peak': $p3}}"
# The same values with CGM2's packings in the other order: the mean difference is the same
# (+0.1) but CGM2 is above CGM3 in 3 pairs of 5 only.
expect "the same values unpaired: 3 pairs of 5" 3 "within scatter" \
  "{'n': 5, 'CGM1': {'peak': [x - 0.5 for x in $p3]}, 'CGM2': {'peak': [x + 0.1 for x in $p3][::-1]},
    'CGM3': {'peak': $p3}}"
expect "CGM2 clearly below" 3 "not reproduced" \
  "{'n': 3, 'CGM2': {'peak': [2.0, 1.95, 2.05]}}"
# Equal in every packing: CGM2 is higher in none, so the claim is not reproduced.
expect "CGM2 equal to the others in every packing" 3 "not reproduced" "{'n': 3}"
# q at 0.3 %: the same in all three cases, so "similar" holds; no psi_max: n/a.
[ "$(verdict "$work/table.md" 1)" = "reproduced" ] || fail "q at 0.3 % alike is not reproduced"
[ "$(verdict "$work/table.md" 10)" = "n/a" ] || fail "a missing observable is not n/a"
ok "alike cases reproduced, a missing observable n/a"
# Identification rows marked; the held-out summary counts the other rows' verdicts.
python3 - "$work/table.md" <<'PY' && ok "identification rows marked, held-out summary counts the rest" ||
import re, sys
text = open(sys.argv[1]).read()
rows = [[c.strip() for c in line.strip("| \n").split(" | ")]
        for line in text.splitlines() if re.match(r"^\| \d+ \|", line)]
used = {int(r[0]): r[8] for r in rows}
ident = sorted(k for k, u in used.items() if u == "identification")
assert ident == [1, 5, 29, 30], ident
assert all(u in ("identification", "held out") for u in used.values()), set(used.values())
held = [r[7].strip("*").replace("one packing: ", "") for r in rows if r[8] == "held out"]
want = (f"Held out: {len(held)} observations: {held.count('reproduced')} reproduced, "
        f"{held.count('within scatter')} within scatter, {held.count('not reproduced')} not reproduced")
assert want in text, (want, re.findall(r"Held out: [^.]*", text))
PY
  fail "identification rows or held-out summary"
printf '# Page\n\nHand-written intro.\n\n<!-- fidelity table: begin (bench/fidelity.py) -->\nold\n<!-- fidelity table: end -->\n\nHand-written outro.\n' >"$work/page.md"
python3 "$src/bench/fidelity.py" "$work/obs.json" --out "$work/page.md" || die "fidelity.py --out"
grep -q "Hand-written intro." "$work/page.md" && grep -q "Hand-written outro." "$work/page.md" ||
  die "the hand-written text around the markers was lost"
! grep -qx "old" "$work/page.md" || die "the old table was not replaced"
grep -q "^| 3 | 3.2.1 " "$work/page.md" || die "the new table is missing"
ok "--out replaces only the text between the markers"
python3 "$src/bench/fidelity.py" "$work/none.json" 2>/dev/null && die "a missing input succeeded"
ok "a missing input fails"
summary
