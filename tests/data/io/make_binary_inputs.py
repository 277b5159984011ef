#!/usr/bin/env python3
"""Writes the binary test inputs of tests/data/io (run once; the outputs are committed).

cube_solid_header.stl  binary STL of the unit cube whose 80-byte header starts with "solid"
cube_binary.ply        binary_little_endian PLY of the unit cube: double x y z plus an extra
                       uchar property, quad faces as a uchar/int list, and an extra element
"""
import struct

V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
QUADS = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (0, 4, 7, 3), (1, 2, 6, 5)]
TRIS = [t for a, b, c, d in QUADS for t in ((a, b, c), (a, c, d))]

with open("cube_solid_header.stl", "wb") as f:
    f.write(b"solid cube written as binary, header starts with solid".ljust(80, b" "))
    f.write(struct.pack("<I", len(TRIS)))
    for t in TRIS:
        f.write(struct.pack("<3f", 0, 0, 0))
        for i in t:
            f.write(struct.pack("<3f", *V[i]))
        f.write(struct.pack("<H", 0))

with open("cube_binary.ply", "wb") as f:
    f.write(b"ply\nformat binary_little_endian 1.0\ncomment unit cube\n")
    f.write(b"element vertex 8\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n")
    f.write(b"element face 6\nproperty list uchar int vertex_indices\n")
    f.write(b"element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n")
    for v in V:
        f.write(struct.pack("<3dB", *v, 200))
    for q in QUADS:
        f.write(struct.pack("<B4i", 4, *q))
    f.write(struct.pack("<2i", 0, 1))
