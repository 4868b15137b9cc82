// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pre-image on the working disk of a straight segment of its planar embedding, traced face by
// face (the link path of the paper's section 2.2).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_TRACER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_TRACER_H

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Planar_embedding.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// The exact orientation of three uv points, shared with the planar embedding's flip count.
inline CGAL::Orientation orient(const Uv& a, const Uv& b, const Uv& c)
{
  return planar_embedding_detail::uv_orientation(a, b, c);
}
inline double signed_area(const Uv& a, const Uv& b, const Uv& c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// Traces the segment between two vertices of the working disk in its uv coordinates: a walk from
/// vertex state or edge state towards the far end, through the faces the segment crosses. A
/// crossing near a border vertex is kept just outside the snapping range of the surgery, so that
/// the inserted path does not touch a boundary.
template <class TriangleMesh, class LabelMap>
class Segment_tracer
{
public:
  typedef Working_disk<TriangleMesh, LabelMap> Disk;
  typedef typename Disk::GT GT;
  typedef typename Disk::vertex_descriptor vertex_descriptor;
  typedef typename Disk::halfedge_descriptor halfedge_descriptor;

  /// `snap_tolerance`: that of the surgery that will insert the traced curves.
  Segment_tracer(const Disk& disk, double snap_tolerance)
    : m_disk(disk), m_tm(disk.mesh()), m_keep((std::min)(0.5, 1.01 * snap_tolerance))
  {}

  /// The pre-image of the segment from `vp` (or a copy of it at the same uv) to `vq` in `curve`.
  /// Returns false if the segment leaves the surface (meets a boundary before `vq`) or cannot
  /// leave `vp`. Cost: the number of faces crossed.
  bool trace(vertex_descriptor vp, vertex_descriptor vq, Surface_curve<TriangleMesh>& curve)
  {
    m_curve = &curve;
    curve.points.clear();
    curve.is_closed = false;
    m_p = m_disk.uv(vp);
    m_q = m_disk.uv(vq);
    vertex_descriptor v = vp;
    halfedge_descriptor corner = GT::null_halfedge();
    Way_out way_out = leave_vertex(v, corner);
    if(way_out == none) way_out = leave_a_copy(vp, v, corner);
    if(way_out == none) return false;
    push_vertex(corner); // target(corner) == v
    const std::size_t guard = 4 * num_faces(m_tm) + 16;
    halfedge_descriptor entry = GT::null_halfedge(); // edge state: halfedge of the face crossed into
    for(std::size_t iteration = 0; iteration < guard; ++iteration)
    {
      if(entry == GT::null_halfedge())
      {
        // Vertex state at v, leaving through `way_out` of the face of `corner`.
        if(way_out == along_next || way_out == along_previous)
        {
          const halfedge_descriptor along = (way_out == along_next) ? next(corner, m_tm) : opposite(corner, m_tm);
          const vertex_descriptor w = target(along, m_tm);
          push_vertex(along);
          if(w == vq) return true;
          if(is_border(w, m_tm)) return false;
          v = w;
          way_out = leave_vertex(v, corner);
          if(way_out == none) return false;
          continue;
        }
        const halfedge_descriptor crossed = next(next(corner, m_tm), m_tm); // w -> u
        if(target(next(corner, m_tm), m_tm) == vq) { push_vertex(next(corner, m_tm)); return true; }
        if(source(corner, m_tm) == vq) { push_vertex(opposite(corner, m_tm)); return true; }
        push_crossing(crossed);
        entry = opposite(crossed, m_tm);
        if(is_border(entry, m_tm)) return false;
      }
      // Edge state: entered the face of `entry` (x -> y, x left of P Q, y right).
      const vertex_descriptor z = target(next(entry, m_tm), m_tm);
      if(z == vq) { push_vertex(next(entry, m_tm)); return true; }
      const CGAL::Orientation o = orient(m_p, m_q, m_disk.uv(z));
      if(o == CGAL::COLLINEAR)
      {
        push_vertex(next(entry, m_tm));
        if(is_border(z, m_tm)) return false;
        v = z;
        entry = GT::null_halfedge();
        way_out = leave_vertex(v, corner);
        if(way_out == none) return false;
        continue;
      }
      const halfedge_descriptor crossed = (o == CGAL::LEFT_TURN) ? next(entry, m_tm) : next(next(entry, m_tm), m_tm);
      push_crossing(crossed);
      entry = opposite(crossed, m_tm);
      if(is_border(entry, m_tm)) return false;
    }
    return false;
  }

private:
  enum Way_out { none, through_opposite_edge, along_next, along_previous };

  // A face around v whose corner contains the direction towards Q: `corner` is the halfedge of
  // that face with target v, and the result says how the segment leaves the corner.
  Way_out leave_vertex(vertex_descriptor v, halfedge_descriptor& corner) const
  {
    const Uv V = m_disk.uv(v);
    auto ahead = [&](const Uv& X) { return (X[0] - V[0]) * (m_q[0] - V[0]) + (X[1] - V[1]) * (m_q[1] - V[1]) > 0.; };
    for(halfedge_descriptor h : halfedges_around_target(v, m_tm))
    {
      if(is_border(h, m_tm)) continue;
      const Uv U = m_disk.uv(source(h, m_tm)), W = m_disk.uv(target(next(h, m_tm), m_tm));
      const CGAL::Orientation ow = orient(V, W, m_q), ou = orient(V, U, m_q);
      corner = h;
      if(ow == CGAL::LEFT_TURN && ou == CGAL::RIGHT_TURN) return through_opposite_edge;
      if(ow == CGAL::COLLINEAR && ahead(W) && ou == CGAL::RIGHT_TURN) return along_next;
      if(ou == CGAL::COLLINEAR && ahead(U) && ow == CGAL::LEFT_TURN) return along_previous;
    }
    return none;
  }

  // The start through a copy of vp: a border vertex with the same uncut point and uv (the single
  // schedule's slits); for the source point, a copy of s itself, not of its partner across a
  // meridian (see `Working_disk::is_source`). Sets `v` to the copy used.
  Way_out leave_a_copy(vertex_descriptor vp, vertex_descriptor& v, halfedge_descriptor& corner) const
  {
    const std::size_t id = m_disk.uncut_point(vp);
    const bool is_source_copy = m_disk.is_source(vp);
    for(halfedge_descriptor loop : m_disk.loops())
      for(halfedge_descriptor b : halfedges_around_face(loop, m_tm))
      {
        const vertex_descriptor c = target(b, m_tm);
        if(c == vp || m_disk.uncut_point(c) != id || m_disk.uv(c) != m_p) continue;
        if(m_disk.is_source(c) != is_source_copy) continue;
        const Way_out way_out = leave_vertex(c, corner);
        if(way_out != none) { v = c; return way_out; }
      }
    return none;
  }

  void push_vertex(halfedge_descriptor h_to_v)
  {
    Edge_point<TriangleMesh> ep;
    ep.halfedge = h_to_v;
    ep.t = 1.;
    m_curve->points.push_back(ep);
  }

  // e = x -> y, crossed by the line P Q.
  void push_crossing(halfedge_descriptor e)
  {
    const double ox = signed_area(m_p, m_q, m_disk.uv(source(e, m_tm)));
    const double oy = signed_area(m_p, m_q, m_disk.uv(target(e, m_tm)));
    double t = (ox != oy) ? ox / (ox - oy) : 0.5;
    t = std::min(1. - 1e-12, std::max(1e-12, t));
    // The surgery snaps crossings near a vertex to it; near a border vertex that would make the
    // link path touch a boundary (or slide along it to a link end).
    if(t < m_keep && is_border(source(e, m_tm), m_tm)) t = m_keep;
    if(t > 1. - m_keep && is_border(target(e, m_tm), m_tm)) t = 1. - m_keep;
    Edge_point<TriangleMesh> ep;
    ep.halfedge = e;
    ep.t = t;
    m_curve->points.push_back(ep);
  }

  const Disk& m_disk;
  TriangleMesh& m_tm;
  const double m_keep;
  Uv m_p{}, m_q{};
  Surface_curve<TriangleMesh>* m_curve = nullptr;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_TRACER_H
