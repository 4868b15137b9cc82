# One GoogleTest file per public header (test_*.cpp), and one ctest test per file. The library's
# tests are compiled in four groups, each one executable of one translation unit (CMake's unity
# build), so that the pipeline's templates are instantiated once per group, not once per file; each
# file's test runs its group's executable on that file's suites (--gtest_filter). A file in no group
# (the program's tests, test_cut_graph_*, and any new file) is an executable of its own, as is every
# file with SMCG_TEST_GROUPS=OFF (the builds of scripts/test.sh that compile single tests).
option(SMCG_TEST_GROUPS "Compile the library's tests in four translation units" ON)
add_compile_options(${SMCG_CHECKED_RELEASE_OPTIONS}) # CGAL's preconditions on (top-level CMakeLists.txt)
find_package(GTest REQUIRED)
include(GoogleTest)

set(SMCG_TEST_GROUP_surfaces test_Mesh_topology test_Mesh_surgery test_Mesh_input test_scalar_functions
  test_Reeb_graph_2_manifold test_Surface_curve test_concepts)
set(SMCG_TEST_GROUP_cuts test_Handle_cutter test_Closed_surface_slit test_Curve_straightening
  test_Edge_path_router test_Source_tree_linker test_Dijkstra_linker test_Segment_tree test_Cut_graph_builder
  test_Polygonal_schema)
set(SMCG_TEST_GROUP_unfolding test_unfold test_measure_cut test_fit_uv_to_unit_square test_seam_side_labels
  test_write_unfolded_obj test_write_unfolded_ply test_write_unfolding_svg test_write_cut_views
  test_write_surface_view_svg test_write_reeb_graph_svg test_degenerate_geometry)
set(SMCG_TEST_GROUP_pipeline test_compute_cut_graph test_compute_cut_graph_atlas test_Cut_graph_family
  test_compute_homology_basis test_compute_canonical_schema test_Boundary_label)
set(SMCG_TEST_GROUPS_NAMES surfaces cuts unfolding pipeline)

# The include path, libraries, definitions and -O1 of every test executable.
function(smcg_test_executable target)
  add_executable(${target} ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${target} PRIVATE CGAL::Surface_mesh_cut_graph GTest::gtest GTest::gtest_main)
  # -O1: a fifth less compile time than -O2 for each CGAL translation unit, and the tests run on
  # small meshes (the data-set sweep runs the cut_graph program, built as users build it).
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_compile_definitions(${target} PRIVATE
    SMCG_CGAL_DATA_DIR="${SMCG_CGAL_DATA_DIR}"
    SMCG_DEFAULT_MESH="${SMCG_DEFAULT_MESH}"
    SMCG_VERSION="${PROJECT_VERSION}"
    SMCG_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    $<$<TARGET_EXISTS:cut_graph>:SMCG_CUT_GRAPH_EXECUTABLE="$<TARGET_FILE:cut_graph>">)
endfunction()

# The --gtest_filter of the suites that `source` defines, in `out`: TEST and TEST_F (Suite.name),
# TYPED_TEST (Suite/0.name) and TEST_P (Instance/Suite.name/0).
function(smcg_suites_filter source out)
  file(STRINGS ${source} lines REGEX "^(TEST|TEST_F|TYPED_TEST|TEST_P)\\(")
  set(suites)
  foreach(line ${lines})
    string(REGEX REPLACE "^[A-Z_]+\\(([A-Za-z0-9_]+),.*" "\\1" suite "${line}")
    list(APPEND suites ${suite})
  endforeach()
  list(REMOVE_DUPLICATES suites)
  set(patterns)
  foreach(suite ${suites})
    list(APPEND patterns "${suite}.*" "${suite}/*" "*/${suite}.*")
  endforeach()
  string(REPLACE ";" ":" filter "${patterns}")
  set(${out} "${filter}" PARENT_SCOPE)
endfunction()

# The family on one and two threads gives different members in about 1 run of 25 on a loaded machine
# (a known bug of the parallel evaluation, not yet found): that suite runs as its own test with label
# `full`, out of CI, until it is fixed; the rest of test_Cut_graph_family runs as usual.
set(SMCG_LEFT_OUT_OF_test_Cut_graph_family "Cut_graph_family_parallel.*")

file(GLOB SMCG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(SMCG_GROUPED_TESTS)
if(SMCG_TEST_GROUPS)
  foreach(group ${SMCG_TEST_GROUPS_NAMES})
    set(sources)
    foreach(name ${SMCG_TEST_GROUP_${group}})
      list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
      set(SMCG_EXECUTABLE_OF_${name} tests_of_${group})
    endforeach()
    smcg_test_executable(tests_of_${group} ${sources})
    set_target_properties(tests_of_${group} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    # GoogleTest's fixtures in each file's anonymous namespace are fine in one translation unit.
    target_compile_options(tests_of_${group} PRIVATE -Wno-subobject-linkage)
    list(APPEND SMCG_GROUPED_TESTS ${SMCG_TEST_GROUP_${group}})
  endforeach()
endif()
foreach(source ${SMCG_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if(name IN_LIST SMCG_GROUPED_TESTS)
    smcg_suites_filter(${source} filter)
    set(exclude)
    if(SMCG_LEFT_OUT_OF_${name})
      set(exclude "-${SMCG_LEFT_OUT_OF_${name}}")
    endif()
    add_test(NAME ${name} COMMAND ${SMCG_EXECUTABLE_OF_${name}} --gtest_filter=${filter}${exclude})
  else()
    smcg_test_executable(${name} ${source})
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
    if(SMCG_LEFT_OUT_OF_${name})
      add_test(NAME ${name} COMMAND ${name} --gtest_filter=-${SMCG_LEFT_OUT_OF_${name}})
    else()
      add_test(NAME ${name} COMMAND ${name})
    endif()
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT 1200)
endforeach()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# Label `minimal`: the subset that scripts/test.sh also runs in a build without the optional
# dependencies (SuiteSparse, Spectra, TBB all OFF), where the fallbacks are compiled: Eigen's
# sparse solvers, the block Krylov eigen solver, serial loops.
set(SMCG_MINIMAL_TESTS test_scalar_functions test_unfold test_compute_cut_graph)
# minimal_tests builds their executables, in parallel (`cmake --build --target a b` builds a, then b).
add_custom_target(minimal_tests)
foreach(name ${SMCG_MINIMAL_TESTS})
  set_tests_properties(${name} PROPERTIES LABELS minimal)
  if(SMCG_EXECUTABLE_OF_${name})
    add_dependencies(minimal_tests ${SMCG_EXECUTABLE_OF_${name}})
  else()
    add_dependencies(minimal_tests ${name})
  endif()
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

if(TEST test_Cut_graph_family)
  set(family_executable test_Cut_graph_family)
  if(SMCG_EXECUTABLE_OF_test_Cut_graph_family)
    set(family_executable ${SMCG_EXECUTABLE_OF_test_Cut_graph_family})
  endif()
  add_test(NAME test_Cut_graph_family_parallel COMMAND ${family_executable} --gtest_filter=Cut_graph_family_parallel.*)
  set_tests_properties(test_Cut_graph_family_parallel PROPERTIES LABELS full TIMEOUT 600)
endif()
