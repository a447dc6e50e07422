# mbgen_add_model(<target> MODEL <file> [NAME <id>] [PARAMS numeric|symbolic]
#                 [SUBJECT <s>] [GRAVITY <x> <y> <z>] [CONSTRAINTS <file>]
#                 [INERTIA strict|lenient] [SNAP_ANGLES <tol>]
#                 [DERIVATIVES auto|unrolled|loop] [DYNAMICS auto|unrolled|loop] [SLEEF]
#                 [SEPARATE])
#
# Runs `mbgen generate` on <file> at build time and gives an INTERFACE library
# <target> whose include directory holds <id>.hpp and <id>/*.hpp (written to
# ${CMAKE_CURRENT_BINARY_DIR}/mbgen_models/<target>/). Link <target> and
# `#include "<id>.hpp"`. The headers are regenerated whenever the model file,
# a template, the constraints file or the mbgen executable changes. <id>
# defaults to the model file's stem; the other options are those of
# `mbgen generate` (CONSTRAINTS is --constraints: <id>/constraints.hpp with
# the constraint terms of that file, models/constraints.md; INERTIA is --inertia:
# lenient accepts vendor inertia tensors that no rigid body can have, with a
# warning each, as long as the mass matrix stays positive definite; SNAP_ANGLES is
# --snap-angles; DERIVATIVES is --derivatives: the derivative functions unrolled or
# as loops, by their cost (auto) or as given; DYNAMICS is --dynamics, the same for M, V,
# G, tau, bias, Kane's a, b and c, forward dynamics and the CoM and angular
# Jacobians). SLEEF defines MBGEN_USE_SLEEF for every target that links <target>
# and links SLEEF (Debian libsleef-dev): the sin and cos of the joint angles are
# then computed four at a time in code compiled with AVX2 (-mavx2, or -march=native
# on an AVX2 machine).
# The macro changes the emitted inline functions, so every translation unit that
# includes the headers must agree on it: set it on the target, as here.
#
# SEPARATE compiles the functions once each, in parallel, instead of in every
# translation unit that calls them: `mbgen generate --instances` also writes
# <id>/instances/<function>.cpp, one explicit instantiation for double per
# function, which become the STATIC library <target>_instances, and <target>
# defines MBGEN_SEPARATE_<ID> (<id> in upper case) and links that library. With
# the macro the headers declare those instances extern, so a call whose vectors
# are Eigen::Matrix<double, kDof, 1> (pi: kInertialParameters entries), with
# double parameters and t, compiles to a call; other argument types (Map,
# VectorXd, segments, AutoDiff) still instantiate the function where it is
# called. <target>_instances is compiled with the project's flags; give it
# others with target_compile_options (under SLEEF it needs the AVX2 flags of the
# code that calls it).
#
# Needs the executable target named by the global property
# MBGEN_GENERATOR_TARGET (mbgen's own build: mbgen_generator), else mbgen::mbgen
# (imported by find_package(mbgen)), and the global property MBGEN_TEMPLATES_DIR
# (set by mbgen's root CMakeLists or by mbgenConfig.cmake).
include_guard(GLOBAL)

