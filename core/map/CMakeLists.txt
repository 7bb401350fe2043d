pkg_check_modules(MAP_CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg)
target_sources(otslam_core PRIVATE frames.cc map.cc map_file.cc map_picture.cc)
target_link_libraries(otslam_core PRIVATE PkgConfig::MAP_CAIRO)

# Synthetic scenes (true markers, a robot loop, detections made with the real camera model):
# test and benchmark data for the map and both optimisations, never part of a run.
add_library(otslam_synthetic STATIC synthetic_scene.cc)
target_link_libraries(otslam_synthetic PUBLIC otslam_core)
otslam_warnings(otslam_synthetic)

otslam_test(core_map_test SOURCES frames_test.cc map_test.cc map_file_test.cc map_picture_test.cc
            LINK otslam_core otslam_synthetic opencv_imgcodecs)
