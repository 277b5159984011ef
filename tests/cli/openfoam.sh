#!/usr/bin/env bash
# openfoam.sh TETFRONT FOAM_CHECK DECK OUTDIR PATCHES...: meshes DECK, then OpenFOAM takes its
# MSH 2.2 output (scripts/foam-check: gmshToFoam, checkMesh): checkMesh says "Mesh OK" and the
# patches are exactly the deck's boundary tags, by name.
set -u
tetfront=$1; foam_check=$2; deck=$3; out=$4; shift 4
rm -rf "$out"
"$tetfront" -q run "$deck" -o "$out" || { echo "FAIL: tetfront run exited $?"; exit 1; }
mesh=$(ls "$out"/*.msh | head -n 1)
report=$("$foam_check" "$mesh" 2>&1); status=$?
echo "$report"
[[ $status -eq 0 ]] || { echo "FAIL: checkMesh exited $status"; exit 1; }
grep -q "^Mesh OK\.$" <<<"$report" || { echo "FAIL: checkMesh did not say Mesh OK"; exit 1; }
patches=$(sed -n 's/^patches: //p' <<<"$report" | tr ' ' '\n' | grep -v '^$' | sort | tr '\n' ' ')
expected=$(printf '%s\n' "$@" | sort | tr '\n' ' ')
[[ "$patches" == "$expected" ]] || { echo "FAIL: patches '$patches', expected '$expected'"; exit 1; }
echo "openfoam: ok"
