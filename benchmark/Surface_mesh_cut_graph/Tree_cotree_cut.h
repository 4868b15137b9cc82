// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The reference cut of the benchmark: a cut-graph along mesh edges by the tree-cotree decomposition
// (Eppstein 2003) with Erickson and Whittlesey's greedy loops (2005). The package's cuts are measured
// against it (measure_cut.h), both unfolded with the package's unfold().

#ifndef SURFACE_MESH_CUT_GRAPH_BENCHMARK_TREE_COTREE_CUT_H
#define SURFACE_MESH_CUT_GRAPH_BENCHMARK_TREE_COTREE_CUT_H

#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_graph.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

namespace Surface_mesh_cut_graph_benchmark {

/// What `compute_tree_cotree_cut()` returns.
template <class TriangleMesh>
struct Tree_cotree_cut
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  /// The cut: interior edges only (the boundaries are part of the cut-graph but are not seams).
  std::vector<edge_descriptor> seam_edges;
  /// Edges left out of both the tree and the cotree: 2g + b - 1 for genus g and b >= 1 boundaries,
  /// 2g on a closed surface (whose generators are the loops they close).
  std::size_t leftover_edges = 0;
  double length = 0.;
};

namespace internal {

// The mesh by indices: vertex and face index of each descriptor, the two ends, the two faces
// (npos for none) and the length of every edge.
template <class TriangleMesh, class VertexPointMap>
struct Indexed_mesh
{
  typedef boost::graph_traits<TriangleMesh> GT;
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();
  std::vector<typename GT::edge_descriptor> edges;
  std::vector<std::size_t> end0, end1, face0, face1;
  std::vector<double> length;
  std::vector<std::vector<std::size_t> > incident; // edges around each vertex
  std::vector<bool> on_border;                     // per vertex
  std::size_t number_of_faces = 0;

  Indexed_mesh(const TriangleMesh& tm, const VertexPointMap& vpm)
  {
    auto vertex_index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
    auto face_index = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
    std::size_t n = 0;
    for(auto v : vertices(tm)) put(vertex_index, v, n++);
    for(auto f : faces(tm)) put(face_index, f, number_of_faces++);
    incident.resize(n);
    on_border.assign(n, false);
    for(auto e : CGAL::edges(tm))
    {
      const auto h = halfedge(e, tm), o = opposite(h, tm);
      const std::size_t a = get(vertex_index, source(h, tm)), b = get(vertex_index, target(h, tm));
      const std::size_t k = edges.size();
      edges.push_back(e);
      end0.push_back(a);
      end1.push_back(b);
      face0.push_back(is_border(h, tm) ? npos : get(face_index, face(h, tm)));
      face1.push_back(is_border(o, tm) ? npos : get(face_index, face(o, tm)));
      if(face0.back() == npos || face1.back() == npos) on_border[a] = on_border[b] = true;
      const auto p = get(vpm, source(h, tm)), q = get(vpm, target(h, tm));
      length.push_back(std::sqrt(CGAL::square(CGAL::to_double(p.x()) - CGAL::to_double(q.x())) +
                                 CGAL::square(CGAL::to_double(p.y()) - CGAL::to_double(q.y())) +
                                 CGAL::square(CGAL::to_double(p.z()) - CGAL::to_double(q.z()))));
      incident[a].push_back(k);
      incident[b].push_back(k);
    }
  }

  std::size_t number_of_vertices() const { return incident.size(); }
  std::size_t other_end(std::size_t edge, std::size_t v) const { return end0[edge] == v ? end1[edge] : end0[edge]; }
  bool is_border_edge(std::size_t edge) const { return face0[edge] == npos || face1[edge] == npos; }
};

// Dijkstra over the edges from `roots`: the distance of every vertex and the edge to its parent
// (npos at a root and where no root reaches). Border edges are not used when `skip_border` is set,
// so that each boundary is reached from its own vertices. Cost O(E log V).
template <class Mesh>
void shortest_path_tree(const Mesh& mesh, const std::vector<std::size_t>& roots, bool skip_border,
                        std::vector<double>& distance, std::vector<std::size_t>& parent_edge)
{
  distance.assign(mesh.number_of_vertices(), std::numeric_limits<double>::infinity());
  parent_edge.assign(mesh.number_of_vertices(), Mesh::npos);
  // The package's Dijkstra loop; an edge that lowers the distance of its far end becomes its parent.
  CGAL::Surface_mesh_cut_graph::internal::lower_distances(roots, distance, [&](std::size_t v, const auto& relax) {
    for(std::size_t e : mesh.incident[v])
    {
      if(skip_border && mesh.is_border_edge(e)) continue;
      const std::size_t w = mesh.other_end(e, v);
      const double before = distance[w];
      relax(w, mesh.length[e]);
      if(distance[w] < before) parent_edge[w] = e;
    }
  }, [](std::size_t) {});
}

// Marks in `in_cut` the edges from `v` up the tree to its root.
template <class Mesh>
void mark_path_to_root(const Mesh& mesh, const std::vector<std::size_t>& parent_edge, std::size_t v,
                       std::vector<bool>& in_cut)
{
  while(parent_edge[v] != Mesh::npos && !in_cut[parent_edge[v]])
  {
    in_cut[parent_edge[v]] = true;
    v = mesh.other_end(parent_edge[v], v);
  }
}

// Removes dangling edges from the cut: repeatedly, a cut edge with an end of cut-degree 1 (border
// edges count towards the degree and are never removed).
template <class Mesh>
void prune_dangling_edges(const Mesh& mesh, std::vector<bool>& in_cut)
{
  std::vector<std::size_t> degree(mesh.number_of_vertices(), 0);
  for(std::size_t e = 0; e < in_cut.size(); ++e)
    if(in_cut[e] || mesh.is_border_edge(e)) { ++degree[mesh.end0[e]]; ++degree[mesh.end1[e]]; }
  std::vector<std::size_t> stack;
  for(std::size_t v = 0; v < degree.size(); ++v)
    if(degree[v] == 1) stack.push_back(v);
  while(!stack.empty())
  {
    const std::size_t v = stack.back();
    stack.pop_back();
    if(degree[v] != 1) continue;
    for(std::size_t e : mesh.incident[v])
      if(in_cut[e])
      {
        in_cut[e] = false;
        degree[v] = 0;
        const std::size_t w = mesh.other_end(e, v);
        if(--degree[w] == 1) stack.push_back(w);
        break;
      }
  }
}

// The slit of a closed genus-0 surface: the shortest edge path between two far-apart vertices
// (the far end of a sweep from vertex 0, then the far end of a sweep from there).
template <class Mesh>
void mark_slit(const Mesh& mesh, std::vector<bool>& in_cut)
{
  std::vector<double> distance;
  std::vector<std::size_t> parent;
  auto farthest = [&]() {
    std::size_t best = 0;
    for(std::size_t v = 0; v < distance.size(); ++v)
      if(std::isfinite(distance[v]) && distance[v] > distance[best]) best = v;
    return best;
  };
  shortest_path_tree(mesh, {0}, false, distance, parent);
  const std::size_t a = farthest();
  shortest_path_tree(mesh, {a}, false, distance, parent);
  mark_path_to_root(mesh, parent, farthest(), in_cut);
}

} // namespace internal

