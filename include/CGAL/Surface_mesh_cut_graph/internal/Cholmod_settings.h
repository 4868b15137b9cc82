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
/// fronts): the supernodal factorization of the package's Laplacians is the faster one from about
/// a thousand rows on.
constexpr Eigen::Index cholmod_supernodal_threshold = 1000;

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
/// The package's CHOLMOD settings for a matrix of `rows` rows: simplicial or supernodal (see
/// `cholmod_supernodal_threshold`), and the AMD ordering alone. CHOLMOD's default also tries METIS
/// when AMD's fill is heavy (at about 1M rows here) and keeps the better ordering, but METIS's
/// analysis costs more than its ordering saves on the package's matrices, whether they are factored
/// by Cholesky or by `Multifrontal_lu` on the same analysis.
inline void configure_cholmod(cholmod_common& common, Eigen::Index rows)
{
  common.supernodal = (rows < cholmod_supernodal_threshold) ? CHOLMOD_SIMPLICIAL : CHOLMOD_SUPERNODAL;
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_AMD;
}
#endif

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CHOLMOD_SETTINGS_H
