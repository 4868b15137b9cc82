// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

/// \file compute_cut_graph.h
/// The whole pipeline of Patanè, Spagnuolo, Falcidieno, "Families of cut-graphs for bordered meshes
/// with arbitrary genus": Reeb graph of f (section 2.1) -> handle cuts along meridians (2.1) ->
/// link paths (2.2) -> polygonal schema -> unfolding of the disk: `compute_cut_graph()`, the one-call
/// facade for one member. `Cut_graph_family` (Cut_graph_family.h) keeps what the members of a family
/// share, and enumerates, ranks and searches them.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CUT_GRAPH_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CUT_GRAPH_H

#include <CGAL/Surface_mesh_cut_graph/Cut_graph_family.h>

#include <CGAL/boost/graph/copy_face_graph.h>

#include <boost/graph/graph_traits.hpp>

#include <iterator>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// \brief Computes a cut-graph γ of `tm` from the scalar field `f` and unfolds the disk it
/// opens: the one-call facade of the pipeline (see `Cut_graph_family` for several members).
///
/// `refined` (empty on entry: its property maps, such as `seam_map`, are kept) receives the input
/// surface refined along γ (the iso-contours and link paths cut
/// through faces), and `seam_map` (a writable edge property map of `refined`, value `bool`) is set
/// to true exactly on the edges of γ, ready for `CGAL::Seam_mesh`. The returned result also holds
/// the disk, the polygonal schema, the unfolding and every figure.
/// A closed genus-0 mesh (a sphere) is cut along one slit between two far-apart vertices, the
/// schema γ₁γ₁⁻¹ of the paper.
/// Cost: O(n log n + m) for the Reeb graph, plus the handle cuts and link paths (one sparse
/// factorization of the embedding with the single schedule, b̄ - 1 with the paper's) and one
/// sparse solve for the unfolding.
template <class TriangleMesh, class VertexScalarMap, class SeamEdgeMap>
Cut_graph_result<TriangleMesh>
compute_cut_graph(const TriangleMesh& tm, VertexScalarMap f, TriangleMesh& refined, SeamEdgeMap seam_map,
                  const Cut_graph_options& options = Cut_graph_options(),
                  const Reeb_graph_options& reeb_options = Reeb_graph_options())
{
  Cut_graph_family<TriangleMesh, VertexScalarMap> family(tm, f, reeb_options);
  Cut_graph_result<TriangleMesh> result;
  family.compute(options, result);
  // Copy the refined mesh out, with the seam edges through the edge correspondence.
  typedef boost::graph_traits<TriangleMesh> GT;
  std::vector<std::pair<typename GT::halfedge_descriptor, typename GT::halfedge_descriptor> > h2h;
  if(!faces(refined).empty() || !vertices(refined).empty())
    throw std::invalid_argument("compute_cut_graph: the output mesh `refined` must be empty");
  CGAL::copy_face_graph(result.cut_graph.refined_mesh, refined,
                        parameters::halfedge_to_halfedge_output_iterator(std::back_inserter(h2h)));
  std::map<typename GT::edge_descriptor, typename GT::edge_descriptor> edge_map;
  for(const auto& pair : h2h)
    edge_map[edge(pair.first, result.cut_graph.refined_mesh)] = edge(pair.second, refined);
  for(auto e : edges(refined))
    put(seam_map, e, false);
  for(auto e : result.cut_graph.seam_edges)
    put(seam_map, edge_map.at(e), true);
  return result;
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CUT_GRAPH_H
