find_package(GTest REQUIRED)
include(GoogleTest)

# One *_test.cpp per unit, all linked into one binary (one GiNaC link, fast CI).
file(GLOB MBGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(mbgen_tests ${MBGEN_TEST_SOURCES})
target_link_libraries(mbgen_tests PRIVATE mbgen::cli mbgen::reference mbgen::studies mbgen::generated
  mbgen::collocation GTest::gtest_main mbgen_warnings)
target_include_directories(mbgen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
if(MBGEN_TEST_OPT)
  target_compile_options(mbgen_tests PRIVATE ${MBGEN_TEST_OPT})
endif()
target_compile_definitions(mbgen_tests PRIVATE
  MBGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MBGEN_BINARY_DIR="${PROJECT_BINARY_DIR}"
  MBGEN_EXE="$<TARGET_FILE:mbgen>"
  MBGEN_GENERATOR_EXE="$<TARGET_FILE:mbgen_generator>"
  MBGEN_VERSION_STRING="${PROJECT_VERSION}")
add_dependencies(mbgen_tests mbgen mbgen_generator)

# mbgen_add_model() in the build tree: arm2 generated at build time under
# another name, compared with the checked-in generated/arm2.hpp (add_model_test).
mbgen_add_model(mbgen_arm2_fresh MODEL ${PROJECT_SOURCE_DIR}/models/arm2.yaml NAME arm2_fresh)
target_link_libraries(mbgen_tests PRIVATE mbgen_arm2_fresh)
# and with CONSTRAINTS: arm3d under an element of every constraint kind
# (generated_constraints_test compares its constraint_* with the numeric terms).
mbgen_add_model(mbgen_arm3d_every_kind MODEL ${PROJECT_SOURCE_DIR}/models/arm3d.urdf NAME arm3d_every_kind
  CONSTRAINTS ${CMAKE_CURRENT_SOURCE_DIR}/models/arm3d_every_kind.constraints.yaml)
target_link_libraries(mbgen_tests PRIVATE mbgen_arm3d_every_kind)
# SLEEF's vectorised sin/cos (MBGEN_USE_SLEEF): chinup14 generated again under another
# name (the macro changes the inline functions, so it must not share a namespace with
# generated/chinup14) and compiled with -mavx2 in its own library; sleef_test compares
# it with generated/chinup14. Needs SLEEF and a machine that runs AVX2 code.
if(MBGEN_SLEEF_FOUND AND MBGEN_HOST_RUNS_AVX2)
  mbgen_add_model(mbgen_chinup14_sleef MODEL ${PROJECT_SOURCE_DIR}/models/chinup14.yaml NAME chinup14_sleef SLEEF)
  add_library(mbgen_sleef_functions STATIC sleef_functions.cpp)
  target_compile_options(mbgen_sleef_functions PRIVATE -mavx2)
  # (Eigen's ABI switch for AVX units linked with SSE ones: README, "SLEEF")
  target_compile_definitions(mbgen_sleef_functions PRIVATE EIGEN_MAX_ALIGN_BYTES=16)
  target_link_libraries(mbgen_sleef_functions PRIVATE mbgen_chinup14_sleef mbgen_warnings)
  target_link_libraries(mbgen_tests PRIVATE mbgen_sleef_functions)
  target_compile_definitions(mbgen_tests PRIVATE MBGEN_TEST_HAVE_SLEEF=1)
else()
  target_compile_definitions(mbgen_tests PRIVATE MBGEN_TEST_HAVE_SLEEF=0)
endif()
# Models whose forward_dynamics is emitted as loops (forward_dynamics_form): the
# benchmarks' 24-dof planar chain with symbolic parameters (so that a test can make
# M indefinite) and a random 3D tree of 28 dof in shuffled coordinate order
# (random-urdf.py, command in the file). generated_forward_dynamics_loop_test.
mbgen_add_model(mbgen_chain24 MODEL models/planar_chain24.urdf NAME chain24 PARAMS symbolic)
mbgen_add_model(mbgen_tree28 MODEL models/random_tree28.urdf NAME tree28)
target_link_libraries(mbgen_tests PRIVATE mbgen_chain24 mbgen_tree28)
# A floating base (URDF floating joint: six coordinates) and a planar free pelvis
# (YAML free2d: three), generated as users get them. multi_dof_joint_test.
mbgen_add_model(mbgen_floating_base MODEL models/floating_base.urdf NAME floating_base)
mbgen_add_model(mbgen_free2d_walker MODEL models/free2d_walker.yaml NAME free2d_walker)
target_link_libraries(mbgen_tests PRIVATE mbgen_floating_base mbgen_free2d_walker)
# Mimic joints: two models with <mimic> and the same files without it, generated as
# users get them; mimic_joint_test projects the full ones with the mimic Jacobian.
# (the hand also with symbolic parameters, with the derivative functions as loops, with
# every function that has a loop form as loops over the full tree (numeric and symbolic
# parameters), and with constraint rows on its mimic joints; mimic_chain24's 22 coordinates
# get the forward dynamics as loops)
foreach(m mimic_chain mimic_chain_full mimic_hand mimic_hand_full mimic_chain24 mimic_chain24_full)
  mbgen_add_model(mbgen_${m} MODEL models/${m}.urdf NAME ${m})
  target_link_libraries(mbgen_tests PRIVATE mbgen_${m})
endforeach()
mbgen_add_model(mbgen_mimic_hand_sym MODEL models/mimic_hand.urdf NAME mimic_hand_sym PARAMS symbolic)
mbgen_add_model(mbgen_mimic_hand_loop MODEL models/mimic_hand.urdf NAME mimic_hand_loop DERIVATIVES loop)
mbgen_add_model(mbgen_mimic_hand_tree MODEL models/mimic_hand.urdf NAME mimic_hand_tree DERIVATIVES loop DYNAMICS loop)
mbgen_add_model(mbgen_mimic_hand_tree_sym MODEL models/mimic_hand.urdf NAME mimic_hand_tree_sym PARAMS symbolic
  DERIVATIVES loop DYNAMICS loop)
# random_tree7 with two of its joints made mimics (bench/add_mimics.py): body frames turned to z
# axes, every loop form, against tree7 (defined below) projected
mbgen_add_model(mbgen_tree7_mimic_loop MODEL models/random_tree7_mimic.urdf NAME tree7_mimic_loop DERIVATIVES loop
  DYNAMICS loop)
foreach(m mimic_hand mimic_hand_full)
  mbgen_add_model(mbgen_${m}_constrained MODEL models/${m}.urdf NAME ${m}_constrained
    CONSTRAINTS ${CMAKE_CURRENT_SOURCE_DIR}/models/mimic_hand.constraints.yaml)
endforeach()
target_link_libraries(mbgen_tests PRIVATE mbgen_mimic_hand_sym mbgen_mimic_hand_loop mbgen_mimic_hand_tree
  mbgen_mimic_hand_tree_sym mbgen_tree7_mimic_loop mbgen_mimic_hand_constrained
  mbgen_mimic_hand_full_constrained)
# the same test alone, for a quick run without building the whole suite (not in ctest:
# mbgen_tests holds it)
add_executable(mbgen_mimic_tests EXCLUDE_FROM_ALL mimic_joint_test.cpp)
target_link_libraries(mbgen_mimic_tests PRIVATE mbgen::model mbgen_mimic_chain mbgen_mimic_chain_full mbgen_mimic_hand
  mbgen_mimic_hand_full mbgen_mimic_hand_sym mbgen_mimic_hand_loop mbgen_mimic_hand_tree mbgen_mimic_hand_tree_sym
  mbgen_tree7_mimic_loop mbgen_tree7 mbgen_mimic_chain24 mbgen_mimic_chain24_full
  mbgen_mimic_hand_constrained mbgen_mimic_hand_full_constrained GTest::gtest_main mbgen_warnings)
target_include_directories(mbgen_mimic_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(mbgen_mimic_tests PRIVATE MBGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MBGEN_BINARY_DIR="${PROJECT_BINARY_DIR}" MBGEN_EXE="$<TARGET_FILE:mbgen>"
  MBGEN_GENERATOR_EXE="$<TARGET_FILE:mbgen_generator>")
add_dependencies(mbgen_mimic_tests mbgen_generator)
# Small random 3D trees of random-urdf.py (prismatic and fixed joints, branches, shuffled
# document order; the command is in each file), one also with symbolic parameters (so
# that a test can change a body's inertia): generated_derivatives_test and
# generated_regressor_test hold the emitted derivatives and regressor to references.
foreach(n 5 6 7)
  mbgen_add_model(mbgen_tree${n} MODEL models/random_tree${n}.urdf NAME tree${n})
  target_link_libraries(mbgen_tests PRIVATE mbgen_tree${n})
endforeach()
mbgen_add_model(mbgen_tree7_sym MODEL models/random_tree7.urdf NAME tree7_sym PARAMS symbolic)
target_link_libraries(mbgen_tests PRIVATE mbgen_tree7_sym)
# and with every derivative function and every function of --dynamics as loops over the
# tree, as large trees get them by default: generated_derivatives_loop_test (the derivatives
# against differences and AutoDiff of these loops) and generated_tree_loops_test (the loops
# against tree7 and tree7_sym)
mbgen_add_model(mbgen_tree7_loop MODEL models/random_tree7.urdf NAME tree7_loop DERIVATIVES loop DYNAMICS loop)
target_link_libraries(mbgen_tests PRIVATE mbgen_tree7_loop)
mbgen_add_model(mbgen_tree7_sym_loop MODEL models/random_tree7.urdf NAME tree7_sym_loop PARAMS symbolic
  DERIVATIVES loop DYNAMICS loop)
target_link_libraries(mbgen_tests PRIVATE mbgen_tree7_sym_loop)
# and with SEPARATE, the functions' double instances compiled in parallel in a library of
# their own: generated_separate_test calls them and compares with tree7, tree7_sym and
# arm3d_every_kind bit for bit
mbgen_add_model(mbgen_tree7_separate MODEL models/random_tree7.urdf NAME tree7_separate SEPARATE)
mbgen_add_model(mbgen_tree7_sym_separate MODEL models/random_tree7.urdf NAME tree7_sym_separate PARAMS symbolic
  SEPARATE)
mbgen_add_model(mbgen_arm3d_every_kind_separate MODEL ${PROJECT_SOURCE_DIR}/models/arm3d.urdf
  NAME arm3d_every_kind_separate CONSTRAINTS ${CMAKE_CURRENT_SOURCE_DIR}/models/arm3d_every_kind.constraints.yaml
  SEPARATE)
foreach(m tree7_separate tree7_sym_separate arm3d_every_kind_separate)
  target_link_libraries(mbgen_${m}_instances PRIVATE mbgen_warnings)
  if(MBGEN_TEST_OPT)
    target_compile_options(mbgen_${m}_instances PRIVATE ${MBGEN_TEST_OPT})
  endif()
  target_link_libraries(mbgen_tests PRIVATE mbgen_${m})
endforeach()
# These instantiate the large emitted derivative functions for many models, in double and
# with AutoDiffScalar: g++ 12 needs minutes for them at -O3 (and stopped with an internal
# compiler error in gimple_duplicate_bb on one), seconds at -O0, where they still run in
# well under a second; the checks are numerical, not timings. mimic_joint_test instantiates
# every function of 13 models (57 s of g++ at -O1, 36 s at -O0).
set_source_files_properties(generated_derivatives_test.cpp generated_derivatives_random_test.cpp
  generated_derivatives_tree7_test.cpp generated_derivatives_loop_test.cpp generated_regressor_test.cpp
  mimic_joint_test.cpp PROPERTIES COMPILE_OPTIONS -O0)
# Every test unit parses gtest and Eigen (about 1.7 s of g++ each): once, precompiled. Not for
# the units at -O0 above (a header precompiled at another optimisation level does not apply)
target_precompile_headers(mbgen_tests PRIVATE <gtest/gtest.h> <Eigen/Dense>)
set_source_files_properties(generated_derivatives_test.cpp generated_derivatives_random_test.cpp
  generated_derivatives_tree7_test.cpp generated_derivatives_loop_test.cpp generated_regressor_test.cpp
  mimic_joint_test.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
gtest_discover_tests(mbgen_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)

# The installed package used by an outside project (examples/embed): install,
# configure, build, run, then edit the model and check it is regenerated.
add_test(NAME embed_example COMMAND ${CMAKE_COMMAND}
  -DMBGEN_BINARY_DIR=${PROJECT_BINARY_DIR}
  -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/embed
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embed_example
  -DGENERATOR=${CMAKE_GENERATOR}
  -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_example.cmake)
set_tests_properties(embed_example PROPERTIES LABELS "install;embed_example" TIMEOUT 120)

add_subdirectory(oracle)

# The installed tool is relocatable and needs no source or build tree:
# install, move the prefix, hide both trees, run chinup, gait and generate.
add_test(NAME relocation COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/relocation_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(relocation PROPERTIES LABELS install SKIP_RETURN_CODE 77 TIMEOUT 300)
