#!/usr/bin/env python3
"""Shrinks a screenshot PNG for the docs: RGB(A) to a 256-colour palette.

Colours are grouped in buckets of 8 levels a channel; the 256 most used
buckets become the palette, each as its most used colour (the flat UI stays
exact, a colour bar keeps its shades to 8 levels); a pixel takes its
bucket's colour, or the nearest palette colour when its bucket is rare. Standard library only (no pngquant or Pillow on the build machines).
  python3 scripts/png_palette.py IN.png OUT.png
"""
import struct
import sys
import zlib
from collections import Counter


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), f"{path}: 8-bit RGB or RGBA only"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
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
