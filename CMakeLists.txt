cmake_minimum_required(VERSION 3.22)
project(mbgen VERSION 0.1.0 LANGUAGES CXX)

# Tests and tools only when mbgen is the top-level project (fmt's trick).
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(MBGEN_MASTER_PROJECT ON)
else()
  set(MBGEN_MASTER_PROJECT OFF)
endif()

option(MBGEN_BUILD_TESTS "Build the GoogleTest suite" ${MBGEN_MASTER_PROJECT})
option(MBGEN_BUILD_BENCH "Build the benchmarks under bench/" OFF)
# the test build only runs the benchmarks' cross-checks and smoke runs, which measure nothing:
# -O0 there compiles them in a quarter of the time (scripts/bench builds them as measured)
option(MBGEN_BENCH_SMOKE_BUILD "Compile the benchmarks at -O0 (for their cross-checks only)" OFF)
# The tests check numbers, not speed: a build that only runs them (scripts/run-tests) compiles
# their own sources at a lower level, after the build type's flags (the last -O wins)
set(MBGEN_TEST_OPT "" CACHE STRING "Optimisation flag for the test suite's sources, e.g. -O1 (empty: the build type's)")
option(MBGEN_WERROR "Treat compiler warnings as errors" OFF)
option(MBGEN_BUILD_FUZZERS "Build the libFuzzer harnesses under tests/fuzz/ (clang; see scripts/fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)

# Warnings are PRIVATE to each of our targets.
add_library(mbgen_warnings INTERFACE)
target_compile_options(mbgen_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${MBGEN_WERROR}>:-Werror>)
# GCC 12 with -march=native on an AVX-512 machine warns inside its own intrinsics headers
# when Eigen inlines them: -W(maybe-)uninitialized on _mm256_undefined_pd (GCC bug 105593)
# and -Warray-bounds on the masked 512-bit loads Eigen uses for 3-vectors; both fixed in
# GCC 13. Only such builds (scripts/bench's second one) lose these three warnings.
string(CONCAT mbgen_all_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13
   AND mbgen_all_flags MATCHES "-march=native")
  target_compile_options(mbgen_warnings INTERFACE -Wno-uninitialized -Wno-maybe-uninitialized -Wno-array-bounds)
endif()

# mbgen_add_model() and the templates it passes to `mbgen generate`. In this
# build it runs mbgen-generator (generator/: the verbs without the studies), so
# that the studies can be compiled against headers generated from models/.
include(GNUInstallDirs)
set(MBGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mbgen)
set(MBGEN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/mbgen)
set(MBGEN_INSTALL_TEMPLATEDIR ${MBGEN_INSTALL_DATADIR}/templates)
set_property(GLOBAL PROPERTY MBGEN_TEMPLATES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/templates)
set_property(GLOBAL PROPERTY MBGEN_GENERATOR_TARGET mbgen_generator)
include(MbgenAddModel)

# The executables find templates/, models/ and data/ relative to themselves
# (generator/support/resources.hpp): P/bin/mbgen reads P/share/mbgen, and
# build/mbgen reads build/share/mbgen, which links to the source folders.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/mbgen)
foreach(folder templates models data)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${PROJECT_BINARY_DIR}/share/mbgen/${folder} SYMBOLIC)
endforeach()
# MBGEN_SLEEF_FOUND, MBGEN_HOST_RUNS_AVX2: whether tests/ and bench/ also build a SLEEF variant
include(MbgenSleef)

add_subdirectory(runtime)
add_subdirectory(generator)
include(MbgenGenerated)
add_subdirectory(studies)

# Installed: the mbgen tool, its templates, models and data, the runtime and shipped headers,
# and a package config so that find_package(mbgen) gives mbgen::mbgen,
# mbgen::runtime, mbgen::generated and mbgen_add_model().
include(CMakePackageConfigHelpers)
install(DIRECTORY templates/ DESTINATION ${MBGEN_INSTALL_TEMPLATEDIR} FILES_MATCHING PATTERN "*.in")
# the shipped models and the data the studies read, beside the templates
install(DIRECTORY models/ DESTINATION ${MBGEN_INSTALL_DATADIR}/models
  FILES_MATCHING PATTERN "*.yaml" PATTERN "*.urdf" PATTERN "*.md" PATTERN "*.txt")
install(DIRECTORY data/winter data/anthropometry DESTINATION ${MBGEN_INSTALL_DATADIR}/data)
install(EXPORT mbgenTargets NAMESPACE mbgen:: DESTINATION ${MBGEN_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/mbgenConfig.cmake.in ${PROJECT_BINARY_DIR}/mbgenConfig.cmake
  INSTALL_DESTINATION ${MBGEN_INSTALL_CMAKEDIR}
  PATH_VARS MBGEN_INSTALL_TEMPLATEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mbgenConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mbgenConfig.cmake ${PROJECT_BINARY_DIR}/mbgenConfigVersion.cmake
  cmake/MbgenAddModel.cmake DESTINATION ${MBGEN_INSTALL_CMAKEDIR})

if(MBGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MBGEN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(MBGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
