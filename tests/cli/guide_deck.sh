#!/usr/bin/env bash
# The coastal deck in docs/guide.md is a deck tetfront accepts (its data paths taken from
# decks/): the guide stays true. Usage: guide_deck.sh TETFRONT GUIDE DECKS_DIR WORK_DIR
set -euo pipefail
tetfront=$1 guide=$2 decks=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
/usr/bin/python3 - "$guide" "$decks" "$work/guide.yaml" <<'PY'
import sys
text = open(sys.argv[1]).read()
start = text.index("   ```yaml\n   tetfront: 1")
end = text.index("   ```\n", start + 10)
deck = "\n".join(line[3:] for line in text[start:end].split("\n")[1:])
open(sys.argv[3], "w").write(deck.replace("file: data/", f"file: {sys.argv[2]}/data/"))
PY
"$tetfront" validate "$work/guide.yaml" -o "$work/out"
