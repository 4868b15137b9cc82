// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shortest paths over the edge graph of a mesh with 3D edge lengths, by vertex index (through the
// package's Dijkstra loop, `search_shortest_paths`): used by the scalar functions (farthest-point
// sampling, far-apart vertices), the heat method's time step and the builder's choice of a central
// boundary.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_GRAPH_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_GRAPH_H

#include <CGAL/Surface_mesh_cut_graph/internal/Cotangent_laplacian.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Shortest_paths.h>

#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Dijkstra from `starts` that lowers `distance` (by index) where it can and stops where it
/// cannot: on an array of infinities, the distances from the nearest start; on the distances from
/// earlier starts, the distances from the nearest of all of them, visiting only the vertices that
/// get closer (and their rim). `for_each_neighbour(v, relax)` calls `relax(w, length)` for each
/// edge v w; `settled(v)` is called once per vertex whose distance is final, in increasing order of
/// distance (ties by index). Cost O(visited log visited).
template <class ForEachNeighbour, class Settled>
void lower_distances(const std::vector<std::size_t>& starts, std::vector<double>& distance,
                     const ForEachNeighbour& for_each_neighbour, const Settled& settled)
{
  for(std::size_t s : starts) distance[s] = 0;
  auto expand = [&](std::size_t v, double d, const auto& relax) {
    for_each_neighbour(v, [&](std::size_t w, double length) { relax(w, d + length); });
  };
  search_shortest_paths(starts, boost::make_iterator_property_map(distance.begin(), boost::typed_identity_property_map<std::size_t>()),
                        std::numeric_limits<std::size_t>::max(), expand, [&](std::size_t v) { settled(v); return false; });
}

/// The edge graph of a mesh in compressed form, by vertex index: the neighbours of vertex i are
/// neighbour[offset[i] .. offset[i + 1]), with the Euclidean lengths of the edges. Built once in
/// O(n) for several Dijkstra runs.
class Edge_graph
{
public:
  /// From a face graph; `by_index[i]` is the vertex of index i.
  template <class TriangleMesh, class VertexPointMap, class VertexIndexMap, class Vertices>
  Edge_graph(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim, const Vertices& by_index)
  {
    const std::size_t n = by_index.size();
    m_offset.assign(n + 1, 0);
    m_neighbour.reserve(2 * std::size_t(num_edges(tm)));
    m_length.reserve(2 * std::size_t(num_edges(tm)));
    for(std::size_t i = 0; i < n; ++i)
    {
      const Vector3d p = to_vector3d(get(vpm, by_index[i]));
      if(halfedge(by_index[i], tm) != boost::graph_traits<TriangleMesh>::null_halfedge())
        for(auto h : CGAL::halfedges_around_target(halfedge(by_index[i], tm), tm))
        {
          m_neighbour.push_back(static_cast<std::size_t>(get(vim, source(h, tm))));
          m_length.push_back(norm3(sub3(to_vector3d(get(vpm, source(h, tm))), p)));
        }
      m_offset[i + 1] = m_neighbour.size();
    }
  }

  /// From an indexed triangle mesh: `points` by vertex index, the triangles (consistently
  /// oriented) and the border loops (each in the direction opposite to its triangles' edges, so
  /// that each border edge gets its second direction from its loop).
  Edge_graph(const std::vector<std::array<double, 3> >& points,
             const std::vector<std::array<std::size_t, 3> >& triangles,
             const std::vector<std::vector<std::size_t> >& border_loops)
  {
    const std::size_t n = points.size();
    auto for_each_arc = [&](auto&& arc) {
      for(const std::array<std::size_t, 3>& t : triangles)
        for(int c = 0; c < 3; ++c) arc(t[c], t[(c + 1) % 3]);
      for(const std::vector<std::size_t>& loop : border_loops)
        for(std::size_t l = 0; l < loop.size(); ++l) arc(loop[l], loop[(l + 1) % loop.size()]);
    };
    m_offset.assign(n + 1, 0);
    for_each_arc([&](std::size_t x, std::size_t) { ++m_offset[x + 1]; });
    for(std::size_t i = 0; i < n; ++i) m_offset[i + 1] += m_offset[i];
    m_neighbour.resize(m_offset[n]);
    m_length.resize(m_offset[n]);
    std::vector<std::size_t> fill(m_offset.begin(), m_offset.end() - 1);
    for_each_arc([&](std::size_t x, std::size_t y) {
      m_neighbour[fill[x]] = y;
      m_length[fill[x]++] = norm3(sub3(points[x], points[y]));
    });
  }

  std::size_t number_of_vertices() const { return m_offset.size() - 1; }

  /// See the free function `lower_distances`.
  void lower_distances(const std::vector<std::size_t>& starts, std::vector<double>& distance) const
  {
    internal::lower_distances(starts, distance, [this](std::size_t v, const auto& relax) {
      for(std::size_t e = m_offset[v]; e < m_offset[v + 1]; ++e) relax(m_neighbour[e], m_length[e]);
    }, [](std::size_t) {});
  }

  /// The distances (by index) from the nearest of `sources`; infinity where none is reached.
  std::vector<double> distances(const std::vector<std::size_t>& sources) const
  {
    std::vector<double> distance(number_of_vertices(), std::numeric_limits<double>::infinity());
    lower_distances(sources, distance);
    return distance;
  }

private:
  std::vector<std::size_t> m_offset, m_neighbour;
  std::vector<double> m_length;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_GRAPH_H
