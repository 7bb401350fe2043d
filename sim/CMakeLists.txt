# The simulated robot behind hal::Robot: world files, Box2D skid-steer physics, the OSMesa camera,
# the ultrasonic sensor and the battery. It may use the core's marker and camera models (one
# source of truth for what the detector will read); the core never includes sim/.
find_package(box2d 2.4 CONFIG REQUIRED)
# Link OSMesa directly and never find_package(OpenGL): libGL/libOpenGL before libOSMesa binds the
# gl* calls to GLVND and the renderer crashes.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)

add_library(otslam_sim STATIC world.cc)
target_include_directories(otslam_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(otslam_sim PUBLIC otslam_core otslam_hal box2d::box2d PkgConfig::OSMESA
                                        PkgConfig::GLU)
otslam_warnings(otslam_sim)

# World files and rendering.
target_sources(otslam_sim PRIVATE world_loader.cc lighting.cc procedural_texture.cc camera_mount.cc
                                  camera_warp.cc sensor_effects.cc gl_scene.cc mipmap.cc
                                  top_down.cc renderer.cc marker_regions.cc)
# The procedural textures run once per texel (a million for the thesis arena): optimised in
# every configuration, or a debug build's first photo takes over a second.
set_source_files_properties(procedural_texture.cc PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Debug>:-O2>")
otslam_test(sim_world_loader_test SOURCES world_loader_test.cc LINK otslam_sim)
otslam_test(sim_renderer_test SOURCES renderer_test.cc camera_mount_test.cc marker_regions_test.cc
            mipmap_test.cc procedural_texture_test.cc LINK otslam_sim)

# Robot model, physics, sensors and the sim backend.
target_sources(otslam_sim PRIVATE robot_model.cc battery.cc skid_steer.cc sim_robot.cc
               square_room.cc motion_experiment.cc sim_config.cc
               nelder_mead.cc motion_fit.cc fixed_camera.cc overhead_rig.cc random_streams.cc)
otslam_test(sim_robot_test SOURCES robot_model_test.cc skid_steer_test.cc sim_robot_test.cc
            sim_config_test.cc motion_experiment_test.cc motion_fit_test.cc sim_camera_test.cc
            LINK otslam_sim)
# The overhead camera's tables against the true poses of the same runs: the rig of
# core/motion/overhead_rig.h on the simulator, its FixedCamera, the renderer and the detector.
otslam_test(sim_characterization_test SOURCES overhead_rig_test.cc LINK otslam_sim
            LABELS heavy)

otslam_test(sim_world_test SOURCES world_test.cc LINK otslam_sim)

# Navigation: the world as a layout and a map, for planning on the true room and for tests.
target_sources(otslam_sim PRIVATE nav_layout.cc)

# Faults injected behind the HAL (a scenario's faults: section).
target_sources(otslam_sim PRIVATE faults.cc photo_faults.cc)
otslam_test(sim_faults_test SOURCES faults_test.cc photo_faults_test.cc random_streams_test.cc
            LINK otslam_sim)
