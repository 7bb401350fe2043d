target_sources(otslam_core PRIVATE camera_model.cc calibration.cc)
otslam_test(core_camera_test SOURCES camera_model_test.cc LINK otslam_core)