function(mbgen_add_model target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SLEEF;SEPARATE" "MODEL;NAME;PARAMS;SUBJECT;CONSTRAINTS;INERTIA;SNAP_ANGLES;DERIVATIVES;DYNAMICS" "GRAVITY")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mbgen_add_model(${target}): unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_MODEL)
    message(FATAL_ERROR "mbgen_add_model(${target}): MODEL <file> is required")
  endif()
  get_property(generator GLOBAL PROPERTY MBGEN_GENERATOR_TARGET)
  if(NOT generator)
    set(generator mbgen::mbgen)
  endif()
  if(NOT TARGET ${generator})
    message(FATAL_ERROR "mbgen_add_model(${target}): no ${generator} executable (call find_package(mbgen) first)")
  endif()
  get_property(templates GLOBAL PROPERTY MBGEN_TEMPLATES_DIR)
  if(NOT IS_DIRECTORY "${templates}")
    message(FATAL_ERROR "mbgen_add_model(${target}): templates folder '${templates}' not found")
  endif()

  get_filename_component(model "${arg_MODEL}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${model}")
    message(FATAL_ERROR "mbgen_add_model(${target}): model file '${model}' not found")
  endif()
  set(id "${arg_NAME}")
  if(NOT id)
    get_filename_component(id "${model}" NAME_WLE)
  endif()
  if(NOT id MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "mbgen_add_model(${target}): NAME '${id}' must be a C++ identifier")
  endif()
  set(params "${arg_PARAMS}")
  if(NOT params)
    set(params numeric)
  elseif(NOT params MATCHES "^(numeric|symbolic)$")
    message(FATAL_ERROR "mbgen_add_model(${target}): PARAMS must be numeric or symbolic, not '${params}'")
  endif()

  set(options --name ${id} --params ${params} --templates ${templates})
  if(arg_INERTIA)
    if(NOT arg_INERTIA MATCHES "^(strict|lenient)$")
      message(FATAL_ERROR "mbgen_add_model(${target}): INERTIA must be strict or lenient, not '${arg_INERTIA}'")
    endif()
    list(APPEND options --inertia ${arg_INERTIA})
  endif()
  if(arg_SNAP_ANGLES)
    list(APPEND options --snap-angles ${arg_SNAP_ANGLES})
  endif()
  foreach(form DERIVATIVES DYNAMICS)  # --derivatives, --dynamics
    if(arg_${form})
      if(NOT arg_${form} MATCHES "^(auto|unrolled|loop)$")
        message(FATAL_ERROR "mbgen_add_model(${target}): ${form} must be auto, unrolled or loop, not '${arg_${form}}'")
      endif()
      string(TOLOWER ${form} flag)
      list(APPEND options --${flag} ${arg_${form}})
    endif()
  endforeach()
  if(arg_SUBJECT)
    list(APPEND options --subject ${arg_SUBJECT})
  endif()
  if(DEFINED arg_GRAVITY)
    list(LENGTH arg_GRAVITY n)
    if(NOT n EQUAL 3)
      message(FATAL_ERROR "mbgen_add_model(${target}): GRAVITY takes three numbers, x y z")
    endif()
    list(APPEND options --gravity ${arg_GRAVITY})
  endif()
  set(constraints)
  if(arg_CONSTRAINTS)
    get_filename_component(constraints "${arg_CONSTRAINTS}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT EXISTS "${constraints}")
      message(FATAL_ERROR "mbgen_add_model(${target}): constraints file '${constraints}' not found")
    endif()
    list(APPEND options --constraints ${constraints})
  endif()

  # The umbrella header stands for the whole set: mbgen rewrites every file of
  # the model in one run, and the set of quantity headers is the generator's
  # business, so they are not listed one by one. The instances are sources of
  # <target>_instances, so they are listed: one per function `mbgen generate`
  # emits (generator/emit/generate.cpp, function_specs.cpp; GenerateCli.Instances*
  # in tests/generate_cli_test.cpp holds the generator to this list).
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/mbgen_models/${target}")
  set(umbrella "${out_dir}/${id}.hpp")
  set(instances)
  if(arg_SEPARATE)
    set(functions mass_matrix coriolis gravity inverse_dynamics bias forward_dynamics kane_a kane_b kane_c kane_f
      body_poses com_positions angular_velocities com_velocities angular_accelerations com_accelerations
      com_jacobians angular_jacobians inverse_dynamics_directional inverse_dynamics_from_parameters
      inverse_dynamics_derivatives forward_dynamics_derivatives regressor inertial_parameters)
    if(arg_CONSTRAINTS)
      list(APPEND functions constraint_phi constraint_jacobian constraint_bias constraint_phi_t constraint_phi_tt)
    endif()
    foreach(function IN LISTS functions)
      list(APPEND instances "${out_dir}/${id}/instances/${function}.cpp")
    endforeach()
    list(APPEND options --instances)
  endif()
  file(GLOB template_files CONFIGURE_DEPENDS "${templates}/*.in")
  add_custom_command(
    OUTPUT "${umbrella}" ${instances}
    COMMAND ${CMAKE_COMMAND} -E rm -rf "${out_dir}/${id}"
    COMMAND ${generator} generate "${model}" --out "${out_dir}" ${options}
    DEPENDS "${model}" ${constraints} ${template_files} ${generator}
    COMMENT "mbgen: generating ${id}.hpp from ${arg_MODEL}"
    VERBATIM)
  add_custom_target(${target}_headers DEPENDS "${umbrella}")

  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE "${out_dir}")
  target_link_libraries(${target} INTERFACE Eigen3::Eigen)
  target_compile_features(${target} INTERFACE cxx_std_17)
  add_dependencies(${target} ${target}_headers)
  if(arg_SLEEF)
    if(NOT TARGET PkgConfig::SLEEF)
      find_package(PkgConfig REQUIRED)
      pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET GLOBAL sleef)
    endif()
    target_compile_definitions(${target} INTERFACE MBGEN_USE_SLEEF)
    target_link_libraries(${target} INTERFACE PkgConfig::SLEEF)
  endif()
  if(arg_SEPARATE)
    # the instances see the headers as their callers do (macros, SLEEF); with the
    # macro they call each other's instances too (regressor: inverse_dynamics_from_parameters)
    string(TOUPPER "MBGEN_SEPARATE_${id}" separate)
    add_library(${target}_instances STATIC ${instances})
    add_dependencies(${target}_instances ${target}_headers)
    target_link_libraries(${target}_instances PUBLIC Eigen3::Eigen)
    target_compile_features(${target}_instances PUBLIC cxx_std_17)
    target_compile_definitions(${target}_instances PRIVATE ${separate})
    if(arg_SLEEF)
      target_compile_definitions(${target}_instances PRIVATE MBGEN_USE_SLEEF)
      target_link_libraries(${target}_instances PUBLIC PkgConfig::SLEEF)
    endif()
    target_compile_definitions(${target} INTERFACE ${separate})
    target_link_libraries(${target} INTERFACE ${target}_instances)
  endif()
endfunction()
