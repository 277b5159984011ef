#!/usr/bin/env bash
# coast_crs.sh TETFRONT DECK WORKDIR CRS-ID
# Runs a deck whose lon/lat grid is projected (domain.coastal.crs) and checks that the run
# succeeds with a valid mesh, that the log names the CRS and the resampling, and that the JSON
# report records the CRS's id.
set -euo pipefail
tetfront=$1; deck=$2; work=$3; id=$4
rm -rf "$work"; mkdir -p "$work"
log=$("$tetfront" run "$deck" -o "$work" --check 2>&1)
grep -qE "^\[info\] coordinates in $id \(" <<<"$log" || { echo "$log"; echo "FAIL: the log does not name $id"; exit 1; }
grep -qE "in EPSG:4326 \(WGS 84\), resampled to [0-9]+ x [0-9]+ cells" <<<"$log" || { echo "$log"; echo "FAIL: no resampling line"; exit 1; }
report=$(ls "$work"/*.quality.json)
grep -q "\"id\": \"$id\"" "$report" || { echo "FAIL: $report does not record $id"; exit 1; }
grep -q '"wkt": "PROJCRS\[' "$report" || { echo "FAIL: $report has no WKT"; exit 1; }
echo "ok: $id in log and report"
