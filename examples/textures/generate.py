#!/usr/bin/env python3
"""Writes the example textures (small PNGs, Python's standard library only). Run from anywhere:
    python3 examples/textures/generate.py
brick_normal.png is then baked from brick_height.png by `shadegraph bake-normal` (see README.md)."""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write_png(name, width, height, channels, pixel):
    """pixel(x, y) -> tuple of `channels` floats in [0, 1]; row 0 is the top of the image."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)
        for x in range(width):
            for v in pixel(x, y):
                rows.append(max(0, min(255, int(round(v * 255)))))
    colour_type = {1: 0, 3: 2, 4: 6}[channels]

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(png)


def checker(x, y):
    """8x8 squares with a thin red grid: aliasing and MIP blurring are easy to see."""
    if x % 32 == 0 or y % 32 == 0:
        return (0.8, 0.1, 0.1)
    v = 0.9 if ((x // 32) + (y // 32)) % 2 == 0 else 0.1
    return (v, v, v)


def texels(x, y):
    """4x4 texels of distinct colours: nearest magnification must return them exactly."""
    palette = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1), (0, 0, 0),
               (0.5, 0, 0), (0, 0.5, 0), (0, 0, 0.5), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5), (0.5, 0.5, 0.5),
               (1, 0.5, 0)]
    return palette[(y % 4) * 4 + x % 4]


def brick_height(x, y, size=256):
    """Bricks 64x32 texels with rounded 4-texel mortar joints; height 1 on bricks, 0 in the mortar."""
    row = y // 32
    bx = (x + (32 if row % 2 else 0)) % 64
    by = y % 32
    d = min(bx, 64 - bx, by, 32 - by)
    return (min(1.0, d / 4.0) ** 0.5,)


def diffuse_map(x, y):
    """Warm and cool quarters: k_d read from a texture."""
    u, v = x / 128.0, y / 128.0
    return (0.2 + 0.6 * u, 0.3, 0.8 - 0.6 * v)


def specular_mask(x, y):
    """Shiny stripes on a matte surface: k_s read from a texture."""
    return (1.0 if (x // 16) % 2 == 0 else 0.05,)


def shininess_map(x, y):
    """Exponent e in [0, 1] (remapped in the graph): sharp highlights on the left, broad on the right."""
    return (1.0 - x / 127.0,)


write_png("checker.png", 256, 256, 3, checker)
write_png("texels4.png", 4, 4, 3, texels)
write_png("brick_height.png", 256, 256, 1, brick_height)
write_png("diffuse.png", 128, 128, 3, diffuse_map)
write_png("specular_mask.png", 128, 128, 1, specular_mask)
write_png("shininess.png", 128, 128, 1, shininess_map)
