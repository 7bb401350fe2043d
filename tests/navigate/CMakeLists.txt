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
