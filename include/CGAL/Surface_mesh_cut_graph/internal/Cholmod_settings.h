// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's settings for CHOLMOD: simplicial or supernodal factors, orderings.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CHOLMOD_SETTINGS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CHOLMOD_SETTINGS_H

#include <Eigen/Core>

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
#include <cholmod.h>
#endif

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Below this many rows CHOLMOD factors simplicially, above it supernodally (dense BLAS calls on
/// fronts). Measured on the benchmark's genus-1 plate Laplacians (2026-12-13, serial OpenBLAS,
/// CHOLMOD's OpenMP regions kept serial by Serial_openmp_scope), simplicial / supernodal
/// factorization: 0.20 / 0.17 ms at 300 rows, 0.67 / 0.44 at 1k, 6.8 / 2.6 at 5k, 19 / 5.5 at 10k,
/// 108 / 21 at 30k. (The earlier threshold of 50000 dated from before that scope, when libgomp's
/// system call at the end of each of the supernodal factorization's OpenMP regions made it slower
/// than the simplicial one below about 50k rows.)
constexpr Eigen::Index cholmod_supernodal_threshold = 1000;

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
/// The package's CHOLMOD settings for a matrix of `rows` rows: simplicial or supernodal (see
/// `cholmod_supernodal_threshold`), and CHOLMOD's default orderings (AMD, and METIS too when AMD's
/// fill is heavy; the better of the two is kept). Tried and measured (2026-12-12): AMD alone. On the
/// benchmark's 1M-vertex plate Laplacian it is the better choice (METIS's analysis took 5.3 s to save
/// 0.5 s of factorization: 10.1 s instead of 6.7 s for analysis + factorization + solve), but on the
/// cut-graph pipeline's systems (M* with its holes' virtual fans, the cut disk) METIS's ordering
/// pays off: the genus-10 plate of 1M vertices went from mesh to disk in 27.9 s with AMD alone,
/// 18.2 s with the default.
inline void configure_cholmod(cholmod_common& common, Eigen::Index rows)
{
  common.supernodal = (rows < cholmod_supernodal_threshold) ? CHOLMOD_SIMPLICIAL : CHOLMOD_SUPERNODAL;
}
#endif

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CHOLMOD_SETTINGS_H
