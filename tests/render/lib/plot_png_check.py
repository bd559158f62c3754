"""Checks an exported plot PNG (tests/render/gui_plot_export.sh): its size,
that it is not blank, and that a series of a known colour is drawn across
the plot's width, as a curve over the whole x range is.
  plot_png_check.py PNG WIDTH HEIGHT R,G,B
Prints what it measured; exit status 1 when a check fails."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from png_decode import decode_png  # noqa: E402


def main():
    path, want_w, want_h, rgb = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    colour = [int(c) for c in rgb.split(",")]
    with open(path, "rb") as f:
        w, h, bpp, rows = decode_png(f.read())
    print(f"{path}: {w}x{h}")
    ok = True
    if (w, h) != (want_w, want_h):
        print(f"size {w}x{h}, want {want_w}x{want_h}")
        ok = False
    background = rows[0][0:3]  # the corner: the plot's background
    drawn, columns = 0, set()
    for y, row in enumerate(rows):
        for x in range(w):
            p = row[x * bpp:x * bpp + 3]
            if max(abs(p[i] - background[i]) for i in range(3)) > 24:
                drawn += 1
            if max(abs(p[i] - colour[i]) for i in range(3)) <= 40:
                columns.add(x)
    share = drawn / (w * h)
    span = (max(columns) - min(columns) + 1) if columns else 0
    print(f"{100 * share:.1f} % of the pixels drawn; the series' colour in {len(columns)} columns "
          f"over {span} px of {w}")
    if share < 0.02:
        print("blank: under 2 % of the pixels differ from the background")
        ok = False
    # The curve spans the axes: more than half the picture's width, and
    # (a line, not a few dots) most columns inside that span.
    if span < w / 2 or len(columns) < 0.8 * span:
        print("the series is not drawn across the plot")
        ok = False
    sys.exit(0 if ok else 1)


main()
