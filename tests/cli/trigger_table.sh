#!/usr/bin/env bash
# bench/triggers.py on a synthetic trigger study whose answer is known: runs
# are grouped by the tag in their folder names (none = the shipped scene),
# each variant's peak is the mean and sample std of its packings, the bands
# through element 1 are counted, each packing's band is listed; --out
# replaces only the text between its markers; a folder name it cannot read
# fails.
set -eu
. "$(dirname "$0")/lib/harness.sh"
make_obs() {  # make_obs FILE [BAD_LABEL]
  python3 - "$@" <<'PY'
import json, sys
out = sys.argv[1]
runs = []
# (tag, peaks per seed, through element 1 per seed, main segment per seed)
study = (("", (2.0, 2.2, 2.4), (0, 1, 0), ((9, 14, 19), (1, 6, 10), (5, 10, 15))),
         ("packing", (2.6, 2.6, 2.6), (1, 1, 1), ((1, 6), (1, 5, 10), (1, 6, 11))),
         ("none", (3.0, 3.2, 3.4), (0, 0, 0), ((5, 10), (6, 11), (7, 12))))
for tag, peaks, through, segs in study:
    for seed in (1, 2, 3):
        label = f"cgm2-standard-{tag}-s{seed}" if tag else f"cgm2-standard-s{seed}"
        runs.append({"label": label, "seed": seed, "layout": "meso-grains",
                     "observables": {"peak": peaks[seed - 1], "eps_peak": 1.2, "plateau": 1.1,
                                     "band_angle": 45.0, "band_width_cells": 0.7,
                                     "band_through_weak": through[seed - 1],
                                     "flagged_steps": 0, "eps11_end": 6.0},
                     "band_at_end": {"eps11_pct": 6.0, "elements": list(segs[seed - 1]),
                                     "main_segment": list(segs[seed - 1])}})
if len(sys.argv) > 2:
    runs[0]["label"] = sys.argv[2]
json.dump({"runs": runs}, open(out, "w"))
PY
}
make_obs "$work/obs.json"
python3 "$src/bench/triggers.py" "$work/obs.json" >"$work/table.md" || die "triggers.py"
row() { grep "^| $1" "$work/table.md"; }
# Shipped: peaks 2.0, 2.2, 2.4 -> 2.2 +/- 0.2; one band of three through element 1.
row "shipped" | grep -q "| 3 | 2.2 ± 0.2 (3) |" || { row shipped; die "shipped peak is not 2.2 ± 0.2"; }
row "shipped" | grep -q "| 1 of 3 |" || { row shipped; die "shipped: not 1 of 3 through element 1"; }
row "shipped" | grep -q "s1: 9-14-19; s2: 1-6-10; s3: 5-10-15" || die "shipped bands not listed per packing"
ok "shipped: mean ± std of the peak, bands through element 1 counted, bands per packing"
row "another packing" | grep -q "| 3 of 3 |" || { row "another packing"; die "packing: not 3 of 3"; }
row "no imperfection" | grep -q "| — |" || die "no imperfection: bands through element 1 is not —"
# The table's order: shipped, none, packing (the study's order, not the input's).
order=$(grep -o "^| [a-z]*" "$work/table.md" | tr -d '| ' | tr '\n' ' ')
[ "$order" = "trigger shipped no another " ] || die "row order '$order'"
ok "variants grouped by tag and shown in the study's order"
printf '# Page\n\nIntro.\n\n<!-- trigger table: begin (bench/triggers.py) -->\nold\n<!-- trigger table: end -->\n\nOutro.\n' >"$work/page.md"
python3 "$src/bench/triggers.py" "$work/obs.json" --out "$work/page.md" || die "triggers.py --out"
grep -q "^Intro.$" "$work/page.md" && grep -q "^Outro.$" "$work/page.md" || die "text around the markers lost"
! grep -qx "old" "$work/page.md" || die "the old table was not replaced"
row "shipped" >/dev/null || die "no table"
ok "--out replaces only the text between the markers"
make_obs "$work/failed.json" "cgm2-standard-s1 (failed)"
python3 "$src/bench/triggers.py" "$work/failed.json" | grep -q "^| shipped.* | 3 | 2.2 ± 0.2 (3) |" ||
  die "a run's failed/ folder (label 'NAME (failed)') is not counted with its variant"
ok "a stopped run (its failed/ folder) counts with its variant"
# A run that stopped at 3 %: its peak counts, its plateau and band do not.
python3 - "$work/obs.json" "$work/stopped.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["runs"][0]["observables"].update({"eps11_end": 3.0, "plateau": 9.9, "band_through_weak": 1})
json.dump(d, open(sys.argv[2], "w"))
PY
python3 "$src/bench/triggers.py" "$work/stopped.json" >"$work/stopped.md" || die "triggers.py (stopped run)"
grep "^| shipped" "$work/stopped.md" | grep -q "| 2.2 ± 0.2 (3) | 1.2 ± 0 (3) | 1.1 ± 0 (2) |" ||
  { grep "^| shipped" "$work/stopped.md"; die "a stopped run's plateau was counted"; }
grep "^| shipped" "$work/stopped.md" | grep -q "| 1 of 2 | s1: stopped; s2" || die "a stopped run's band was counted"
ok "a run that stopped after the peak gives its peak, not its plateau or band"
make_obs "$work/bad.json" "not-a-seed-run"
python3 "$src/bench/triggers.py" "$work/bad.json" >/dev/null 2>"$work/bad.err" && die "a bad label succeeded"
grep -q "not-a-seed-run" "$work/bad.err" || die "the error does not name the run"
ok "a folder name that is not SCENE-PRESET[-TAG]-sSEED fails, naming it"
summary
