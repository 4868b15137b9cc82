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
/// 108 / 21 at 30k.
constexpr Eigen::Index cholmod_supernodal_threshold = 1000;

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
/// The package's CHOLMOD settings for a matrix of `rows` rows: simplicial or supernodal (see
/// `cholmod_supernodal_threshold`), and the AMD ordering alone. CHOLMOD's default also tries METIS
/// when AMD's fill is heavy (at about 1M rows here) and keeps the better ordering, but METIS's
/// analysis costs more than its ordering saves. Measured 2026-12-13 at 1M vertices:
/// - the benchmark plate's Laplacian (genus 1), analysis + factorization + solve: 7.5 s with the
///   default (analysis 5.1 s), 3.0 s with AMD alone (analysis 0.37 s, factorization 2.5 against
///   2.2 s); genus 10: 7.2 against 2.0 s;
/// - mesh to disk with the default weights (`Multifrontal_lu` on the same analysis), genus 1:
///   21.8 against 12.5 s; with symmetric weights and unfolding, genus 1: 17.9 against 9.8 s, genus
///   10: 9.8 against 8.0 s.
/// (An earlier measurement, 2026-12-12, found the opposite on the genus-10 pipeline: 27.9 s with
/// AMD alone against 18.2 s; it predates the supernodal threshold of 1000 rows, the serial OpenMP
/// regions and the package's LU.)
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
