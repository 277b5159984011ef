#!/usr/bin/env bash
# tetfront compare: a re-run is the same; one node moved by 1e-6 of the diagonal is found with
# the default tolerances and passes with --tol-distance 1e-5 (the other measures loosened too);
# --exact finds a one-byte change. Usage: compare.sh TETFRONT DECK WORK_DIR
set -euo pipefail
tetfront=$1 deck=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$tetfront" -q run "$deck" -o "$work/a"
"$tetfront" -q run "$deck" -o "$work/b"
mesh=$(cd "$work/a" && ls *.msh | head -n 1)
"$tetfront" compare "$work/a/$mesh" "$work/b/$mesh" | tee "$work/rerun.txt"
grep -q "same within the tolerances" "$work/rerun.txt" || fail "a re-run is not the same"
"$tetfront" compare "$work/a/$mesh" "$work/b/$mesh" --exact | grep -q "identical" || fail "--exact: a re-run differs"

# Move node 1 by 1e-6 of the bounding-box diagonal in x.
/usr/bin/python3 - "$work/a/$mesh" "$work/moved.msh" <<'PY'
import math, sys
lines = open(sys.argv[1]).read().split("\n")
start = lines.index("$Nodes") + 2
count = int(lines[start - 1])
nodes = [list(map(float, lines[start + k].split()[1:4])) for k in range(count)]
lo = [min(n[a] for n in nodes) for a in range(3)]
hi = [max(n[a] for n in nodes) for a in range(3)]
diagonal = math.dist(lo, hi)
fields = lines[start].split()
fields[1] = repr(float(fields[1]) + 1e-6 * diagonal)
lines[start] = " ".join(fields)
open(sys.argv[2], "w").write("\n".join(lines))
PY
set +e
"$tetfront" compare "$work/moved.msh" "$work/a/$mesh" > "$work/moved.txt"
code=$?
"$tetfront" compare "$work/moved.msh" "$work/a/$mesh" --tol-distance 1e-5 --tol-quality 1e-3 --tol-angle 0.1 \
  --tol-volume 1e-3 > "$work/loose.txt"
code_loose=$?
cp "$work/a/$mesh" "$work/byte.msh"
printf 'X' | dd of="$work/byte.msh" bs=1 seek=100 conv=notrunc status=none
"$tetfront" compare "$work/byte.msh" "$work/a/$mesh" --exact > "$work/byte.txt"
code_byte=$?
set -e
cat "$work/moved.txt" "$work/byte.txt"
[[ $code == 7 ]] || fail "a node moved by 1e-6 of the diagonal: exit $code, expected 7"
grep -q "^! nodes, farthest from the other's .*1e-06 of the diagonal" "$work/moved.txt" ||
  fail "the moved node's distance is not reported"
[[ $code_loose == 0 ]] || fail "within --tol-distance 1e-5 the moved node should pass (exit $code_loose)"
[[ $code_byte == 7 ]] || fail "--exact: a one-byte change gave exit $code_byte, expected 7"
grep -q "differ first at byte 100" "$work/byte.txt" || fail "--exact does not name the byte"
echo ok
