#!/usr/bin/env bash
# Installs what is needed (tools/setup.sh: clang and libFuzzer among the rest), builds the
# libFuzzer targets (the fuzz preset: clang, ASan, UBSan) and runs each for a bounded time on its
# seed corpus in tests/data/fuzz/<target>/. New inputs the fuzzer finds go to
# build/fuzz/corpus/<target>/ (kept between runs, never into the repository); the dictionary
# tests/data/fuzz/<target>.dict gives the fuzzer the format's keys and tricky tokens. A crash, a
# leak, a timeout or a broken invariant is saved as build/fuzz/findings/<target>-* and fails the
# run. Each target's log (with libFuzzer's final stats) is build/fuzz/logs/<target>.log.
# Usage: tools/fuzz.sh [--jobs N] [SECONDS_PER_TARGET] [TARGET ...]
#   default 60 s, every target, one at a time; --jobs N (or FUZZ_JOBS=N) runs N targets at once,
#   one core each, so 9 targets of 60 s take about 5 minutes on 2 cores with --jobs 2.
# Targets: world scenario robot_model sim_config pi_config camera_file map protocol detector
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${FUZZ_JOBS:-1}
if [[ "${1:-}" == "--jobs" ]]; then
  jobs=${2:-}
  shift 2 || { echo "fuzz: --jobs needs a number" >&2; exit 2; }
fi
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: --jobs must be a whole number from 1, got '$jobs'" >&2; exit 2; }
seconds=${1:-60}
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(world scenario robot_model sim_config pi_config camera_file map protocol detector)
fi
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "fuzz: SECONDS must be a whole number, got '$seconds'" >&2; exit 2; }
for t in "${targets[@]}"; do
  [[ -d "tests/data/fuzz/$t" ]] || { echo "fuzz: no target '$t'" >&2; exit 2; }
done

tools/setup.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "${CMAKE_BUILD_PARALLEL_LEVEL:-$jobs}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan-third-party.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
mkdir -p build/fuzz/findings build/fuzz/logs
rm -f build/fuzz/logs/*.result

# Runs one target and writes its table row to build/fuzz/logs/<target>.result.
fuzz_one() {
  local t=$1
  local binary=build/fuzz/tests/fuzz/${t}_fuzz
  local log=build/fuzz/logs/$t.log
  local result
  mkdir -p "build/fuzz/corpus/$t"
  local dict=()
  [[ -f "tests/data/fuzz/$t.dict" ]] && dict=(-dict="tests/data/fuzz/$t.dict")
  # -timeout: one input taking longer than 10 s is a finding (a hang); -rss_limit_mb: so is
  # using more than 2 GB.
  if [[ ! -x "$binary" ]]; then
    echo "fuzz: $binary was not built" >"$log"
    result="NOT BUILT"
  elif "$binary" "build/fuzz/corpus/$t" "tests/data/fuzz/$t" -max_total_time="$seconds" \
      -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="build/fuzz/findings/$t-" >"$log" 2>&1; then
    result=ok
  else
    result="FINDING (see $log)"
  fi
  local execs rate
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  printf '%s\t%s\t%s\n' "${execs:-0}" "${rate:-?}" "$result" >"build/fuzz/logs/$t.result"
}

start=$(date +%s)
running=0
for t in "${targets[@]}"; do
  if ((running >= jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
wait

failed=()
total_execs=0
printf '%-12s %8s %12s %10s  %s\n' target seconds inputs "inputs/s" result
for t in "${targets[@]}"; do
  IFS=$'\t' read -r execs rate result <"build/fuzz/logs/$t.result"
  [[ "$result" == ok ]] || failed+=("$t")
  total_execs=$((total_execs + execs))
  printf '%-12s %8s %12s %10s  %s\n' "$t" "$seconds" "$execs" "$rate" "$result"
done
echo "fuzz: ${#targets[@]} targets, $total_execs inputs in $(($(date +%s) - start)) s ($jobs at once)"
if ((${#failed[@]} > 0)); then
  echo "fuzz: findings in: ${failed[*]} (inputs in build/fuzz/findings/)" >&2
  exit 1
fi
