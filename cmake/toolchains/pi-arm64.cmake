# 64-bit Raspberry Pi OS / Debian 12 arm64 (Pi 3, 4, 5). Usage: cmake --preset pi-arm64
set(OTSLAM_PI_ARCH arm64)
set(OTSLAM_PI_TRIPLE aarch64-linux-gnu)
set(OTSLAM_PI_QEMU qemu-aarch64-static)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/pi-common.cmake)
