# Examples: one entry point per file, each reading the mesh given as its first argument, by default
# CGAL::data_file_path("meshes/eight.off") as CGAL's own examples do; the test suite runs each on the
# bundled mesh.
add_compile_options(${SMCG_CHECKED_RELEASE_OPTIONS}) # CGAL's preconditions on (top-level CMakeLists.txt)
# The directory of CGAL::data_file_path(): CGAL's CGAL_DATA_DIR when it holds the data set (CGAL::Data
# defines it), else the data set unpacked into the build tree (cmake/Surface_mesh_cut_graph_data.cmake).
# The environment variable CGAL_DATA_DIR overrides either when an example runs.
get_filename_component(SMCG_CGAL_DATA_ROOT "${SMCG_CGAL_DATA_DIR}" DIRECTORY)
file(GLOB SMCG_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${SMCG_EXAMPLE_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE CGAL::Surface_mesh_cut_graph)
  if(CGAL_DATA_DIR AND EXISTS "${CGAL_DATA_DIR}/meshes/eight.off")
    target_link_libraries(${name} PRIVATE CGAL::Data)
  elseif(EXISTS "${SMCG_CGAL_DATA_DIR}/eight.off")
    target_compile_definitions(${name} PRIVATE CGAL_DATA_DIR="${SMCG_CGAL_DATA_ROOT}")
  endif()
  if(SMCG_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND ${name} ${SMCG_DEFAULT_MESH})
  endif()
endforeach()
# Meshes an example cannot take end with the message and EXIT_FAILURE, never an uncaught exception:
# several components, quads, zero-area faces; and the atlas of several components.
if(SMCG_BUILD_TESTS)
  foreach(case "compute_cut_graph_example;blobby_3cc.off;components"
                "compute_cut_graph_example;cube_quad.off;not a triangle"
                "compute_cut_graph_example;degtri_sliding.off;degenerate"
                "compute_cut_graph_polyhedron_example;blobby_3cc.off;components"
                "compute_cut_graph_atlas_example;cube_quad.off;not a triangle"
                "cut_graph_stages_example;cube_quad.off;not a triangle")
    list(GET case 0 name)
    list(GET case 1 mesh)
    list(GET case 2 message)
    add_test(NAME example_${name}_refuses_${mesh} COMMAND ${name} ${SMCG_CGAL_DATA_DIR}/${mesh})
    set_tests_properties(example_${name}_refuses_${mesh} PROPERTIES
      PASS_REGULAR_EXPRESSION "error: .*${message}" FAIL_REGULAR_EXPRESSION "terminate called")
  endforeach()
  # Without an argument, the default mesh of CGAL's data set: eight.off, genus 2.
  add_test(NAME example_mesh_topology_example_default_mesh COMMAND mesh_topology_example)
  set_tests_properties(example_mesh_topology_example_default_mesh PROPERTIES
    PASS_REGULAR_EXPRESSION "meshes/eight.off: V = [0-9]+.*genus = 2" FAIL_REGULAR_EXPRESSION "WARNING")
  add_test(NAME example_compute_cut_graph_atlas_example_blobby_3cc
           COMMAND compute_cut_graph_atlas_example ${SMCG_CGAL_DATA_DIR}/blobby_3cc.off)
  set_tests_properties(example_compute_cut_graph_atlas_example_blobby_3cc PROPERTIES
    PASS_REGULAR_EXPRESSION "3 charts")
endif()
