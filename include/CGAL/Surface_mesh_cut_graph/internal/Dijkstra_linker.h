// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The hybrid linker of the paper's section 3: link paths along the edges of the working disk,
// found by Dijkstra's algorithm with weights that mix edge length and the stretch
// of a planar embedding; with λ = 1 it needs no embedding at all.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_DIJKSTRA_LINKER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_DIJKSTRA_LINKER_H

#include <CGAL/Surface_mesh_cut_graph/internal/Edge_path_router.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Planar_embedding.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Shortest_paths.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>


#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Options of `Dijkstra_linker`.
struct Dijkstra_linker_options
{
  /// ρ = λ ρ_g + (1 - λ) ρ_s per edge: ρ_g its length, ρ_s the inverse of the summed L² stretch of
  /// its two faces in the planar embedding, each divided by its largest value. λ = 1: pure length,
  /// no embedding; the paper uses 1/2.
  double lambda = 0.5;
  /// Link starts: the whole base loop (bifurcations), or its vertices off earlier link paths
  /// (all of it if none is left), or the copies of the source point.
  enum Allowed_starts { whole_base_loop, base_loop_without_links, source_copies };
  Allowed_starts allowed_starts = whole_base_loop;
};

/// Links the loops of the working disk one by one along its edges: from the allowed starts on the
/// base loop, a multi-source Dijkstra (`search_shortest_paths`) through interior vertices and
/// interior edges (edges already on the cut are border edges and never used) to the nearest vertex
/// of another loop that is not the same surface point as its start (the two copies of a meridian
/// vertex would close the path into a loop); the path is cut open at once, so the disk is not
/// refined. A start whose faces have no interior edge (an ear between two cuts, copies of the
/// source point) is linked through faces instead (`Edge_path_router`), which splits a few faces.
///
/// With the whole base loop as starts (bifurcations) the search is incremental: the distances from
/// the base loop are kept from link to link, and after each cut the new part of the base loop (the
/// loop that joined it and both sides of the path) lowers them, visiting only the vertices that get
/// closer; the nearest goal is then read on the other loops. Other starts search afresh per link.
///
/// The stretch term uses one embedding of M* (`Embedder`, as for `Segment_linker`), whose uv the
/// cuts carry over, scaled so that the uv area equals the 3D area; without a link to make, or
/// without an interior vertex to embed, there is no embedding and the weight is the length alone.
/// Cost: O(n log n) for the first search plus the lowering after each link (incremental), or
/// O(n log n) per link.
template <class TriangleMesh, class LabelMap, class Statistics, class Embedder>
class Dijkstra_linker
{
public:
  typedef Working_disk<TriangleMesh, LabelMap> Disk;
  typedef typename Disk::GT GT;
  typedef typename Disk::vertex_descriptor vertex_descriptor;
  typedef typename Disk::halfedge_descriptor halfedge_descriptor;
  typedef typename Disk::edge_descriptor edge_descriptor;
  typedef typename Disk::face_descriptor face_descriptor;
  typedef std::chrono::steady_clock Clock;
  static constexpr std::size_t npos = Disk::npos;

  /// `outer_loop`: the loop put on the circle for the stretch term. `s`: the source point (null
  /// unless the starts are its copies).
  Dijkstra_linker(Disk& disk, const Dijkstra_linker_options& options, Statistics& stats, Embedder embed,
                  std::size_t outer_loop, vertex_descriptor s)
    : m_disk(disk), m_tm(disk.mesh()), m_options(options), m_stats(stats), m_embed(std::move(embed)),
      m_outer_loop(outer_loop), m_s(s),
      m_distance(get(CGAL::dynamic_vertex_property_t<double>(), m_tm)),
      m_predecessor(get(CGAL::dynamic_vertex_property_t<halfedge_descriptor>(), m_tm)),
      m_origin(get(CGAL::dynamic_vertex_property_t<vertex_descriptor>(), m_tm)),
      m_is_start(get(CGAL::dynamic_vertex_property_t<bool>(), m_tm)),
      m_stretch(get(CGAL::dynamic_face_property_t<double>(), m_tm))
  {}

