#!/usr/bin/env bash
# The coastal tutorial of docs/guide.md, end to end as a new user runs it: its deck (data paths
# taken from decks/) validates and meshes; plan and section pictures are drawn; gmsh and meshio
# open the MSH 2.2 file with the physical groups the guide names; OpenFOAM's gmshToFoam and
# checkMesh take it (patches named after the tags, "Mesh OK"); and meshio writes it as XDMF (the
# FEniCS route: tets with their region, boundary triangles with their tag) and reads that back.
# Usage: guide_deck.sh TETFRONT GUIDE DECKS_DIR WORK_DIR FOAM_CHECK
set -euo pipefail
tetfront=$1 guide=$2 decks=$3 work=$4 foam_check=$5
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
/usr/bin/python3 - "$guide" "$decks" "$work/guide.yaml" <<'PY'
import sys
text = open(sys.argv[1]).read()
start = text.index("   ```yaml\n   tetfront: 1")
end = text.index("   ```\n", start + 10)
deck = "\n".join(line[3:] for line in text[start:end].split("\n")[1:])
open(sys.argv[3], "w").write(deck.replace("file: data/", f"file: {sys.argv[2]}/data/"))
PY
"$tetfront" validate "$work/guide.yaml" -o "$work/out"
"$tetfront" -q run "$work/guide.yaml" -o "$work/out" || fail "the guide's deck did not mesh"
mesh=$work/out/zadar.msh
[[ -f $mesh ]] || fail "the guide names out/zadar/zadar.msh; $mesh is missing"
"$tetfront" -q check "$mesh" > /dev/null || fail "the tutorial's mesh is invalid"
"$tetfront" plan "$mesh" --svg "$work/plan.svg" > /dev/null && grep -q "<svg" "$work/plan.svg" || fail "plan"
"$tetfront" section "$mesh" --plane x=507500 --stretch 32 --color tag --svg "$work/cut.svg" > /dev/null &&
  grep -q "<svg" "$work/cut.svg" || fail "section"

# gmsh reads it and sees the physical groups the guide names.
gmsh "$mesh" -0 -o "$work/groups.geo_unrolled" > "$work/gmsh.log" 2>&1 || { cat "$work/gmsh.log"; fail "gmsh cannot read it"; }
for group in free_surface seabed land open_sea; do
  grep -q "Physical Surface(\"$group\")" "$work/groups.geo_unrolled" || fail "gmsh does not see the physical group $group"
done
grep -q "Physical Volume(" "$work/groups.geo_unrolled" || fail "gmsh sees no physical volume"

# meshio: the same groups, then XDMF written (HDF5) and read back, tags kept.
/usr/bin/python3 - "$mesh" "$work" <<'PY' || fail "meshio"
import sys, collections, meshio, numpy as np
m = meshio.read(sys.argv[1])
groups = {name for name, (tag, dim) in ((n, tuple(v)) for n, v in m.field_data.items()) if dim == 2}
assert {"free_surface", "seabed", "land", "open_sea"} <= groups, groups
physical = m.cell_data["gmsh:physical"]
tets = [(c.data, physical[i]) for i, c in enumerate(m.cells) if c.type == "tetra"]
tris = [(c.data, physical[i]) for i, c in enumerate(m.cells) if c.type == "triangle"]
tetra = np.concatenate([d for d, _ in tets]); regions = np.concatenate([t for _, t in tets])
triangle = np.concatenate([d for d, _ in tris]); tags = np.concatenate([t for _, t in tris])
meshio.write(f"{sys.argv[2]}/zadar.xdmf", meshio.Mesh(m.points, [("tetra", tetra)], cell_data={"region": [regions]}))
meshio.write(f"{sys.argv[2]}/zadar_facets.xdmf", meshio.Mesh(m.points, [("triangle", triangle)], cell_data={"tag": [tags]}))
back = meshio.read(f"{sys.argv[2]}/zadar.xdmf")
facets = meshio.read(f"{sys.argv[2]}/zadar_facets.xdmf")
assert len(back.cells[0].data) == len(tetra) and (back.cell_data["region"][0] == regions).all()
assert len(facets.cells[0].data) == len(triangle) and (facets.cell_data["tag"][0] == tags).all()
assert np.array_equal(back.points, m.points)
print(f"meshio: {len(tetra)} tets, {len(triangle)} boundary triangles, groups {sorted(groups)}; XDMF read back, tags kept")
PY

# OpenFOAM.
report=$("$foam_check" "$mesh" 2>&1) || { echo "$report"; fail "checkMesh failed"; }
echo "$report"
grep -q "^Mesh OK\.$" <<<"$report" || fail "checkMesh did not say Mesh OK"
patches=$(sed -n 's/^patches: //p' <<<"$report" | tr ' ' '\n' | grep -v '^$' | sort | tr '\n' ' ')
[[ "$patches" == "free_surface land open_sea seabed " ]] || fail "patches '$patches'"
echo "guide tutorial: ok"
