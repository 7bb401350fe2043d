target_sources(otslam_core PRIVATE localise.cc)
otslam_test(core_localise_test SOURCES localise_test.cc LINK otslam_core)
