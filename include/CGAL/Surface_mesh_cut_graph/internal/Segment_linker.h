// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The planar linker of the paper's section 2.2 (Fig. 5): link paths as pre-images of the shortest
// segments between the outer boundary of a planar embedding and the nearest remaining hole.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_LINKER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_LINKER_H

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Boundary_segments.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Curve_straightening.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_path_router.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Segment_tracer.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Segment_tree.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// What the segment linker needs of the builder's options.
struct Segment_linker_options
{
  enum Allowed_starts { whole_base_loop, base_loop_without_links, source_copies };
  Allowed_starts allowed_starts = whole_base_loop; // bifurcations, no bifurcations, source point
  bool embed_before_every_link = true;            // the paper's schedule
  bool straighten_links = true;
  bool geodesic_links = true; // flips over interior vertices (see `Straightening_options::flip_rounds`)
  Surgery_options surgery;     // of the inserted link paths
};

/// Links the loops of the working disk one by one: embed the disk in the plane when the schedule
/// asks for it (the paper's schedule: before every link; the single one: once, and again only when
/// a segment cannot be traced), take the exact closest pair between the allowed part A of the base
/// loop and the other loops T, trace its segment (`Segment_tracer`), shorten it if asked
/// (`straighten_curve`), insert it and cut. A segment that cannot be traced even in a fresh
/// embedding is replaced by a routed path (`Edge_path_router`).
///
/// A: with bifurcations, the whole base loop; without, the part of it that came from M*, minus the
/// edges that touch a link end (so that no two link ends meet), those edges allowed again only if
/// nothing else is left; through a source point, s and the copies of s. The ends of the closest
/// pair are put on the nearer vertex of their edge (the other is a second choice), so that no
/// boundary edge of M* is split.
///
/// \tparam Statistics `Cut_graph_statistics`.
/// \tparam Embedder a callable `embed(std::size_t loop_index, bool first, bool& solved)` that sets
///         the uv of every vertex of the disk to an embedding with loop `loop_index` on the circle
///         (`first`: the disk is still M*, and its loops are those of M*), returns its
///         `Planar_embedding_report` and sets `solved` when it solved a system (not a cached one).
template <class TriangleMesh, class LabelMap, class Statistics, class Embedder>
class Segment_linker
{
public:
  typedef Working_disk<TriangleMesh, LabelMap> Disk;
  typedef typename Disk::GT GT;
  typedef typename Disk::vertex_descriptor vertex_descriptor;
  typedef typename Disk::halfedge_descriptor halfedge_descriptor;
  typedef typename Disk::edge_descriptor edge_descriptor;
  typedef std::chrono::steady_clock Clock;
  static constexpr std::size_t npos = Disk::npos;

  /// `outer_star`: the loop of M* put on the circle while the base is unset (interior source
  /// point). `check_growth(links)` throws if the disk outgrew its bound after `links` paths.
  Segment_linker(Disk& disk, const Segment_linker_options& options, Statistics& stats, Embedder embed, std::size_t outer_star,
                 vertex_descriptor s, std::function<void(std::size_t)> check_growth)
    : m_disk(disk), m_tm(disk.mesh()), m_options(options), m_stats(stats), m_embed(std::move(embed)),
      m_outer_star(outer_star), m_s(s), m_check_growth(std::move(check_growth)),
      m_source_variant(options.allowed_starts == Segment_linker_options::source_copies), m_segments(disk)
  {
    // The cost of one face crossed by a routed source link (`Edge_path_router::source_route`):
    // twice the mean edge length of M*, so that running along k edges of free surface is cheaper
    // than crossing about k/2 faces next to an earlier link.
    if(m_source_variant) m_crossing_penalty = 2. * disk.mean_edge_length();
  }

  /// Links until one loop is left. Cost per link: an embedding when one is needed, the closest
  /// pair (O(boundary size log)), the trace, the surgery (O(n)).
  /// \throws std::runtime_error if a link cannot be made by any means.
  void link_all()
  {
    while(true)
    {
      const Clock::time_point t_link = Clock::now();
      if(m_source_variant) m_disk.set_base_at(m_s);
      if(m_disk.base() != npos && m_disk.loops().size() == 1) return;
      link_once(t_link);
    }
  }

private:
  struct Link
  {
    Surface_curve<TriangleMesh> curve;
    vertex_descriptor vp = GT::null_vertex(), vq = GT::null_vertex();
    std::size_t target_loop = npos;
    std::vector<vertex_descriptor> allowed_starts; // those of the last attempt
  };

  void embed(std::size_t loop_index)
  {
    const Clock::time_point t0 = Clock::now();
    bool solved = false;
    const Planar_embedding_report report = m_embed(loop_index, m_disk.number_of_link_paths() == 0, solved);
    count_embedding(m_stats, report, solved, milliseconds_since(t0));
    m_uv_valid = true;
    m_uv_fresh = true;
    ++m_generation;
  }

