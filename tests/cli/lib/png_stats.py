#!/usr/bin/env python3
"""How uniform the colour-map part of a frame is, from the PNG alone (zlib
and struct, no imaging library): `png_stats.py FILE` prints

    colourful N top F

N the pixels with a saturated colour (max - min channel > 40: the colour-map
fill and the colour bar, not the grey background, edges or text), F the
fraction of them that the most common such colour covers. A field drawn
with a fixed range much wider than its values is nearly one colour (F
large); drawn on its own range it spreads over the map (F small).
"""
import os
import sys
from collections import Counter

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "lib"))
from png_decode import decode_png  # noqa: E402  (tests/lib, shared by the test scripts)


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    return decode_png(data)


def main():
    width, height, bpp, rows = read_png(sys.argv[1])
    colours = Counter()
    for line in rows:
        for x in range(width):
            r, g, b = line[x * bpp], line[x * bpp + 1], line[x * bpp + 2]
            if max(r, g, b) - min(r, g, b) > 40:
                colours[(r, g, b)] += 1
    n = sum(colours.values())
    top = colours.most_common(1)[0][1] / n if n else 0.0
    print(f"colourful {n} top {top:.4f}")


if __name__ == "__main__":
    main()
