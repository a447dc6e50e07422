# The generator: one static library per folder, each linking only the layers
# below it, and the bootstrap tool mbgen-generator (the generator's verbs, no
# studies) that the build uses to emit headers. The order is the design:
#
#   support  numbers, atomic files, CSV, gnuplot, the data folder
#   model    model formats, validation, anthropometric scaling, constraints files
#   symbolic symbolic model, straight-line program, common subexpressions, evaluator
#   derive   kinematics, Newton-Euler/CRBA, Kane, constraints, L^T D L
#   reference  Lagrange-Euler and per-body Kane, for the tests only
#   emit     C++ printer, function specs, templates, header writing
#   cli      the verbs validate, generate, kinematics, simulate
#
# A layer that links a layer above it, or a file that includes a header of a
# layer its own does not link (directly or below), stops the configuration.
set(MBGEN_LAYERS support model symbolic derive reference emit cli)

# mbgen_layer(<name> [LAYERS lower...] [PUBLIC libs...] [PRIVATE libs...])
function(mbgen_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LAYERS;PUBLIC;PRIVATE")
  list(FIND MBGEN_LAYERS ${name} self)
  if(self LESS 0)
    message(FATAL_ERROR "generator/${name}: not a layer of MBGEN_LAYERS (${MBGEN_LAYERS})")
  endif()
  set(visible ${name})
  foreach(dep IN LISTS arg_LAYERS)
    list(FIND MBGEN_LAYERS ${dep} below)
    if(below LESS 0 OR NOT below LESS self)
      message(FATAL_ERROR "generator/${name} may not link generator/${dep}: the layers run ${MBGEN_LAYERS}, "
                          "each linking only those before it")
    endif()
    get_property(dep_visible GLOBAL PROPERTY MBGEN_LAYER_VISIBLE_${dep})
    list(APPEND visible ${dep_visible})
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set_property(GLOBAL PROPERTY MBGEN_LAYER_VISIBLE_${name} ${visible})
  foreach(lib IN LISTS arg_PUBLIC arg_PRIVATE)
    if(lib MATCHES "generated")
      message(FATAL_ERROR "generator/${name} may not link ${lib}: the generator never uses generated code")
    endif()
  endforeach()

  # the headers this layer may include: its own and those of the layers it links
  set(allowed)
  foreach(layer IN LISTS visible)
    file(GLOB headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${layer} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.hpp)
    list(APPEND allowed ${headers})
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")  # an executable's, not the library's
  file(GLOB own_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.hpp)
  file(GLOB main CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/main.cpp)
  foreach(file IN LISTS sources own_headers main)
    file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" header "${line}")
      list(FIND allowed "${header}" found)
      if(found LESS 0)
        file(RELATIVE_PATH shown ${PROJECT_SOURCE_DIR} ${file})
        message(FATAL_ERROR "${shown} includes \"${header}\", which is not a header of generator/${name} "
                            "or of the layers it links (${visible}): a dependency against the layer order")
      endif()
    endforeach()
  endforeach()

  add_library(mbgen_${name} STATIC ${sources})
  add_library(mbgen::${name} ALIAS mbgen_${name})
  target_include_directories(mbgen_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  target_compile_features(mbgen_${name} PUBLIC cxx_std_17)
  # The generator computes model parameters (anthropometric scaling, inertia
  # shifts) in double before they become exact constants, so the emitted headers
  # are byte-identical only if that arithmetic rounds the same everywhere: no
  # fused multiply-add contraction (GCC contracts by default wherever the target
  # has FMA, e.g. -march=native or aarch64).
  target_compile_options(mbgen_${name} PRIVATE -ffp-contract=off)
  target_compile_definitions(mbgen_${name} PRIVATE MBGEN_VERSION="${PROJECT_VERSION}")
  set(layer_libs)
  foreach(dep IN LISTS arg_LAYERS)
    list(APPEND layer_libs mbgen::${dep})
  endforeach()
  target_link_libraries(mbgen_${name} PUBLIC ${layer_libs} ${arg_PUBLIC} PRIVATE ${arg_PRIVATE} mbgen_warnings)
endfunction()

find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)

mbgen_layer(support PUBLIC fmt::fmt)
mbgen_layer(model LAYERS support PUBLIC mbgen::runtime Eigen3::Eigen PRIVATE yaml-cpp tinyxml2::tinyxml2)
mbgen_layer(symbolic LAYERS support model PUBLIC PkgConfig::GINAC)
mbgen_layer(derive LAYERS symbolic model)
mbgen_layer(reference LAYERS derive)
mbgen_layer(emit LAYERS derive support PRIVATE OpenSSL::Crypto)
mbgen_layer(cli LAYERS emit derive model support PUBLIC CLI11::CLI11)

add_executable(mbgen_generator cli/main.cpp)
target_link_libraries(mbgen_generator PRIVATE mbgen::cli mbgen_warnings)
set_target_properties(mbgen_generator PROPERTIES OUTPUT_NAME mbgen-generator
                                                 RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
