# The core: everything that thinks. It links no backend (no Box2D, OSMesa, libgpiod, libcamera);
# tests/dependency_rule_test.sh checks that this stays true.
otslam_library(otslam_core
  SOURCES
    io/input_error.cc io/yaml_fields.cc io/atomic_file.cc
    util/log.cc
    geometry/pose2.cc
    camera/camera_model.cc
    markers/marker_model.cc
  PUBLIC_LINK otslam_hal Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d yaml-cpp
              nlohmann_json::nlohmann_json Ceres::ceres)

otslam_test(core_test
  SOURCES
    io/yaml_fields_test.cc io/atomic_file_test.cc
    geometry/pose2_test.cc
    camera/camera_model_test.cc
    markers/marker_model_test.cc
  LINK otslam_core opencv_imgcodecs)
