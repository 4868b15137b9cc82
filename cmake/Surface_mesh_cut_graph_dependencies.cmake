# Finds the dependencies of Surface_mesh_cut_graph. Used by the build and by the installed package
# config, so that a consumer gets the optional dependencies found on its own machine.
# - Required: CGAL, Eigen 3, Boost.Graph. A missing one is a fatal error naming its Debian package.
# - Optional, each used when found unless its option is OFF:
#   SMCG_WITH_SUITESPARSE  CHOLMOD and UMFPACK, with the BLAS (cblas.h) and the OpenMP runtime that
#                          Debian's CHOLMOD uses: defines CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
#                          (and _HAS_OPENMP_RUNTIME); without it Eigen's SimplicialLDLT and SparseLU.
#   SMCG_WITH_SPECTRA      Spectra: defines CGAL_SURFACE_MESH_CUT_GRAPH_HAS_SPECTRA (the Lanczos
#                          eigen solver); without it the package's block Krylov solver.
#   SMCG_WITH_TBB          TBB: defines CGAL_SURFACE_MESH_CUT_GRAPH_HAS_TBB (families and heat
#                          factorizations on several threads); without it they run one after the other.
# What is used is gathered in the interface target SMCG::Optional_dependencies, which the package
# target links; SMCG_USES_SUITESPARSE, SMCG_USES_SPECTRA and SMCG_USES_TBB say which were found.

option(SMCG_WITH_SUITESPARSE "Use SuiteSparse (CHOLMOD, UMFPACK) and the BLAS when found" ON)
option(SMCG_WITH_SPECTRA "Use Spectra when found" ON)
option(SMCG_WITH_TBB "Use TBB when found" ON)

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

# Links `libraries` into the package's target and defines `definition` for its users.
macro(smcg_add_optional_dependency libraries definition)
  set_property(TARGET SMCG::Optional_dependencies APPEND PROPERTY INTERFACE_LINK_LIBRARIES "${libraries}")
  set_property(TARGET SMCG::Optional_dependencies APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS ${definition})
endmacro()

# With `option` ON, find_package(`package`) and, when it is found, use `target` with `definition` and
# set `uses` ON.
macro(smcg_use_package_when_found option package target definition uses)
  if(${option})
    find_package(${package} QUIET)
    if(${package}_FOUND)
      smcg_add_optional_dependency(${target} ${definition})
      set(${uses} ON)
    endif()
  endif()
endmacro()

if(NOT TARGET SMCG::Optional_dependencies)
  add_library(SMCG::Optional_dependencies INTERFACE IMPORTED)
  set(SMCG_USES_SUITESPARSE OFF)
  set(SMCG_USES_SPECTRA OFF)
  set(SMCG_USES_TBB OFF)
  set(SMCG_HAS_OPENMP_RUNTIME OFF)

  smcg_use_package_when_found(SMCG_WITH_SPECTRA spectra Spectra::Spectra CGAL_SURFACE_MESH_CUT_GRAPH_HAS_SPECTRA
    SMCG_USES_SPECTRA)
  smcg_use_package_when_found(SMCG_WITH_TBB TBB TBB::tbb CGAL_SURFACE_MESH_CUT_GRAPH_HAS_TBB SMCG_USES_TBB)

  # Debian bookworm ships no CMake config for SuiteSparse, and CGAL's module lists wrong Debug
  # libraries: find CHOLMOD and UMFPACK directly. The BLAS is the one they link; the package's
  # multifrontal LU calls it too, through CBLAS (internal/Multifrontal_lu.h).
  if(SMCG_WITH_SUITESPARSE)
    find_path(SMCG_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
    find_library(SMCG_CHOLMOD_LIBRARY cholmod)
    find_library(SMCG_UMFPACK_LIBRARY umfpack)
    find_library(SMCG_AMD_LIBRARY amd)
    find_library(SMCG_COLAMD_LIBRARY colamd)
    find_library(SMCG_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
    find_path(SMCG_CBLAS_INCLUDE_DIR cblas.h PATH_SUFFIXES openblas)
    find_library(SMCG_BLAS_LIBRARY blas)
    set(smcg_suitesparse_found ON)
    foreach(part SMCG_CHOLMOD_INCLUDE_DIR SMCG_CHOLMOD_LIBRARY SMCG_UMFPACK_LIBRARY SMCG_AMD_LIBRARY
        SMCG_COLAMD_LIBRARY SMCG_SUITESPARSECONFIG_LIBRARY SMCG_CBLAS_INCLUDE_DIR SMCG_BLAS_LIBRARY)
      if(NOT ${part})
        set(smcg_suitesparse_found OFF)
      endif()
    endforeach()
    if(smcg_suitesparse_found)
      set_property(TARGET SMCG::Optional_dependencies APPEND PROPERTY
        INTERFACE_INCLUDE_DIRECTORIES "${SMCG_CHOLMOD_INCLUDE_DIR};${SMCG_CBLAS_INCLUDE_DIR}")
      smcg_add_optional_dependency("${SMCG_CHOLMOD_LIBRARY};${SMCG_UMFPACK_LIBRARY};${SMCG_AMD_LIBRARY};${SMCG_COLAMD_LIBRARY};${SMCG_SUITESPARSECONFIG_LIBRARY};${SMCG_BLAS_LIBRARY}"
        CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD)
      set(SMCG_USES_SUITESPARSE ON)
      # Debian's CHOLMOD runs OpenMP regions; the package links the OpenMP runtime (not -fopenmp:
      # its own code has no pragmas) to keep them on the calling thread (internal::Serial_openmp_scope).
      find_package(OpenMP QUIET COMPONENTS CXX)
      if(OpenMP_CXX_FOUND AND OpenMP_CXX_LIBRARIES)
        smcg_add_optional_dependency("${OpenMP_CXX_LIBRARIES}" CGAL_SURFACE_MESH_CUT_GRAPH_HAS_OPENMP_RUNTIME)
        set(SMCG_HAS_OPENMP_RUNTIME ON)
      endif()
    endif()
  endif()

  message(STATUS "Surface_mesh_cut_graph: SuiteSparse ${SMCG_USES_SUITESPARSE} (OpenMP runtime "
    "${SMCG_HAS_OPENMP_RUNTIME}), Spectra ${SMCG_USES_SPECTRA}, TBB ${SMCG_USES_TBB}")
endif()
