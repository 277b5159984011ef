#!/usr/bin/env python3
"""Writes tank.stl for decks/tank-remesh.yaml: a cylindrical tank (radius 1, height 1.5) as a
CAD export would give it: 24 facets around, each side a single tall quad split into two
slivers, each cap a fan of 24 thin triangles from its centre. Meshing it as given would put
tets on those slivers; the deck remeshes it on its smooth geometry. Run it from this folder."""
import math

n, r, h = 24, 1.0, 1.5
ring = [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n)) for k in range(n)]
tris = []
for k in range(n):
    (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
    a, b, c, d = (x0, y0, 0.0), (x1, y1, 0.0), (x1, y1, h), (x0, y0, h)
    tris += [(a, b, c), (a, c, d)]               # side, outward
    tris.append(((0.0, 0.0, 0.0), b, a))          # bottom cap, normal -z
    tris.append(((0.0, 0.0, h), d, c))            # top cap, normal +z
with open("tank.stl", "w") as f:
    f.write("solid tank\n")
    for t in tris:
        f.write("  facet normal 0 0 0\n    outer loop\n")
        for p in t:
            f.write("      vertex %.17g %.17g %.17g\n" % p)
        f.write("    endloop\n  endfacet\n")
    f.write("endsolid tank\n")
