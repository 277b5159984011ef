#!/usr/bin/env bash
# A real solver takes the mesh: FreeFem++ reads tetfront's Medit output with its boundary
# labels and solves -laplace(u) = 1 in the unit ball, u = 0 on the wall (label 1). The exact
# solution is (1 - r^2) / 6: the discrete one must be close, and FreeFem++'s volume and wall
# area must be the mesh's own. Usage: freefem_poisson.sh TETFRONT DECK WORK_DIR
set -euo pipefail
tetfront=$1 deck=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
command -v FreeFem++-nw > /dev/null || { echo "FAIL: FreeFem++ is missing: run scripts/setup"; exit 1; }
"$tetfront" -q run "$deck" -o "$work"
mesh=$(cd "$work" && ls *.mesh | head -n 1)
"$tetfront" quality "$work/$mesh" --json "$work/q.json" > /dev/null
cat > "$work/poisson.edp" <<EDP
mesh3 Th = readmesh3("$work/$mesh");
fespace Vh(Th, P1);
Vh u, v;
solve Poisson(u, v) = int3d(Th)(dx(u)*dx(v) + dy(u)*dy(v) + dz(u)*dz(v)) - int3d(Th)(v) + on(1, u = 0);
real err = sqrt(int3d(Th)((u - (1 - x^2 - y^2 - z^2) / 6)^2));
cout.precision(12);
cout << "RESULT " << Th.nt << " " << int3d(Th)(1.) << " " << int2d(Th, 1)(1.) << " " << u[].max << " " << err << endl;
EDP
FreeFem++-nw -v 0 "$work/poisson.edp" > "$work/freefem.log" 2>&1 || { cat "$work/freefem.log"; echo "FAIL: FreeFem++"; exit 1; }
grep RESULT "$work/freefem.log"
/usr/bin/python3 - "$work/freefem.log" "$work/q.json" <<'PY'
import json, math, sys
tets, volume, wall, umax, err = [float(x) for x in
                                 next(l for l in open(sys.argv[1]) if l.startswith("RESULT")).split()[1:]]
q = json.load(open(sys.argv[2]))
assert int(tets) == q["tets"], (tets, q["tets"])
assert abs(volume - q["volume"]) <= 1e-6 * q["volume"], (volume, q["volume"])
assert 0.9 * 4 * math.pi < wall < 4 * math.pi, wall  # the wall label is there, on the whole sphere
assert abs(umax - 1 / 6) < 0.05 / 6, umax            # P1 on a coarse mesh: within 5 %
assert err < 0.02, err
print("ok: FreeFem++ solved on the mesh, u max", umax, "(exact 1/6), L2 error", err)
PY
