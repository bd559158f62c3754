#!/usr/bin/env bash
# bench/lammps/packing_to_data.py, which gives LAMMPS the discs of a femxdem
# packing for the kernel's side-by-side benchmark (bench/kernel-vs-lammps.sh):
# every disc once, in order, with its diameter, inside the same periodic cell
# (LAMMPS's triclinic box: a = (h00, 0), b = (h01, h11)); the smallest radius
# printed; a cell LAMMPS cannot take refused, naming h10.
set -eu
. "$(dirname "$0")/lib/harness.sh"
conv="$src/bench/lammps/packing_to_data.py"
"$bin" prepare "$src/assets/scenes/cgm2-ve-small.json" --out "$work/packing.txt" >/dev/null ||
  die "prepare: exit $?"
rmin=$(python3 "$conv" "$work/packing.txt" "$work/pack.data") || die "packing_to_data.py: exit $?"
read -r h00 h01 h10 h11 < <(awk '$1 == "cell" {print $2, $3, $4, $5}' "$work/packing.txt")
n=$(awk '$1 == "discs" {print $2}' "$work/packing.txt")
grep -q "^$n atoms$" "$work/pack.data" && ok "the data file has the packing's $n discs" ||
  fail "atom count: $(grep atoms "$work/pack.data")"
awk -v h00="$h00" -v h01="$h01" -v h11="$h11" '
  $3 == "xlo" { if ($1 != 0 || $2 != h00) bad = bad " x-range " $0 }
  $3 == "ylo" { if ($1 != 0 || $2 != h11) bad = bad " y-range " $0 }
  $4 == "xy" { if ($1 != h01 || $2 != 0 || $3 != 0) bad = bad " tilt " $0 }
  END { if (bad != "") { print bad; exit 1 } }' "$work/pack.data" &&
  ok "the box is the cell (lx = h00, ly = h11, xy = h01)" || fail "the box is not the cell"
# The same discs given one period away (x + h00 + h01, y + h11: any image is
# the disc, docs/packing-format.md) are written back inside the cell.
awk -v h00="$h00" -v h01="$h01" -v h11="$h11" '
  $1 == "discs" { d = 1; print; next } $1 == "bonds" { d = 0 }
  d && NF == 4 { $1 = sprintf("%.17g", $1 + h00 + h01); $2 = sprintf("%.17g", $2 + h11) }
  { print }' "$work/packing.txt" >"$work/shifted.txt"
python3 "$conv" "$work/shifted.txt" "$work/shifted.data" >/dev/null || die "shifted: exit $?"
# Discs in order with diameter 2r, each inside the cell in reduced coordinates.
for data in pack shifted; do
awk 'NR == FNR { if ($1 == "discs") { d = 1; next } if ($1 == "bonds") d = 0
                 if (d && NF == 4) r[++m] = $3; next }
     /^Atoms/ { a = 1; next }
     a && NF == 7 { k = $1
       if ($3 != 2 * r[k]) { print "atom " k " diameter " $3 " != 2 * " r[k]; bad = 1 }
       sy = $6 / h11; sx = ($5 - h01 * sy) / h00
       if (sx < -1e-12 || sx >= 1 + 1e-12 || sy < -1e-12 || sy >= 1 + 1e-12) {
         print "atom " k " outside the cell: s = " sx ", " sy; bad = 1 }
       seen++ }
     END { if (seen != m) { print seen " atoms for " m " discs"; bad = 1 } exit bad }' \
  h00="$h00" h01="$h01" h11="$h11" "$work/packing.txt" "$work/$data.data" &&
  ok "$data: every disc once, in order, diameter 2r, inside the cell" ||
  fail "$data: the atoms are not the discs"
done
expect=$(awk '$1 == "discs" { d = 1; next } $1 == "bonds" { d = 0 }
              d && NF == 4 && (m == "" || $3 < m) { m = $3 } END { print m }' "$work/packing.txt")
awk -v a="$rmin" -v b="$expect" 'BEGIN { exit !(a == b) }' && ok "prints the smallest radius" ||
  fail "printed radius $rmin, smallest $expect"
# LAMMPS's first box edge lies along x: a cell with h10 != 0 is refused.
awk '$1 == "cell" { $4 = "0.001" } { print }' "$work/packing.txt" >"$work/tilted.txt"
if python3 "$conv" "$work/tilted.txt" "$work/tilted.data" 2>"$work/tilted.err"; then
  fail "a cell with h10 != 0 was taken"
else
  grep -q "h10" "$work/tilted.err" && ok "a cell with h10 != 0 is refused, naming h10" ||
    fail "refusal message: $(cat "$work/tilted.err")"
fi
summary
