#!/usr/bin/env bash
# bench/fidelity_compare.py on two synthetic ensembles in one report whose
# answer is known: set "standard" has CGM2's peak clearly above the others'
# (claim 3 reproduced), set "standard-alt" (folders tagged alt) clearly below
# (not reproduced); each set is judged on its own runs, the counts are per
# set (all rows and the held-out ones), claim 3 is among those whose verdict
# differs; a set without runs of every case is refused.
set -eu
. "$(dirname "$0")/lib/harness.sh"
python3 - "$work/obs.json" <<'PY'
import json, sys
runs = []
for tag, offset in (("", 0.5), ("-alt", -0.5)):
    for case, layout, base in (("cgm1", "uniform-weak", 2.5), ("cgm2", "meso-grains", 2.5 + offset),
                               ("cgm3", "uniform-strong", 2.5)):
        for seed, ripple in ((1, -0.05), (2, 0.0), (3, 0.05)):
            eps = [0.001 * k for k in range(61)]
            runs.append({"label": f"{case}-standard{tag}-s{seed}", "group": f"{case}-standard{tag}",
                         "layout": layout, "preset": "standard", "seed": seed,
                         "observables": {"peak": base + ripple, "q_0.3": 1.9 + ripple, "flagged_steps": 0,
                                         "eps11_end": 6.0},
                         "curve": {"eps11": eps, "q_over_sigma3": [1.5] * 61, "eps_v": [0.0] * 61}})
json.dump({"runs": runs}, open(sys.argv[1], "w"))
PY
python3 "$src/bench/fidelity_compare.py" "$work/obs.json" >"$work/cmp.md" || die "fidelity_compare.py"
row3=$(grep '^| 3 |' "$work/cmp.md")
echo "$row3" | grep -q "CGM2 3 ± 0.05 (3).* | yes | .*CGM2 2 ± 0.05 (3).* | \*\*no\*\* |" &&
  ok "claim 3: reproduced in one set, not in the other, each on its own runs" || { echo "$row3"; fail "claim 3"; }
grep -q "^standard (packings 1, 2, 3): " "$work/cmp.md" && grep -q "^standard-alt (packings 1, 2, 3): " "$work/cmp.md" &&
  ok "counts per set" || { cat "$work/cmp.md"; fail "counts per set"; }
# Of the 32 rows, 4 are used for identification (docs/calibration.md): 28 held out.
grep -Eq "^standard \(packings 1, 2, 3\): [0-9]+ reproduced, [0-9]+ within scatter, [0-9]+ not reproduced; held out: 28 observations: [0-9]+ reproduced, [0-9]+ within scatter, [0-9]+ not reproduced$" "$work/cmp.md" &&
  ok "held-out counts per set" || { grep "^standard " "$work/cmp.md"; fail "held-out counts per set"; }
grep -Eq "^claims whose verdict differs: (.*, )?3(,|$)" "$work/cmp.md" && ok "claim 3 listed as differing" ||
  { grep differs "$work/cmp.md"; fail "differing claims"; }
python3 "$src/bench/fidelity_compare.py" "$work/obs.json" --sets standard-alt,standard >"$work/swap.md" ||
  fail "--sets"
head -1 "$work/swap.md" | grep -q "standard-alt: measured | verdict | standard: measured" && ok "--sets orders the columns" ||
  fail "--sets order"
python3 - "$work/obs.json" "$work/part.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["runs"] = [r for r in d["runs"] if not r["label"].startswith("cgm3-standard-alt")]
json.dump(d, open(sys.argv[2], "w"))
PY
if python3 "$src/bench/fidelity_compare.py" "$work/part.json" --sets standard-alt >"$work/bad.md" 2>&1; then
  fail "a set without CGM3 runs accepted"
else
  grep -q "set standard-alt: no runs of every case" "$work/bad.md" && ok "a set without every case refused" ||
    { cat "$work/bad.md"; fail "refusal message"; }
fi
summary
