#!/usr/bin/env bash
# A test may call only what the plain scripts/setup installs. scripts/test runs the suite with
# PATH set to scripts/fresh-path's directory (the programs of the essential packages, of
# scripts/setup's base list and of what those depend on), so a test that calls another program
# fails there as on a user's fresh machine. This test checks that the restriction is on, and
# what PATH cannot catch: programs named by absolute path and the Python modules the tests'
# scripts import. Usage: fresh_machine.sh TESTS_DIR. Outside scripts/test it is skipped (77).
set -euo pipefail
tests_dir=$1
fresh=${TETFRONT_FRESH_PATH:-}
if [[ -z $fresh ]]; then
  echo "skipped: run by scripts/test, which sets TETFRONT_FRESH_PATH"
  exit 77
fi
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

[[ $PATH == "$fresh" ]] || fail "PATH is '$PATH', not the fresh machine's '$fresh'"
[[ -s $fresh/.packages ]] || fail "$fresh/.packages is missing: scripts/fresh-path did not finish"

# Programs named by absolute path.
while read -r program; do
  [[ -e $fresh/$(basename "$program") ]] ||
    fail "a test runs $program, which scripts/setup does not install (add its package to scripts/setup)"
done < <(grep -rhoE '(/usr)?/bin/[A-Za-z0-9_.+-]+' "$tests_dir" --include='*.sh' --include='*.py' \
           --include=CMakeLists.txt | sort -u)

# Python modules imported by the tests' scripts (inline python3 -c, heredocs, .py files).
modules=$(grep -rhoE '(^|[;" ])(import [A-Za-z_][A-Za-z0-9_]*( *, *[A-Za-z_][A-Za-z0-9_]*)*|from [A-Za-z_][A-Za-z0-9_]* import)' \
            "$tests_dir" --include='*.sh' --include='*.py' |
          sed -E 's/^[;" ]//; s/^from ([A-Za-z0-9_]+) import/\1/; s/^import //' | tr ',' '\n' | tr -d ' ' | sort -u)
for module in $modules; do
  file=$(/usr/bin/python3 -c "import $module, sys; print(getattr($module, '__file__', '') or '')" 2>/dev/null) ||
    { fail "a test imports Python module '$module', which does not import"; continue; }
  # Built in, or the standard library (python3's own package).
  [[ -z $file || ($file =~ ^/usr/lib/python3\.[0-9]+/ && $file != */dist-packages/*) ]] && continue
  owner=$(dpkg -S "$file" 2>/dev/null | head -1 | cut -d: -f1) || owner=""
  grep -qx "$owner" "$fresh/.packages" ||
    fail "a test imports Python module '$module' ($file, package '${owner:-none}'), which scripts/setup does not install"
done

if ((failures > 0)); then exit 1; fi
echo "fresh machine: PATH restricted, $(ls "$fresh" | wc -l) programs; absolute paths and Python modules ($(echo $modules | wc -w)) covered"
