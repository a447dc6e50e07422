# libFuzzer harnesses (scripts/fuzz): built only with clang and
# -DMBGEN_BUILD_FUZZERS=ON; the script compiles the tree with
# -fsanitize=fuzzer-no-link,address,undefined. The harnesses link the layers
# they exercise: the loaders (generator/model) or the emitter (generator/emit).
foreach(harness fuzz_yaml fuzz_urdf fuzz_generate)
  add_executable(${harness} ${harness}.cpp)
  if(harness STREQUAL fuzz_generate)
    target_link_libraries(${harness} PRIVATE mbgen::emit mbgen_warnings)
  else()
    target_link_libraries(${harness} PRIVATE mbgen::model mbgen_warnings)
  endif()
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${harness} PRIVATE MBGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