  void link_once(Clock::time_point t_link)
  {
    Link link;
    bool traced = false;
    for(int attempt = 0; attempt < 2 && !traced; ++attempt)
    {
      const bool need_embedding = !m_uv_valid || attempt == 1 ||
                                  (m_options.embed_before_every_link && !m_uv_fresh);
      if(need_embedding)
      {
        if(attempt == 1 && m_uv_fresh) break; // a fresh embedding already failed
        if(attempt == 1) ++m_stats.reembeddings;
        m_stats.linking_ms += milliseconds_since(t_link);
        embed(m_disk.base() == npos ? m_outer_star : m_disk.base());
      }
      const Clock::time_point t0 = Clock::now();
      traced = trace_closest_pair(link);
      m_stats.linking_ms += milliseconds_since(t0);
    }
    if(!traced) route_instead(link);
    if(m_options.allowed_starts == Segment_linker_options::whole_base_loop && m_disk.is_link_junction(link.vp)) ++m_stats.bifurcations;
    if(m_options.straighten_links)
    {
      Straightening_options straightening;
      straightening.border_clearance = (std::max)(straightening.border_clearance, 1.01 * m_options.surgery.snap_tolerance);
      if(!m_options.geodesic_links) straightening.flip_rounds = 0;
      if(straighten_curve(m_tm, m_disk.vertex_point_map(), link.curve, straightening)) ++m_stats.straightened_links;
    }
    const Clock::time_point t1 = Clock::now();
    m_disk.insert_and_cut(std::vector<Surface_curve<TriangleMesh> >(1, link.curve), m_options.surgery);
    m_uv_fresh = false;
    if(m_options.embed_before_every_link) m_uv_valid = false;
    m_stats.surgery_ms += milliseconds_since(t1);
    m_check_growth(m_disk.number_of_link_paths());
    m_disk.merge_into_base(link.target_loop);
  }

  // The straight segment could not be traced (see `Cut_graph_statistics::edge_path_fallbacks`):
  // link instead along a shortest edge path (3D lengths) through interior vertices and edges, from
  // an allowed start to a vertex of another boundary.
  void route_instead(Link& link)
  {
    const Edge_path_router<TriangleMesh, LabelMap> router(m_disk);
    typename Edge_path_router<TriangleMesh, LabelMap>::Route route;
    const bool routed = router.interior_edge_path(link.allowed_starts, false, link.curve, route) ||
                        router.interior_edge_path(link.allowed_starts, true, link.curve, route);
    if(!routed)
      throw std::runtime_error("Cut_graph_builder: link path " + std::to_string(m_disk.number_of_link_paths()) +
                               ": no segment can be traced and no interior edge path joins the allowed "
                               "part of the outer boundary to another boundary");
    link.vp = route.start;
    link.vq = route.end;
    link.target_loop = route.reached_loop;
    ++m_stats.edge_path_fallbacks;
  }

  // The closest pair of the current embedding and its traced segment, trying the second choices of
  // its ends when the first one grazes a boundary; through s, a routed path in the same surface
  // (not a fresh embedding) when the segment meets a linked hole.
  bool trace_closest_pair(Link& link)
  {
    vertex_descriptor vp_other = GT::null_vertex(), vq_other = GT::null_vertex();
    find_closest_pair(link, vp_other, vq_other);
    Segment_tracer<TriangleMesh, LabelMap> tracer(m_disk, m_options.surgery.snap_tolerance);
    // Two copies of one point of the surface (a meridian vertex on both sides of its cut) would make
    // the link a closed loop: such a pair is never linked.
    auto distinct = [&](vertex_descriptor a, vertex_descriptor b) { return m_disk.uncut_point(a) != m_disk.uncut_point(b); };
    if(distinct(link.vp, link.vq) && tracer.trace(link.vp, link.vq, link.curve)) return true;
    if(vq_other != GT::null_vertex() && distinct(link.vp, vq_other) && tracer.trace(link.vp, vq_other, link.curve))
    {
      link.vq = vq_other;
      return true;
    }
    if(vp_other != GT::null_vertex() && distinct(vp_other, link.vq) &&
       !(m_options.allowed_starts == Segment_linker_options::base_loop_without_links && m_disk.is_link_junction(vp_other)) &&
       tracer.trace(vp_other, link.vq, link.curve))
    {
      link.vp = vp_other;
      return true;
    }
    if(!m_source_variant) return false;
    const Edge_path_router<TriangleMesh, LabelMap> router(m_disk);
    typename Edge_path_router<TriangleMesh, LabelMap>::Route route;
    if(!router.source_route(link.allowed_starts, m_crossing_penalty, link.curve, route)) return false;
    link.vp = route.start;
    link.vq = route.end;
    link.target_loop = route.reached_loop;
    ++m_stats.edge_path_fallbacks;
    return true;
  }

