# Benchmarks: built, never run by ctest. Each prints the figures the README quotes.
add_executable(mission_sweep mission_sweep.cc)
target_link_libraries(mission_sweep PRIVATE nlohmann_json::nlohmann_json)
otslam_warnings(mission_sweep)

# Map optimisations on synthetic scenes (thesis size and 1000 markers / 5000 photos).
add_executable(optimise_bench optimise_bench.cc)
target_link_libraries(optimise_bench PRIVATE otslam_synthetic)
otslam_warnings(optimise_bench)
