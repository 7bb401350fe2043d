# The core: everything that thinks. It links no backend (no Box2D, OSMesa, libgpiod, libcamera);
# the dependency_rule test checks that this stays true. Each module adds its sources and tests
# from its own folder.
add_library(otslam_core STATIC)
target_include_directories(otslam_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(otslam_core PUBLIC
  otslam_hal Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d yaml-cpp
  nlohmann_json::nlohmann_json Ceres::ceres)
otslam_warnings(otslam_core)

add_subdirectory(io)
add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(camera)
add_subdirectory(markers)
add_subdirectory(print)
add_subdirectory(map)
add_subdirectory(optimise)
add_subdirectory(localise)
add_subdirectory(explore)
add_subdirectory(mission)
add_subdirectory(navigate)
add_subdirectory(motion)
