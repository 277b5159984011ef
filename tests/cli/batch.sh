#!/usr/bin/env bash
# A batch with a broken deck: with --keep-going the good decks are meshed and valid, the broken
# ones reported with their errors, the summary lists every deck, and the exit code is the first
# failure's; with --jobs 2 the files are the same. Usage: batch.sh TETFRONT DECKS_DIR WORK_DIR
set -euo pipefail
tetfront=$1 decks=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

set +e
"$tetfront" run "$decks/small_sphere.yaml" "$decks/misspelt.yaml" "$decks/hole.yaml" "$decks/no_such.yaml" \
  --keep-going -o "$work/out" --summary "$work/summary.json" 2> "$work/log"
code=$?
"$tetfront" run "$decks/small_sphere.yaml" "$decks/misspelt.yaml" -k -o "$work/out_csv" --summary "$work/summary.csv" \
  2> /dev/null
code_csv=$?
"$tetfront" run "$decks/small_sphere.yaml" "$decks/misspelt.yaml" "$decks/coastal_harbour.yaml" -k --jobs 2 \
  -o "$work/out_j2" --summary "$work/summary_j2.json" 2> "$work/log_j2"
code_j2=$?
"$tetfront" run "$decks/coastal_harbour.yaml" -o "$work/out_j1" -q
set -e
cat "$work/log"
[[ $code == 2 ]] || fail "exit code $code, expected 2 (the first failure: a bad deck)"
[[ $code_csv == 2 ]] || fail "exit code $code_csv with the CSV summary, expected 2"
[[ $code_j2 == 2 ]] || fail "exit code $code_j2 with --jobs 2, expected 2"
# Two decks at once, each in its own process: the same files as one at a time.
for f in "$work/out_j1"/* "$work/out"/small_sphere*; do
  cmp "$f" "$work/out_j2/$(basename "$f")" || fail "--jobs 2 wrote a different $(basename "$f")"
done
grep -q "\[harbour\] " "$work/log_j2" || fail "--jobs 2: the log lines do not name their deck"
"$tetfront" check "$work/out/small_sphere.msh" || fail "the good deck's mesh is missing or invalid"
grep -q "unknown key 'sizng'" "$work/log" || fail "the misspelt deck's error is not logged"
grep -q "summary of 4 deck(s)" "$work/log" || fail "no summary table in the log"
/usr/bin/python3 - "$work/summary.json" "$work/summary.csv" <<'PY'
import csv, json, sys
s = json.load(open(sys.argv[1]))
assert s["decks"] == 4 and s["ok"] == 1, s
status = {r["name"] or r["deck"].rsplit("/", 1)[-1]: r["status"] for r in s["runs"]}
assert status == {"small_sphere": "ok", "misspelt.yaml": "bad input", "hole": "bad input",
                  "no_such.yaml": "bad input"}, status
ok = s["runs"][0]
assert ok["tets"] > 0 and 0.0 < ok["mean_radius_ratio"] <= 1.0 and ok["exit_code"] == 0, ok
assert any(w.endswith("small_sphere.msh") for w in ok["written"]), ok
assert "not closed" in s["runs"][2]["message"], s["runs"][2]
rows = list(csv.DictReader(open(sys.argv[2])))
assert [r["status"] for r in rows] == ["ok", "bad input"], rows
assert int(rows[0]["tets"]) == ok["tets"] and rows[1]["exit_code"] == "2", rows
PY
/usr/bin/python3 - "$work/summary_j2.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert [r["status"] for r in s["runs"]] == ["ok", "bad input", "ok"], s
assert s["runs"][2]["tets"] > 0 and s["runs"][2]["mean_radius_ratio_meshing_space"] > 0.5, s
PY
echo ok
