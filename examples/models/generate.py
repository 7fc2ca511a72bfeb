#!/usr/bin/env python3
"""Writes the example meshes (OBJ text, Python's standard library only). Run from anywhere:
    python3 examples/models/generate.py
vase.obj: a surface of revolution with texture coordinates (s around, t up) and no normals, so the
preview's mesh loader makes smooth ones, as it does for most exported assets.
knot.obj: a (2, 3) torus knot's tube with texture coordinates (s along the knot, t around the tube)
and normals of its own, the textured asset of textured_knot_under_sky.json."""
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


def knot_point(phi, p=2, q=3):
    r = 2.0 + math.cos(q * phi)
    return (r * math.cos(p * phi), -math.sin(q * phi), r * math.sin(p * phi))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def normalized(a):
    n = math.sqrt(dot(a, a))
    return tuple(x / n for x in a)


def write_knot(name, segments=128, sides=12, tube=0.42):
    """The tube's frame is carried along the knot by parallel transport (no twist, unlike Frenet's);
    the angle it is off by when it comes back round is spread over the length, so the tube closes."""
    centres = [knot_point(2.0 * math.pi * i / segments) for i in range(segments)]
    tangents = [normalized(sub(centres[(i + 1) % segments], centres[i - 1])) for i in range(segments)]
    normals = [normalized(cross(tangents[0], (0.0, 1.0, 0.0)))]
    for i in range(1, segments + 1):
        t = tangents[i % segments]
        n = normals[-1]
        n = normalized(sub(n, tuple(dot(n, t) * x for x in t)))
        normals.append(n)
    # The transported frame's turn against the first one, about the tangent.
    first, last = normals[0], normals[segments]
    closing = math.atan2(dot(cross(last, first), tangents[0]), dot(last, first))
    lines = ["# " + name + ": written by examples/models/generate.py"]
    rows = []
    for i in range(segments + 1):
        c, t = centres[i % segments], tangents[i % segments]
        n = normals[i]
        b = cross(t, n)
        twist = closing * i / segments
        ring = []
        for j in range(sides + 1):
            a = 2.0 * math.pi * j / sides + twist
            d = tuple(math.cos(a) * x + math.sin(a) * y for x, y in zip(n, b))
            ring.append((tuple(ci + tube * di for ci, di in zip(c, d)), d, (i / segments, j / sides)))
        rows.append(ring)
    for ring in rows:
        for p, _, _ in ring:
            lines.append("v %.5f %.5f %.5f" % p)
    for ring in rows:
        for _, d, _ in ring:
            lines.append("vn %.5f %.5f %.5f" % d)
    for ring in rows:
        for _, _, st in ring:
            lines.append("vt %.5f %.5f" % st)
    for i in range(segments):
        for j in range(sides):
            a = i * (sides + 1) + j + 1
            b, c, d = a + sides + 1, a + sides + 2, a + 1
            # Counter-clockwise seen from outside: around the tube, then along the knot.
            lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, d, d, d, c, c, c))
            lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, c, c, c, b, b, b))
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write_vase("vase.obj")
    write_knot("knot.obj")
