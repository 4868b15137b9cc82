# Google Benchmark executables (bench_*.cpp) and the Table 1 runner. Each links the process tuning
# (tools/process_tuning), which tunes only with SMCG_TUNE_PROCESS.
find_package(benchmark REQUIRED)
file(GLOB SMCG_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${SMCG_BENCHMARK_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test/Surface_mesh_cut_graph/include)
  target_link_libraries(${name} PRIVATE CGAL::Surface_mesh_cut_graph CGAL::Surface_mesh_cut_graph_process_tuning
    benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE NDEBUG CGAL_NDEBUG
    SMCG_CGAL_DATA_DIR="${SMCG_CGAL_DATA_DIR}" SMCG_DEFAULT_MESH="${SMCG_DEFAULT_MESH}")
  target_compile_options(${name} PRIVATE -O3)
endforeach()

# The cut-quality runner: the package's cut beside the tree-cotree reference (Tree_cotree_cut.h).
add_executable(cut_quality cut_quality.cpp)
target_include_directories(cut_quality PRIVATE ${PROJECT_SOURCE_DIR}/test/Surface_mesh_cut_graph/include)
target_link_libraries(cut_quality PRIVATE CGAL::Surface_mesh_cut_graph CGAL::Surface_mesh_cut_graph_process_tuning)
target_compile_definitions(cut_quality PRIVATE NDEBUG CGAL_NDEBUG SMCG_CGAL_DATA_DIR="${SMCG_CGAL_DATA_DIR}")
target_compile_options(cut_quality PRIVATE -O3)

# bench_table1 --whole-run runs the cut_graph program on files, as a user does.
if(TARGET cut_graph)
  target_compile_definitions(bench_table1 PRIVATE SMCG_CUT_GRAPH_EXECUTABLE="$<TARGET_FILE:cut_graph>")
  add_dependencies(bench_table1 cut_graph)
else()
  target_compile_definitions(bench_table1 PRIVATE SMCG_CUT_GRAPH_EXECUTABLE="cut_graph")
endif()

# The family runner: the default member, the shortest and the least-distorted of a family, and the
# cost of a further member against the first (issue 20).
add_executable(family_table family_table.cpp)
target_include_directories(family_table PRIVATE ${PROJECT_SOURCE_DIR}/test/Surface_mesh_cut_graph/include)
target_link_libraries(family_table PRIVATE CGAL::Surface_mesh_cut_graph)
target_compile_definitions(family_table PRIVATE NDEBUG CGAL_NDEBUG SMCG_CGAL_DATA_DIR="${SMCG_CGAL_DATA_DIR}")
target_compile_options(family_table PRIVATE -O3)
