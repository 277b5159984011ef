#!/usr/bin/env bash
# anchors_validate.sh TETFRONT SURFACE.stl WORKDIR
# The validator passes good meshes made by other tools: Gmsh (HXT) and TetGen mesh the same
# closed surface, and `tetfront check --surface` must find both valid and bounded by exactly
# its facets (points matched within 1e-9 of the diagonal: gmsh prints 16 digits).
set -euo pipefail
tetfront=$1; surface=$2; work=$3
for tool in gmsh tetgen; do
  command -v $tool > /dev/null || { echo "FAIL: $tool missing: run scripts/setup"; exit 1; }
done
rm -rf "$work"; mkdir -p "$work"; cd "$work"
printf 'Merge "%s";\nSurface Loop(1) = {1};\nVolume(1) = {1};\n' "$surface" > surface.geo
gmsh -3 -algo hxt -nt 1 surface.geo -o hxt.msh > gmsh.log 2>&1
"$tetfront" check hxt.msh --surface "$surface" --tolerance 1e-9
/usr/bin/python3 -c "import meshio,sys; m=meshio.read(sys.argv[1]); meshio.write('surface.stl', m, file_format='stl', binary=False)" "$surface"
tetgen -pYQ surface.stl
"$tetfront" check surface.1.ele --surface "$surface" --tolerance 1e-9
echo ok
