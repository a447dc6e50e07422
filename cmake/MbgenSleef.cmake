# SLEEF for the emitted headers' vectorised sin/cos (MBGEN_USE_SLEEF, model_info.hpp).
#   MBGEN_SLEEF_FOUND     SLEEF's pkg-config module exists (target PkgConfig::SLEEF)
#   MBGEN_HOST_RUNS_AVX2  this machine compiles and runs -mavx2 code, so tests and
#                         benchmarks built with -mavx2 can run here
include_guard(GLOBAL)
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::SLEEF)
  pkg_check_modules(SLEEF QUIET IMPORTED_TARGET GLOBAL sleef)
endif()
if(TARGET PkgConfig::SLEEF)
  set(MBGEN_SLEEF_FOUND ON)
else()
  set(MBGEN_SLEEF_FOUND OFF)
endif()
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -mavx2)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" MBGEN_HOST_RUNS_AVX2)
unset(CMAKE_REQUIRED_FLAGS)
