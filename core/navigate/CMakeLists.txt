# Navigation in a saved map: the layout and occupancy grid, path planning, relocalisation from
# any pose, route following with the timed primitives and change detection (issue 7). Tests
# against the simulator, renderer and detector are in tests/navigate.
target_sources(otslam_core PRIVATE layout.cc occupancy_grid.cc planner.cc relocalise.cc
                                   look_around.cc route_follower.cc
                                   navigate_options.cc navigate_mission.cc route_picture.cc
                                   change_detection.cc)
otslam_test(core_navigate_test SOURCES test_arena.cc planner_test.cc relocalise_test.cc
                                      change_detection_test.cc
            LINK otslam_core)
