#!/usr/bin/env python3
"""Writes the meshes of the examples (OFF, object frame, outward faces).

part-b.off: Huber's part B, "itself an assembly of two subparts, one shaped
like a cuboid and another shaped like a cylinder" (appendix A): the cuboid
carries the box end B1 (3.4 x 1.6, facing +y) and the cylinder (diameter
2.6, a 24-sided prism) the threaded end B2 (facing -y). They are two closed
solids 0.01 apart, as two subparts would be. Run from this folder:
python3 make_meshes.py
"""
import math


def box(lo, hi):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
    return v, [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]


def prism_along_y(radius, y0, y1, sides):
    """A regular prism about the y axis from y0 to y1 (y0 < y1)."""
    v = []
    for y in (y0, y1):
        for k in range(sides):
            a = 2 * math.pi * k / sides
            v.append((radius * math.cos(a), y, radius * math.sin(a)))
    v += [(0.0, y0, 0.0), (0.0, y1, 0.0)]
    lo_c, hi_c = 2 * sides, 2 * sides + 1
    f = []
    for k in range(sides):
        n = (k + 1) % sides
        # side: outward; with angle running from +x towards +z, the face
        # (k, n, n + sides) is counter-clockwise seen from outside
        f += [(k, sides + n, n), (k, sides + k, sides + n)]
        f += [(lo_c, k, n)]                 # bottom cap faces -y
        f += [(hi_c, sides + n, sides + k)]  # top cap faces +y
    return v, f


def write_off(path, solids):
    verts, faces = [], []
    for v, f in solids:
        base = len(verts)
        verts += v
        faces += [tuple(base + i for i in t) for t in f]
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
        for x, y, z in verts:
            out.write("%.6f %.6f %.6f\n" % (x, y, z))
        for t in faces:
            out.write("3 %d %d %d\n" % t)


if __name__ == "__main__":
    cuboid = box((-1.7, -0.35, -0.8), (1.7, 1.55, 0.8))
    cylinder = prism_along_y(1.3, -1.55, -0.36, 24)
    write_off("part-b.off", [cuboid, cylinder])
