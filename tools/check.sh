#!/usr/bin/env bash
# Installs what is needed, builds, and runs every test. This is the README's test command.
# Usage: tools/check.sh [preset]     preset: release (default), debug or asan
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
tools/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
