// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The walk along mesh edges beside an iso-contour: each crossing of the contour replaced by the end
// of its edge on one side of the level. Two consecutive crossings lie on one triangle, so their
// ends on one side are one vertex or the two ends of the triangle's third edge: the walk runs along
// edges, and it is homotopic to the contour (each piece of the contour in a triangle slides to the
// triangle's corner or edge on that side). Cutting along it instead of the contour leaves the mesh
// unrefined.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_WALK_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_WALK_H

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>

#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Drops consecutive repeats and back-and-forth steps (u, v, u becomes u) from `walk`, cyclically
/// when `is_closed`. Cost: O(k) for k vertices.
template <class Vertex>
void reduce_edge_walk(std::vector<Vertex>& walk, bool is_closed)
{
  std::vector<Vertex> reduced;
  reduced.reserve(walk.size());
  for(const Vertex& v : walk)
  {
    if(!reduced.empty() && reduced.back() == v) continue;
    if(reduced.size() >= 2 && reduced[reduced.size() - 2] == v) { reduced.pop_back(); continue; }
    reduced.push_back(v);
  }
  // Around the start of a closed walk: the same steps across the seam of the cycle.
  for(bool changed = is_closed; changed;)
  {
    changed = false;
    const std::size_t n = reduced.size();
    if(n >= 2 && reduced.front() == reduced.back()) { reduced.pop_back(); changed = true; }
    else if(n >= 3 && reduced[n - 1] == reduced[1]) { reduced.erase(reduced.begin()); reduced.pop_back(); changed = true; }
    else if(n >= 3 && reduced[n - 2] == reduced[0]) { reduced.resize(n - 2); changed = true; }
  }
  walk.swap(reduced);
}

/// The walk along the edges of `tm` beside `curve`, a contour of `values` (a readable vertex map of
/// `tm`): each point of the curve inside an edge replaced by the end of the edge with the smaller
/// value (`below`) or the larger one (ties: the source of the point's halfedge); a point at a vertex
/// stays. Reduced by `reduce_edge_walk`. Returns false, `walk` unspecified, unless the walk is a
/// simple path along edges of `tm` that stays off the border (but for the two ends of an open curve,
/// which must lie on it), with at least three vertices if closed and two if open.
/// \pre two consecutive points of `curve` lie on a common face. Cost: O(k log k) for k points.
template <class TriangleMesh, class ValueMap>
bool edge_walk_beside(const Surface_curve<TriangleMesh>& curve, const ValueMap& values, bool below,
                      const TriangleMesh& tm,
                      std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& walk)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  walk.clear();
  for(const Edge_point<TriangleMesh>& p : curve.points)
  {
    const vertex_descriptor a = source(p.halfedge, tm), b = target(p.halfedge, tm);
    if(p.t <= 0.) walk.push_back(a);
    else if(p.t >= 1.) walk.push_back(b);
    else if(get(values, a) == get(values, b)) walk.push_back(a);
    else walk.push_back((get(values, a) < get(values, b)) == below ? a : b);
  }
  reduce_edge_walk(walk, curve.is_closed);
  const std::size_t n = walk.size();
  if(n < (curve.is_closed ? 3u : 2u))
    return false;
  std::vector<vertex_descriptor> sorted(walk);
  std::sort(sorted.begin(), sorted.end());
  if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    return false;
  for(std::size_t i = 0; i < n; ++i)
  {
    const bool is_end = !curve.is_closed && (i == 0 || i + 1 == n);
    if(static_cast<bool>(CGAL::is_border(walk[i], tm)) != is_end)
      return false;
    if(i + 1 == n && !curve.is_closed)
      break;
    const auto step = halfedge(walk[i], walk[(i + 1) % n], tm);
    if(!step.second || CGAL::is_border(edge(step.first, tm), tm))
      return false;
  }
  return true;
}

/// `walk` as a curve of `tm` whose points are its vertices (`t == 0`).
template <class TriangleMesh>
Surface_curve<TriangleMesh>
curve_of_edge_walk(const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& walk,
                   bool is_closed, const TriangleMesh& tm)
{
  Surface_curve<TriangleMesh> curve;
  curve.is_closed = is_closed;
  for(const auto v : walk)
  {
    Edge_point<TriangleMesh> point;
    point.halfedge = opposite(halfedge(v, tm), tm); // from v
    point.t = 0.;
    curve.points.push_back(point);
  }
  return curve;
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_WALK_H
