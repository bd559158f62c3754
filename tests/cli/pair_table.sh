#!/usr/bin/env bash
# bench/pairs.py on a synthetic two-strategy study whose answer is known:
# runs pair by group and seed; the largest q/σ3 difference is B against A
# at A's strains, relative to the larger of the two; the bands compare as
# |A∩B| / |A∪B| and by angle only where both runs reached the end; a run
# that stopped is compared up to its last step and listed as stopped; the
# mean curves are over the packings that both reach each strain.
set -eu
. "$(dirname "$0")/lib/harness.sh"
python3 - "$work/obs.json" <<'PY'
import json, sys
eps = [0.002 * k for k in range(31)]  # 0 ... 6 %
def run(group, seed, q, band, angle, last=30):
    return {"label": f"{group}-s{seed}", "group": group, "seed": seed,
            "curve": {"eps11": eps[:last + 1], "q_over_sigma3": q[:last + 1]},
            "band_at_end": {"elements": band}, "observables": {"peak": max(q[:last + 1]), "band_angle": angle}}
flat = [2.0] * 31
bump = list(flat)
bump[15] = 2.2  # at 3 %: |2.0 - 2.2| / 2.2 = 9.1 %
runs = [run("a", 1, flat, [1, 2, 3], 45.0), run("b", 1, bump, [2, 3, 4], 50.0),
        run("a", 2, flat, [5, 6], 40.0), run("b", 2, [1.0] + [1.5] * 30, [5, 6], 41.0, last=10)]
json.dump({"runs": runs}, open(sys.argv[1], "w"))
PY
python3 "$src/bench/pairs.py" "$work/obs.json" >"$work/table.md" || die "pairs.py"
row() { grep "^| $1 |" "$work/table.md"; }
row 1 | grep -q "| 9.1 % (3.00 %) | 50 % | 5.0° |" && ok "packing 1: difference, bands, angle" || { row 1; fail "packing 1"; }
# Packing 2: B is 1.5 against 2.0 from 0.2 % to its end at 2 %: 25 %, at the first such strain.
row 2 | grep -q "| 25.0 % (0.20 %) | — (a run stopped) | — |" && ok "packing 2: stopped run" || { row 2; fail "packing 2"; }
grep -q "stopped before 6 %.*B packing 2 (to 2.00 %)" "$work/table.md" && ok "stopped run listed" || fail "stopped run listed"
# Mean curves: at 1.2 % both packings (A 2.0, B (2.0 + 1.5) / 2 = 1.75: gap 0.25 / 1.875 = 13.3 %);
# at 3 % only packing 1 (2.0 against 2.2: 0.2 / 2.1 = 9.5 %).
row 1.2 | grep -q "| 2.000 (0.000) | 1.750 (0.354) | 2 | 13.3 % |" && ok "mean curve over both packings" || { row 1.2; fail "mean at 1.2 %"; }
row 3.0 | grep -q "| 2.000 (nan) | 2.200 (nan) | 1 | 9.5 % |" && ok "mean curve over the packing that reaches" || { row 3.0; fail "mean at 3 %"; }
grep -q "largest gap of the mean curves .*: 13.3 %" "$work/table.md" && ok "largest mean gap" || { grep "largest gap" "$work/table.md"; fail "largest mean gap"; }
# Groups named on the command line; an unknown one fails.
python3 "$src/bench/pairs.py" "$work/obs.json" --a b --b a >"$work/swapped.md" || fail "--a b --b a"
grep -q "^A = b, B = a" "$work/swapped.md" && ok "--a/--b" || fail "--a/--b"
if python3 "$src/bench/pairs.py" "$work/obs.json" --a zzz >"$work/bad.md" 2>&1; then fail "unknown group accepted"
else grep -q "\-\-a = zzz" "$work/bad.md" && ok "unknown group refused" || fail "unknown group message"; fi
# --subsets on three packings whose B is A + d everywhere (A = 2.0; d = 0.2, -0.2, 0.4): a subset's
# gap is |mean d| / (2 + mean d / 2). n = 1: 9.5, 10.5, 18.2 % (median 10.5); n = 2: 0 ({1,2}),
# 14.0 ({1,3}), 4.9 % ({2,3}) (median 4.9); n = 3: 0.133 / 2.067 = 6.5 %; the 1/sqrt(n) law
# from 10.5 %: 7.4 % and 6.1 %.
python3 - "$work/sub.json" <<'PY'
import json, sys
eps = [0.002 * k for k in range(31)]
def run(group, seed, q):
    return {"label": f"{group}-s{seed}", "group": group, "seed": seed,
            "curve": {"eps11": eps, "q_over_sigma3": [q] * 31},
            "band_at_end": {"elements": [1]}, "observables": {"peak": q, "band_angle": 45.0}}
runs = [run("a", s, 2.0) for s in (1, 2, 3)] + [run("b", s, 2.0 + d) for s, d in ((1, 0.2), (2, -0.2), (3, 0.4))]
json.dump({"runs": runs}, open(sys.argv[1], "w"))
PY
python3 "$src/bench/pairs.py" "$work/sub.json" --subsets >"$work/sub.md" || die "pairs.py --subsets"
grep -q "^| 1 | 3 | 10.5 % | 9.5 – 18.2 % | 10.5 % |" "$work/sub.md" && ok "subsets of one packing" || { cat "$work/sub.md"; fail "n = 1"; }
grep -q "^| 2 | 3 | 4.9 % | 0.0 – 14.0 % | 7.4 % |" "$work/sub.md" && ok "subsets of two packings" || { grep "^| 2 |" "$work/sub.md"; fail "n = 2"; }
grep -q "^| 3 | 1 | 6.5 % | 6.5 – 6.5 % | 6.1 % |" "$work/sub.md" && ok "all three packings" || { grep "^| 3 |" "$work/sub.md"; fail "n = 3"; }
# More subsets of a size than --max-subsets: that many distinct ones are drawn, with a fixed seed
# (the same table twice); their gaps are among the full enumeration's (n = 1: 9.5, 10.5, 18.2 %).
python3 "$src/bench/pairs.py" "$work/sub.json" --subsets --max-subsets 2 >"$work/draw1.md" || die "--max-subsets 2"
python3 "$src/bench/pairs.py" "$work/sub.json" --subsets --max-subsets 2 >"$work/draw2.md" || die "--max-subsets 2 (again)"
cmp -s "$work/draw1.md" "$work/draw2.md" && ok "drawn subsets: the same table on every call" || fail "drawn subsets differ between calls"
# Any two of the three: median and range of that pair.
grep -Eq "^\| 1 \| 2 drawn of 3 \| (10\.0 % \| 9\.5 – 10\.5|13\.9 % \| 9\.5 – 18\.2|14\.[34] % \| 10\.5 – 18\.2) % \|" "$work/draw1.md" &&
  ok "two of three single packings drawn" || { cat "$work/draw1.md"; fail "n = 1 drawn"; }
grep -q "^| 3 | 1 | 6.5 % |" "$work/draw1.md" && ok "a size with fewer subsets than the limit: all" || fail "n = 3 with --max-subsets 2"
if python3 "$src/bench/pairs.py" "$work/sub.json" --subsets --max-subsets 0 >"$work/bad2.md" 2>&1; then fail "--max-subsets 0 accepted"
else grep -q "\-\-max-subsets = 0" "$work/bad2.md" && ok "--max-subsets 0 refused" || fail "--max-subsets 0 message"; fi
grep -q "subsets" "$work/table.md" && fail "subset table without --subsets" || ok "subset table only on request"
summary
