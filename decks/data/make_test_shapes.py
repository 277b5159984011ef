#!/usr/bin/env python3
"""Writes the small surfaces of the example decks that are not in the shared corpus:
l-prism.off (an L-shaped prism, re-entrant edge, triangles of edge 0.1) and schonhardt.off
(the Schönhardt prism: no tetrahedrization of its own six vertices exists). Run it from this
folder; the output is committed, this script says how it was made."""
import math

def write_off(name, points, triangles):
    with open(name, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(triangles)))
        for p in points:
            f.write("%.17g %.17g %.17g\n" % p)
        for t in triangles:
            f.write("3 %d %d %d\n" % t)

class Builder:
    def __init__(self, scale):
        self.scale, self.index, self.points, self.triangles = scale, {}, [], []
    def point(self, i, j, k):  # integer lattice coordinates, so shared edges weld exactly
        key = (i, j, k)
        if key not in self.index:
            self.index[key] = len(self.points)
            self.points.append((i * self.scale, j * self.scale, k * self.scale))
        return self.index[key]
    def quad(self, a, b, c, d):  # a b c d counter-clockwise seen from outside
        self.triangles += [(a, b, c), (a, c, d)]

def l_prism(n=10):
    """L = [0,2]x[0,2] minus [1,2]x[1,2], z in [0,1]; n cells per unit length."""
    b = Builder(1.0 / n)
    inside = lambda i, j: not (i >= n and j >= n)  # cell (i, j) of the L
    for i in range(2 * n):
        for j in range(2 * n):
            if not inside(i, j):
                continue
            # bottom (normal -z) and top (normal +z)
            b.quad(b.point(i, j, 0), b.point(i, j + 1, 0), b.point(i + 1, j + 1, 0), b.point(i + 1, j, 0))
            b.quad(b.point(i, j, n), b.point(i + 1, j, n), b.point(i + 1, j + 1, n), b.point(i, j + 1, n))
            # side walls where the neighbouring cell is outside the L
            for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                ni, nj = i + di, j + dj
                if 0 <= ni < 2 * n and 0 <= nj < 2 * n and inside(ni, nj):
                    continue
                for k in range(n):
                    if di == 1:
                        b.quad(b.point(i + 1, j, k), b.point(i + 1, j + 1, k), b.point(i + 1, j + 1, k + 1), b.point(i + 1, j, k + 1))
                    elif di == -1:
                        b.quad(b.point(i, j + 1, k), b.point(i, j, k), b.point(i, j, k + 1), b.point(i, j + 1, k + 1))
                    elif dj == 1:
                        b.quad(b.point(i + 1, j + 1, k), b.point(i, j + 1, k), b.point(i, j + 1, k + 1), b.point(i + 1, j + 1, k + 1))
                    else:
                        b.quad(b.point(i, j, k), b.point(i + 1, j, k), b.point(i + 1, j, k + 1), b.point(i, j, k + 1))
    write_off("l-prism.off", b.points, b.triangles)

def schonhardt(twist_deg=30.0):
    pts = [(math.cos(2 * math.pi * i / 3), math.sin(2 * math.pi * i / 3), 0.0) for i in range(3)]
    t = math.radians(twist_deg)
    pts += [(math.cos(2 * math.pi * i / 3 + t), math.sin(2 * math.pi * i / 3 + t), 1.0) for i in range(3)]
    tris = [(0, 2, 1), (3, 4, 5)]
    for i in range(3):
        a, b, ta, tb = i, (i + 1) % 3, 3 + i, 3 + (i + 1) % 3
        # the twist makes the diagonal a-tb reflex: split the side quad a, b, tb, ta along it
        tris += [(a, b, tb), (a, tb, ta)]
    write_off("schonhardt.off", pts, tris)

l_prism()
schonhardt()
