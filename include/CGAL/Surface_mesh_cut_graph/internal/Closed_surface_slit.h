// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cut of a closed genus-0 working disk (a sphere): one slit, the paper's schema γ₁γ₁⁻¹.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CLOSED_SURFACE_SLIT_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CLOSED_SURFACE_SLIT_H

#include <CGAL/Surface_mesh_cut_graph/internal/Shortest_paths.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// The slit of a closed surface, as a chain of halfedges: the shortest edge path (Dijkstra, 3D edge
/// lengths) from a vertex a to the vertex b farthest from it, where a is `s` if it is not null,
/// otherwise the vertex farthest from the first vertex (a double sweep, so a and b are far apart).
/// If that path is a single edge a b (tiny meshes such as a tetrahedron), the slit is a -> c -> b
/// through an opposite vertex c of the edge, so that the disk has at least 4 border edges (the
/// seam-mesh unfolding rejects a digon). Cost: O(n log n).
/// \throws std::runtime_error for a mesh of one vertex.
template <class TriangleMesh, class LabelMap>
std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>
closed_surface_slit(const Working_disk<TriangleMesh, LabelMap>& disk,
                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor s)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  TriangleMesh& tm = disk.mesh();
  auto dist = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto pred = get(CGAL::dynamic_vertex_property_t<halfedge_descriptor>(), tm);
  auto dijkstra = [&](vertex_descriptor from, std::vector<halfedge_descriptor>* path_to_farthest) {
    for(vertex_descriptor v : vertices(tm)) { put(dist, v, std::numeric_limits<double>::infinity()); put(pred, v, GT::null_halfedge()); }
    put(dist, from, 0.);
    vertex_descriptor farthest = from;
    double far = 0.;
    auto expand = [&](vertex_descriptor u, double d, const auto& relax) {
      for(halfedge_descriptor h : halfedges_around_target(u, tm))
        if(relax(source(h, tm), d + disk.distance(source(h, tm), u))) put(pred, source(h, tm), opposite(h, tm));
    };
    auto settle = [&](vertex_descriptor u) {
      if(get(dist, u) > far) { far = get(dist, u); farthest = u; }
      return false;
    };
    search_shortest_paths(std::vector<vertex_descriptor>(1, from), dist, GT::null_vertex(), expand, settle);
    if(path_to_farthest)
      for(vertex_descriptor v = farthest; v != from; v = source(get(pred, v), tm)) path_to_farthest->push_back(get(pred, v));
    return farthest;
  };
  const vertex_descriptor a = (s != GT::null_vertex()) ? s : dijkstra(*vertices(tm).begin(), nullptr);
  std::vector<halfedge_descriptor> path;
  dijkstra(a, &path);
  std::reverse(path.begin(), path.end());
  if(path.empty()) throw std::runtime_error("Cut_graph_builder: closed M* with a single vertex cannot be cut");
  if(path.size() == 1)
  {
    const halfedge_descriptor ab = path.front();
    const vertex_descriptor va = source(ab, tm), vb = target(ab, tm);
    const vertex_descriptor c1 = target(next(ab, tm), tm), c2 = target(next(opposite(ab, tm), tm), tm);
    const vertex_descriptor c =
        (disk.distance(va, c1) + disk.distance(c1, vb) <= disk.distance(va, c2) + disk.distance(c2, vb)) ? c1 : c2;
    path.assign({halfedge(va, c, tm).first, halfedge(c, vb, tm).first});
  }
  return path;
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CLOSED_SURFACE_SLIT_H
