#!/usr/bin/env bash
# `./run paper` in small: one round of the Hole case must give a REPORT.md with its Table VI
# row (every way run, ratios written) and Figure 5.   usage: test_reproduce.sh BUILD_DIR DATA_DIR
set -euo pipefail
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
RUNS=1 CASES=hole bash "$(dirname "$0")/../../bench/reproduce.sh" "$1" "$out" "$2" 2>"$out/log" || {
  cat "$out/log" >&2
  exit 1
}
row=$(grep '^| Hole |' "$out/REPORT.md") || { echo "no Hole row in REPORT.md" >&2; exit 1; }
echo "$row"
# 6 ratio columns (bypass/glue/remote x single/block) after native, none "not run".
if [[ "$row" == *"not run"* ]]; then echo "a way was not run: $row" >&2; exit 1; fi
[ -s "$out/figure5.png" ] || { echo "no figure5.png" >&2; exit 1; }
echo "ok"
