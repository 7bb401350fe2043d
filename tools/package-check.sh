#!/usr/bin/env bash
# Builds the Debian package of this machine's architecture from the release build tree (made
# by tools/check.sh: no third build), installs it with dpkg -i, runs the installed program on
# the installed files, and purges the package again. Needs root (CI is root).
# Usage: tools/package-check.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tree=build/release
[[ -f $tree/CPackConfig.cmake && -x $tree/tools/otslam ]] ||
  { echo "package-check: no release build in $tree: run tools/check.sh first" >&2; exit 2; }
((EUID == 0)) || { echo "package-check: dpkg -i needs root" >&2; exit 2; }

start=$SECONDS
cpack --config "$tree/CPackConfig.cmake" -B "$tree" >/dev/null
deb=$(ls "$tree"/otslam_*_"$(dpkg --print-architecture)".deb)
echo "package-check: built $deb in $((SECONDS - start)) s"
dpkg-deb -f "$deb" Package Version Architecture Depends

trap 'dpkg --purge otslam >/dev/null' EXIT
dpkg -i "$deb"
otslam=/usr/bin/otslam
"$otslam" --version
# `otslam X --help` exits 0 for any X, so look for `run` in the list of subcommands.
if "$otslam" --help | grep -qE '^ +run '; then
  out=$(mktemp -d)
  "$otslam" run /usr/share/otslam/scenarios/thesis-test1.yaml --out "$out"
  ls "$out"
  rm -rf "$out"
else
  echo "package-check: 'otslam run' is not built yet; the installed program's help instead:"
  "$otslam" --help
fi
echo "package-check: installed, ran and purged in $((SECONDS - start)) s"
