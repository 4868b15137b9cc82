# libFuzzer targets, built with -DSMCG_BUILD_FUZZERS=ON and clang (Debian's clang with
# libclang-rt-14-dev; scripts/setup.sh installs both). Each target is instrumented for libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer; scripts/test_sanitized.sh runs it on a fixed number of inputs.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SMCG_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
add_compile_options(${SMCG_CHECKED_RELEASE_OPTIONS}) # CGAL's preconditions on (top-level CMakeLists.txt)
set(SMCG_FUZZ_SANITIZERS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_executable(fuzz_mesh_input fuzz_mesh_input.cpp)
target_link_libraries(fuzz_mesh_input PRIVATE CGAL::Surface_mesh_cut_graph)
target_compile_options(fuzz_mesh_input PRIVATE ${SMCG_FUZZ_SANITIZERS})
target_link_options(fuzz_mesh_input PRIVATE ${SMCG_FUZZ_SANITIZERS})
# The seed corpus and every input that once made a finding, each run once: a regression test; and
# every file of CGAL's data set (the readers under the sanitizers, the pipeline on the small ones).
if(SMCG_BUILD_TESTS)
  file(GLOB SMCG_FUZZ_INPUTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/* ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*)
  add_test(NAME fuzz_mesh_input_regressions COMMAND fuzz_mesh_input ${SMCG_FUZZ_INPUTS})
  file(GLOB SMCG_DATA_SET_FILES ${SMCG_CGAL_DATA_DIR}/*)
  add_test(NAME fuzz_mesh_input_data_set COMMAND fuzz_mesh_input ${SMCG_DATA_SET_FILES})
  set_tests_properties(fuzz_mesh_input_regressions fuzz_mesh_input_data_set PROPERTIES LABELS fuzz TIMEOUT 900)
endif()

# What scripts/test_sanitized.sh builds, as one target so that its translation units compile in
# parallel (`cmake --build --target a b` builds a, then b).
add_custom_target(sanitizer_stage)
add_dependencies(sanitizer_stage fuzz_mesh_input)
if(TARGET test_degenerate_geometry)
  add_dependencies(sanitizer_stage test_degenerate_geometry)
endif()
