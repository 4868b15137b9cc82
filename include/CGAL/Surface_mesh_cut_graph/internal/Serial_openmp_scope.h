// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Keeps the OpenMP regions of the sparse solvers (Debian's CHOLMOD) on the calling thread, and, with
// src/Surface_mesh_cut_graph/serial_openmp_regions.cpp linked in, lets them skip the OpenMP runtime.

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
/// of its supernodal factorization, whatever OMP_NUM_THREADS says, and their wake-ups and
/// spin-waits cost more than they bring with the serial BLAS the package installs: on the
/// benchmark's plates (2 cores, 2026-12-12) one supernodal factorization took 1.3x as long at
/// 100k vertices and 2x at 1M (6.1 s against 3.0 s) with them.
///
/// A region kept on one thread still goes through the OpenMP runtime, and GCC's libgomp ends
/// every region, even a one-thread one, with a futex system call: CHOLMOD opens a few regions per
/// supernode, about 110,000 per factorization of a 100k-vertex Laplacian, and on the virtual
/// machines measured a system call costs about 1 us, so they took 110 of its 230 ms. The package's
/// CMake target therefore compiles src/Surface_mesh_cut_graph/serial_openmp_regions.cpp into every
/// program that links it: its GOMP_parallel runs the region's body directly while `is_active()`
/// (OpenMP's semantics for a region of one thread without a team: omp_get_level() reads 0 inside),
/// and hands every other region to libgomp. With it, that factorization takes 120 ms.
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
    ++depth();
#endif
  }
  ~Serial_openmp_scope()
  {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_OPENMP_RUNTIME
    if(m_previous < 0) return;
    --depth();
    omp_set_max_active_levels(m_previous);
#endif
  }
  Serial_openmp_scope(const Serial_openmp_scope&) = delete;
  Serial_openmp_scope& operator=(const Serial_openmp_scope&) = delete;

  /// Whether the calling thread is inside a scope (that keeps its regions on the thread).
  static bool is_active() { return depth() > 0; }

private:
  static int& depth()
  {
    static thread_local int value = 0;
    return value;
  }

  int m_previous = -1;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SERIAL_OPENMP_SCOPE_H
