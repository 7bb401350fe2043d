# Navigation in a saved map: the layout and occupancy grid, path planning, relocalisation from
# any pose, route following with the timed primitives and change detection (issue 7).
target_sources(otslam_core PRIVATE layout.cc occupancy_grid.cc planner.cc)
otslam_test(core_navigate_test SOURCES planner_test.cc LINK otslam_core)
