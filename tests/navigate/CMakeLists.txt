# Navigation against the real parts: worlds loaded from their files, photos rendered by the
# simulator's OSMesa camera, markers found by the detector, motion by the Box2D robot.
# Rendering costs ~50 ms a photo in a debug build: the sweeps are labelled heavy.
otslam_test(navigate_relocalise_render_test SOURCES relocalise_render_test.cc LINK otslam_sim
            LABELS heavy)
otslam_test(navigate_look_around_test SOURCES look_around_test.cc LINK otslam_sim LABELS heavy)
otslam_test(navigate_motion_tables_test SOURCES motion_tables_test.cc LINK otslam_sim
            LABELS heavy)
otslam_test(navigate_route_follower_test SOURCES route_follower_test.cc LINK otslam_sim
            LABELS heavy)

# The navigate and relocalise scenarios through the program, at their own seeds (a minute or two
# in a debug build). Runs the program itself, so not under a cross-build emulator.
if(NOT CMAKE_CROSSCOMPILING)
  otslam_test(navigate_scenarios_test SOURCES navigate_scenarios_test.cc LINK otslam_core
              LABELS scenario TIMEOUT 900)
  target_compile_definitions(navigate_scenarios_test PRIVATE OTSLAM_BINARY="$<TARGET_FILE:otslam>")
  add_dependencies(navigate_scenarios_test otslam)
endif()
