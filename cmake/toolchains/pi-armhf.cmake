# 32-bit Debian 12 armhf (ARMv7 with VFP: Pi 2, 3, 4; not the ARMv6 Pi Zero and Pi 1).
# Usage: cmake --preset pi-armhf
set(OTSLAM_PI_ARCH armhf)
set(OTSLAM_PI_TRIPLE arm-linux-gnueabihf)
set(OTSLAM_PI_QEMU qemu-arm-static)
set(CMAKE_SYSTEM_PROCESSOR arm)
include(${CMAKE_CURRENT_LIST_DIR}/pi-common.cmake)
