# Benchmarks: built, never run by ctest. Each prints the figures the README quotes.
add_executable(mission_sweep mission_sweep.cc)
target_link_libraries(mission_sweep PRIVATE nlohmann_json::nlohmann_json)
otslam_warnings(mission_sweep)
