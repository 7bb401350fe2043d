target_sources(otslam_core PRIVATE camera_model.cc calibration.cc)
otslam_test(core_camera_test SOURCES camera_model_test.cc LINK otslam_core)

# Rendered chessboard photos through a known camera, for the calibration tests (here and in
# tests/): test support, never linked into otslam_core.
if(OTSLAM_BUILD_TESTS)
  add_library(otslam_chessboard_photos STATIC chessboard_photos.cc)
  target_link_libraries(otslam_chessboard_photos PUBLIC otslam_core)
  otslam_warnings(otslam_chessboard_photos)
  otslam_test(core_calibration_test SOURCES calibration_test.cc
              LINK otslam_chessboard_photos opencv_imgcodecs)
endif()
