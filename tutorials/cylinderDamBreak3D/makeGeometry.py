#!/usr/bin/python3
"""Writes constant/geometry/cylinder.stl: a closed vertical cylinder (ascii STL), the
structure of this tutorial. Usage: makeGeometry.py [radius height segments]."""
import math
import sys

radius = float(sys.argv[1]) if len(sys.argv) > 1 else 0.05
height = float(sys.argv[2]) if len(sys.argv) > 2 else 0.4
n = int(sys.argv[3]) if len(sys.argv) > 3 else 64

ring = [(radius * math.cos(2 * math.pi * k / n), radius * math.sin(2 * math.pi * k / n)) for k in range(n)]
facets = []
for k in range(n):
    (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
    facets.append(((x0, y0, 0), (x1, y1, 0), (x1, y1, height)))  # side, outward
    facets.append(((x0, y0, 0), (x1, y1, height), (x0, y0, height)))
    facets.append(((0, 0, 0), (x1, y1, 0), (x0, y0, 0)))  # bottom, facing -z
    facets.append(((0, 0, height), (x0, y0, height), (x1, y1, height)))  # top, facing +z


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    w = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in w))
    return [x / length for x in w]


with open("constant/geometry/cylinder.stl", "w") as f:
    f.write("solid cylinder\n")
    for a, b, c in facets:
        f.write(" facet normal %.9g %.9g %.9g\n  outer loop\n" % tuple(normal(a, b, c)))
        for v in (a, b, c):
            f.write("   vertex %.9g %.9g %.9g\n" % v)
        f.write("  endloop\n endfacet\n")
    f.write("endsolid cylinder\n")
print("wrote constant/geometry/cylinder.stl: %d facets, r = %g m, height %g m" % (len(facets), radius, height))
