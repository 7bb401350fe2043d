# Read by cpack (CPACK_PROJECT_CONFIG_FILE): sets the package's Depends from dpkg-shlibdeps on
# the built program and its plugin modules, so it names exactly the Debian runtime library
# packages (and minimum versions) they link. Native builds use the host's dpkg database; cross
# builds give dpkg-shlibdeps the sysroot as a package build tree (-S), whose DEBIAN/symbols and
# DEBIAN/shlibs tools/cross/make-sysroot.sh collected from the target's packages.
if(NOT CPACK_GENERATOR STREQUAL "DEB")
  return()
endif()
if(NOT EXISTS "${CPACK_OTSLAM_PROGRAM}")
  message(FATAL_ERROR "deb_depends: ${CPACK_OTSLAM_PROGRAM} is not built yet")
endif()

set(work ${CPACK_PACKAGE_DIRECTORY}/_CPack_Packages/shlibdeps)
file(WRITE ${work}/debian/control "Source: otslam\n\nPackage: otslam\nArchitecture: any\n")
set(command dpkg-shlibdeps -O --warnings=0)
if(CPACK_OTSLAM_SYSROOT)
  list(PREPEND command ${CMAKE_COMMAND} -E env
       DEB_HOST_ARCH=${CPACK_DEBIAN_PACKAGE_ARCHITECTURE})
  list(APPEND command -S${CPACK_OTSLAM_SYSROOT})
endif()
execute_process(COMMAND ${command} ${CPACK_OTSLAM_PROGRAM} ${CPACK_OTSLAM_MODULES}
                WORKING_DIRECTORY ${work} OUTPUT_VARIABLE out ERROR_VARIABLE err
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "shlibs:Depends=([^\n]+)")
  message(FATAL_ERROR "deb_depends: dpkg-shlibdeps failed (${rc}):\n${err}${out}")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${CMAKE_MATCH_1}")
message(STATUS "deb_depends: Depends: ${CPACK_DEBIAN_PACKAGE_DEPENDS}")
