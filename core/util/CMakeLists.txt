target_sources(otslam_core PRIVATE log.cc plugin.cc)
target_link_libraries(otslam_core PRIVATE ${CMAKE_DL_LIBS})
# Where tests and benchmarks, which run from other directories than tools/, find the modules.
set_source_files_properties(plugin.cc DIRECTORY ${PROJECT_SOURCE_DIR}/core PROPERTIES
                            COMPILE_DEFINITIONS OTSLAM_PLUGIN_BUILD_DIR="${OTSLAM_MODULE_DIR}")
