target_sources(otslam_core PRIVATE pose2.cc)
otslam_test(core_geometry_test SOURCES pose2_test.cc LINK otslam_core)
