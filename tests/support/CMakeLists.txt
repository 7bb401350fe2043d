# Shared by the detector's tests, its benchmark and other suites that need photos with ground truth.
otslam_library(otslam_test_support SOURCES marker_scene.cc detection_scoring.cc detector_quality.cc
               PUBLIC_LINK otslam_core opencv_imgproc)
