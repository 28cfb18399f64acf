#!/usr/bin/env python3
"""Writes the example Magic Sheet images (88 x 88 grey PNGs, authored here, no third-party
content): three covers (sun, waves, tiles) and two secrets (the words KEY and OPEN).
Run from anywhere: python3 examples/images/make_images.py"""
import math
import os
import struct
import zlib

# Drawn on a 200 x 200 design and sampled at 88 x 88: small enough that the set, at the dots per
# subpixel its stacks need to survive 0.2 mm of misregistration, fits an A4 transparency.
W = H = 200
SIZE = 88
HERE = os.path.dirname(os.path.abspath(__file__))

# 5 x 7 glyphs of the letters used by the secrets.
GLYPHS = {
    "K": ["X...X", "X..X.", "X.X..", "XX...", "X.X..", "X..X.", "X...X"],
    "E": ["XXXXX", "X....", "X....", "XXXX.", "X....", "X....", "XXXXX"],
    "Y": ["X...X", "X...X", ".X.X.", "..X..", "..X..", "..X..", "..X.."],
    "O": [".XXX.", "X...X", "X...X", "X...X", "X...X", "X...X", ".XXX."],
    "P": ["XXXX.", "X...X", "X...X", "XXXX.", "X....", "X....", "X...."],
    "N": ["X...X", "XX..X", "X.X.X", "X..XX", "X...X", "X...X", "X...X"],
}


def write_png(name, pixel):
    at = lambda v: int((v + 0.5) * W / SIZE)
    rows = b"".join(b"\x00" + bytes(max(0, min(255, int(round(pixel(at(x), at(y)))))) for x in range(SIZE))
                    for y in range(SIZE))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(png)


def sun(x, y):
    dx, dy = x - 70, y - 80
    r = math.hypot(dx, dy)
    if r < 38:
        return 245 - r
    rays = 0.5 + 0.5 * math.cos(12 * math.atan2(dy, dx))
    return 40 + 150 * rays * math.exp(-(r - 38) / 70) + 0.3 * y


def waves(x, y):
    return 128 + 90 * math.sin(x / 11.0 + 3 * math.sin(y / 23.0)) * (0.4 + 0.6 * y / H)


def tiles(x, y):
    checker = ((x // 40) + (y // 40)) % 2
    return 50 + 150 * checker * (x + y) / (W + H) + (70 if math.hypot(x - 140, y - 140) < 30 else 0)


def word(text):
    scale = 7
    width = len(text) * 6 * scale - scale
    x0, y0 = (W - width) // 2, (H - 7 * scale) // 2

    def pixel(x, y):
        gx, gy = (x - x0) // scale, (y - y0) // scale
        if 0 <= gy < 7 and 0 <= gx < len(text) * 6 and gx % 6 < 5:
            if GLYPHS[text[gx // 6]][gy][gx % 6] == "X":
                return 0
        return 255
    return pixel


write_png("sun.png", sun)
write_png("waves.png", waves)
write_png("tiles.png", tiles)
write_png("secret-key.png", word("KEY"))
write_png("secret-open.png", word("OPEN"))
