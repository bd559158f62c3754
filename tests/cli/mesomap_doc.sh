#!/usr/bin/env bash
# docs/fidelity.md's meso-grain map section and its figure are what
# bench/ve-calibration/mesomap.py makes of the committed single-VE runs
# (docs/data/mesomap/runs.csv, shares.csv): regenerating them gives the page
# and docs/data/mesomap/mesomap.svg again, byte for byte. A data row changed
# without regenerating the page, or a hand edit of the section, fails here.
set -eu
. "$(dirname "$0")/lib/harness.sh"
cp "$src/docs/fidelity.md" "$work/page.md"
(cd "$src" && python3 bench/ve-calibration/mesomap.py --out "$work/page.md" --svg "$work/map.svg") ||
  die "mesomap.py on the committed data"
if diff "$src/docs/fidelity.md" "$work/page.md" >"$work/diff.txt"; then
  ok "docs/fidelity.md's meso-grain map is that of the committed data"
else
  head -20 "$work/diff.txt"
  fail "docs/fidelity.md differs from its regeneration: rerun python3 bench/ve-calibration/mesomap.py --out docs/fidelity.md"
fi
cmp -s "$src/docs/data/mesomap/mesomap.svg" "$work/map.svg" && ok "the committed figure is that of the data" ||
  fail "docs/data/mesomap/mesomap.svg differs from its regeneration (rerun mesomap.py --out docs/fidelity.md)"
# The generated section sits between its markers, once, and links the figure.
[ "$(grep -c '^<!-- meso-grain map: begin' "$src/docs/fidelity.md")" = 1 ] &&
  [ "$(grep -c '^<!-- meso-grain map: end -->' "$src/docs/fidelity.md")" = 1 ] &&
  ok "one generated section" || fail "docs/fidelity.md: the meso-grain map markers missing or repeated"
sed -n '/^<!-- meso-grain map: begin/,/^<!-- meso-grain map: end -->/p' "$src/docs/fidelity.md" >"$work/section.md"
grep -q '](data/mesomap/mesomap.svg)' "$work/section.md" && ok "the section links the figure" ||
  fail "the section does not link data/mesomap/mesomap.svg"
# Every committed run succeeded or is named as failed in the section.
failed=$(awk -F, 'NR > 1 && $NF != 0' "$src/docs/data/mesomap/runs.csv" | wc -l)
if [ "$failed" -eq 0 ]; then ok "no failed runs in the data"; else
  grep -q '^Failed runs, left out:' "$work/section.md" && ok "$failed failed runs named" || fail "failed runs not named"; fi
# Deterministic: two runs give the same text.
(cd "$src" && python3 bench/ve-calibration/mesomap.py) >"$work/a.md"
(cd "$src" && python3 bench/ve-calibration/mesomap.py) >"$work/b.md"
cmp -s "$work/a.md" "$work/b.md" && ok "deterministic" || fail "mesomap.py gives different text on the same data"
summary
