// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Edge flips that raise the smallest angle of a refined surface without moving it: an interior edge
// whose two faces lie in one plane (as the pieces of one input face do after curves are inserted
// through it) is replaced by the other diagonal of their quadrilateral when that raises the smaller
// of the two faces' smallest angles (Lawson's flips, the Delaunay triangulation of each flat piece).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_FLAT_EDGE_FLIPS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_FLAT_EDGE_FLIPS_H

#include <CGAL/Surface_mesh_cut_graph/internal/Mesh_surgery.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Flips interior edges of `tm` whose two triangles are coplanar (the fourth vertex within
/// `flatness` times the edge's length of the other triangle's plane) and form a strictly convex
/// quadrilateral, whenever the other diagonal gives two triangles with a larger smallest angle.
/// Repeats over the neighbouring edges until no flip helps. The surface (as a point set) and its
/// border do not change, nor any vertex; `keep(a, b, c)` may forbid a new face (a, b, c) (for example
/// one whose three corners lie on the border). Returns the number of flips.
/// Cost: O(m) flips in practice (each strictly raises the smallest angle of its pair; capped at
/// 8 flips per edge).
/// \pre `tm` is a triangle mesh.
template <class TriangleMesh, class VertexPointMap, class FaceFilter>
std::size_t flip_flat_edges(TriangleMesh& tm, VertexPointMap vpm, const FaceFilter& keep, double flatness = 1e-9)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  using namespace surgery_detail;
  typedef Vec3 Vec;
  auto length = [](const Vec& a) { return std::sqrt(dot(a, a)); };

  auto point = [&](vertex_descriptor v) { return to_array(get(vpm, v)); };
  auto queued = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  std::vector<edge_descriptor> stack;
  for(edge_descriptor e : edges(tm))
  {
    put(queued, e, !is_border(e, tm));
    if(!is_border(e, tm)) stack.push_back(e);
  }
  auto push = [&](halfedge_descriptor h) {
    const edge_descriptor e = edge(h, tm);
    if(is_border(e, tm) || get(queued, e)) return;
    put(queued, e, true);
    stack.push_back(e);
  };

  std::size_t flips = 0;
  const std::size_t flip_limit = 8 * static_cast<std::size_t>(num_edges(tm));
  while(!stack.empty() && flips < flip_limit)
  {
    const edge_descriptor e = stack.back();
    stack.pop_back();
    put(queued, e, false);
    // Faces (a, b, c) and (b, a, d); the quadrilateral a, d, b, c; the other diagonal c-d.
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    const vertex_descriptor a = source(h, tm), b = target(h, tm);
    const vertex_descriptor c = target(next(h, tm), tm), d = target(next(o, tm), tm);
    if(c == d || halfedge(c, d, tm).second) continue;
    if(!keep(a, d, c) || !keep(d, b, c)) continue;
    const Vec pa = point(a), pb = point(b), pc = point(c), pd = point(d);
    const Vec n1 = cross(minus(pb, pa), minus(pc, pa)), n2 = cross(minus(pa, pb), minus(pd, pb));
    const double l1 = length(n1), l2 = length(n2), lab = length(minus(pb, pa));
    if(l1 == 0. || l2 == 0.) continue;
    // The fourth vertex against the plane of the larger face (its normal is the better conditioned).
    const double off_plane = l1 >= l2 ? std::abs(dot(minus(pd, pa), n1)) / l1 : std::abs(dot(minus(pc, pa), n2)) / l2;
    if(off_plane > flatness * lab) continue;
    const Vec n = l1 >= l2 ? n1 : n2;
    // Strict convexity: both new triangles keep the orientation of the old ones.
    const double new_area_1 = dot(cross(minus(pd, pa), minus(pc, pa)), n);
    const double new_area_2 = dot(cross(minus(pb, pd), minus(pc, pd)), n);
    const double tiny = 1e-12 * dot(n, n);
    if(new_area_1 <= tiny || new_area_2 <= tiny) continue;
    const double before = (std::min)(minimum_angle(pa, pb, pc), minimum_angle(pb, pa, pd));
    const double after = (std::min)(minimum_angle(pa, pd, pc), minimum_angle(pd, pb, pc));
    if(after <= before + 1e-9) continue;
    CGAL::Euler::flip_edge(h, tm);
    ++flips;
    for(halfedge_descriptor g : halfedges_around_face(h, tm)) push(g);
    for(halfedge_descriptor g : halfedges_around_face(opposite(h, tm), tm)) push(g);
  }
  return flips;
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_FLAT_EDGE_FLIPS_H
