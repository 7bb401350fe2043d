# The otslam program. It links whatever it needs: the core and every backend this build has.
configure_file(otslam/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tools/otslam/version.h)

add_executable(otslam
  otslam/main.cc
  otslam/backends.cc
  otslam/cmd_backends.cc
  # Markers: detection.
  otslam/cmd_detect.cc

  # Markers: printing and camera calibration.
  otslam/cmd_markers.cc
  otslam/cmd_calibrate.cc

  # Simulator.

  # Mission.
  otslam/cmd_run.cc
  otslam/scenario_run.cc
  otslam/run_truth.cc

  # Robot servers.
  otslam/cmd_robotd.cc
  otslam/cmd_characterize.cc

  # Navigation.
  otslam/navigate_run.cc

)
target_include_directories(otslam PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(otslam PRIVATE otslam_core otslam_hal CLI11::CLI11)
otslam_warnings(otslam)
# The libraries' writable pages made present in one call each before they are relocated
# (otslam/prefault_audit.cc): a fiftieth of a simulated run's CPU time. Found beside the program
# as the plugin modules are (bin/../lib/otslam installed, tools/../lib/otslam in a build tree).
# Not under the sanitizers, whose run-time libraries want to be the first loaded, nor with
# OTSLAM_PREFAULT off (heaptrack's preload crashes beside any audit module, glibc 2.36).
if(OTSLAM_PREFAULT AND NOT OTSLAM_SANITIZE AND NOT OTSLAM_FUZZ)
  otslam_module(prefault FOR otslam SOURCES otslam/prefault_audit.cc)
  set_target_properties(otslam_prefault PROPERTIES LINKER_LANGUAGE C)
  # LINK_FLAGS, single-quoted for the shell: target_link_options mangles the "$" of $ORIGIN.
  set_property(TARGET otslam APPEND_STRING PROPERTY LINK_FLAGS
               " '-Wl,--audit=$ORIGIN/../lib/otslam/libotslam_prefault.so'")
endif()
# Simulator.
if(TARGET otslam_sim)
  target_sources(otslam PRIVATE otslam/cmd_fit_motion.cc)
  target_link_libraries(otslam PRIVATE otslam_sim)
  target_compile_definitions(otslam PRIVATE OTSLAM_HAVE_SIM=1)
  target_sources(otslam PRIVATE otslam/cmd_render.cc)
endif()

# Raspberry Pi and remote backends.
target_link_libraries(otslam PRIVATE otslam_pi otslam_remote)

