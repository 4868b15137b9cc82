# The manual: `cmake --build build --target doc` writes build/doc/Surface_mesh_cut_graph/html.
# Only when Doxygen is found (scripts/setup.sh installs it); the rest of the build never needs it.
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: no doc target")
  return()
endif()

set(SMCG_DOC_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}")
configure_file(Doxyfile.in "${SMCG_DOC_OUTPUT}/Doxyfile" @ONLY)
set(smcg_run_doxygen ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DOUTPUT=${SMCG_DOC_OUTPUT}
  -P "${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake")
add_custom_target(doc COMMAND ${smcg_run_doxygen}
  COMMENT "Building the manual in ${SMCG_DOC_OUTPUT}/html" VERBATIM)

# The manual stays warning-free: the test fails on any Doxygen warning and prints them.
if(SMCG_BUILD_TESTS)
  add_test(NAME doc_has_no_warnings COMMAND ${smcg_run_doxygen})
  set_tests_properties(doc_has_no_warnings PROPERTIES LABELS doc)
endif()
