#!/usr/bin/env python3
"""Writes the multi-piece STL input of decks/flume.yaml into flume/: a laboratory flume
10 m x 4 m x 2 m given as six open patches (bed, free surface, two side walls, inlet, outlet),
each its own file with its own tag, that meet along shared edges, plus a closed submerged block
(1 m x 1 m x 1 m) as a separate file: a cavity. Vertices lie on a 0.25 m lattice, so the
patches' shared edges weld exactly. Run it from this folder; the output is committed."""
import os

H = 0.25  # lattice step, m


def write_stl(name, quads):
    """quads: lists of 4 lattice points (counter-clockwise seen from outside the water)."""
    with open(os.path.join("flume", name), "w") as f:
        f.write("solid %s\n" % name)
        for a, b, c, d in quads:
            for tri in ((a, b, c), (a, c, d)):
                f.write("  facet normal 0 0 0\n    outer loop\n")
                for p in tri:
                    f.write("      vertex %g %g %g\n" % tuple(H * v for v in p))
                f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


def grid(origin, u, v, nu, nv):
    """Quads of a lattice rectangle spanned by unit steps u, v from origin (normal u x v)."""
    quads = []
    for i in range(nu):
        for j in range(nv):
            p = [origin[k] + i * u[k] + j * v[k] for k in range(3)]
            quads.append((tuple(p), tuple(p[k] + u[k] for k in range(3)),
                          tuple(p[k] + u[k] + v[k] for k in range(3)), tuple(p[k] + v[k] for k in range(3))))
    return quads


NX, NY, NZ = 40, 16, 8  # 10 m x 4 m x 2 m in lattice steps
X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
MX, MY, MZ = (-1, 0, 0), (0, -1, 0), (0, 0, -1)
os.makedirs("flume", exist_ok=True)
write_stl("bed.stl", grid((0, 0, 0), Y, X, NY, NX))                 # normal -z
write_stl("surface.stl", grid((0, 0, NZ), X, Y, NX, NY))            # normal +z
write_stl("wall_south.stl", grid((0, 0, 0), X, Z, NX, NZ))          # normal -y
write_stl("wall_north.stl", grid((0, NY, 0), Z, X, NZ, NX))         # normal +y
write_stl("inlet.stl", grid((0, 0, 0), Z, Y, NZ, NY))               # normal -x
write_stl("outlet.stl", grid((NX, 0, 0), Y, Z, NY, NZ))             # normal +x
# The block [4, 5] x [1.5, 2.5] x [0.5, 1.5] m; its facets face into the block here on purpose:
# the order stage orients every shell itself.
bx, by, bz, n = 16, 6, 2, 4
block = (grid((bx, by, bz), X, Y, n, n) + grid((bx, by, bz + n), Y, X, n, n) +
         grid((bx, by, bz), Z, X, n, n) + grid((bx, by + n, bz), X, Z, n, n) +
         grid((bx, by, bz), Y, Z, n, n) + grid((bx + n, by, bz), Z, Y, n, n))
write_stl("block.stl", block)
