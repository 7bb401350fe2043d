target_sources(otslam_core PRIVATE localise.cc map_fix.cc)
otslam_test(core_localise_test SOURCES localise_test.cc map_fix_test.cc LINK otslam_core)
