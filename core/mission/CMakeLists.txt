target_sources(otslam_core PRIVATE scenario.cc evaluate.cc report.cc)
otslam_test(core_mission_test SOURCES scenario_test.cc evaluate_test.cc report_test.cc
            LINK otslam_core)
