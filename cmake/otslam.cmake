# Build settings shared by every otslam target, and helpers to declare libraries and tests.

# Determinism: gcc would contract a*b+c into FMA at -O2/-O3 on some targets, changing the last
# bits of Box2D and of our own floating-point code between builds.
add_compile_options(-ffp-contract=off)

if(OTSLAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Fuzzing (clang only): every library gets libFuzzer's coverage instrumentation and the
# sanitizers; only the fuzz targets link libFuzzer's main (tests/fuzz/CMakeLists.txt).
if(OTSLAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OTSLAM_FUZZ needs clang (cmake --preset fuzz)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to our own targets only; third-party headers come in as SYSTEM includes.
function(otslam_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  # gcc 12 reports false -Wrestrict errors inside std::string concatenation at -O2
  # (GCC bug 105329); the warning stays on for other compilers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(OTSLAM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# otslam_library(NAME SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
# Headers are included by their path from the repository root: #include "core/markers/order_type.h".
function(otslam_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK})
  otslam_warnings(${name})
endfunction()

# otslam_test(NAME SOURCES ... LINK ... [LABELS ...])
# One GoogleTest executable; its cases are registered with ctest one by one (natively).
function(otslam_test name)
  if(NOT OTSLAM_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LINK;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OTSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  otslam_warnings(${name})
  if(CMAKE_CROSSCOMPILING)
    # Under qemu-user every process takes about a second of CPU to start (OpenCV and libcamera
    # load some 150 libraries): one ctest entry per executable, not one per case. The timeout,
    # a budget per case natively, then covers a whole executable running 15 to 40 times slower
    # (core_calibration_test: 53 s of CPU emulated, 2.4 s natively in debug) on a machine that
    # may be shared: four times the native budget.
    math(EXPR emulated_timeout "4 * ${ARG_TIMEOUT}")
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${emulated_timeout} LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
  endif()
endfunction()

# otslam_module(NAME FOR TARGET SOURCES ... LINK ...)
# A plugin module libotslam_NAME.so (core/util/plugin.h), loaded by the program only when a
# command needs it: for libraries whose loading would slow down every run (OpenCV's image
# codecs and video I/O bring about 190 shared libraries). Built into the build tree's lib/otslam,
# installed into lib/otslam; TARGET, the library that loads it, depends on it, so whatever links
# TARGET has it built.
set(OTSLAM_MODULE_DIR ${PROJECT_BINARY_DIR}/lib/otslam)
function(otslam_module name)
  cmake_parse_arguments(ARG "" "FOR" "SOURCES;LINK" ${ARGN})
  set(target otslam_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARG_LINK})
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${OTSLAM_MODULE_DIR}
                                             CXX_VISIBILITY_PRESET hidden)
  otslam_warnings(${target})
  install(TARGETS ${target} LIBRARY DESTINATION lib/otslam)
  set_property(GLOBAL APPEND PROPERTY OTSLAM_MODULES ${OTSLAM_MODULE_DIR}/lib${target}.so)
  add_dependencies(${ARG_FOR} ${target})
endfunction()
