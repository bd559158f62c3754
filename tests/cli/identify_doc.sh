#!/usr/bin/env bash
# docs/calibration.md's "Fitting procedure" table is what
# bench/ve-calibration/identify.py makes of the committed single-VE runs
# (docs/data/calibration/results.csv and identify.csv): regenerating it gives
# the page again, byte for byte. A misfit, a proxy or a data row changed
# without regenerating the page fails here; so does a page whose winner line
# names a point other than the first of its table.
set -eu
. "$(dirname "$0")/lib/harness.sh"
cp "$src/docs/calibration.md" "$work/page.md"
(cd "$src" && python3 bench/ve-calibration/identify.py --out "$work/page.md") || die "identify.py on the committed data"
if diff "$src/docs/calibration.md" "$work/page.md" >"$work/diff.txt"; then
  ok "docs/calibration.md is the identification of the committed data"
else
  head -20 "$work/diff.txt"
  fail "docs/calibration.md differs from its regeneration: rerun python3 bench/ve-calibration/identify.py --out docs/calibration.md"
fi
# The generated section sits between its markers, once.
[ "$(grep -c '^<!-- identification table: begin' "$src/docs/calibration.md")" = 1 ] &&
  [ "$(grep -c '^<!-- identification table: end -->' "$src/docs/calibration.md")" = 1 ] &&
  ok "one generated section" || fail "docs/calibration.md: the identification markers missing or repeated"
# The winner is the smallest misfit: the point of the winner line is rank 1,
# and the misfit column (M ± SE) never decreases down the table.
sed -n '/^<!-- identification table: begin/,/^<!-- identification table: end -->/p' "$src/docs/calibration.md" >"$work/section.md"
win=$(sed -n 's/^\*\*Winner: \(.*\)\*\* (meso-grains.*/\1/p' "$work/section.md")
first=$(grep -m1 '^| 1 | ' "$work/section.md" | cut -d'|' -f3 | sed 's/ (shipped)//; s/^ //; s/ $//')
[ -n "$win" ] && [ "$win" = "$first" ] && ok "the winner is rank 1" || fail "winner line '$win' is not rank 1 '$first'"
grep -E '^\| [0-9]+ \| κ' "$work/section.md" | awk -F'|' '{split($9, a, " "); print a[1]}' >"$work/m.txt"
[ -s "$work/m.txt" ] && sort -g -c "$work/m.txt" && ok "the table is ordered by misfit" || fail "the misfit column is not ascending"
# The procedure is deterministic: two runs give the same text.
(cd "$src" && python3 bench/ve-calibration/identify.py) >"$work/a.md"
(cd "$src" && python3 bench/ve-calibration/identify.py) >"$work/b.md"
cmp -s "$work/a.md" "$work/b.md" && ok "deterministic" || fail "identify.py gives different text on the same data"
summary
