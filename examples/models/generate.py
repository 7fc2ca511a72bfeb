#!/usr/bin/env python3
"""Writes the example meshes (OBJ text, Python's standard library only). Run from anywhere:
    python3 examples/models/generate.py
vase.obj: a surface of revolution with texture coordinates (s around, t up) and no normals, so the
preview's mesh loader makes smooth ones, as it does for most exported assets."""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def vase_radius(t):
    """A belly low down, a neck, and a lip at the top."""
    return 0.32 + 0.34 * math.exp(-((t - 0.33) / 0.24) ** 2) + 0.1 * math.exp(-((t - 0.97) / 0.05) ** 2)


def write_vase(name, columns=48, rows=32, height=2.2):
    lines = ["# " + name + ": written by examples/models/generate.py"]
    for j in range(rows + 1):
        t = j / rows
        for i in range(columns + 1):
            s = i / columns
            # s = 0.5 faces +Z (the camera) as on the built-in sphere; dp/ds x dp/dt points outward.
            angle = 2.0 * math.pi * (s - 0.5)
            r = vase_radius(t)
            lines.append("v %.5f %.5f %.5f" % (r * math.sin(angle), height * (t - 0.5), r * math.cos(angle)))
    for j in range(rows + 1):
        for i in range(columns + 1):
            lines.append("vt %.5f %.5f" % (i / columns, j / rows))
    for j in range(rows):
        for i in range(columns):
            a = j * (columns + 1) + i + 1
            b, c, d = a + 1, a + columns + 2, a + columns + 1
            lines.append("f %d/%d %d/%d %d/%d" % (a, a, b, b, c, c))
            lines.append("f %d/%d %d/%d %d/%d" % (a, a, c, c, d, d))
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write_vase("vase.obj")
