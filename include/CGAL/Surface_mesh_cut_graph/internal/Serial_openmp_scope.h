// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Keeps the OpenMP regions of the sparse solvers (Debian's CHOLMOD) on the calling thread.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SERIAL_OPENMP_SCOPE_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SERIAL_OPENMP_SCOPE_H

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_OPENMP_RUNTIME
#include <omp.h>
#endif

#include <cstdlib>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// While alive, OpenMP parallel regions opened by the calling thread run on that thread alone
/// (max-active-levels 0, a per-thread setting: other threads are not affected), and the previous
/// setting comes back at the end of the scope. Every CHOLMOD call of the package runs inside one:
/// Debian's CHOLMOD (SuiteSparse 5) opens OpenMP regions of 4 threads around the front assembly
/// of its supernodal factorization, whatever OMP_NUM_THREADS says, and with a serial BLAS their
/// wake-ups and spin-waits cost more than they bring; the package's own parallelism is at the
/// level of families (members on several threads). Plain calls of the OpenMP API; nothing is
/// interposed.
///
/// Setting the environment variable SMCG_CHOLMOD_OPENMP (to anything) leaves CHOLMOD's regions as
/// they are. Without an OpenMP runtime this does nothing.
class Serial_openmp_scope
{
public:
  Serial_openmp_scope()
  {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_OPENMP_RUNTIME
    static const bool keep_threads = std::getenv("SMCG_CHOLMOD_OPENMP") != nullptr;
    if(keep_threads) return;
    m_previous = omp_get_max_active_levels();
    omp_set_max_active_levels(0);
#endif
  }
  ~Serial_openmp_scope()
  {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_OPENMP_RUNTIME
    if(m_previous < 0) return;
    omp_set_max_active_levels(m_previous);
#endif
  }
  Serial_openmp_scope(const Serial_openmp_scope&) = delete;
  Serial_openmp_scope& operator=(const Serial_openmp_scope&) = delete;

private:
  int m_previous = -1;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SERIAL_OPENMP_SCOPE_H
