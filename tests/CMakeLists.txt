# Suites that span modules: the command line as a user meets it, and the layering rule.
otslam_test(cli_test SOURCES cli_test.cc LINK otslam_core)
target_compile_definitions(cli_test PRIVATE OTSLAM_BINARY="$<TARGET_FILE:otslam>")
add_dependencies(cli_test otslam)

# The core must not depend on any backend: no backend header included, no backend library in the
# core's own test binary (which links the core and nothing else of ours).
add_test(NAME dependency_rule
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dependency_rule_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:core_test>)
