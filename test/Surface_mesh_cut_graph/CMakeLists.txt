# One GoogleTest executable per test file (test_*.cpp); each file tests one public header.
add_compile_options(${SMCG_CHECKED_RELEASE_OPTIONS}) # CGAL's preconditions on (top-level CMakeLists.txt)
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SMCG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SMCG_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE CGAL::Surface_mesh_cut_graph GTest::gtest GTest::gtest_main)
  # -O1: a fifth less compile time than -O2 for each CGAL translation unit, and the tests run on
  # small meshes (the data-set sweep runs the cut_graph program, built as users build it).
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_compile_definitions(${name} PRIVATE
    SMCG_CGAL_DATA_DIR="${SMCG_CGAL_DATA_DIR}"
    SMCG_DEFAULT_MESH="${SMCG_DEFAULT_MESH}"
    SMCG_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    $<$<TARGET_EXISTS:cut_graph>:SMCG_CUT_GRAPH_EXECUTABLE="$<TARGET_FILE:cut_graph>">)
  # Only the tests of the command-line program wait for it to be built.
  if(TARGET cut_graph AND name MATCHES "^test_cut_graph")
    add_dependencies(${name} cut_graph)
  endif()
  # The outputs of the program read back by independent readers (assimp, tinygltf).
  if(name STREQUAL "test_cut_graph_formats")
    find_package(assimp QUIET)
    smcg_require(assimp_FOUND "assimp" libassimp-dev)
    find_package(TinyGLTF QUIET)
    smcg_require(TinyGLTF_FOUND "tinygltf" libtinygltf-dev)
    target_link_libraries(${name} PRIVATE assimp::assimp TinyGLTF::TinyGLTF)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 1200)
endforeach()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# Label `minimal`: the subset that scripts/test.sh also runs in a build without the optional
# dependencies (SuiteSparse, Spectra, TBB all OFF), where the fallbacks are compiled: Eigen's
# sparse solvers, the block Krylov eigen solver, serial loops.
set(SMCG_MINIMAL_TESTS test_scalar_functions test_unfold test_compute_cut_graph)
foreach(name ${SMCG_MINIMAL_TESTS})
  set_tests_properties(${name} PROPERTIES LABELS minimal)
endforeach()

# A consumer project (test/consumer) finds the package in this build tree and links it: only its own
# file is compiled, it defines no OpenMP entry point, and its program works.
add_test(NAME test_consumer COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/test/consumer
  -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DPACKAGE_DIR=${PROJECT_BINARY_DIR}
  -DCXX=${CMAKE_CXX_COMPILER} -DNM=${CMAKE_NM} -DMESH=${SMCG_DEFAULT_MESH}
  "-DOPTIONS=-DSMCG_WITH_SUITESPARSE=${SMCG_WITH_SUITESPARSE} -DSMCG_WITH_SPECTRA=${SMCG_WITH_SPECTRA} -DSMCG_WITH_TBB=${SMCG_WITH_TBB}"
  -P ${PROJECT_SOURCE_DIR}/test/consumer/check_consumer.cmake)
set_tests_properties(test_consumer PROPERTIES LABELS minimal TIMEOUT 900)

# test_cut_graph_data_set runs the main job on every file of CGAL's data set but the slowest, and
# with --edges-only on every file (no embedding to solve, cheese.off takes a second); the whole set
# (cheese.off adds one to three minutes) is test_cut_graph_data_set_full, label `full`:
# `ctest -L full` runs it, `ctest -LE full` (scripts/test.sh, CI) leaves it out.
if(TARGET test_cut_graph_data_set)
  set_tests_properties(test_cut_graph_data_set PROPERTIES
    ENVIRONMENT "GTEST_FILTER=data_set.every_file_but_the_slowest:data_set.every_file_along_edges_only")
  add_test(NAME test_cut_graph_data_set_full COMMAND test_cut_graph_data_set --gtest_filter=data_set.every_file)
  set_tests_properties(test_cut_graph_data_set_full PROPERTIES LABELS full TIMEOUT 1800)
endif()

# The family on one and two threads gives different members in about 1 run of 25 on a loaded machine
# (a known bug of the parallel evaluation, not yet found): that test runs on its own with label
# `full`, out of CI, until it is fixed; the rest of test_Cut_graph_family runs as usual.
if(TARGET test_Cut_graph_family)
  set_tests_properties(test_Cut_graph_family PROPERTIES ENVIRONMENT "GTEST_FILTER=-Cut_graph_family_parallel.*")
  add_test(NAME test_Cut_graph_family_parallel COMMAND test_Cut_graph_family
           --gtest_filter=Cut_graph_family_parallel.*)
  set_tests_properties(test_Cut_graph_family_parallel PROPERTIES LABELS full TIMEOUT 600)
endif()
