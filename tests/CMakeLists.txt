# Suites that span modules: the command line as a user meets it, and the layering rule.
# How the tests start the program: OTSLAM_BINARY="${otslam_command}". In a cross build it runs
# through the same emulator (qemu-user) as the test itself.
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " otslam_run_prefix)
string(STRIP "${otslam_run_prefix} $<TARGET_FILE:otslam>" otslam_command)

otslam_test(cli_test SOURCES cli_test.cc LINK otslam_core)
target_compile_definitions(cli_test PRIVATE OTSLAM_BINARY="${otslam_command}")
add_dependencies(cli_test otslam)

# The core must not depend on any backend: no backend header included in core/ or the hal/
# interfaces, and no backend library in what otslam_core and otslam_hal link.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/core_links.txt
     CONTENT "otslam_core: $<TARGET_PROPERTY:otslam_core,LINK_LIBRARIES>\notslam_hal: $<TARGET_PROPERTY:otslam_hal,LINK_LIBRARIES>\n")
add_test(NAME dependency_rule
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dependency_rule_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/core_links.txt)

# What the program loads at start: OpenCV's image codecs and video I/O (about 190 shared
# libraries, a fifth of a whole simulated run) only as modules, when a command needs them
# (core/util/plugin.h). ldd runs the target's loader: native builds only.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME startup_libraries
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/startup_libraries_test.sh $<TARGET_FILE:otslam>)
endif()

# Printing and calibration commands, end to end.
otslam_test(cli_markers_calibrate_test SOURCES cli_markers_calibrate_test.cc
            LINK otslam_chessboard_photos opencv_imgcodecs)
target_compile_definitions(cli_markers_calibrate_test PRIVATE OTSLAM_BINARY="${otslam_command}")
add_dependencies(cli_markers_calibrate_test otslam)

# Navigation against the real simulator, renderer and detector (core/navigate).
if(TARGET otslam_sim)
  add_subdirectory(navigate)
endif()

# The mission end to end with the real simulator, detector, map and optimisers (two seeds and a
# killed run; the 20-seed sweep is bench/mission_sweep). Runs the program itself (fork, exec,
# SIGKILL), so not under a cross-build emulator.
if(OTSLAM_BUILD_SIM AND NOT CMAKE_CROSSCOMPILING)
  otslam_test(scenario_run_test SOURCES scenario_run_test.cc LINK otslam_core LABELS scenario
              TIMEOUT 900)
  target_compile_definitions(scenario_run_test PRIVATE OTSLAM_BINARY="$<TARGET_FILE:otslam>")
  add_dependencies(scenario_run_test otslam)

  # A whole exploration through robotd and the remote backend against the in-process run.
  otslam_test(remote_exploration_test SOURCES remote_exploration_test.cc LINK otslam_core
              LABELS scenario TIMEOUT 900)
  target_compile_definitions(remote_exploration_test
                             PRIVATE OTSLAM_BINARY="$<TARGET_FILE:otslam>")
  add_dependencies(remote_exploration_test otslam)

  # The fault scenarios (scenarios/faults/), one short run each.
  otslam_test(fault_scenarios_test SOURCES fault_scenarios_test.cc LINK otslam_core otslam_sim
              LABELS heavy
              TIMEOUT 600)
  target_compile_definitions(fault_scenarios_test PRIVATE OTSLAM_BINARY="$<TARGET_FILE:otslam>")
  add_dependencies(fault_scenarios_test otslam)
endif()

# `otslam characterize` on a real robot without one: its refusals, and that the robot is never
# opened when the overhead camera or an option is wrong.
otslam_test(cli_characterize_test
            SOURCES cli_characterize_test.cc ${PROJECT_SOURCE_DIR}/tools/otslam/cmd_characterize.cc
            LINK otslam_core otslam_pi CLI11::CLI11)
if(TARGET otslam_sim)
  target_link_libraries(cli_characterize_test PRIVATE otslam_sim)
  target_compile_definitions(cli_characterize_test PRIVATE OTSLAM_HAVE_SIM=1)
endif()

# Broken input files through the real program: exit code 2 and one clear message each.
otslam_test(cli_bad_input_test SOURCES cli_bad_input_test.cc LINK otslam_core opencv_imgcodecs)
target_compile_definitions(cli_bad_input_test PRIVATE OTSLAM_BINARY="${otslam_command}"
                                                      OTSLAM_TEST_WITH_SIM=$<BOOL:${OTSLAM_BUILD_SIM}>)
add_dependencies(cli_bad_input_test otslam)

# The inputs the fuzzers found crashing a parser (tests/fuzz, tools/fuzz.sh), fed to it again.
# TIMEOUT: one of them hung a parser; each takes milliseconds.
otslam_test(fuzz_findings_test SOURCES fuzz_findings_test.cc LINK otslam_core TIMEOUT 10)
