#!/usr/bin/env bash
# A golden file edited by hand (one metric loosened) fails its signature check; the file as
# scripts/update-golden wrote it passes. Usage: golden_hand_edit.sh REGRESS_DIR WORK_DIR
set -euo pipefail
regress=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
cp "$regress/sphere.json" "$work/sphere.json"
/usr/bin/python3 "$regress/golden.py" verify "$work/sphere.json"
sed -i 's/"slivers": 0/"slivers": 5/' "$work/sphere.json"
! cmp -s "$regress/sphere.json" "$work/sphere.json" || { echo "FAIL: the edit changed nothing"; exit 1; }
set +e
out=$(/usr/bin/python3 "$regress/golden.py" verify "$work/sphere.json" 2>&1)
code=$?
set -e
echo "$out"
[[ $code != 0 && $out == *"edited by hand"* ]] || { echo "FAIL: the hand edit was not caught"; exit 1; }
echo ok
