#!/usr/bin/env bash
# Cross-builds otslam for the Raspberry Pi (no simulator), runs the core's, the HAL's and the Pi
# backend's tests under qemu-user with ctest, and writes the Debian package
# build/pi-ARCH/otslam_<version>_ARCH.deb. Each step prints its wall and CPU time.
# Every test executable of the Pi build runs emulated, none excluded (README, "Raspberry Pi
# builds"); a cross build gives each one four times the native timeout (cmake/otslam.cmake).
# Usage: tools/cross/check.sh arm64|armhf
set -euo pipefail
cd "$(dirname "$0")/../.."
arch=${1:-}
[[ "$arch" == arm64 || "$arch" == armhf ]] || { echo "usage: $0 arm64|armhf" >&2; exit 2; }

# Wall time, and the CPU time of the step's processes (the machine may be shared).
step() {
  local TIMEFORMAT="cross-check $arch: $1 took %0R s (CPU %0U s user, %0S s sys)"
  shift
  time "$@"
}
quiet() { "$@" >/dev/null; }
sysroot=$(step sysroot tools/cross/make-sysroot.sh "$arch")
step configure quiet cmake --preset "pi-$arch"
step build cmake --build --preset "pi-$arch"
step test ctest --preset "pi-$arch"
step package quiet cpack --config "build/pi-$arch/CPackConfig.cmake" -B "build/pi-$arch"
deb=$(ls "build/pi-$arch"/otslam_*_"$arch".deb)

# The package as a Pi would get it: its Depends resolve on Debian 12 for the architecture, and
# the installed (stripped) program runs.
tools/cross/make-sysroot.sh "$arch" --resolve "$deb"
unpacked=$(mktemp -d)
trap 'rm -rf "$unpacked"' EXIT
dpkg-deb -x "$deb" "$unpacked"
qemu=$([[ $arch == arm64 ]] && echo qemu-aarch64-static || echo qemu-arm-static)
echo "cross-check $arch: $deb: $("$qemu" -L "$sysroot" "$unpacked/usr/bin/otslam" --version)," \
  "backends: $("$qemu" -L "$sysroot" "$unpacked/usr/bin/otslam" backends | cut -d' ' -f1 | xargs)"
