cmake_minimum_required(VERSION 3.16)
# A top-level build without a build type is a Release build (set before project(), which would
# otherwise create the entry empty; a parent project's choice is left alone).
get_property(smcg_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT DEFINED CMAKE_BUILD_TYPE AND NOT smcg_multi_config)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type")
endif()
project(Surface_mesh_cut_graph VERSION 0.1.0 LANGUAGES CXX)

# Header-only CGAL package: families of cut-graphs of triangle meshes (Patanè, Spagnuolo, Falcidieno).

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(SMCG_IS_TOP_LEVEL ON)
else()
  set(SMCG_IS_TOP_LEVEL OFF)
endif()
option(SMCG_BUILD_TESTS "Build the test suite" ${SMCG_IS_TOP_LEVEL})
option(SMCG_BUILD_EXAMPLES "Build the examples" ${SMCG_IS_TOP_LEVEL})
option(SMCG_BUILD_BENCHMARKS "Build the benchmarks" ${SMCG_IS_TOP_LEVEL})
option(SMCG_BUILD_TOOLS "Build the cut_graph command-line program" ${SMCG_IS_TOP_LEVEL})
option(SMCG_BUILD_FUZZERS "Build the libFuzzer targets (fuzz/; needs clang)" OFF)
# Malloc tunables, transparent huge pages and CHOLMOD's one-thread OpenMP regions without the OpenMP
# runtime, for the project's own programs (tools/process_tuning); the library never tunes a process.
option(SMCG_TUNE_PROCESS "Tune the process of the cut_graph program and the benchmarks" OFF)

# CGAL's preconditions vanish with NDEBUG and a bad call then crashes instead of throwing: Release
# builds of this project's tests, tools and examples keep them, at -O2 (the tests lower it to -O1).
# Those directories add these options; the benchmarks define NDEBUG and use -O3 themselves.
if(SMCG_IS_TOP_LEVEL)
  set(SMCG_CHECKED_RELEASE_OPTIONS $<$<CONFIG:Release>:-O2> $<$<CONFIG:Release>:-UNDEBUG>)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

include(Surface_mesh_cut_graph_dependencies)

add_library(Surface_mesh_cut_graph INTERFACE)
add_library(CGAL::Surface_mesh_cut_graph ALIAS Surface_mesh_cut_graph)
target_include_directories(Surface_mesh_cut_graph INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Surface_mesh_cut_graph INTERFACE cxx_std_17)
target_link_libraries(Surface_mesh_cut_graph INTERFACE
  CGAL::CGAL Eigen3::Eigen Boost::graph SMCG::Optional_dependencies)
include(GNUInstallDirs)

# The bundled default mesh and CGAL's data set (extracted into the build tree for tests).
set(SMCG_DEFAULT_MESH "${CMAKE_CURRENT_SOURCE_DIR}/data/genus2.off")
include(Surface_mesh_cut_graph_data)

if(SMCG_BUILD_TESTS)
  enable_testing()
endif()
if(SMCG_BUILD_TOOLS OR SMCG_BUILD_BENCHMARKS)
  add_subdirectory(tools/process_tuning)
endif()
if(SMCG_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(SMCG_BUILD_TESTS)
  add_subdirectory(test/Surface_mesh_cut_graph)
endif()
if(SMCG_BUILD_EXAMPLES)
  add_subdirectory(examples/Surface_mesh_cut_graph)
endif()
if(SMCG_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Surface_mesh_cut_graph)
endif()
if(SMCG_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
# The manual (the doc target), when Doxygen is found.
add_subdirectory(doc/Surface_mesh_cut_graph)

# Installable package: find_package(Surface_mesh_cut_graph) gives CGAL::Surface_mesh_cut_graph, from
# the install prefix or from this build tree (export below; test/consumer uses it).
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Surface_mesh_cut_graph EXPORT Surface_mesh_cut_graphTargets)
install(EXPORT Surface_mesh_cut_graphTargets NAMESPACE CGAL::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_cut_graph)
install(FILES cmake/Surface_mesh_cut_graph_dependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_cut_graph)
configure_package_config_file(cmake/Surface_mesh_cut_graphConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_cut_graphConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_cut_graph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_cut_graphConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
export(EXPORT Surface_mesh_cut_graphTargets NAMESPACE CGAL::
  FILE ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_cut_graphTargets.cmake)
configure_file(cmake/Surface_mesh_cut_graph_dependencies.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_cut_graph_dependencies.cmake COPYONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_cut_graphConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_cut_graphConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_cut_graph)
