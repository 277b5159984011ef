#!/usr/bin/python3
"""Meshes the volume inside a closed triangulated surface with Netgen (Debian's python3-netgen),
keeping the surface as it is: the anchor "Netgen default, surface fixed" of scripts/bench.
Usage: netgen_volume.py SURFACE MAXH OUT.msh   (SURFACE: any file meshio reads, normals outward)"""
import sys

import meshio
from netgen.meshing import Element2D, FaceDescriptor, Mesh, MeshingParameters, MeshPoint, Pnt


def main():
    surface, maxh, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    given = meshio.read(surface)
    triangles = given.get_cells_type("triangle")
    mesh = Mesh(dim=3)
    ids = [mesh.Add(MeshPoint(Pnt(*map(float, p)))) for p in given.points]
    mesh.Add(FaceDescriptor(surfnr=1, domin=1, domout=0, bc=1))
    for a, b, c in triangles:
        # Outward facets, as Netgen wants them for domin = 1 (inside), domout = 0.
        mesh.Add(Element2D(1, [ids[a], ids[b], ids[c]]))
    mesh.CalcLocalH(0.3)
    mesh.GenerateVolumeMesh(MeshingParameters(maxh=maxh))
    # Written by meshio at full precision (Netgen's own Gmsh export prints 6 digits, and the
    # surface would no longer match the input). Netgen numbers a tet's vertices with the opposite
    # handedness (negative volume in the usual convention): two are swapped, so that the
    # validator sees positive tets, as every other tool writes them.
    points = [p.p for p in mesh.Points()]
    tets = [[v.nr - 1 for v in (e.vertices[0], e.vertices[2], e.vertices[1], e.vertices[3])]
            for e in mesh.Elements3D()]
    faces = [[v.nr - 1 for v in e.vertices] for e in mesh.Elements2D()]
    meshio.write(out, meshio.Mesh(points, [("triangle", faces), ("tetra", tets)]), file_format="gmsh22", binary=False)

if __name__ == "__main__":
    main()