  // The allowed set A on the base loop: segments and points (see the class comment).
  void allowed_set(std::vector<Segment_tree::Segment>& a_segments, std::vector<halfedge_descriptor>& a_halfedges,
                   std::vector<std::pair<Uv, vertex_descriptor> >& a_points) const
  {
    const std::size_t base = m_disk.base();
    for(int strict = 1; strict >= 0 && a_points.empty() && a_segments.empty(); --strict)
    {
      if(base == npos) break;
      for(halfedge_descriptor b : halfedges_around_face(m_disk.loops()[base], m_tm))
      {
        const vertex_descriptor x = source(b, m_tm), y = target(b, m_tm);
        if(m_source_variant)
        {
          if(m_disk.is_source(y)) a_points.emplace_back(m_disk.uv(y), y);
          continue;
        }
        if(m_options.allowed_starts == Segment_linker_options::base_loop_without_links)
        {
          if(m_disk.label(b).kind == Boundary_label::link_path) continue;
          if(strict && (m_disk.is_link_junction(x) || m_disk.is_link_junction(y))) continue;
        }
        a_segments.push_back(Segment_tree::Segment{m_disk.uv(x), m_disk.uv(y), a_segments.size()});
        a_halfedges.push_back(b);
        if(m_options.allowed_starts == Segment_linker_options::whole_base_loop || !m_disk.is_link_junction(y))
          a_points.emplace_back(m_disk.uv(y), y);
      }
    }
    if(m_source_variant && base == npos) a_points.emplace_back(m_disk.uv(m_s), m_s);
  }

  // Exact closest pair of two sets of disjoint segments: it is attained at an end point of one of
  // them, so each end point is queried against the other set. The ends are then put on the nearer
  // vertex of their edge (the other one is kept as a second choice). The other loops' segments,
  // and the base loop's when A is all of it, are kept from link to link (`Boundary_segments`).
  void find_closest_pair(Link& link, vertex_descriptor& vp_other, vertex_descriptor& vq_other)
  {
    const bool whole_base = m_options.allowed_starts == Segment_linker_options::whole_base_loop;
    m_segments.update(m_generation, whole_base);
    std::vector<Segment_tree::Segment> a_segments;
    std::vector<halfedge_descriptor> a_halfedges;
    std::vector<std::pair<Uv, vertex_descriptor> > a_points;
    allowed_set(a_segments, a_halfedges, a_points);
    link.allowed_starts.clear();
    for(const auto& ap : a_points) link.allowed_starts.push_back(ap.second);
    if(!m_segments.has_other_segments()) throw std::runtime_error("Cut_graph_builder: internal error, no target boundary");
    if(a_points.empty() && a_segments.empty())
      throw std::runtime_error("Cut_graph_builder: no allowed part of the outer boundary is left");
    Segment_tree a_tree;
    if(!whole_base) a_tree.build(a_segments);
    auto nearest_in_a = [&](const Uv& p, double bound) {
      return whole_base ? m_segments.nearest_base(p, bound) : a_tree.nearest(p, bound);
    };
    double best = std::numeric_limits<double>::infinity();
    std::size_t target_segment = npos;
    link.vp = link.vq = GT::null_vertex();
    for(const auto& ap : a_points)
    {
      const Segment_tree::Nearest nq = m_segments.nearest_other(ap.first, best);
      if(nq.id == npos) continue;
      best = nq.squared_distance;
      const halfedge_descriptor e = m_segments.other_halfedge(nq.id);
      link.vp = ap.second;
      vp_other = GT::null_vertex();
      link.vq = (nq.t < 0.5) ? source(e, m_tm) : target(e, m_tm);
      vq_other = (nq.t < 0.5) ? target(e, m_tm) : source(e, m_tm);
      target_segment = nq.id;
    }
    if(whole_base || !a_tree.empty())
      m_segments.for_each_other_segment([&](std::size_t id, const Uv& end) {
        const Segment_tree::Nearest np = nearest_in_a(end, best);
        if(np.id == npos) return;
        best = np.squared_distance;
        const halfedge_descriptor e = whole_base ? m_segments.base_halfedge(np.id) : a_halfedges[np.id];
        vertex_descriptor first = (np.t < 0.5) ? source(e, m_tm) : target(e, m_tm);
        vertex_descriptor second = (np.t < 0.5) ? target(e, m_tm) : source(e, m_tm);
        if(m_options.allowed_starts == Segment_linker_options::base_loop_without_links && m_disk.is_link_junction(first)) std::swap(first, second);
        link.vp = first;
        vp_other = second;
        link.vq = target(m_segments.other_halfedge(id), m_tm);
        vq_other = GT::null_vertex();
        target_segment = id;
      });
    if(link.vp == GT::null_vertex() || link.vq == GT::null_vertex())
      throw std::runtime_error("Cut_graph_builder: no closest pair found");
    link.target_loop = m_segments.other_loop(target_segment);
  }

  Disk& m_disk;
  TriangleMesh& m_tm;
  const Segment_linker_options m_options;
  Statistics& m_stats;
  Embedder m_embed;
  const std::size_t m_outer_star;
  const vertex_descriptor m_s;
  std::function<void(std::size_t)> m_check_growth;
  const bool m_source_variant;
  double m_crossing_penalty = 0.;
  bool m_uv_valid = false; // the uv map is an embedding of the disk, possibly with slits since
  bool m_uv_fresh = false; // the uv map is a solve of the current surface (no surgery since)
  std::size_t m_generation = 0; // of the uv map: one more at each embedding
  Boundary_segments<TriangleMesh, LabelMap> m_segments;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_LINKER_H
