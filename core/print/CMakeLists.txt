# Printable pages (markers, calibration chessboards) drawn with cairo. cairo stays private to
# the core: nothing outside this folder includes its headers.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg)
target_sources(otslam_core PRIVATE page.cc page_render.cc)
target_link_libraries(otslam_core PRIVATE PkgConfig::CAIRO)
otslam_test(core_print_test SOURCES page_test.cc page_render_test.cc LINK otslam_core
            opencv_imgcodecs)
