target_sources(otslam_core PRIVATE input_error.cc yaml_fields.cc atomic_file.cc)

# Image files: PNG encoded here (libpng), any format read and written through OpenCV's codecs
# in a module loaded on first use (a run that writes only its own pictures never loads them).
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
target_sources(otslam_core PRIVATE png.cc image_file.cc)
target_link_libraries(otslam_core PRIVATE PkgConfig::LIBPNG)
# cairo draws the pictures; io/cairo_image.h hands its pixels and bytes to the rest.
pkg_check_modules(IO_CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg)
target_sources(otslam_core PRIVATE cairo_image.cc)
target_link_libraries(otslam_core PRIVATE PkgConfig::IO_CAIRO)
otslam_module(image_codecs FOR otslam_core SOURCES image_codecs_module.cc LINK opencv_imgcodecs opencv_core)

otslam_test(core_io_test SOURCES yaml_fields_test.cc atomic_file_test.cc png_test.cc
                                 image_file_test.cc cairo_image_test.cc
            LINK otslam_core opencv_imgcodecs PkgConfig::IO_CAIRO)