  /// Links until one loop is left.
  /// \throws std::runtime_error if some loop cannot be reached from the allowed starts.
  void link_all()
  {
    if(m_disk.base() != npos && m_disk.loops().size() == 1) return; // nothing to link
    initialize_weights();
    const bool incremental = m_options.allowed_starts == Dijkstra_linker_options::whole_base_loop && m_disk.base() != npos;
    bool searched = false; // the distances are those from the current base loop
    while(true)
    {
      m_disk.set_base_at(m_s);
      if(m_disk.base() != npos && m_disk.loops().size() == 1) return;
      Clock::time_point t0 = Clock::now();
      const std::vector<vertex_descriptor> starts = allowed_starts();
      std::pair<vertex_descriptor, std::size_t> goal(GT::null_vertex(), npos);
      if(incremental)
      {
        if(!searched) { reset(); lower(starts); searched = true; }
        goal = nearest_goal();
      }
      else
      {
        reset();
        goal = search_to_goal(starts);
      }
      m_stats.linking_ms += milliseconds_since(t0);
      t0 = Clock::now();
      std::size_t target_loop = goal.second;
      if(goal.first != GT::null_vertex())
        m_disk.cut_and_label(std::vector<std::vector<halfedge_descriptor> >(1, path_to(goal.first)));
      else
      {
        link_through_a_face(starts, target_loop);
        searched = false; // faces were split: search afresh
      }
      m_stats.surgery_ms += milliseconds_since(t0);
      m_disk.merge_into_base(target_loop);
      if(incremental && searched)
      {
        t0 = Clock::now();
        lower(new_starts());
        m_stats.linking_ms += milliseconds_since(t0);
      }
    }
  }

private:
  // The normalizers of the two terms, and the embedding and face stretch for the stretch term.
  void initialize_weights()
  {
    for(edge_descriptor e : edges(m_tm))
      m_longest = (std::max)(m_longest, m_disk.distance(source(halfedge(e, m_tm), m_tm), target(halfedge(e, m_tm), m_tm)));
    if(!(m_longest > 0.)) m_longest = 1.;
    // The stretch term needs an embedding, which needs an interior vertex (a strip between two
    // boundaries has none: length alone then).
    bool has_interior_vertex = false;
    for(vertex_descriptor v : vertices(m_tm))
      if(!is_border(v, m_tm)) { has_interior_vertex = true; break; }
    m_use_stretch = m_options.lambda < 1. && has_interior_vertex;
    if(!m_use_stretch) return;
    const Clock::time_point t0 = Clock::now();
    bool solved = false;
    const Planar_embedding_report report = m_embed(m_outer_loop, m_disk.number_of_link_paths() == 0, solved);
    count_embedding(m_stats, report, solved, milliseconds_since(t0));
    double area_3d = 0., area_uv = 0.;
    for(face_descriptor f : faces(m_tm))
    {
      put(m_stretch, f, 0.);
      const halfedge_descriptor h = halfedge(f, m_tm);
      const vertex_descriptor a = source(h, m_tm), b = target(h, m_tm), c = target(next(h, m_tm), m_tm);
      const std::array<double, 3> p = m_disk.point(a), q = m_disk.point(b), r = m_disk.point(c);
      const std::array<double, 3> u{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
      const std::array<double, 3> n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      area_3d += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const Uv& s = m_disk.uv(a);
      const Uv& t = m_disk.uv(b);
      const Uv& o = m_disk.uv(c);
      area_uv += 0.5 * std::abs((t[0] - s[0]) * (o[1] - s[1]) - (t[1] - s[1]) * (o[0] - s[0]));
    }
    m_uv_scale = area_uv > 0. ? std::sqrt(area_3d / area_uv) : 1.;
    for(edge_descriptor e : edges(m_tm))
      if(m_disk.is_interior_edge(halfedge(e, m_tm)))
        m_largest_inverse = (std::max)(m_largest_inverse, inverse_stretch(halfedge(e, m_tm)));
  }

  // L² stretch (Sander et al.) of a face's map from the scaled uv to 3D; infinity for a flipped or
  // degenerate uv triangle. Computed once per face (0 stands for not yet).
  double stretch(face_descriptor f) const
  {
    const double known = get(m_stretch, f);
    if(known > 0.) return known;
    const halfedge_descriptor h = halfedge(f, m_tm);
    const vertex_descriptor v[3] = {source(h, m_tm), target(h, m_tm), target(next(h, m_tm), m_tm)};
    std::array<double, 3> p[3];
    Uv q[3];
    for(int i = 0; i < 3; ++i)
    {
      p[i] = m_disk.point(v[i]);
      q[i] = Uv{m_uv_scale * m_disk.uv(v[i])[0], m_uv_scale * m_disk.uv(v[i])[1]};
    }
    const double twice_area = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
    double result = std::numeric_limits<double>::infinity();
    if(twice_area > 0.)
    {
      double ss = 0., tt = 0.;
      for(int k = 0; k < 3; ++k)
      {
        const double ds = p[0][k] * (q[1][1] - q[2][1]) + p[1][k] * (q[2][1] - q[0][1]) + p[2][k] * (q[0][1] - q[1][1]);
        const double dt = p[0][k] * (q[2][0] - q[1][0]) + p[1][k] * (q[0][0] - q[2][0]) + p[2][k] * (q[1][0] - q[0][0]);
        ss += ds * ds;
        tt += dt * dt;
      }
      result = std::sqrt(0.5 * (ss + tt)) / twice_area;
    }
    put(m_stretch, f, result);
    return result;
  }

  double inverse_stretch(halfedge_descriptor h) const
  {
    return 1. / (stretch(face(h, m_tm)) + stretch(face(opposite(h, m_tm), m_tm)));
  }

  // ρ of an interior edge (see `Dijkstra_linker_options::lambda`), kept above 0 so that a path
  // through a vertex is never as short as one that starts there.
  double weight(halfedge_descriptor h) const
  {
    double rho = m_disk.distance(source(h, m_tm), target(h, m_tm)) / m_longest;
    if(m_use_stretch)
      rho = m_options.lambda * rho +
            (1. - m_options.lambda) * (m_largest_inverse > 0. ? inverse_stretch(h) / m_largest_inverse : 0.);
    return (std::max)(rho, 1e-12);
  }

  std::vector<vertex_descriptor> allowed_starts() const
  {
    std::vector<vertex_descriptor> starts;
    if(m_disk.base() == npos) return std::vector<vertex_descriptor>(1, m_s);
    for(int strict = 1; strict >= 0 && starts.empty(); --strict)
      for(halfedge_descriptor b : halfedges_around_face(m_disk.loops()[m_disk.base()], m_tm))
      {
        const vertex_descriptor v = target(b, m_tm);
        if(m_options.allowed_starts == Dijkstra_linker_options::source_copies) { if(m_disk.is_source(v)) starts.push_back(v); }
        else if(m_options.allowed_starts == Dijkstra_linker_options::whole_base_loop || !strict || !m_disk.is_link_junction(v))
          starts.push_back(v);
      }
    return starts;
  }

  void reset()
  {
    for(vertex_descriptor v : vertices(m_tm))
    {
      put(m_distance, v, std::numeric_limits<double>::infinity());
      put(m_predecessor, v, GT::null_halfedge());
      put(m_origin, v, GT::null_vertex());
      put(m_is_start, v, false);
    }
  }

  // The vertices of the base loop that are not starts yet (after a link: the loop that joined it
  // and both sides of the path).
  std::vector<vertex_descriptor> new_starts() const
  {
    std::vector<vertex_descriptor> starts;
    for(halfedge_descriptor b : halfedges_around_face(m_disk.loops()[m_disk.base()], m_tm))
      if(!get(m_is_start, target(b, m_tm))) starts.push_back(target(b, m_tm));
    return starts;
  }

  // Dijkstra from `starts` (at distance 0) through interior edges, expanding the starts and the
  // interior vertices; `settle` may stop it at a goal.
  template <class Settle>
  vertex_descriptor lower(const std::vector<vertex_descriptor>& starts, const Settle& settle)
  {
    for(vertex_descriptor v : starts)
    {
      put(m_is_start, v, true);
      put(m_distance, v, 0.);
      put(m_origin, v, v);
      put(m_predecessor, v, GT::null_halfedge());
    }
    auto expand = [&](vertex_descriptor u, double d, const auto& relax) {
      if(is_border(u, m_tm) && !get(m_is_start, u)) return; // a goal, or a base vertex that is no start
      for(halfedge_descriptor h : halfedges_around_source(u, m_tm))
      {
        if(!m_disk.is_interior_edge(h)) continue;
        const vertex_descriptor w = target(h, m_tm);
        if(relax(w, d + weight(h))) { put(m_predecessor, w, h); put(m_origin, w, get(m_origin, u)); }
      }
    };
    return search_shortest_paths(starts, m_distance, GT::null_vertex(), expand, settle);
  }
  void lower(const std::vector<vertex_descriptor>& starts)
  {
    lower(starts, [](vertex_descriptor) { return false; });
  }

  bool is_usable_goal(vertex_descriptor v) const
  {
    const vertex_descriptor origin = get(m_origin, v);
    return origin != GT::null_vertex() && m_disk.uncut_point(origin) != m_disk.uncut_point(v);
  }

  // The nearest usable vertex of a loop other than the base, and its loop; null if none is reached.
  std::pair<vertex_descriptor, std::size_t> nearest_goal() const
  {
    std::pair<vertex_descriptor, std::size_t> best(GT::null_vertex(), npos);
    double nearest = std::numeric_limits<double>::infinity();
    for(std::size_t r = 0; r < m_disk.loops().size(); ++r)
    {
      if(r == m_disk.base()) continue;
      for(halfedge_descriptor b : halfedges_around_face(m_disk.loops()[r], m_tm))
      {
        const vertex_descriptor v = target(b, m_tm);
        if(get(m_distance, v) < nearest && is_usable_goal(v)) { nearest = get(m_distance, v); best = std::make_pair(v, r); }
      }
    }
    return best;
  }

  // A fresh search from `starts`, stopped at the nearest usable goal.
  std::pair<vertex_descriptor, std::size_t> search_to_goal(const std::vector<vertex_descriptor>& starts)
  {
    const auto loop_of = m_disk.loop_marks();
    const std::size_t base = m_disk.base();
    const vertex_descriptor goal = lower(starts, [&](vertex_descriptor v) {
      return get(loop_of, v) != npos && get(loop_of, v) != base && is_usable_goal(v);
    });
    return std::make_pair(goal, goal == GT::null_vertex() ? npos : get(loop_of, goal));
  }

  // The halfedges from the goal's start to the goal.
  std::vector<halfedge_descriptor> path_to(vertex_descriptor goal) const
  {
    std::vector<halfedge_descriptor> path;
    for(vertex_descriptor v = goal; get(m_predecessor, v) != GT::null_halfedge(); v = source(path.back(), m_tm))
    {
      path.push_back(get(m_predecessor, v));
      if(path.size() > num_edges(m_tm)) throw std::runtime_error("Cut_graph_builder: internal error, a cycle of predecessors");
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  // Through the source point, copies of s run out of interior edges after a few links: the
  // router's path through vertices and edge midpoints (`Edge_path_router::source_route`) serves;
  // otherwise a start that is an ear leaves through the face beyond its opposite edge.
  void link_through_a_face(const std::vector<vertex_descriptor>& starts, std::size_t& target_loop)
  {
    const Edge_path_router<TriangleMesh, LabelMap> router(m_disk);
    typename Edge_path_router<TriangleMesh, LabelMap>::Route route;
    Surface_curve<TriangleMesh> curve;
    const bool routed = (m_options.allowed_starts == Dijkstra_linker_options::source_copies &&
                         router.source_route(starts, 2. * m_disk.mean_edge_length(), curve, route)) ||
                        router.interior_edge_path(starts, true, curve, route);
    if(!routed)
      throw std::runtime_error("Cut_graph_builder: link path " + std::to_string(m_disk.number_of_link_paths()) +
                               ": no edge path joins the allowed part of the outer boundary to another boundary");
    Surgery_options surgery;
    m_disk.insert_and_cut(std::vector<Surface_curve<TriangleMesh> >(1, curve), surgery);
    target_loop = route.reached_loop;
    ++m_stats.edge_path_fallbacks;
  }

  Disk& m_disk;
  TriangleMesh& m_tm;
  const Dijkstra_linker_options m_options;
  Statistics& m_stats;
  Embedder m_embed;
  const std::size_t m_outer_loop;
  const vertex_descriptor m_s;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<double> >::type m_distance;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<halfedge_descriptor> >::type m_predecessor;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<vertex_descriptor> >::type m_origin;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<bool> >::type m_is_start;
  mutable typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<double> >::type m_stretch;
  double m_longest = 0., m_largest_inverse = 0., m_uv_scale = 1.;
  bool m_use_stretch = false;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_DIJKSTRA_LINKER_H
