target_sources(otslam_core PRIVATE motion_table.cc explore_options.cc states.cc box_clearance.cc
                                   explorer.cc)
otslam_test(core_explore_test SOURCES advance_drift_test.cc motion_table_test.cc
            explore_options_test.cc states_test.cc loop_area_test.cc
            box_clearance_test.cc
            LINK otslam_core)
