"""The height in pixels of the title bar of the window at the top left of a
PNG screenshot (ImGui draws the bar as one flat colour under its title):
the rows of column X, from row 1 (row 0 is the border), that keep row 1's
colour. Reads 8-bit RGB/RGBA PNGs with the standard library only.
  python3 title_bar.py SHOT.png [X]"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "lib"))
from png_decode import decode_png  # noqa: E402


def read_png(path):
    return decode_png(open(path, "rb").read())


def main():
    w, h, bpp, rows = read_png(sys.argv[1])
    x = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    px = lambda y: tuple(rows[y][x * bpp:x * bpp + 3])
    bar = px(1)
    y = 1
    while y < h and px(y) == bar:
        y += 1
    print(y - 1)


main()
