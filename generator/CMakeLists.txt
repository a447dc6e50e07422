# The generator library (model loading, validation, symbolic derivation,
# emission) and the `mbgen` command-line tool. Sources are picked up by glob
# so that each concern can live in its own file (generator/<concern>.cpp).
file(GLOB MBGEN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
                                               ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER MBGEN_CORE_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")

add_library(mbgen_core STATIC ${MBGEN_CORE_SOURCES})
add_library(mbgen::core ALIAS mbgen_core)
target_include_directories(mbgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(mbgen_core PUBLIC cxx_std_17)
# The generator computes model parameters (anthropometric scaling, inertia
# shifts) in double before they become exact constants, so the emitted headers
# are byte-identical only if that arithmetic rounds the same everywhere: no
# fused multiply-add contraction (GCC contracts by default wherever the target
# has FMA, e.g. -march=native or aarch64).
target_compile_options(mbgen_core PRIVATE -ffp-contract=off)
target_compile_definitions(mbgen_core PRIVATE
  MBGEN_VERSION="${PROJECT_VERSION}"
  MBGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(mbgen_core
  PUBLIC mbgen::runtime mbgen::generated Eigen3::Eigen fmt::fmt PkgConfig::GINAC
  PRIVATE yaml-cpp tinyxml2::tinyxml2 mbgen_warnings)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
target_link_libraries(mbgen_core PRIVATE OpenSSL::Crypto)
target_link_libraries(mbgen_core PUBLIC CLI11::CLI11)

add_executable(mbgen main.cpp)
add_executable(mbgen::mbgen ALIAS mbgen)
target_link_libraries(mbgen PRIVATE mbgen::core mbgen_warnings)
set_target_properties(mbgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(mbgen PRIVATE MBGEN_VERSION="${PROJECT_VERSION}")

# Only the tool is installed; mbgen_core is linked into it statically.
install(TARGETS mbgen EXPORT mbgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
