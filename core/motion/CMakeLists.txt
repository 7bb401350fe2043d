# The thesis's motion characterisation (section 3.6) that is not the simulator's: its measured
# tables and the bar, the arithmetic of a run, and the overhead-camera rig that measures the
# robot (simulated or real) through the HAL.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/thesis_motion_tables.csv OTSLAM_MOTION_TABLES_CSV)
configure_file(motion_tables_data.cc.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/core/motion/motion_tables_data.cc @ONLY)
target_sources(otslam_core PRIVATE motion_tables.cc motion_measure.cc overhead_rig.cc
               ${CMAKE_CURRENT_BINARY_DIR}/generated/core/motion/motion_tables_data.cc)
otslam_test(core_motion_test SOURCES motion_tables_test.cc overhead_rig_test.cc LINK otslam_core)
