# Debian packages: `cpack -G DEB` in a build tree writes otslam_<version>_<arch>.deb with the
# program, its data and the robot servers' systemd unit. The installed tree keeps the
# repository's layout under /usr/share/otslam, so the paths inside scenario files, which resolve
# against the file that names them, find the installed worlds and robot models unchanged.
#   /usr/bin/otslam
#   /usr/share/otslam/{robots,worlds,scenarios}/...    read-only defaults
#   /etc/otslam/k0073-pi.yaml                          the pin config (a conffile)
#   /lib/systemd/system/otslam-robotd.service          installed disabled
# Depends comes from dpkg-shlibdeps on the built program (cmake/deb_depends.cmake), also for
# the cross builds, where it reads the target's library metadata from the sysroot.
install(TARGETS otslam RUNTIME DESTINATION bin)
foreach(data robots worlds scenarios)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${data})
    install(DIRECTORY ${data}/ DESTINATION share/otslam/${data})
  endif()
endforeach()
set(otslam_conffiles "")
if(EXISTS ${PROJECT_SOURCE_DIR}/robots/k0073-pi.yaml)
  install(FILES robots/k0073-pi.yaml DESTINATION /etc/otslam)
  string(APPEND otslam_conffiles "/etc/otslam/k0073-pi.yaml\n")
endif()
install(FILES packaging/otslam-robotd.service DESTINATION /lib/systemd/system)

if(CMAKE_CROSSCOMPILING)
  set(otslam_deb_arch ${OTSLAM_PI_ARCH})
else()
  execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE otslam_deb_arch
                  OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME otslam)
set(CPACK_PACKAGE_VENDOR otslam)
set(CPACK_PACKAGE_CONTACT "otslam maintainers <otslam@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "SLAM with order-type markers for a camera robot, simulated or a Raspberry Pi K0073")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES TRUE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${otslam_deb_arch})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
if(otslam_conffiles)
  file(WRITE ${PROJECT_BINARY_DIR}/packaging/conffiles "${otslam_conffiles}")
  set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_BINARY_DIR}/packaging/conffiles)
endif()
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
# Read at cpack time by cmake/deb_depends.cmake.
set(CPACK_OTSLAM_PROGRAM ${PROJECT_BINARY_DIR}/tools/otslam)
get_property(CPACK_OTSLAM_MODULES GLOBAL PROPERTY OTSLAM_MODULES)  # lib/otslam's plugins
set(CPACK_OTSLAM_SYSROOT "${CMAKE_SYSROOT}")
set(CPACK_PROJECT_CONFIG_FILE ${PROJECT_SOURCE_DIR}/cmake/deb_depends.cmake)
include(CPack)
