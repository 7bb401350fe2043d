target_sources(otslam_core PRIVATE views.cc thesis_method.cc joint_method.cc optimised_file.cc)
otslam_test(core_optimise_test SOURCES optimise_test.cc optimised_file_test.cc
            LINK otslam_core otslam_synthetic)
