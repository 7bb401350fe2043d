#!/usr/bin/env bash
# How often a robot model meets the tables bar against tables measured from itself: each set
# draws ten runs a row (as the thesis measured) with `otslam characterize --ground-truth --out`,
# then holds 100 fresh runs a row against them with `--tables`. The count a correct model
# reaches says what the thesis's tables' count (docs/motion-model.md) means.
# Usage: bench/tables_consistency.sh [SETS] [SCENARIO]   (from a tree built with the release preset)
set -euo pipefail
sets=${1:-50} scenario=${2:-scenarios/characterize.yaml}
otslam=build/release/tools/otslam
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ((s = 1; s <= sets; s++)); do
  "$otslam" characterize --config "$scenario" --ground-truth --runs 10 --seed $((1000 * s)) \
    --out "$work/tables" >/dev/null
  "$otslam" characterize --config "$scenario" --ground-truth --runs 100 \
    --seed $((1000 * s + 500)) --tables "$work/tables" | grep -o '^bar: [0-9]* of [0-9]*'
done | sort | uniq -c | sort -k3 -n -r
