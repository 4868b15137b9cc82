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
#include <CGAL/Dynamic_property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <iterator>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

namespace internal {

// Copies the refined surface of `result` into `refined` (empty) and sets `seam_map` on it; returns
// the halfedge correspondence (halfedge of `result.cut_graph.refined_mesh`, halfedge of `refined`).
// \throws std::invalid_argument if `refined` is not empty. Cost: O(n).
template <class TriangleMesh, class SeamEdgeMap>
std::vector<std::pair<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor,
                      typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> >
copy_refined_mesh(const Cut_graph_result<TriangleMesh>& result, TriangleMesh& refined, SeamEdgeMap seam_map)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  const TriangleMesh& source = result.cut_graph.refined_mesh;
  if(!faces(refined).empty() || !vertices(refined).empty())
    throw std::invalid_argument("compute_cut_graph: the output mesh `refined` must be empty");
  std::vector<std::pair<typename GT::halfedge_descriptor, typename GT::halfedge_descriptor> > h2h;
  CGAL::copy_face_graph(source, refined, parameters::halfedge_to_halfedge_output_iterator(std::back_inserter(h2h)));
  auto copied_edge = get(CGAL::dynamic_edge_property_t<typename GT::edge_descriptor>(), source);
  for(const auto& pair : h2h)
    put(copied_edge, edge(pair.first, source), edge(pair.second, refined));
  for(auto e : edges(refined))
    put(seam_map, e, false);
  for(auto e : result.cut_graph.seam_edges)
    put(seam_map, get(copied_edge, e), true);
  return h2h;
}

} // namespace internal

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
/// \throws std::invalid_argument if `refined` is not empty or `tm` is not a connected manifold
///         triangle mesh without degenerate faces (`check_mesh()`).
template <class TriangleMesh, class VertexScalarMap, class SeamEdgeMap>
Cut_graph_result<TriangleMesh>
compute_cut_graph(const TriangleMesh& tm, VertexScalarMap f, TriangleMesh& refined, SeamEdgeMap seam_map,
                  const Cut_graph_options& options = Cut_graph_options(),
                  const Reeb_graph_options& reeb_options = Reeb_graph_options())
{
  Cut_graph_family<TriangleMesh, VertexScalarMap> family(tm, f, reeb_options);
  Cut_graph_result<TriangleMesh> result;
  family.compute(options, result);
  internal::copy_refined_mesh(result, refined, seam_map);
  return result;
}

/// \brief Computes a cut-graph of `tm` as the overload above does, and writes the unfolding into
/// `uv_map` on the caller's `refined` mesh, as `CGAL::Surface_mesh_parameterization::parameterize()`
/// writes its UV map.
///
/// `uv_map` is a writable halfedge property map of `refined` whose value type is
/// `Cut_graph_result<TriangleMesh>::Point_2`. A halfedge `h` of a face gets the UV of corner
/// `target(h)` of `face(h)`; a border halfedge (on the boundary of the input) gets the UV of its
/// target in the face on its other side. So every halfedge that a `CGAL::Seam_mesh` over `refined`
/// and `seam_map` uses as a vertex holds the UV of that vertex, and `uv_map` serves as the seam
/// mesh's UV map (for `Surface_mesh_parameterization::IO::output_uvmap_to_off()`, say). `uv_map`
/// is left unchanged when the unfolding failed (`result.unfolding.ok()` is false).
/// Cost: the overload above, plus O(n).
/// \throws std::invalid_argument as the overload above.
template <class TriangleMesh, class VertexScalarMap, class SeamEdgeMap, class HalfedgeUVMap,
          class = std::enable_if_t<!std::is_convertible<HalfedgeUVMap, Cut_graph_options>::value> >
Cut_graph_result<TriangleMesh>
compute_cut_graph(const TriangleMesh& tm, VertexScalarMap f, TriangleMesh& refined, SeamEdgeMap seam_map,
                  HalfedgeUVMap uv_map, const Cut_graph_options& options = Cut_graph_options(),
                  const Reeb_graph_options& reeb_options = Reeb_graph_options())
{
  typedef Cut_graph_result<TriangleMesh> Result;
  Cut_graph_family<TriangleMesh, VertexScalarMap> family(tm, f, reeb_options);
  Result result;
  family.compute(options, result);
  const auto h2h = internal::copy_refined_mesh(result, refined, seam_map);
  if(!result.unfolding.ok())
    return result;
  const TriangleMesh& source = result.cut_graph.refined_mesh;
  auto corner_uv = get(CGAL::dynamic_halfedge_property_t<typename Result::Point_2>(), source);
  result.copy_uv(corner_uv);
  for(const auto& pair : h2h)
  {
    const auto h = pair.first;
    put(uv_map, pair.second, get(corner_uv, is_border(h, source) ? prev(opposite(h, source), source) : h));
  }
  return result;
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CUT_GRAPH_H
