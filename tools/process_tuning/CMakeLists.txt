# The process tuning of the project's own programs (the cut_graph program and the benchmarks), not of
# the library: a static library with one function, `tune_process(argv)`, to call first in `main`.
# With SMCG_TUNE_PROCESS ON it sets glibc's malloc up for the repeated sparse factorizations
# (freed memory kept, transparent huge pages through a re-exec) and defines GOMP_parallel so that
# the one-thread OpenMP regions of CHOLMOD skip the OpenMP runtime; OFF, `tune_process` does nothing
# and nothing is interposed. A program of another project may link it the same way.
add_library(Surface_mesh_cut_graph_process_tuning STATIC process_tuning.cpp)
add_library(CGAL::Surface_mesh_cut_graph_process_tuning ALIAS Surface_mesh_cut_graph_process_tuning)
target_include_directories(Surface_mesh_cut_graph_process_tuning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(Surface_mesh_cut_graph_process_tuning PUBLIC cxx_std_17)
if(SMCG_TUNE_PROCESS)
  target_compile_definitions(Surface_mesh_cut_graph_process_tuning PRIVATE SMCG_TUNE_PROCESS)
  target_link_libraries(Surface_mesh_cut_graph_process_tuning PRIVATE ${CMAKE_DL_LIBS})
endif()

# The interposed regions, checked against libgomp (no CGAL: builds in seconds).
if(SMCG_TUNE_PROCESS AND SMCG_BUILD_TESTS AND SMCG_HAS_OPENMP_RUNTIME)
  find_package(GTest REQUIRED)
  add_executable(test_process_tuning test_process_tuning.cpp)
  target_link_libraries(test_process_tuning PRIVATE Surface_mesh_cut_graph_process_tuning
    ${OpenMP_CXX_LIBRARIES} GTest::gtest GTest::gtest_main)
  add_test(NAME test_process_tuning COMMAND test_process_tuning)
endif()
