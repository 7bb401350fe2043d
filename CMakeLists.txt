# otslam: SLAM with order-type markers for a skid-steer camera robot, with a deterministic
# simulator and a Raspberry Pi backend behind one HAL. Layers (a lower one never links a higher):
#   otslam_hal   interfaces only            (OpenCV core for images)
#   otslam_core  the thinking               (Eigen, OpenCV, Ceres, yaml-cpp, nlohmann_json)
#   otslam_sim   simulated robot            (core, hal, Box2D, OSMesa)
#   otslam_pi    Raspberry Pi robot         (hal, libgpiod, libcamera)
#   tools/       the otslam program         (whatever it needs)
cmake_minimum_required(VERSION 3.25)
project(otslam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OTSLAM_WERROR "Treat warnings as errors" ON)
option(OTSLAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OTSLAM_BUILD_SIM "Build the simulator backend (Box2D, OSMesa)" ON)
option(OTSLAM_BUILD_TESTS "Build the GoogleTest suites" ON)

include(cmake/otslam.cmake)

find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(Ceres 2.0 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(nlohmann_json 3.2 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)

if(OTSLAM_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

add_subdirectory(hal)
add_subdirectory(core)
add_subdirectory(tools)
if(OTSLAM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
