# libFuzzer targets, one per parser or decoder that reads what a user or a network peer wrote
# (docs/reliability.md). Built only by the fuzz preset (clang, OTSLAM_FUZZ); tools/fuzz.sh runs
# each for a bounded time on its seed corpus in tests/data/fuzz/<target>/. A crash it finds is
# fixed and its input kept as a regression case in the normal suite (tests/fuzz_regression_test.cc).
add_custom_target(otslam_fuzzers)

# otslam_fuzz_target(NAME LINK ...): NAME_fuzz from NAME_fuzz.cc.
function(otslam_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LINK" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cc)
  target_link_libraries(${name}_fuzz PRIVATE ${ARG_LINK})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  otslam_warnings(${name}_fuzz)
  add_dependencies(otslam_fuzzers ${name}_fuzz)
endfunction()

otslam_fuzz_target(world LINK otslam_sim)
otslam_fuzz_target(scenario LINK otslam_core)
otslam_fuzz_target(robot_model LINK otslam_sim)
otslam_fuzz_target(sim_config LINK otslam_sim)
otslam_fuzz_target(pi_config LINK otslam_pi)
otslam_fuzz_target(camera_file LINK otslam_core)
otslam_fuzz_target(map LINK otslam_core)
otslam_fuzz_target(protocol LINK otslam_remote otslam_pi_fakes)
otslam_fuzz_target(detector LINK otslam_core)
