target_sources(otslam_core PRIVATE input_error.cc yaml_fields.cc atomic_file.cc)
otslam_test(core_io_test SOURCES yaml_fields_test.cc atomic_file_test.cc LINK otslam_core)
