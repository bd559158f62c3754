#!/usr/bin/env python3
"""Shrinks a screenshot PNG for the docs: RGB(A) to a 256-colour palette.

Colours are grouped in buckets of 8 levels a channel; the 256 most used
buckets become the palette, each as its most used colour (the flat UI stays
exact, a colour bar keeps its shades to 8 levels); a pixel takes its
bucket's colour, or the nearest palette colour when its bucket is rare. Standard library only (no pngquant or Pillow on the build machines).
  python3 scripts/png_palette.py IN.png OUT.png
"""
import os
import struct
import sys
import zlib
from collections import Counter

# The PNG decoder the test scripts share (tests/lib/png_decode.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "lib"))
from png_decode import decode_png  # noqa: E402


def read_png(path):
    w, h, bpp, rows = decode_png(open(path, "rb").read())
    pixels = [[tuple(r[x * bpp:x * bpp + 3]) for x in range(w)] for r in rows]
    return w, h, pixels


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def main(src, dst):
    w, h, pixels = read_png(src)
    counts = Counter(p for row in pixels for p in row)
    # Colours within 8 levels a channel share a bucket (a colour bar's
    # neighbouring shades, the anti-aliased edges of one line); the 256
    # most used buckets are the palette, each as its most used colour.
    bucket = lambda c: (c[0] >> 3, c[1] >> 3, c[2] >> 3)
    used, best = Counter(), {}
    for c, n in counts.items():
        b = bucket(c)
        used[b] += n
        if b not in best or counts[best[b]] < n:
            best[b] = c
    palette = [best[b] for b, _ in used.most_common(256)]
    slot = {b: k for k, (b, _) in enumerate(used.most_common(256))}
    index = {}
    for c in counts:
        b = bucket(c)
        index[c] = slot[b] if b in slot else min(
            range(len(palette)), key=lambda k: sum((x - y) ** 2 for x, y in zip(c, palette[k])))
    raw = b"".join(b"\x00" + bytes(index[p] for p in row) for row in pixels)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 3, 0, 0, 0))
    out += chunk(b"PLTE", b"".join(bytes(c) for c in palette))
    out += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(dst, "wb").write(out)
    print(f"{dst}: {w}x{h}, {len(counts)} colours to {len(palette)}, {len(out)} bytes")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
