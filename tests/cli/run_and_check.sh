#!/usr/bin/env bash
# run_and_check.sh TETFRONT DECK WORKDIR [GOLDEN_JSON]
# Meshes DECK twice into two folders and checks that: both runs succeed; every mesh file is
# valid by `tetfront check` against the deck's own output surface; the two runs wrote
# byte-identical files (determinism); `convert` and `quality` work on the result; and, with
# GOLDEN_JSON, that the mesh matches its golden results (tests/regress/golden.py check).
set -euo pipefail
tetfront=$1; deck=$2; work=$3; golden=${4:-}
rm -rf "$work"; mkdir -p "$work"
"$tetfront" -q run "$deck" -o "$work/a" --check
"$tetfront" -q run "$deck" -o "$work/b"
files=$(cd "$work/a" && find . -type f | sort)
[[ -n "$files" ]] || { echo "FAIL: no output files"; exit 1; }
for f in $files; do
  cmp "$work/a/$f" "$work/b/$f" || { echo "FAIL: $f differs between two runs"; exit 1; }
done
echo "identical: $(echo $files | wc -w) files"
for mesh in $(cd "$work/a" && ls *.msh *.vtu *.mesh *.ele 2>/dev/null); do
  "$tetfront" check "$work/a/$mesh" || { echo "FAIL: check $mesh"; exit 1; }
done
first=$(cd "$work/a" && ls *.msh | head -n 1)
"$tetfront" convert "$work/a/$first" "$work/converted.vtu"
"$tetfront" check "$work/converted.vtu"
"$tetfront" quality "$work/converted.vtu" --json "$work/q.json" --svg "$work/q.svg" --before "$work/a/$first"
grep -q '"radius_ratio"' "$work/q.json"
grep -q '<svg' "$work/q.svg"
grep -q "$first: [0-9]* tets" "$work/q.svg" || { echo "FAIL: the SVG has no legend for --before $first"; exit 1; }
if [[ -n $golden ]]; then
  "$tetfront" quality "$work/a/$first" --json "$work/golden_q.json" > /dev/null
  /usr/bin/python3 "$(dirname "$0")/../regress/golden.py" check "$work/a" "$work/golden_q.json" "$golden"
fi
echo "ok"
