#!/usr/bin/env bash
# Does `otslam fit-motion --tables` find a robot from its tables? Two other K0073s (robots/k0073.yaml
# with other motors, gears, grip and yaw inertia) are each measured as the thesis measured, 10 runs
# a row (`otslam characterize --ground-truth --out`), on SETS seeds; the fit starts from
# robots/k0073.yaml. For each set it prints the fit's means cost and the rows its model meets
# with 100 fresh runs a row, beside the rows the true robot itself meets against the same tables
# (ten runs a row scatter: a correct model does not always meet all 30).
# Usage: bench/fit_recovery.sh [SETS] [EVALUATIONS]   (from a tree built with the release preset)
set -euo pipefail
sets=${1:-5} evaluations=${2:-1000}
otslam=$PWD/build/release/tools/otslam
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# name: the robot model's changed lines (key: value), then its sed script.
declare -A robots=(
  [heavier]='s/yaw_inertia_kgm2: .*/yaw_inertia_kgm2: 0.026/; s/no_load_speed_mps: .*/no_load_speed_mps: 1.8/;
    s/stall_force_n: .*/stall_force_n: 4.2/; s/gear_friction_n: .*/gear_friction_n: 0.9/;
    s/release_brake: .*/release_brake: 0.2/; s/  lateral: .*/  lateral: 0.33/; s/longitudinal: .*/longitudinal: 2/'
  [lighter]='s/yaw_inertia_kgm2: .*/yaw_inertia_kgm2: 0.013/; s/no_load_speed_mps: .*/no_load_speed_mps: 1.40/;
    s/stall_force_n: .*/stall_force_n: 5.6/; s/gear_friction_n: .*/gear_friction_n: 0.60/;
    s/release_brake: .*/release_brake: 0.50/; s/  lateral: .*/  lateral: 0.50/;
    s/slip_smoothing_mps: .*/slip_smoothing_mps: 0.30/'
)
scenario() {  # robot file -> scenario file on the open floor
  printf 'sim:\n  world: %s\n  robot: %s\n  start: {x: 0.0, y: 0.0, yaw_deg: 0}\n  battery: nominal\n  seed: 1\n' \
    "$PWD/worlds/open-floor.yaml" "$1" >"$1.scenario.yaml"
}
count() { grep -o '^bar: [0-9]* of [0-9]*' | cut -d' ' -f2; }
for name in heavier lighter; do
  sed "${robots[$name]}" robots/k0073.yaml >"$work/$name.yaml"
  scenario "$work/$name.yaml"
  for ((s = 1; s <= sets; s++)); do
    tables=$work/$name-$s
    "$otslam" characterize --config "$work/$name.yaml.scenario.yaml" --ground-truth --runs 10 \
      --seed $((100 * s)) --out "$tables" >/dev/null
    fit=$("$otslam" fit-motion --tables "$tables" --evaluations "$evaluations" --runs 100 \
      --seed 7 --out "$work/fitted.yaml" || true)
    true_rows=$("$otslam" characterize --config "$work/$name.yaml.scenario.yaml" --ground-truth \
      --runs 100 --seed 7 --tables "$tables" | count)
    echo "$name set $s: means cost $(grep -o 'means: cost .*rows' <<<"$fit" | cut -d' ' -f3-5)," \
      "fitted model $(count <<<"$fit") of 30, the true robot $true_rows of 30"
  done
done
