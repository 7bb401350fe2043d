#!/usr/bin/env bash
# Two trees' speed, alternated run by run: this machine's host drifts by a third from minute to
# minute, so only figures taken in the same minutes compare. Each round runs, for the OLD tree
# then the NEW one, on CPU 0: a whole thesis-test1 run (CPU time, perf stat), the scripted drive
# (sim_bench) and the photo (render_bench configs 0 and 1); then it prints each figure's medians,
# ranges, the median of the pairs' ratios and how many runs met the target.
# Usage: bench/alternate.sh OLD_TREE NEW_TREE [ROUNDS]   (each tree built with the release preset)
set -euo pipefail
old=$(realpath "$1") new=$(realpath "$2") rounds=${3:-11}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ((i = 1; i <= rounds; i++)); do
  for tree in "$old" "$new"; do
    tag=$([[ $tree == "$old" ]] && echo old || echo new)
    bin=$tree/build/release
    perf stat -e task-clock -x, -o "$work/perf" taskset -c 0 "$bin/tools/otslam" run \
      "$tree/scenarios/thesis-test1.yaml" --out "$work/run" --no-progress >/dev/null 2>&1
    echo "run $tag $(grep task-clock "$work/perf" | cut -d, -f1)"
    echo "drive $tag $(OMP_THREAD_LIMIT=1 taskset -c 0 "$bin/bench/sim_bench" 2>&1 |
      grep '^scripted drive' | grep -o '[0-9.]*x real time')"
    # Google Benchmark's row: name, time, CPU time, iterations; the CPU time of each config.
    echo "photo $tag $(taskset -c 0 "$bin/bench/render_bench" \
      --benchmark_filter='BM_Photo/config:[01]' 2>&1 | awk '/^BM_Photo/ {printf "%s ", $4}')"
  done
done | tee "$work/log"
python3 - "$work/log" <<'PY'
import re, statistics, sys
runs = {}
for line in open(sys.argv[1]):
    kind, tag, rest = line.split(" ", 2)
    numbers = [float(x) for x in re.findall(r"[0-9]+(?:\.[0-9]+)?", rest)]
    if kind == "run": numbers = [numbers[0] / 1000.0]  # ms of CPU to s
    runs.setdefault((kind, tag), []).append(numbers)
targets = {"run": ("s of CPU", lambda v: v <= 1.0), "drive": ("x real time", lambda v: v >= 100),
           "photo": ("ms", lambda v: v <= 5.0)}
for kind, (unit, met) in targets.items():
    for column in range(len(runs[(kind, "old")][0])):
        old = [r[column] for r in runs[(kind, "old")]]
        new = [r[column] for r in runs[(kind, "new")]]
        ratio = statistics.median(n / o for o, n in zip(old, new))
        label = f"{kind}" + (f" config {column}" if kind == "photo" else "")
        print(f"{label}: old {statistics.median(old):.3f} ({min(old):.3f}-{max(old):.3f}), "
              f"new {statistics.median(new):.3f} ({min(new):.3f}-{max(new):.3f}) {unit}; "
              f"pairs' ratio {ratio:.3f}; target met by old {sum(map(met, old))}, "
              f"new {sum(map(met, new))} of {len(new)}")
PY
