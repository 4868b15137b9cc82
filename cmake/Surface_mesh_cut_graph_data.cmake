# Makes CGAL's data set (Debian package libcgal-demo) available in the build tree.
# A missing archive is a configure error when tests are built: tests never skip silently.
set(SMCG_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL's data set archive (from libcgal-demo)")
set(SMCG_CGAL_DATA_DIR "${CMAKE_BINARY_DIR}/cgal_data/meshes")
if(SMCG_BUILD_TESTS OR SMCG_BUILD_BENCHMARKS)
  if(NOT EXISTS "${SMCG_CGAL_DATA_ARCHIVE}")
    message(FATAL_ERROR "CGAL's data set ${SMCG_CGAL_DATA_ARCHIVE} is missing: install the Debian "
      "package 'libcgal-demo' (scripts/setup.sh does it).")
  endif()
  if(NOT EXISTS "${SMCG_CGAL_DATA_DIR}/elephant.off")
    file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/cgal_data")
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${SMCG_CGAL_DATA_ARCHIVE}" data/meshes
      WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/cgal_data" RESULT_VARIABLE smcg_tar_result)
    if(NOT smcg_tar_result EQUAL 0)
      message(FATAL_ERROR "Could not extract ${SMCG_CGAL_DATA_ARCHIVE}")
    endif()
    file(RENAME "${CMAKE_BINARY_DIR}/cgal_data/data/meshes" "${SMCG_CGAL_DATA_DIR}")
  endif()
endif()
