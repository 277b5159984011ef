#!/usr/bin/env bash
# scripts/sweep: one deck at several values of one key; every value runs, the summary has a row
# per value (the key's value first), a bad value fails alone and sets the exit code.
# Usage: sweep.sh TETFRONT SWEEP_SCRIPT DECK WORK_DIR
set -euo pipefail
tetfront=$1 sweep=$2 deck=$3 work=$4
rm -rf "$work"
set +e
TETFRONT=$tetfront SWEEP_OUT=$work "$sweep" "$deck" sizing.default 0.3 0.5 -1 -- -q
code=$?
set -e
[[ $code == 2 ]] || { echo "FAIL: exit code $code, expected 2 (sizing.default=-1 is bad input)"; exit 1; }
/usr/bin/python3 - "$work/summary.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by_value = {r["sizing.default"]: r for r in rows}
assert sorted(by_value) == ["-1", "0.3", "0.5"], rows
assert by_value["0.3"]["status"] == "ok" and by_value["0.5"]["status"] == "ok", rows
assert int(by_value["0.3"]["tets"]) > int(by_value["0.5"]["tets"]) > 0, rows
assert by_value["-1"]["status"] == "bad input" and "--set sizing.default=-1" in by_value["-1"]["message"], rows
PY
"$tetfront" check "$work/small_sphere-0.5/small_sphere.msh" > /dev/null
echo ok
