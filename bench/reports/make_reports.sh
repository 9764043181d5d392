#!/usr/bin/env bash
# The JSON reports a change must leave alone (or change only as intended): every built-in arm,
# every arm of tests/cli/arms, and the random 5R, 6R and 7R of bench/growth/random_arm.py, each
# `analyze --no-numeric --format json`. Compare two such folders with compare_reports.py.
# Usage (from the checkout's root): bench/reports/make_reports.sh path/to/singscope OUTDIR
set -u
program=$1
out=$2
mkdir -p "$out"
for arm in $("$program" list | awk '{ print $1 }'); do
  timeout 120 "$program" analyze "$arm" --no-numeric --format json -o "$out/cat-$arm.json" \
    >/dev/null 2>&1
done
for file in tests/cli/arms/*; do
  timeout 120 "$program" analyze "$file" --no-numeric --format json \
    -o "$out/arm-$(basename "$file").json" >/dev/null 2>&1
done
for n in 5 6 7; do
  python3 bench/growth/random_arm.py "$n" >"$out/random$n.yaml"
  timeout 120 "$program" analyze "$out/random$n.yaml" --no-numeric --format json \
    -o "$out/rand-$n.json" >/dev/null 2>&1
done
echo "$(ls "$out"/*.json | wc -l) reports in $out"
