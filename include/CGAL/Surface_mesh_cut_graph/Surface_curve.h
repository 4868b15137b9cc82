// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_SURFACE_CURVE_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_SURFACE_CURVE_H

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// The default relative snapping tolerance of the curves inserted into a mesh (the meridians and
/// the link paths): a crossing within this fraction of an edge's length from a vertex moves to the
/// vertex. The default of every `snap_tolerance` option.
constexpr double default_snap_tolerance = 0.05;
/// Relative parameter along an edge under which an inserted crossing may move the vertex onto the
/// curve instead (the default of every `vertex_move_tolerance` option).
constexpr double default_move_tolerance = 0.15;
/// How far such a move may move the surface, relative to the shortest edge at the vertex (the
/// default of every `vertex_move_deviation` option): 0, only moves that leave the surface as it was.
constexpr double default_move_deviation = 0.;

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// A point on an edge of a triangle mesh: `(1 - t) * source(halfedge) + t * target(halfedge)`.
/// `t == 0` and `t == 1` stand for the two vertices of the edge.
template <class TriangleMesh>
struct Edge_point
{
  /// The halfedge type of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  /// The halfedge whose edge holds the point, oriented from the point at `t == 0`.
  halfedge_descriptor halfedge;
  /// Where the point lies along `halfedge`, in [0, 1].
  double t = 0.;
};

/// A curve drawn on the faces of a triangle mesh, such as an iso-contour or a link path.
/// Each point lies on a mesh edge, and two consecutive points (and the last and the first when
/// `is_closed`) lie on a common face, so the curve can be inserted into the mesh exactly by
/// splitting the crossed edges and faces. An open curve starts and ends on border edges,
/// or wherever its producer says (a link path ends on boundaries of the current surface).
template <class TriangleMesh>
struct Surface_curve
{
  /// The points of the curve, in order.
  std::vector<Edge_point<TriangleMesh> > points;
  /// Whether the last point is followed by the first one.
  bool is_closed = false;

  /// The number of points.
  std::size_t size() const { return points.size(); }
};

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_SURFACE_CURVE_H
