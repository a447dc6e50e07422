# generated/: the checked-in headers of the shipped models (models/shipped.txt
# lists them), and `regen`, the one path that refreshes that folder. Nothing of
# this lives under generated/ itself, so the folder can be deleted and
# `cmake --build build --target regen` recreates it. Installed under
# include/mbgen/generated so that `#include "arm2.hpp"` reads the same in the
# source tree and in an installed prefix. The generator never links this.
set(MBGEN_GENERATED_DIR ${PROJECT_SOURCE_DIR}/generated)
add_library(mbgen_generated INTERFACE)
add_library(mbgen::generated ALIAS mbgen_generated)
target_include_directories(mbgen_generated INTERFACE
  $<BUILD_INTERFACE:${MBGEN_GENERATED_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mbgen/generated>)
target_link_libraries(mbgen_generated INTERFACE Eigen3::Eigen)
target_compile_features(mbgen_generated INTERFACE cxx_std_17)
set_target_properties(mbgen_generated PROPERTIES EXPORT_NAME generated)
install(TARGETS mbgen_generated EXPORT mbgenTargets)
install(DIRECTORY ${MBGEN_GENERATED_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mbgen/generated
  FILES_MATCHING PATTERN "*.hpp")

file(STRINGS ${PROJECT_SOURCE_DIR}/models/shipped.txt shipped REGEX "^[^#]")
set(regen_commands)
foreach(line IN LISTS shipped)
  separate_arguments(fields UNIX_COMMAND "${line}")
  list(GET fields 0 id)
  list(GET fields 1 model)
  list(GET fields 2 params)
  set(constraints)
  list(LENGTH fields n)
  if(n GREATER 3)
    list(GET fields 3 file)
    set(constraints --constraints ${PROJECT_SOURCE_DIR}/${file})
  endif()
  list(APPEND regen_commands COMMAND $<TARGET_FILE:mbgen_generator> generate ${PROJECT_SOURCE_DIR}/${model}
       --out ${MBGEN_GENERATED_DIR} --name ${id} --params ${params}
       --templates ${PROJECT_SOURCE_DIR}/templates ${constraints})
endforeach()
add_custom_target(regen ${regen_commands} DEPENDS mbgen_generator
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "Regenerating generated/ from models/" VERBATIM)
