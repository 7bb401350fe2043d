# Benchmarks: built, never run by ctest. Each prints the figures the README quotes.
add_executable(mission_sweep mission_sweep.cc)
target_link_libraries(mission_sweep PRIVATE nlohmann_json::nlohmann_json)
otslam_warnings(mission_sweep)

# Navigation: constant against variable advance over many seeds (issue 7).
add_executable(navigate_sweep navigate_sweep.cc)
target_link_libraries(navigate_sweep PRIVATE nlohmann_json::nlohmann_json)
otslam_warnings(navigate_sweep)

# Map optimisations on synthetic scenes (thesis size and 1000 markers / 5000 photos).
add_executable(optimise_bench optimise_bench.cc)
target_link_libraries(optimise_bench PRIVATE otslam_synthetic)
otslam_warnings(optimise_bench)

# The detector against AprilTag 3 and OpenCV ArUco on the same rendered poses.
find_package(OpenCV 4 REQUIRED COMPONENTS aruco)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
add_executable(detector_bench detector_bench.cc)
target_link_libraries(detector_bench PRIVATE otslam_test_support opencv_aruco opencv_imgcodecs
                      PkgConfig::APRILTAG)
otslam_warnings(detector_bench)

# Simulator: rendering (Google Benchmark).
find_package(benchmark REQUIRED)
if(TARGET otslam_sim)
  add_executable(render_bench render_bench.cc)
  target_link_libraries(render_bench PRIVATE otslam_sim benchmark::benchmark)
  target_compile_definitions(render_bench PRIVATE OTSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  otslam_warnings(render_bench)
endif()

# Simulator speed: physics steps per second and a scripted 2-minute drive with photos.
if(TARGET otslam_sim)
  add_executable(sim_bench sim_bench.cc)
  target_link_libraries(sim_bench PRIVATE otslam_sim)
  target_compile_definitions(sim_bench PRIVATE OTSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  otslam_warnings(sim_bench)
endif()
