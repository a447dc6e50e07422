# The studies (chin-up, gait) and the full `mbgen` tool. Their dynamics
# headers are generated at build time from models/ with mbgen_add_model(), as
# in a user's project, by mbgen-generator (the generator without the studies),
# never taken from the checked-in generated/.
mbgen_add_model(mbgen_study_chinup14_sym MODEL ${PROJECT_SOURCE_DIR}/models/chinup14.yaml
  NAME chinup14_sym PARAMS symbolic)
mbgen_add_model(mbgen_study_winter_leg MODEL ${PROJECT_SOURCE_DIR}/models/winter_leg.yaml
  NAME winter_leg PARAMS symbolic)
mbgen_add_model(mbgen_study_winter_free_pelvis MODEL ${PROJECT_SOURCE_DIR}/models/winter_free_pelvis.yaml
  NAME winter_free_pelvis PARAMS symbolic)

file(GLOB study_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/chinup/*.cpp
                                          ${CMAKE_CURRENT_SOURCE_DIR}/gait/*.cpp)
add_library(mbgen_studies STATIC ${study_sources})
add_library(mbgen::studies ALIAS mbgen_studies)
target_include_directories(mbgen_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/chinup ${CMAKE_CURRENT_SOURCE_DIR}/gait)
target_compile_features(mbgen_studies PUBLIC cxx_std_17)
target_link_libraries(mbgen_studies
  PUBLIC mbgen::cli mbgen::runtime mbgen::collocation mbgen_study_chinup14_sym mbgen_study_winter_leg
         mbgen_study_winter_free_pelvis
  PRIVATE mbgen_warnings)

add_executable(mbgen main.cpp)
add_executable(mbgen::mbgen ALIAS mbgen)
target_link_libraries(mbgen PRIVATE mbgen::studies mbgen_warnings)
set_target_properties(mbgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS mbgen EXPORT mbgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
