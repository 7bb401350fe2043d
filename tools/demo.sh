#!/usr/bin/env bash
# Installs what is needed, builds, and runs the main job: a simulated exploration of the thesis
# arena, writing the map, its pictures and a report. This is the README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
status=0
build/release/tools/otslam run scenarios/thesis-test1.yaml --out out/thesis-test1 || status=$?
if [ "$status" -le 1 ]; then
  echo "demo: map, pictures and report are in out/thesis-test1/ (start with report.md,"
  echo "demo: then map_joint.png and compare_joint.png)"
fi
# 0: the scenario's expectations hold; 1: they do not (the report says which); 2: bad input.
exit "$status"