/// Cuts `tm` into one topological disk along its edges: the tree-cotree decomposition with the
/// greedy loops of Erickson and Whittlesey.
/// - T is a shortest-path tree (Dijkstra on edge lengths) from `root` on a closed surface, and from
///   all border vertices at once on a bordered one (as if every boundary were contracted to one
///   root, so that every boundary is joined to the cut); border edges are never in T.
/// - C is a maximum spanning tree of the dual graph over the interior edges not in T, an edge
///   weighing the length of the loop it closes with T (Kruskal).
/// - Each of the edges in neither (2g on a closed surface, 2g + b - 1 with b >= 1 boundaries) closes a
///   loop through T; the cut is the union of these loops with the boundaries, pruned of dangling edges.
/// A closed genus-0 surface has no such edge and is cut along a slit, the shortest edge path between
/// two far-apart vertices; a disk gets an empty cut.
///
/// \pre `tm` is a connected, orientable, manifold triangle mesh with at least one face;
///      `root < num_vertices(tm)` (the index in the order of `vertices(tm)`).
/// Cost: O(E log E) (Dijkstra and the sort of Kruskal) plus O(E) for the loops and the pruning.
///
/// \param np optional `vertex_point_map`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Tree_cotree_cut<TriangleMesh> compute_tree_cotree_cut(const TriangleMesh& tm, std::size_t root = 0,
                                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  const Vpm vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
  typedef internal::Indexed_mesh<TriangleMesh, Vpm> Mesh;
  const Mesh mesh(tm, vpm);
  if(root >= mesh.number_of_vertices())
    throw std::invalid_argument("compute_tree_cotree_cut: the root is not a vertex of the mesh");

  std::vector<std::size_t> roots;
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    if(mesh.on_border[v]) roots.push_back(v);
  const bool closed = roots.empty();
  if(closed) roots.push_back(root);
  std::vector<double> distance;
  std::vector<std::size_t> parent_edge;
  internal::shortest_path_tree(mesh, roots, true, distance, parent_edge);

  // The cotree: Kruskal over the dual edges, longest loop first.
  const std::size_t number_of_edges = mesh.edges.size();
  std::vector<bool> in_tree(number_of_edges, false);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    if(parent_edge[v] != Mesh::npos) in_tree[parent_edge[v]] = true;
  std::vector<std::size_t> candidates;
  for(std::size_t e = 0; e < number_of_edges; ++e)
    if(!in_tree[e] && !mesh.is_border_edge(e)) candidates.push_back(e);
  auto loop_length = [&](std::size_t e) { return distance[mesh.end0[e]] + distance[mesh.end1[e]] + mesh.length[e]; };
  std::sort(candidates.begin(), candidates.end(),
            [&](std::size_t x, std::size_t y) { return loop_length(x) > loop_length(y); });
  CGAL::Surface_mesh_cut_graph::internal::Disjoint_sets dual(mesh.number_of_faces);
  std::vector<bool> in_cut(number_of_edges, false);
  Tree_cotree_cut<TriangleMesh> result;
  for(std::size_t e : candidates)
    if(!dual.unite(mesh.face0[e], mesh.face1[e]))
    {
      ++result.leftover_edges;
      in_cut[e] = true;
      internal::mark_path_to_root(mesh, parent_edge, mesh.end0[e], in_cut);
      internal::mark_path_to_root(mesh, parent_edge, mesh.end1[e], in_cut);
    }
  if(closed && result.leftover_edges == 0)
    internal::mark_slit(mesh, in_cut);
  else
    internal::prune_dangling_edges(mesh, in_cut);

  for(std::size_t e = 0; e < number_of_edges; ++e)
    if(in_cut[e])
    {
      result.seam_edges.push_back(mesh.edges[e]);
      result.length += mesh.length[e];
    }
  return result;
}

} // namespace Surface_mesh_cut_graph_benchmark

#endif // SURFACE_MESH_CUT_GRAPH_BENCHMARK_TREE_COTREE_CUT_H
