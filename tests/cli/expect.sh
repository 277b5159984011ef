#!/usr/bin/env bash
# expect.sh CODE PATTERN [--no-file PATH] -- COMMAND...
# Runs COMMAND, fails unless it exits with CODE and its stdout+stderr match the extended regex
# PATTERN; with --no-file, also fails if PATH exists afterwards (no partial output).
set -u
code=$1; pattern=$2; shift 2
absent=""
if [[ "${1:-}" == "--no-file" ]]; then absent=$2; shift 2; fi
[[ "${1:-}" == "--" ]] && shift
output=$("$@" 2>&1); status=$?
echo "$output"
if [[ $status -ne $code ]]; then echo "FAIL: exit code $status, expected $code"; exit 1; fi
if ! grep -qE -- "$pattern" <<<"$output"; then echo "FAIL: output does not match /$pattern/"; exit 1; fi
if [[ -n "$absent" && -e "$absent" ]]; then echo "FAIL: $absent exists"; exit 1; fi
exit 0
