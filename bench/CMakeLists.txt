# Benchmarks (never inside the tests, STYLE 16). Built only with -DMBGEN_BUILD_BENCH=ON;
# `scripts/bench` builds, runs and writes bench/results/ and bench/RESULTS.md.
find_package(benchmark REQUIRED)
if(MBGEN_BENCH_SMOKE_BUILD)
  add_compile_options(-O0)  # after the build type's -O3: the last -O wins
endif()
find_package(orocos_kdl REQUIRED)
# Debian's mujocoConfig.cmake (2.2.2) lists /usr/include/libqhull_r/ as an include
# directory, which libmujoco-dev does not install, so CMake rejects mujoco::mujoco.
# Find the header and library directly instead.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)

# Timings of the symbolic derivations.
add_executable(derivation_bench derivation_bench.cpp)
target_link_libraries(derivation_bench PRIVATE mbgen::cli mbgen_warnings)
target_include_directories(derivation_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # test_models.hpp

# Model writers shared by the benchmark tools.
add_library(mbgen_bench_models STATIC urdf_writer.cpp mjcf_writer.cpp chain_model.cpp)
target_link_libraries(mbgen_bench_models PUBLIC mbgen::runtime fmt::fmt PRIVATE mbgen_warnings)

add_executable(make_chain_urdf make_chain_urdf.cpp)

# `mbgen generate`'s work timed inside one process (the SymPy comparison).
add_executable(generate_inprocess generate_inprocess.cpp)
target_link_libraries(generate_inprocess PRIVATE mbgen::cli mbgen_warnings)
target_link_libraries(make_chain_urdf PRIVATE mbgen_bench_models mbgen_warnings)

# Planar chains: URDF from make_chain_urdf, headers from the freshly built `mbgen generate`.
set(MBGEN_BENCH_CHAINS 2 4 8 16 32)
set(chain_dir ${CMAKE_CURRENT_BINARY_DIR}/chains)
set(chain_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(GLOB template_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*.in)
set(chain_headers)
foreach(n IN LISTS MBGEN_BENCH_CHAINS)
  set(urdf ${chain_dir}/chain${n}.urdf)
  add_custom_command(OUTPUT ${urdf}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${chain_dir}
    COMMAND make_chain_urdf ${n} ${urdf}
    DEPENDS make_chain_urdf VERBATIM)
  set(outputs ${chain_gen_dir}/chain${n}.hpp)
  foreach(q model_info mass_matrix coriolis gravity inverse_dynamics bias forward_dynamics derivatives regressor)
    list(APPEND outputs ${chain_gen_dir}/chain${n}/${q}.hpp)
  endforeach()
  add_custom_command(OUTPUT ${outputs}
    COMMAND mbgen generate ${urdf} --out ${chain_gen_dir} --name chain${n} --params numeric
    DEPENDS mbgen ${urdf} ${template_files}
    COMMENT "mbgen generate chain${n}" VERBATIM)
  list(APPEND chain_headers ${outputs})
endforeach()
add_custom_target(bench_chain_headers DEPENDS ${chain_headers})

string(CONCAT bench_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
if(MBGEN_BENCH_SMOKE_BUILD)
  string(APPEND bench_flags " -O0")
endif()
# Generated code against KDL, MuJoCo (and the numeric RNEA once it exists).
add_executable(peers_bench peers_bench.cpp kdl_peer.cpp mujoco_peer.cpp)
add_dependencies(peers_bench bench_chain_headers)
target_include_directories(peers_bench PRIVATE ${chain_gen_dir})
target_include_directories(peers_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${MUJOCO_INCLUDE_DIR})
target_compile_definitions(peers_bench PRIVATE
  MBGEN_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MBGEN_BENCH_CHAIN_DIR="${chain_dir}")
# Debian builds liborocos-kdl for baseline x86-64, where Eigen aligns heap blocks to 16 bytes
# and frees them with free(); with -march=native (AVX) Eigen's inline code in KDL's headers
# uses 32/64-byte hand-aligned blocks instead. Objects holding KDL's Eigen members must be
# built, copied and freed by code compiled like the library, so the KDL glue is compiled
# for baseline x86-64 (it only copies vectors; the timed work is in the prebuilt library).
if(bench_flags MATCHES "-march=native" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(kdl_peer.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64;-mtune=generic")
endif()
# A random 3D tree of 44 dof (Talos' size; random-urdf.py, command in the file): the large-tree
# speed of the default forms against MuJoCo (KDL times its inverse dynamics only: not a chain).
mbgen_add_model(mbgen_bench_tree44 MODEL models/tree44.urdf NAME tree44)
# A humanoid of the same size written as vendors write them (make_humanoid_urdf.py: axes along
# x, y or z, most frames only translated, rpy 1.5708 for pi/2), as given and with --snap-angles.
mbgen_add_model(mbgen_bench_humanoid44 MODEL models/humanoid44.urdf NAME humanoid44)
mbgen_add_model(mbgen_bench_humanoid44_snap MODEL models/humanoid44.urdf NAME humanoid44_snap SNAP_ANGLES 1e-4)
target_link_libraries(peers_bench PRIVATE mbgen::cli mbgen::generated mbgen_bench_models mbgen_bench_tree44
  mbgen_bench_humanoid44 mbgen_bench_humanoid44_snap
  benchmark::benchmark ${orocos_kdl_LIBRARIES} ${MUJOCO_LIBRARY} mbgen_warnings)

# The emitted derivatives against central differences, AutoDiff and MuJoCo's
# mjd_transitionFD: chinup14 (generated/), the 32-dof chain, a random 7-dof 3D arm with
# general axes and offsets (random-urdf.py, command in the file) and the random 28-dof 3D
# tree of the tests, whose inverse_dynamics_derivatives is the loop form.
mbgen_add_model(mbgen_bench_arm7 MODEL models/arm7.urdf NAME arm7)
# A vendor-like 7-dof arm (the KUKA LBR iiwa 14's published layout: joint axes along z, frames
# twisted by +-pi/2 written 1.5708; made-up inertias), as given and with --snap-angles.
mbgen_add_model(mbgen_bench_arm7_iiwa MODEL models/arm7_iiwa.urdf NAME arm7_iiwa)
mbgen_add_model(mbgen_bench_arm7_iiwa_snap MODEL models/arm7_iiwa.urdf NAME arm7_iiwa_snap SNAP_ANGLES 1e-4)
mbgen_add_model(mbgen_bench_tree28 MODEL ${PROJECT_SOURCE_DIR}/tests/models/random_tree28.urdf NAME tree28)
add_executable(derivatives_bench derivatives_bench.cpp mujoco_peer.cpp)
add_dependencies(derivatives_bench bench_chain_headers)
target_include_directories(derivatives_bench PRIVATE ${chain_gen_dir})
target_include_directories(derivatives_bench SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_compile_definitions(derivatives_bench PRIVATE
  MBGEN_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MBGEN_BENCH_CHAIN_DIR="${chain_dir}")
target_link_libraries(derivatives_bench PRIVATE mbgen::cli mbgen::generated mbgen_bench_arm7 mbgen_bench_arm7_iiwa
  mbgen_bench_arm7_iiwa_snap mbgen_bench_tree28 mbgen_bench_models
  benchmark::benchmark ${MUJOCO_LIBRARY} mbgen_warnings)

# chinup14 and the 44-dof trees with SLEEF's vectorised sin/cos (MBGEN_USE_SLEEF), generated
# under their own names (the macro changes the inline functions) and built with -mavx2 from
# sleef_bench.cpp, once per header; timed as "Q/<model>/mbgen_sleef" beside the default headers
# when SLEEF and AVX2 are available. The trees also without SLEEF, under their own names (the
# default functions compiled with other flags must not share their symbols), from the same file:
# with -mavx2 as "Q/<model>/mbgen_avx2" and with the default flags as "Q/<model>/mbgen_tu" (a
# small translation unit of its own), the controls for what -mavx2 and the unit do to the rest.
if(MBGEN_SLEEF_FOUND AND MBGEN_HOST_RUNS_AVX2)
  mbgen_add_model(mbgen_bench_chinup14_sleef MODEL ${PROJECT_SOURCE_DIR}/models/chinup14.yaml
    NAME chinup14_sleef SLEEF)
  # (not in the test build, which only cross-checks: six more 44-dof header sets to compile there)
  if(NOT MBGEN_BENCH_SMOKE_BUILD)
    foreach(model tree44 humanoid44)
      mbgen_add_model(mbgen_bench_${model}_sleef MODEL models/${model}.urdf NAME ${model}_sleef SLEEF)
      mbgen_add_model(mbgen_bench_${model}_avx2 MODEL models/${model}.urdf NAME ${model}_avx2)
      mbgen_add_model(mbgen_bench_${model}_tu MODEL models/${model}.urdf NAME ${model}_tu)
    endforeach()
    target_compile_definitions(peers_bench PRIVATE MBGEN_BENCH_LARGE_VARIANTS=1)
  else()
    target_compile_definitions(peers_bench PRIVATE MBGEN_BENCH_LARGE_VARIANTS=0)
  endif()
  foreach(model chinup14 tree44 humanoid44)
    foreach(variant sleef avx2 tu)
      if(NOT TARGET mbgen_bench_${model}_${variant})
        continue()
      endif()
      set(id ${model}_${variant})
      add_library(mbgen_bench_run_${id} STATIC sleef_bench.cpp)
      if(NOT variant STREQUAL "tu")
        # Eigen's ABI switch: this unit shares Eigen's fixed-size instantiations with units built
        # without AVX, and the linker keeps one of each; without it one that assumes 32-byte
        # alignment can meet 16-byte aligned data (a crash in peers_bench, depending on the stack)
        target_compile_options(mbgen_bench_run_${id} PRIVATE -mavx2)
        target_compile_definitions(mbgen_bench_run_${id} PRIVATE EIGEN_MAX_ALIGN_BYTES=16)
      endif()
      target_compile_definitions(mbgen_bench_run_${id} PRIVATE
        MBGEN_BENCH_SLEEF_MODEL=${model} MBGEN_BENCH_SLEEF_ID=${id} MBGEN_BENCH_SLEEF_HEADER="${id}.hpp")
      target_link_libraries(mbgen_bench_run_${id} PRIVATE mbgen_bench_${id} benchmark::benchmark mbgen_warnings)
      target_link_libraries(peers_bench PRIVATE mbgen_bench_run_${id})
    endforeach()
  endforeach()
  target_compile_definitions(peers_bench PRIVATE MBGEN_BENCH_HAVE_SLEEF=1)
else()
  target_compile_definitions(peers_bench PRIVATE MBGEN_BENCH_HAVE_SLEEF=0)
endif()

# CI: the cross-check alone (every peer computes the same tau, M, V, G, FD), no timing.
if(MBGEN_BUILD_TESTS)
  add_test(NAME peers_bench_crosscheck COMMAND peers_bench --benchmark_filter=^$)
  # every benchmark once, a few iterations: catches breakage, measures nothing
  add_test(NAME peers_bench_smoke COMMAND peers_bench --benchmark_min_time=0.0001)
  add_test(NAME derivation_bench_smoke COMMAND derivation_bench 1)
  # the derivatives' cross-check alone, then every benchmark once
  add_test(NAME derivatives_bench_crosscheck COMMAND derivatives_bench --benchmark_filter=^$)
  add_test(NAME derivatives_bench_smoke COMMAND derivatives_bench --benchmark_min_time=0.0001)
  set_tests_properties(peers_bench_smoke derivation_bench_smoke derivatives_bench_smoke PROPERTIES LABELS bench TIMEOUT 300)
endif()
# Wall time of forward simulations (runtime/mbgen/simulate.hpp).
add_executable(simulate_bench simulate_bench.cpp)
target_link_libraries(simulate_bench PRIVATE mbgen::cli mbgen_warnings)
target_include_directories(simulate_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(simulate_bench PRIVATE MBGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Direct collocation of the chin-up with emitted, automatic-differentiation and
# finite-difference derivatives (runtime/mbgen/collocation.hpp).
add_executable(collocation_bench collocation_bench.cpp)
target_link_libraries(collocation_bench PRIVATE mbgen::studies mbgen::collocation mbgen_warnings)
target_compile_definitions(collocation_bench PRIVATE MBGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
