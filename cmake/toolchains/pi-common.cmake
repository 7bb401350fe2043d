# Shared part of the Raspberry Pi toolchain files: a Debian cross compiler, the private sysroot
# made by tools/cross/make-sysroot.sh, and qemu-user as the emulator through which ctest (and
# gtest_discover_tests) run the target's test binaries. The including file sets OTSLAM_PI_ARCH,
# OTSLAM_PI_TRIPLE, OTSLAM_PI_QEMU and CMAKE_SYSTEM_PROCESSOR.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_LIBRARY_ARCHITECTURE ${OTSLAM_PI_TRIPLE})
set(CMAKE_C_COMPILER ${OTSLAM_PI_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${OTSLAM_PI_TRIPLE}-g++)

# The sysroot's place: $OTSLAM_SYSROOT, else make-sysroot.sh's cache. Read from the environment
# so that try_compile projects, which re-read this file, see the same one.
if(DEFINED ENV{OTSLAM_SYSROOT})
  set(otslam_sysroot $ENV{OTSLAM_SYSROOT})
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(otslam_sysroot $ENV{XDG_CACHE_HOME}/otslam/sysroot-${OTSLAM_PI_ARCH})
else()
  set(otslam_sysroot $ENV{HOME}/.cache/otslam/sysroot-${OTSLAM_PI_ARCH})
endif()
if(NOT EXISTS ${otslam_sysroot}/.otslam-sysroot)
  message(FATAL_ERROR "No ${OTSLAM_PI_ARCH} sysroot at ${otslam_sysroot}: run "
                      "tools/cross/make-sysroot.sh ${OTSLAM_PI_ARCH} (or tools/cross/check.sh).")
endif()

set(CMAKE_SYSROOT ${otslam_sysroot})
set(CMAKE_FIND_ROOT_PATH ${otslam_sysroot})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(ENV{PKG_CONFIG_SYSROOT_DIR} ${otslam_sysroot})
set(ENV{PKG_CONFIG_LIBDIR}
    ${otslam_sysroot}/usr/lib/${OTSLAM_PI_TRIPLE}/pkgconfig:${otslam_sysroot}/usr/share/pkgconfig)

# No binfmt handler on these machines: every target binary runs as `qemu -L sysroot binary`.
set(CMAKE_CROSSCOMPILING_EMULATOR ${OTSLAM_PI_QEMU};-L;${otslam_sysroot})
