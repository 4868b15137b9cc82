# Finds every dependency of Surface_mesh_cut_graph; fails with a message that names the missing
# Debian package. Used by the build and by the installed package config.

macro(smcg_require found package debian)
  if(NOT ${found})
    message(FATAL_ERROR "Surface_mesh_cut_graph needs ${package}: install the Debian package "
      "'${debian}' (scripts/setup.sh installs every dependency).")
  endif()
endmacro()

find_package(CGAL QUIET)
smcg_require(CGAL_FOUND "CGAL 5.5" libcgal-dev)
find_package(Eigen3 3.3 QUIET NO_MODULE)
smcg_require(Eigen3_FOUND "Eigen 3" libeigen3-dev)
find_package(Boost 1.70 QUIET COMPONENTS graph)
smcg_require(Boost_FOUND "Boost.Graph" libboost-graph-dev)
find_package(spectra QUIET)
smcg_require(spectra_FOUND "Spectra" libspectra-dev)
find_package(TBB QUIET)
smcg_require(TBB_FOUND "TBB" libtbb-dev)

# Debian bookworm ships no CMake config for SuiteSparse, and CGAL's module lists wrong Debug
# libraries: find CHOLMOD and UMFPACK directly.
if(NOT TARGET SMCG::SuiteSparse)
  find_path(SMCG_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(SMCG_CHOLMOD_LIBRARY cholmod)
  find_library(SMCG_UMFPACK_LIBRARY umfpack)
  find_library(SMCG_AMD_LIBRARY amd)
  find_library(SMCG_COLAMD_LIBRARY colamd)
  find_library(SMCG_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  foreach(lib SMCG_CHOLMOD_INCLUDE_DIR SMCG_CHOLMOD_LIBRARY SMCG_UMFPACK_LIBRARY
      SMCG_AMD_LIBRARY SMCG_COLAMD_LIBRARY SMCG_SUITESPARSECONFIG_LIBRARY)
    smcg_require(${lib} "SuiteSparse (${lib})" libsuitesparse-dev)
  endforeach()
  # The BLAS that CHOLMOD and UMFPACK use; internal/Multifrontal_lu.h calls it too (dgemm, dtrsm).
  find_library(SMCG_BLAS_LIBRARY blas)
  smcg_require(SMCG_BLAS_LIBRARY "BLAS" libblas-dev)
  add_library(SMCG::SuiteSparse INTERFACE IMPORTED)
  set_target_properties(SMCG::SuiteSparse PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${SMCG_CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${SMCG_CHOLMOD_LIBRARY};${SMCG_UMFPACK_LIBRARY};${SMCG_AMD_LIBRARY};${SMCG_COLAMD_LIBRARY};${SMCG_SUITESPARSECONFIG_LIBRARY};${SMCG_BLAS_LIBRARY}")
  # Debian's CHOLMOD runs OpenMP regions; the package links the OpenMP runtime (not -fopenmp: its own
  # code has no pragmas) to keep them on the calling thread (internal::Serial_openmp_scope).
  find_package(OpenMP QUIET COMPONENTS CXX)
  if(OpenMP_CXX_FOUND AND OpenMP_CXX_LIBRARIES)
    set_property(TARGET SMCG::SuiteSparse APPEND PROPERTY INTERFACE_LINK_LIBRARIES "${OpenMP_CXX_LIBRARIES}")
    set_property(TARGET SMCG::SuiteSparse APPEND PROPERTY
      INTERFACE_COMPILE_DEFINITIONS CGAL_SURFACE_MESH_CUT_GRAPH_HAS_OPENMP_RUNTIME)
    set(SMCG_HAS_OPENMP_RUNTIME ON)
  endif()
endif()
