#!/usr/bin/env bash
# Installs every system package otslam builds, tests and benchmarks with, from Debian 12.
# Idempotent and quick when everything is present: apt runs only for what is missing.
# Usage: tools/setup.sh [--cross]  (needs root, or sudo on the PATH)
#   --cross  also the Raspberry Pi cross compilers and qemu-user (tools/cross/)
set -euo pipefail

packages=(
  # toolchain
  cmake g++ ninja-build pkg-config ccache clang-format
  # core
  libeigen3-dev libopencv-dev libceres-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libcairo2-dev fonts-dejavu-core
  # simulator
  libbox2d-dev libosmesa6-dev libglu1-mesa-dev
  # Raspberry Pi backend (always compiled, also off the Pi)
  libgpiod-dev libcamera-dev
  # tests and benchmarks (with the peers we measure against)
  libgtest-dev libgmock-dev libbenchmark-dev libapriltag-dev libopencv-contrib-dev
  poppler-utils librsvg2-bin
  # fuzzing (the fuzz preset, tools/fuzz.sh): clang, libFuzzer and the sanitizer runtimes,
  # llvm-symbolizer for the stack traces
  clang libclang-rt-14-dev llvm
  # Debian packages (cpack DEB: dpkg-shlibdeps finds the runtime dependencies)
  dpkg-dev file
)
if [[ "${1:-}" == "--cross" ]]; then
  packages+=(g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user-static)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
if ((EUID != 0)); then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
