#!/usr/bin/env python3
"""A femxdem packing (docs/packing-format.md) as a LAMMPS data file, for the
kernel's side-by-side benchmark against LAMMPS `pair granular`
(bench/kernel-vs-lammps.sh): the same discs in the same periodic cell.

The cell h (columns: the edge vectors) becomes LAMMPS's triclinic box with
a = (h00, 0) and b = (h01, h11); a cell with h10 != 0 is refused (LAMMPS
needs the first edge along x; `femxdem prepare` writes one). Bonds are
dropped: `pair granular` has none. Masses are per unit thickness as in
femxdem (ρ·π·r², `set ... density/disc` in the input).

usage: packing_to_data.py PACKING DATA   (prints the smallest radius, which
sets the time step: in.granular's -var rmin)
"""
import math
import sys


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    rows = []
    with open(argv[1]) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                rows.append(line.split())
    head = {r[0]: r[1:] for r in rows if r[0] in ("cell", "discs")}
    h00, h01, h10, h11 = (float(v) for v in head["cell"])
    if h10 != 0.0:
        sys.exit("packing_to_data.py: cell h10 must be 0 (first edge along x), got %r" % h10)
    n = int(head["discs"][0])
    start = next(k for k, r in enumerate(rows) if r[0] == "discs") + 1
    discs = [(float(r[0]), float(r[1]), float(r[2])) for r in rows[start : start + n]]
    with open(argv[2], "w") as out:
        out.write("femxdem packing %s as a LAMMPS data file (atom_style sphere)\n\n" % argv[1])
        out.write("%d atoms\n1 atom types\n\n" % n)
        out.write("0 %.17g xlo xhi\n0 %.17g ylo yhi\n" % (h00, h11))
        # z thickness: one mean diameter, only for LAMMPS's box (2D run).
        dz = 2.0 * sum(r for _, _, r in discs) / n
        out.write("%.17g %.17g zlo zhi\n" % (-dz, dz))
        out.write("%.17g 0 0 xy xz yz\n\nAtoms # sphere\n\n" % h01)
        for k, (x, y, r) in enumerate(discs):
            # Wrap into the cell through reduced coordinates.
            sy = y / h11
            sx = (x - h01 * sy) / h00
            sx -= math.floor(sx)
            sy -= math.floor(sy)
            px, py = h00 * sx + h01 * sy, h11 * sy
            # id type diameter density x y z (the density is reset in the input)
            out.write("%d 1 %.17g 1 %.17g %.17g 0\n" % (k + 1, 2.0 * r, px, py))
    print("%.17g" % min(r for _, _, r in discs))


if __name__ == "__main__":
    main(sys.argv)
