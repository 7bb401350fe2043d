target_sources(otslam_core PRIVATE log.cc)
