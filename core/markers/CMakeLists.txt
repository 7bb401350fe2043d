target_sources(otslam_core PRIVATE
  marker_model.cc order_type.cc pose.cc local_threshold.cc edge_lines.cc square_interior.cc
  detector.cc edge_sharpness.cc region_borders.cc)
otslam_test(core_markers_test SOURCES marker_model_test.cc order_type_test.cc pose_test.cc
            edge_sharpness_test.cc edge_lines_test.cc
            LINK otslam_core opencv_imgcodecs)
otslam_test(core_detector_test SOURCES detector_test.cc square_interior_test.cc
            local_threshold_test.cc region_borders_test.cc
            LINK otslam_core otslam_test_support opencv_imgcodecs)
otslam_test(core_detector_quality_test SOURCES detector_quality_test.cc
            LINK otslam_test_support LABELS quality)
