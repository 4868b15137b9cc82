cmake_minimum_required(VERSION 3.16)
project(Surface_mesh_cut_graph VERSION 0.1.0 LANGUAGES CXX)

# Header-only CGAL package: families of cut-graphs of triangle meshes (Patanè, Spagnuolo, Falcidieno).

option(SMCG_BUILD_TESTS "Build the test suite" ON)
option(SMCG_BUILD_EXAMPLES "Build the examples" ON)
option(SMCG_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SMCG_BUILD_TOOLS "Build the cut_graph command-line program" ON)
option(SMCG_BUILD_FUZZERS "Build the libFuzzer targets (fuzz/; needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL's preconditions vanish with NDEBUG and a bad call then crashes instead of throwing:
# keep checks in Release builds of tests and tools. Benchmarks define NDEBUG themselves.
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags" FORCE)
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
  CGAL::CGAL Eigen3::Eigen Boost::graph Spectra::Spectra SMCG::SuiteSparse TBB::tbb)
target_compile_definitions(Surface_mesh_cut_graph INTERFACE
  CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD CGAL_SURFACE_MESH_CUT_GRAPH_HAS_TBB)
# CHOLMOD's one-thread OpenMP regions without libgomp's system calls (internal/Serial_openmp_scope.h):
# compiled into every program that links the package.
include(GNUInstallDirs)
if(SMCG_HAS_OPENMP_RUNTIME)
  target_sources(Surface_mesh_cut_graph INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/Surface_mesh_cut_graph/serial_openmp_regions.cpp>
    $<INSTALL_INTERFACE:$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/Surface_mesh_cut_graph/serial_openmp_regions.cpp>)
  target_link_libraries(Surface_mesh_cut_graph INTERFACE ${CMAKE_DL_LIBS})
  install(FILES src/Surface_mesh_cut_graph/serial_openmp_regions.cpp
    DESTINATION ${CMAKE_INSTALL_DATADIR}/Surface_mesh_cut_graph)
endif()

# The bundled default mesh and CGAL's data set (extracted into the build tree for tests).
set(SMCG_DEFAULT_MESH "${CMAKE_CURRENT_SOURCE_DIR}/data/genus2.off")
include(Surface_mesh_cut_graph_data)

if(SMCG_BUILD_TESTS)
  enable_testing()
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

# Installable package: find_package(Surface_mesh_cut_graph) gives CGAL::Surface_mesh_cut_graph.
include(GNUInstallDirs)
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
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_cut_graphConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_cut_graphConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_cut_graph)
