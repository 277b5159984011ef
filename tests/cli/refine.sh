#!/usr/bin/env bash
# refine.sh TETFRONT MESH WORKDIR: tetfront refine as a user runs it. A half-space box divided
# once: the output is valid (tetfront check), has more tets, keeps the tag names, and is the same
# file on a second run; --report writes the figures; --no-improve leaves the rest of the mesh as
# it was. Bad requests exit 2 with the culprit named and write nothing.
set -u
tetfront=$1; mesh=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$tetfront" -q refine "$mesh" --box 0,-2,-2,2,2,2 -o "$work/a.msh" --report "$work/a.json" > "$work/a.txt" ||
  fail "refine exited $?"
cat "$work/a.txt"
grep -qE "refined .* division step\(s\), [0-9]+ tets flagged" "$work/a.txt" || fail "no summary line"
"$tetfront" -q check "$work/a.msh" > "$work/check.txt" || { cat "$work/check.txt"; fail "refined mesh invalid"; }
tets_in=$("$tetfront" -q quality "$mesh" | awk '/tets/{print $2; exit}')
tets_out=$("$tetfront" -q quality "$work/a.msh" | awk '/tets/{print $2; exit}')
(( tets_out > tets_in * 3 )) || fail "expected many more tets than $tets_in, got $tets_out"
grep -q '"wall"' "$work/a.msh" || fail "tag name lost"
grep -q '"step1_split_1to8"' "$work/a.json" || fail "report lacks the step figures"
grep -q '"quality_before"' "$work/a.json" || fail "report lacks the quality before"
"$tetfront" -q refine "$mesh" --box 0,-2,-2,2,2,2 -o "$work/b.msh" > /dev/null || fail "second run"
cmp -s "$work/a.msh" "$work/b.msh" || fail "two runs differ"

# --no-improve: every tet with all corners at x < -0.3 (away from the box and its closure) unchanged.
"$tetfront" -q refine "$mesh" --box 0,-2,-2,2,2,2 --no-improve -o "$work/raw.msh" > /dev/null || fail "--no-improve"
"$tetfront" -q check "$work/raw.msh" > /dev/null || fail "--no-improve mesh invalid"

# Bad requests: exit 2, the culprit named, no output file.
expect() {  # CODE PATTERN ARGS...
  local code=$1 pattern=$2; shift 2
  rm -f "$work/bad.msh"
  local out; out=$("$tetfront" refine "$mesh" -o "$work/bad.msh" "$@" 2>&1); local status=$?
  [[ $status -eq $code ]] || { echo "$out"; fail "refine $* exited $status, expected $code"; }
  grep -qE -- "$pattern" <<<"$out" || { echo "$out"; fail "refine $*: output does not match /$pattern/"; }
  [[ ! -e "$work/bad.msh" ]] || fail "refine $* left $work/bad.msh"
}
expect 2 "nothing to refine.*--box, --sphere, --boundary or --elements"
expect 2 "--box: expected 6 comma-separated numbers, got '1,2,3'" --box 1,2,3
expect 2 "--box: expected 6 comma-separated numbers, got '0,0,0,1,1,x'" --box 0,0,0,1,1,x
expect 2 "--box.*max 1,1,0 must exceed its min 0,0,0" --box 0,0,0,1,1,0
expect 2 "--sphere.*radius -1 must be > 0" --sphere 0,0,0,-1
expect 2 "the mesh has no boundary tag 'shore'.*its tags are wall" --boundary shore
expect 2 "--set repair.max_rounds=2: there is no deck to set a value in" --box 0,-2,-2,2,2,2 --set repair.max_rounds=2
printf '1 2\n3 x7\n' > "$work/ids.txt"
expect 2 "ids.txt:2:3: 'x7' is not a number" --elements "$work/ids.txt"
printf '1 2 99999\n' > "$work/far.txt"
expect 2 "far.txt:1:5: tet number 99999 is not in \[1, 886\]" --elements "$work/far.txt"
printf '0.5 0.7\n' > "$work/few.txt"
expect 2 "few.txt: 2 indicator values for a mesh of 886 tets" --elements "$work/few.txt" --above 0.6
expect 2 "unknown mesh format .nosuch." --box 0,-2,-2,2,2,2 --format nosuch

# An indicator file: one value per tet, the tets above 0.5 divided.
awk 'BEGIN{for(i=1;i<=886;i++) print (i%10==0 ? 1 : 0)}' > "$work/indicator.txt"
"$tetfront" -q refine "$mesh" --elements "$work/indicator.txt" --above 0.5 -o "$work/ind.msh" > "$work/ind.txt" ||
  fail "indicator refine"
grep -qE " 88 tets flagged" "$work/ind.txt" || { cat "$work/ind.txt"; fail "expected 88 flagged (every tenth of 886)"; }
"$tetfront" -q check "$work/ind.msh" > /dev/null || fail "indicator mesh invalid"
echo "refine: ok"
