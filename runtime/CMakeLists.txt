# Header-only numeric runtime: model data, reference algorithms, planner.
add_library(mbgen_runtime INTERFACE)
add_library(mbgen::runtime ALIAS mbgen_runtime)
target_include_directories(mbgen_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Boost.Odeint (header-only) for simulate.hpp
find_package(Boost 1.74 REQUIRED)
target_link_libraries(mbgen_runtime INTERFACE Eigen3::Eigen Boost::headers)
target_compile_features(mbgen_runtime INTERFACE cxx_std_17)
set_target_properties(mbgen_runtime PROPERTIES EXPORT_NAME runtime)

install(TARGETS mbgen_runtime EXPORT mbgenTargets)
install(DIRECTORY mbgen DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

# Direct collocation on Ipopt (collocation.hpp). Debian's coinor-libipopt-dev ships
# only ipopt.pc, so pkg-config finds it. A target of its own, used in this tree by
# the studies, tests and benchmarks: mbgen::runtime and the installed package stay
# free of Ipopt (an outside project that includes collocation.hpp links ipopt itself).
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(mbgen_collocation INTERFACE)
add_library(mbgen::collocation ALIAS mbgen_collocation)
target_link_libraries(mbgen_collocation INTERFACE mbgen::runtime PkgConfig::IPOPT)
