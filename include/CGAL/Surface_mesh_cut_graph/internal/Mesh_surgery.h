// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MESH_SURGERY_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MESH_SURGERY_H

// Mesh surgery shared by the handle cutter (meridians, section 2.1) and the cut-graph builder
// (link paths, section 2.2): insert curves drawn on the faces of a triangle mesh as chains of
// edges, then cut the mesh open along a set of edges.

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Options of `insert_curves()`.
struct Surgery_options
{
  /// Relative parameter along an edge: a crossing with `t < snap_tolerance` or
  /// `t > 1 - snap_tolerance` is moved to the vertex, so that no sliver triangle appears, unless
  /// snapping would make the curves touch themselves or each other or run along an edge.
  double snap_tolerance = default_snap_tolerance;
  /// Open curves may share end vertices (the link paths through a source point all start at s):
  /// such a vertex is an end of every curve that uses it, no crossing snaps to it, and the curves
  /// must still be disjoint elsewhere. Off: every vertex belongs to one curve.
  bool open_curves_may_share_ends = false;
  /// Relative parameter along an edge under which a crossing moves the vertex onto the curve
  /// instead of the curve onto the vertex (0: never): the curve keeps its shape, the vertex slides
  /// along the crossed edge, and no sliver is left between them. A vertex moves only when it is
  /// interior and free (as for a snap), no other curve point lies on its edges and no neighbour
  /// moves, its faces keep their orientation and do not get thinner than 10 degrees (or than they
  /// were), the surface moves by at most `move_deviation`, and the visitor allows it
  /// (`allow_vertex_move`); a crossing beyond `snap_tolerance` that cannot move its vertex stays on
  /// its edge. A crossing within `move_tolerance` of a vertex that its curve passes through or ends
  /// at anyway snaps to that vertex.
  double move_tolerance = 0.;
  /// How far a vertex move may move the surface, relative to the shortest edge at the vertex
  /// (the distance between its star before and after). 0: only moves that leave the surface as it
  /// was (a flat star, or a vertex sliding along a straight crease).
  double move_deviation = 0.;
};

/// No-op visitor of the surgery; derive from it and hide the members you need.
template <class TriangleMesh>
struct Surgery_visitor_base
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  /// `new_v` was inserted on the edge `(a, b)`, at the point `(1 - t) * a + t * b`.
  void after_split_edge(vertex_descriptor /*new_v*/, vertex_descriptor /*a*/, vertex_descriptor /*b*/,
                        double /*t*/) {}
  /// `new_h` is a new edge drawn inside an old face (a piece of a curve or a re-triangulation diagonal).
  void after_split_face(halfedge_descriptor /*new_h*/) {}
  /// `copy` is a new vertex at the position of `original`, made when cutting along edges.
  void after_vertex_duplicated(vertex_descriptor /*original*/, vertex_descriptor /*copy*/) {}
  /// The cut edge of `h` was opened: `h` keeps its face, `h_new` is the new halfedge that took the
  /// place of `opposite(h)` in the face on the other side; `opposite(h)` and `opposite(h_new)` are
  /// the two border halfedges (the two sides of the cut). Called before the border is stitched.
  void after_cut_edge(halfedge_descriptor /*h*/, halfedge_descriptor /*h_new*/) {}
  /// Whether `v` may move to the point `(1 - t) * source(e) + t * target(e)` of its edge `e`
  /// (see `Surgery_options::move_tolerance`).
  bool allow_vertex_move(vertex_descriptor /*v*/, halfedge_descriptor /*e*/, double /*t*/) const { return true; }
  /// `v` is about to move to the point `(1 - t) * source(e) + t * target(e)` of its edge `e`
  /// (positions before any move of this insertion).
  void before_vertex_move(vertex_descriptor /*v*/, halfedge_descriptor /*e*/, double /*t*/) {}
};

namespace surgery_detail {

template <class Point>
std::array<double, 3> to_array(const Point& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

inline double angle_at(const std::array<double, 3>& a, const std::array<double, 3>& b,
                       const std::array<double, 3>& c) // angle at a of the triangle (a, b, c)
{
  double u[3], v[3];
  for(int i = 0; i < 3; ++i) { u[i] = b[i] - a[i]; v[i] = c[i] - a[i]; }
  const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if(nu == 0. || nv == 0.) return 0.;
  double c_angle = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (nu * nv);
  c_angle = (std::max)(-1., (std::min)(1., c_angle));
  return std::acos(c_angle);
}

typedef std::array<double, 3> Vec3;
inline Vec3 minus(const Vec3& a, const Vec3& b) { return Vec3{{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return Vec3{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

inline double minimum_angle(const std::array<double, 3>& a, const std::array<double, 3>& b,
                            const std::array<double, 3>& c)
{
  return (std::min)(angle_at(a, b, c), (std::min)(angle_at(b, c, a), angle_at(c, a, b)));
}

// The index of a vertex, for error messages only (O(n) on models without stored indices).
template <class TM>
std::string vertex_name(typename boost::graph_traits<TM>::vertex_descriptor v, const TM& tm)
{
  return std::to_string(get(CGAL::get_initialized_vertex_index_map(tm), v));
}

// The halfedge of face(h)'s cycle whose next is h (works on any face degree).
template <class TM>
typename boost::graph_traits<TM>::halfedge_descriptor
previous_in_cycle(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm)
{
  typename boost::graph_traits<TM>::halfedge_descriptor p = h;
  while(next(p, tm) != h) p = next(p, tm);
  return p;
}

// Joins u and w by an edge inside the face that holds both (or returns the edge that already
// joins them). The face is searched around u: with disjoint curves only one face holds both.
template <class TM, class Visitor>
typename boost::graph_traits<TM>::halfedge_descriptor
connect_vertices(typename boost::graph_traits<TM>::vertex_descriptor u,
                 typename boost::graph_traits<TM>::vertex_descriptor w, TM& tm, Visitor& visitor)
{
  typedef typename boost::graph_traits<TM>::halfedge_descriptor halfedge_descriptor;
  std::pair<halfedge_descriptor, bool> existing = halfedge(u, w, tm);
  if(existing.second) return existing.first;
  for(halfedge_descriptor hu : halfedges_around_target(u, tm))
  {
    if(is_border(hu, tm)) continue;
    for(halfedge_descriptor hw : halfedges_around_face(hu, tm))
    {
      if(target(hw, tm) != w) continue;
      halfedge_descriptor hnew = Euler::split_face(hu, hw, tm); // from u to w
      visitor.after_split_face(hnew);
      return hnew;
    }
  }
  throw std::invalid_argument("insert_curves: two consecutive curve points (vertices " +
                              vertex_name(u, tm) + " and " + vertex_name(w, tm) +
                              ") do not lie on a common face");
}

// Triangulates the polygonal face of h (convex and planar: a piece of an old triangle) by the
// diagonals that maximise the smallest angle (dynamic programming, O(k^3) for k corners).
template <class TM, class VPM, class Visitor>
void triangulate_face(typename boost::graph_traits<TM>::halfedge_descriptor h, TM& tm, VPM vpm,
                      Visitor& visitor)
{
  typedef typename boost::graph_traits<TM>::vertex_descriptor vertex_descriptor;
  std::vector<vertex_descriptor> corners;
  for(auto hf : halfedges_around_face(h, tm)) corners.push_back(target(hf, tm));
  const std::size_t k = corners.size();
  if(k <= 3) return;
  std::vector<std::array<double, 3> > p(k);
  for(std::size_t i = 0; i < k; ++i) p[i] = to_array(get(vpm, corners[i]));

  std::vector<double> best(k * k, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> split(k * k, 0);
  for(std::size_t length = 2; length < k; ++length)
    for(std::size_t i = 0; i + length < k; ++i)
    {
      const std::size_t j = i + length;
      double value = -1.;
      for(std::size_t m = i + 1; m < j; ++m)
      {
        double q = minimum_angle(p[i], p[m], p[j]);
        if(m > i + 1) q = (std::min)(q, best[i * k + m]);
        if(j > m + 1) q = (std::min)(q, best[m * k + j]);
        if(q > value) { value = q; split[i * k + j] = m; }
      }
      best[i * k + j] = value;
    }

  std::vector<std::pair<std::size_t, std::size_t> > diagonals, stack(1, std::make_pair(std::size_t(0), k - 1));
  while(!stack.empty())
  {
    std::pair<std::size_t, std::size_t> ij = stack.back();
    stack.pop_back();
    if(ij.second < ij.first + 2) continue;
    const std::size_t m = split[ij.first * k + ij.second];
    if(m > ij.first + 1) { diagonals.emplace_back(ij.first, m); stack.emplace_back(ij.first, m); }
    if(ij.second > m + 1) { diagonals.emplace_back(m, ij.second); stack.emplace_back(m, ij.second); }
  }
  // Insert the diagonals inside the pieces of this face only (two corners on one old edge also
  // lie on the neighbouring face).
  std::vector<typename boost::graph_traits<TM>::face_descriptor> pieces(1, face(h, tm));
  for(const auto& d : diagonals)
  {
    const vertex_descriptor u = corners[d.first], w = corners[d.second];
    bool done = false;
    for(std::size_t f = 0; f < pieces.size() && !done; ++f)
    {
      typename boost::graph_traits<TM>::halfedge_descriptor hu = halfedge(pieces[f], tm), hw = hu;
      bool has_u = false, has_w = false;
      for(auto hf : halfedges_around_face(halfedge(pieces[f], tm), tm))
      {
        if(target(hf, tm) == u) { hu = hf; has_u = true; }
        if(target(hf, tm) == w) { hw = hf; has_w = true; }
      }
      if(!has_u || !has_w) continue;
      auto hnew = Euler::split_face(hu, hw, tm);
      pieces.push_back(face(opposite(hnew, tm), tm));
      visitor.after_split_face(hnew);
      done = true;
    }
    CGAL_assertion(done);
  }
}

// The point (1 - t) * source(e) + t * target(e).
template <class TriangleMesh, class VertexPointMap>
typename boost::property_traits<VertexPointMap>::value_type
point_on_edge(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor e, double t, const TriangleMesh& tm,
              VertexPointMap vpm)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  const Point pa = get(vpm, source(e, tm)), pb = get(vpm, target(e, tm));
  return Point((1. - t) * pa.x() + t * pb.x(), (1. - t) * pa.y() + t * pb.y(), (1. - t) * pa.z() + t * pb.z());
}

// The squared distance from `p` to the triangle (a, b, c).
inline double squared_distance_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  typedef CGAL::Simple_cartesian<double> K;
  return CGAL::squared_distance(K::Point_3(p[0], p[1], p[2]),
                                K::Triangle_3(K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]),
                                              K::Point_3(c[0], c[1], c[2])));
}

// Whether interior vertex v may move to `p`, a point of one of its edges: none of its faces flips or
// is left with a smallest angle under the smaller of 10 degrees and the one it had, and the surface
// moves by at most `max_deviation` times the star's size (its shortest edge), or 1e-9 of it when
// `max_deviation` is 0, so that only moves that leave the surface as it was pass (a flat star, or a
// vertex sliding along a straight crease). The distance between the old and the new star is
// measured from the old vertex to the new star and from the midpoints of the new faces and of
// their edges at v to the old star. O(degree of v squared).
template <class TriangleMesh, class VertexPointMap, class Point>
bool is_acceptable_move(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const Point& p,
                        double max_deviation, const TriangleMesh& tm, VertexPointMap vpm)
{
  const Vec3 old_v = to_array(get(vpm, v)), new_v = to_array(p);
  std::vector<std::array<Vec3, 2> > link; // the far edge (a, b) of each face (v, a, b)
  double size = (std::numeric_limits<double>::infinity)();
  for(auto h : halfedges_around_target(v, tm))
  {
    if(is_border(h, tm)) return false;
    link.push_back({{to_array(get(vpm, source(h, tm))), to_array(get(vpm, target(next(h, tm), tm)))}});
    size = (std::min)(size, std::sqrt(dot(minus(link.back()[0], old_v), minus(link.back()[0], old_v))));
  }
  for(const auto& ab : link)
  {
    const Vec3 n_old = cross(minus(ab[0], old_v), minus(ab[1], old_v));
    const Vec3 n_new = cross(minus(ab[0], new_v), minus(ab[1], new_v));
    if(!(dot(n_old, n_new) > 0.)) return false;
    if(minimum_angle(new_v, ab[0], ab[1]) < (std::min)(minimum_angle(old_v, ab[0], ab[1]), 10. * CGAL_PI / 180.))
      return false;
  }
  const double bound = (max_deviation > 0. ? max_deviation : 1e-9) * size;
  auto distance_to_star = [&](const Vec3& q, const Vec3& centre) {
    double d = (std::numeric_limits<double>::infinity)();
    for(const auto& ab : link) d = (std::min)(d, squared_distance_to_triangle(q, centre, ab[0], ab[1]));
    return std::sqrt(d);
  };
  if(distance_to_star(old_v, new_v) > bound) return false;
  for(const auto& ab : link)
  {
    Vec3 samples[3];
    for(int i = 0; i < 3; ++i)
    {
      samples[0][i] = (new_v[i] + ab[0][i] + ab[1][i]) / 3.;
      samples[1][i] = (new_v[i] + ab[0][i]) / 2.;
      samples[2][i] = (new_v[i] + ab[1][i]) / 2.;
    }
    for(const Vec3& q : samples)
      if(distance_to_star(q, old_v) > bound) return false;
  }
  return true;
}

// The steps of `insert_curves()`, sharing the curve points and their snapping state. Each step reads
// what the previous ones left: `make_items()`, `check_forced_vertices()`, `choose_snaps()`,
// `make_locations()`, `move_vertices()`, `check_locations()`, `split_edges()`, `draw_chains()`.
template <class TriangleMesh, class VertexPointMap, class Visitor>
class Curve_insertion
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;

  // One item per curve point: its edge (parameter w.r.t. halfedge(edge)), the vertex it is at
  // (forced when t is 0 or 1), the vertex it may snap to, and whether it snapped.
  struct Item
  {
    halfedge_descriptor e;       // the canonical halfedge of the edge (see canonical())
    double t = 0.;               // w.r.t. e
    vertex_descriptor forced;    // null unless the point is a vertex
    vertex_descriptor candidate; // snapping target or null
    bool snapped = false;
  };
  // A maximal group of cyclically consecutive items of one curve with the same candidate vertex.
  struct Run { std::size_t curve, first, size; vertex_descriptor v; bool accepted; };
  // An accepted run whose vertex moves onto the crossing `item` of `curve`.
  struct Move { std::size_t curve, item; vertex_descriptor v; };
  // A location of a curve is a vertex of tm, or an index into the list of edge points.
  struct Location { vertex_descriptor v; std::size_t edge_point; };
  struct Edge_point_record { halfedge_descriptor e; double t; vertex_descriptor v; };
  typedef std::vector<std::pair<double, std::pair<std::size_t, std::size_t> > > Points_on_edge;

public:
  Curve_insertion(TriangleMesh& tm, const std::vector<Surface_curve<TriangleMesh> >& curves, VertexPointMap vpm,
                  const Surgery_options& options, Visitor& visitor)
    : m_tm(tm), m_curves(curves), m_vpm(vpm), m_options(options), m_visitor(visitor),
      m_null_vertex(GT::null_vertex()), m_items(curves.size()), m_locations(curves.size())
  {}

  /// Runs every step; see `insert_curves()` for the result and what is thrown.
  std::vector<std::vector<halfedge_descriptor> > insert()
  {
    make_items();
    check_forced_vertices();
    choose_snaps();
    make_locations();
    move_vertices();
    check_locations();
    split_edges();
    return draw_chains();
  }

private:
  // Edges are keyed by the smaller of their two halfedges: edge descriptors of some models
  // (Polyhedron_3) compare by the halfedge they were made from.
  halfedge_descriptor canonical(halfedge_descriptor h) const { return (std::min)(h, opposite(h, m_tm)); }

  // An end point of an open curve, which may be shared with other curves' ends (see the option).
  bool is_shareable_end(std::size_t c, std::size_t i, std::size_t n) const
  {
    return m_options.open_curves_may_share_ends && !m_curves[c].is_closed && (i == 0 || i + 1 == n);
  }

  bool is_incident(halfedge_descriptor h, vertex_descriptor v) const
  {
    return source(h, m_tm) == v || target(h, m_tm) == v;
  }

  vertex_descriptor location_vertex(const Item& item) const
  {
    return item.forced != m_null_vertex ? item.forced : (item.snapped ? item.candidate : m_null_vertex);
  }

  // The number of pieces of curve c with n locations.
  std::size_t number_of_segments(std::size_t c, std::size_t n) const
  {
    return m_curves[c].is_closed ? n : (n == 0 ? 0 : n - 1);
  }

  // The distance, in edge parameter, from item to the end v of its edge.
  double distance_to(const Item& item, vertex_descriptor v) const
  {
    return v == source(item.e, m_tm) ? item.t : 1. - item.t;
  }

  // True when no other curve point lies on item (c, i)'s edge between it and the end vertex v.
  bool is_first_from(std::size_t c, std::size_t i, vertex_descriptor v)
  {
    const Item& item = m_items[c][i];
    const bool toward_source = (v == source(item.e, m_tm));
    for(const auto& entry : m_on_edge[item.e])
    {
      if(entry.second == std::make_pair(c, i)) continue;
      if(toward_source ? entry.first <= item.t : entry.first >= item.t) return false;
    }
    return true;
  }

  // The items of every curve, their snapping candidates (within the larger of the snapping and moving
  // tolerances), and every edge point per edge, sorted by parameter. O(m log m).
  void make_items()
  {
    const double reach = (std::max)(m_options.snap_tolerance, m_options.move_tolerance); // of a snap or a move
    for(std::size_t c = 0; c < m_curves.size(); ++c)
    {
      for(const Edge_point<TriangleMesh>& ep : m_curves[c].points)
      {
        Item item;
        item.e = canonical(ep.halfedge);
        const halfedge_descriptor h0 = item.e;
        item.t = (ep.halfedge == h0) ? ep.t : 1. - ep.t;
        if(!(ep.t >= 0. && ep.t <= 1.))
          throw std::invalid_argument("insert_curves: curve " + std::to_string(c) +
                                      " has a point with parameter outside [0, 1]");
        item.forced = (item.t <= 0.) ? source(h0, m_tm) : (item.t >= 1.) ? target(h0, m_tm) : m_null_vertex;
        item.candidate = item.forced;
        if(item.forced == m_null_vertex)
        {
          if(item.t < reach) item.candidate = source(h0, m_tm);
          else if(item.t > 1. - reach) item.candidate = target(h0, m_tm);
        }
        m_items[c].push_back(item);
      }
    }
    // Every edge point of every curve, per edge, for the "nothing between the point and the vertex" test.
    for(std::size_t c = 0; c < m_items.size(); ++c)
      for(std::size_t i = 0; i < m_items[c].size(); ++i)
        if(m_items[c][i].forced == m_null_vertex)
          m_on_edge[m_items[c][i].e].push_back(std::make_pair(m_items[c][i].t, std::make_pair(c, i)));
    for(auto& entry : m_on_edge) std::sort(entry.second.begin(), entry.second.end());
  }

  // Forced vertices may be used by one curve only, shared ends aside, and a shared end lies inside
  // no curve. Fills `m_vertex_owner` and `m_shared_ends`.
  void check_forced_vertices()
  {
    for(std::size_t c = 0; c < m_items.size(); ++c)
      for(std::size_t i = 0; i < m_items[c].size(); ++i)
        if(m_items[c][i].forced != m_null_vertex)
        {
          const Item& item = m_items[c][i];
          if(is_shareable_end(c, i, m_items[c].size())) { m_shared_ends.insert(item.forced); continue; }
          auto inserted = m_vertex_owner.insert(std::make_pair(item.forced, c));
          if(!inserted.second && inserted.first->second != c)
            throw std::invalid_argument("insert_curves: curves " + std::to_string(inserted.first->second) +
                                        " and " + std::to_string(c) + " both pass through vertex " +
                                        vertex_name(item.forced, m_tm));
        }
    for(vertex_descriptor v : m_shared_ends)
      if(m_vertex_owner.count(v))
        throw std::invalid_argument("insert_curves: vertex " + vertex_name(v, m_tm) +
                                    " is the end of some curves and inside curve " + std::to_string(m_vertex_owner[v]));
  }

  // Runs, then their acceptance. A run that needs a move it cannot make gives back its items beyond
  // the snapping tolerance (they stay on their edges), and the runs are made again without them.
  void choose_snaps()
  {
    for(bool demoted = true; demoted;)
    {
      demoted = false;
      m_runs.clear();
      m_moves.clear();
      m_moving.clear();
      m_taken = std::set<vertex_descriptor>(m_shared_ends.begin(), m_shared_ends.end());
      for(std::vector<Item>& its : m_items)
        for(Item& item : its) item.snapped = false;
      make_runs();
      for(Run& run : m_runs) demoted |= accept_run(run);
    }
  }

  // Runs: maximal groups of cyclically consecutive items with the same candidate vertex, with at
  // least one item on an edge.
  void make_runs()
  {
    for(std::size_t c = 0; c < m_items.size(); ++c)
    {
      std::vector<Item>& its = m_items[c];
      const std::size_t n = its.size();
      if(n == 0) continue;
      // Start after a change of candidate so that a run does not wrap around the start (closed).
      std::size_t start = 0;
      if(m_curves[c].is_closed)
      {
        std::size_t s = 0;
        while(s < n && its[s].candidate == its[(s + n - 1) % n].candidate) ++s;
        if(s == n) continue; // the whole curve has one candidate: never snap it to a point
        start = s;
      }
      std::size_t i = 0;
      while(i < n)
      {
        const std::size_t first = (start + i) % n;
        const vertex_descriptor v = its[first].candidate;
        std::size_t size = 1;
        while(i + size < n && its[(start + i + size) % n].candidate == v) ++size;
        bool has_snap = false;
        for(std::size_t k = 0; k < size; ++k) has_snap |= (its[(first + k) % n].forced == m_null_vertex);
        if(v != m_null_vertex && has_snap) m_runs.push_back(Run{c, first, size, v, false});
        i += size;
      }
    }
  }

  // Conditions of a snap, all static (so the result does not depend on an iteration order beyond
  // "first come, first served" for a vertex):
  // - the vertex is free (or forced on this very run) and is not on the border, unless the run
  //   holds an end of an open curve (a curve must not touch the border in its middle);
  // - no other point lies on an item's edge between the item and the vertex, so the move sweeps
  //   over no other curve;
  // - a neighbour of the run on an edge incident to the vertex is the first point from the vertex
  //   on that edge: the curve will then run along the piece of edge between them.
  // Then the run snaps, moving its vertex if it needs to (`choose_move()`). Returns whether the run
  // gave back some of its items (see `choose_snaps()`).
  bool accept_run(Run& run)
  {
    const std::vector<Item>& its = m_items[run.curve];
    const std::size_t n = its.size();
    const bool closed = m_curves[run.curve].is_closed;
    bool ok = m_taken.count(run.v) == 0;
    bool forced_here = false, holds_end = false;
    for(std::size_t k = 0; k < run.size; ++k)
    {
      const std::size_t idx = (run.first + k) % n;
      forced_here |= (its[idx].forced == run.v);
      holds_end |= (!closed && (idx == 0 || idx + 1 == n));
    }
    if(m_vertex_owner.find(run.v) != m_vertex_owner.end() && !forced_here) ok = false;
    if(ok && !holds_end && !forced_here && is_border(run.v, m_tm)) ok = false;
    for(std::size_t k = 0; ok && k < run.size; ++k)
    {
      const std::size_t idx = (run.first + k) % n;
      if(its[idx].forced == m_null_vertex && !is_first_from(run.curve, idx, run.v)) ok = false;
    }
    const bool has_neighbor[2] = {closed || run.first > 0, closed || run.first + run.size < n};
    const std::size_t neighbors[2] = {(run.first + n - 1) % n, (run.first + run.size) % n};
    for(int s = 0; ok && s < 2; ++s)
    {
      if(!has_neighbor[s]) continue;
      const Item& nb = its[neighbors[s]];
      if(nb.forced == m_null_vertex && is_incident(nb.e, run.v) && !is_first_from(run.curve, neighbors[s], run.v))
        ok = false;
    }
    if(!ok) return false;
    std::size_t nearest = n;
    bool moving = false;
    if(!choose_move(run, forced_here, holds_end && !forced_here, nearest, moving))
      return demote(run);
    if(moving)
    {
      m_moves.push_back(Move{run.curve, nearest, run.v});
      m_moving.insert(run.v);
    }
    run.accepted = true;
    m_taken.insert(run.v);
    for(std::size_t k = 0; k < run.size; ++k) m_items[run.curve][(run.first + k) % n].snapped = true;
    return false;
  }

  // A run within the move tolerance only, or any run when moves are on, moves its vertex to its
  // crossing nearest to the vertex (`nearest`), if it may (`moving`). Returns false when the run
  // needs a move (an item beyond the snapping tolerance) that it cannot make. A run whose curve
  // passes through the vertex anyway (pinned: it is forced there, as at the vertex ends of a link
  // path; or one of its items snaps) needs none: all its items snap to the vertex. A run that holds
  // an end of an open curve on an edge (`holds_free_end`) pins only if it holds less than half of the
  // curve, so that a short curve between two boundaries keeps a vertex inside.
  bool choose_move(const Run& run, bool is_pinned, bool holds_free_end, std::size_t& nearest, bool& moving)
  {
    const std::vector<Item>& its = m_items[run.curve];
    const std::size_t n = its.size();
    bool has_far_item = false;
    double nearest_distance = 2.;
    for(std::size_t k = 0; k < run.size; ++k)
    {
      const std::size_t idx = (run.first + k) % n;
      if(its[idx].forced != m_null_vertex) continue;
      const double d = distance_to(its[idx], run.v);
      has_far_item |= d >= m_options.snap_tolerance;
      if(d < nearest_distance) { nearest_distance = d; nearest = idx; }
    }
    // An end run that takes less than half of its curve pins: the run at the other end cannot take
    // the rest, so a crossing is left inside.
    const bool pinned_end = holds_free_end && 2 * run.size < n;
    const bool needs_move =
        has_far_item && (holds_free_end ? !pinned_end : !is_pinned && nearest_distance >= m_options.snap_tolerance);
    if(m_options.move_tolerance > 0. && !is_pinned && nearest < n && !is_border(run.v, m_tm) &&
       has_only_run_points_at_vertex(run))
    {
      const Item& item = its[nearest];
      moving = !has_moving_neighbour(run.v) &&
               is_acceptable_move(run.v, point_on_edge(item.e, item.t, m_tm, m_vpm), m_options.move_deviation, m_tm,
                                  m_vpm) &&
               m_visitor.allow_vertex_move(run.v, item.e, item.t);
    }
    return !needs_move || moving;
  }

  // Whether a neighbour of v moves: each move is checked against the positions before the moves.
  bool has_moving_neighbour(vertex_descriptor v) const
  {
    for(halfedge_descriptor h : halfedges_around_target(v, m_tm))
      if(m_moving.count(source(h, m_tm))) return true;
    return false;
  }

  // No curve point but the run's own may lie on an edge at the vertex: moving it would move them.
  bool has_only_run_points_at_vertex(const Run& run)
  {
    const std::size_t n = m_items[run.curve].size();
    for(halfedge_descriptor h : halfedges_around_target(run.v, m_tm))
      for(const auto& entry : m_on_edge[canonical(h)])
      {
        const std::size_t offset = (entry.second.second + n - run.first) % n;
        if(entry.second.first != run.curve || offset >= run.size) return false;
      }
    return true;
  }

  // The items of `run` beyond the snapping tolerance stay on their edges. Returns whether there was one.
  bool demote(const Run& run)
  {
    bool demoted = false;
    const std::size_t n = m_items[run.curve].size();
    for(std::size_t k = 0; k < run.size; ++k)
    {
      Item& item = m_items[run.curve][(run.first + k) % n];
      if(item.forced == m_null_vertex && distance_to(item, run.v) >= m_options.snap_tolerance)
      {
        item.candidate = m_null_vertex;
        demoted = true;
      }
    }
    return demoted;
  }

  // The locations of each curve, with consecutive equal vertices merged. Snapping must not shrink a
  // curve to a point or a doubled edge: such a curve takes its snaps back.
  void make_locations()
  {
    for(std::size_t c = 0; c < m_items.size(); ++c)
    {
      const std::size_t minimum = m_curves[c].is_closed ? 3 : 2;
      std::vector<Edge_point_record> records;
      make_curve_locations(c, records);
      if(m_locations[c].size() < minimum && m_items[c].size() >= minimum)
      {
        for(Item& item : m_items[c]) item.snapped = false;
        make_curve_locations(c, records);
      }
      for(Location& l : m_locations[c])
        if(l.v == m_null_vertex) l.edge_point += m_edge_points.size();
      m_edge_points.insert(m_edge_points.end(), records.begin(), records.end());
    }
  }

  // The locations of curve c, its edge points indexed from 0 in `records`.
  void make_curve_locations(std::size_t c, std::vector<Edge_point_record>& records)
  {
    std::vector<Location>& locations = m_locations[c];
    locations.clear();
    records.clear();
    for(const Item& item : m_items[c])
    {
      const vertex_descriptor v = location_vertex(item);
      if(v != m_null_vertex)
      {
        if(!locations.empty() && locations.back().v == v) continue;
        locations.push_back(Location{v, 0});
      }
      else
      {
        locations.push_back(Location{m_null_vertex, records.size()});
        records.push_back(Edge_point_record{item.e, item.t, m_null_vertex});
      }
    }
    if(m_curves[c].is_closed && locations.size() > 1 && locations.front().v != m_null_vertex &&
       locations.front().v == locations.back().v)
      locations.pop_back();
  }

  // Move the vertices of the runs still snapped (a curve shrunk to a point took its snaps back),
  // every target computed from the positions before the moves.
  void move_vertices()
  {
    std::vector<std::pair<vertex_descriptor, Point> > targets;
    for(const Move& move : m_moves)
    {
      const Item& item = m_items[move.curve][move.item];
      if(!item.snapped) continue;
      targets.emplace_back(move.v, point_on_edge(item.e, item.t, m_tm, m_vpm));
      m_visitor.before_vertex_move(move.v, item.e, item.t);
    }
    for(const auto& target : targets) put(m_vpm, target.first, target.second);
  }

  // Checks: no vertex used twice, no two consecutive edge points on one edge. A vertex next to an
  // edge point on an incident edge is fine: the curve runs along the piece of edge between them.
  void check_locations() const
  {
    std::map<vertex_descriptor, std::size_t> used;
    for(std::size_t c = 0; c < m_locations.size(); ++c)
    {
      const std::vector<Location>& loc = m_locations[c];
      const std::size_t n = loc.size();
      for(std::size_t i = 0; i < n; ++i)
        if(loc[i].v != m_null_vertex && !(is_shareable_end(c, i, n) && m_shared_ends.count(loc[i].v)))
        {
          auto inserted = used.insert(std::make_pair(loc[i].v, c));
          if(!inserted.second)
            throw std::invalid_argument("insert_curves: curve " + std::to_string(c) + " passes through vertex " +
                                        vertex_name(loc[i].v, m_tm) + " already used by curve " +
                                        std::to_string(inserted.first->second));
        }
      for(std::size_t i = 0; i < number_of_segments(c, n); ++i)
      {
        const Location& a = loc[i];
        const Location& b = loc[(i + 1) % n];
        if(a.v == m_null_vertex && b.v == m_null_vertex && m_edge_points[a.edge_point].e == m_edge_points[b.edge_point].e)
          throw std::invalid_argument("insert_curves: curve " + std::to_string(c) +
                                      " has two consecutive points on one edge");
      }
    }
  }

  // Split the crossed edges, several points per edge in increasing parameter.
  void split_edges()
  {
    std::map<halfedge_descriptor, std::vector<std::pair<double, std::size_t> > > per_edge;
    for(std::size_t k = 0; k < m_edge_points.size(); ++k)
      per_edge[m_edge_points[k].e].push_back(std::make_pair(m_edge_points[k].t, k));
    for(auto& entry : per_edge)
    {
      std::vector<std::pair<double, std::size_t> >& list = entry.second;
      std::sort(list.begin(), list.end());
      for(std::size_t k = 1; k < list.size(); ++k)
        if(list[k].first == list[k - 1].first)
          throw std::invalid_argument("insert_curves: two curve points coincide on an edge");
      halfedge_descriptor h = entry.first;
      const vertex_descriptor a = source(h, m_tm), b = target(h, m_tm);
      const Point pa = get(m_vpm, a), pb = get(m_vpm, b);
      for(const auto& tk : list)
      {
        const double t = tk.first;
        halfedge_descriptor hnew = Euler::split_edge(h, m_tm); // source(h) -> new vertex, then h
        const vertex_descriptor v = target(hnew, m_tm);
        put(m_vpm, v, Point((1. - t) * pa.x() + t * pb.x(), (1. - t) * pa.y() + t * pb.y(),
                            (1. - t) * pa.z() + t * pb.z()));
        m_edge_points[tk.second].v = v;
        m_visitor.after_split_edge(v, a, b, t);
      }
    }
  }

  // Draws each curve piece inside its face, re-triangulates the faces around the curves, and returns
  // the halfedges of each curve.
  std::vector<std::vector<halfedge_descriptor> > draw_chains()
  {
    std::vector<std::vector<vertex_descriptor> > chains(m_curves.size());
    for(std::size_t c = 0; c < m_locations.size(); ++c)
      for(const Location& l : m_locations[c])
        chains[c].push_back(l.v != m_null_vertex ? l.v : m_edge_points[l.edge_point].v);
    for(std::size_t c = 0; c < chains.size(); ++c)
    {
      const std::size_t n = chains[c].size();
      for(std::size_t i = 0; i < number_of_segments(c, n); ++i)
        connect_vertices(chains[c][i], chains[c][(i + 1) % n], m_tm, m_visitor);
    }

    std::set<face_descriptor> to_triangulate;
    for(const auto& chain : chains)
      for(vertex_descriptor v : chain)
        for(halfedge_descriptor h : halfedges_around_target(v, m_tm))
          if(!is_border(h, m_tm) && degree(face(h, m_tm), m_tm) > 3) to_triangulate.insert(face(h, m_tm));
    // Faces next to a split edge whose other side holds no curve piece also have > 3 corners;
    // they are reached above because every split-edge vertex is on some chain.
    for(face_descriptor f : to_triangulate) triangulate_face(halfedge(f, m_tm), m_tm, m_vpm, m_visitor);

    std::vector<std::vector<halfedge_descriptor> > result(m_curves.size());
    for(std::size_t c = 0; c < chains.size(); ++c)
    {
      const std::size_t n = chains[c].size();
      for(std::size_t i = 0; i < number_of_segments(c, n); ++i)
      {
        std::pair<halfedge_descriptor, bool> h = halfedge(chains[c][i], chains[c][(i + 1) % n], m_tm);
        CGAL_assertion(h.second);
        result[c].push_back(h.first);
      }
    }
    return result;
  }

  TriangleMesh& m_tm;
  const std::vector<Surface_curve<TriangleMesh> >& m_curves;
  VertexPointMap m_vpm;
  const Surgery_options& m_options;
  Visitor& m_visitor;
  const vertex_descriptor m_null_vertex;
  std::vector<std::vector<Item> > m_items;
  std::map<halfedge_descriptor, Points_on_edge> m_on_edge;
  std::set<vertex_descriptor> m_shared_ends;
  std::map<vertex_descriptor, std::size_t> m_vertex_owner; // forced vertex -> curve
  std::vector<Run> m_runs;
  std::vector<Move> m_moves;
  std::set<vertex_descriptor> m_moving; // the vertices of m_moves
  std::set<vertex_descriptor> m_taken;
  std::vector<Edge_point_record> m_edge_points;
  std::vector<std::vector<Location> > m_locations;
};

} // namespace surgery_detail

/// Inserts `curves` into `tm` as chains of edges (sections 2.1 and 2.2: meridians and link paths
/// are cut through triangles). Splits the crossed edges (several points on one edge are sorted by
/// parameter), splits the crossed faces, and re-triangulates every face left with more than three
/// corners by the diagonals that maximise the smallest angle. Crossings closer to a vertex than
/// `options.snap_tolerance` (relative parameter) are moved to the vertex unless that would make the
/// curves touch themselves or each other, or make a piece of curve run along an edge.
/// Points with `t == 0` or `t == 1` are vertices; consecutive equal vertices are merged.
///
/// \returns for each curve the halfedges it now runs along, in curve order: the whole cycle for a
/// closed curve, from the first to the last point for an open one.
/// \pre the curves refer to the current `tm`, are pairwise disjoint (with
/// `options.open_curves_may_share_ends`: disjoint but for shared end vertices) and simple, every face of `tm`
/// is a triangle, and two consecutive points of a curve lie on a common face.
/// Cost: O(m log m + sum over crossed faces of k^3), m the number of curve points, k the number of
/// corners of a crossed face after the edge splits (small).
/// \throws std::invalid_argument if the curves do not satisfy the preconditions.
template <class TriangleMesh, class VertexPointMap, class Visitor>
std::vector<std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> >
insert_curves(TriangleMesh& tm, const std::vector<Surface_curve<TriangleMesh> >& curves, VertexPointMap vpm,
              const Surgery_options& options, Visitor& visitor)
{
  return surgery_detail::Curve_insertion<TriangleMesh, VertexPointMap, Visitor>(tm, curves, vpm, options, visitor).insert();
}

/// Cuts `tm` open along `edges` (any set: closed loops, open paths ending on the border, trees with
/// branchings). Around each vertex, every fan of faces between two consecutive cut (or border)
/// edges gets its own vertex (the first fan keeps the original), and each cut edge becomes two border
/// edges: `halfedge(e, tm)` keeps its face and the other side gets a new halfedge (reported by
/// `visitor.after_cut_edge`). Border edges in `edges` are ignored.
/// Cost: O(sum of the degrees of the vertices on the cut).
/// \pre `tm` is a manifold surface mesh.
template <class TriangleMesh, class EdgeRange, class VertexPointMap, class Visitor>
void cut_along_edges(TriangleMesh& tm, const EdgeRange& edges, VertexPointMap vpm, Visitor& visitor)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;

  // Cut edges keyed by the smaller of their halfedges (edge descriptors of Polyhedron_3 compare
  // by the halfedge they were made from).
  auto canonical = [&](halfedge_descriptor h) { return (std::min)(h, opposite(h, tm)); };
  std::map<halfedge_descriptor, halfedge_descriptor> cut; // canonical -> halfedge(e), which keeps its face
  for(edge_descriptor e : edges)
    if(!is_border(e, tm)) cut.insert(std::make_pair(canonical(halfedge(e, tm)), halfedge(e, tm)));
  if(cut.empty()) return;
  auto is_cut = [&](halfedge_descriptor h) { return cut.count(canonical(h)) != 0; };

  std::set<vertex_descriptor> touched;
  for(const auto& ch : cut)
  {
    touched.insert(source(ch.second, tm));
    touched.insert(target(ch.second, tm));
  }

  // 1. Fans of faces (wedges) around each touched vertex, read on the unmodified mesh: corner
  //    halfedges (incoming, with a face) between two separators (cut edges or border) share a vertex.
  std::vector<halfedge_descriptor> border_halfedges; // incoming border halfedges at touched vertices
  std::vector<std::pair<halfedge_descriptor, vertex_descriptor> > new_targets;
  for(vertex_descriptor v : touched)
  {
    halfedge_descriptor start = halfedge(v, tm), h = start;
    // Start the rotation at a separator.
    do
    {
      if(is_border(h, tm) || is_cut(h)) break;
      h = opposite(next(h, tm), tm);
    } while(h != start);
    start = h;
    std::size_t wedge = 0;
    bool need_new = true, first = true;
    vertex_descriptor current = v;
    do
    {
      if(is_border(h, tm))
      {
        border_halfedges.push_back(h);
        need_new = true;
      }
      else
      {
        if(is_cut(h)) need_new = true;
        if(need_new)
        {
          if(!first)
          {
            current = add_vertex(tm);
            put(vpm, current, get(vpm, v));
            visitor.after_vertex_duplicated(v, current);
          }
          first = false;
          need_new = false;
          ++wedge;
        }
        if(current != v) new_targets.push_back(std::make_pair(h, current));
      }
      h = opposite(next(h, tm), tm);
    } while(h != start);
  }
  for(const auto& ht : new_targets) set_target(ht.first, ht.second, tm);

  // 2. Open each cut edge: a new halfedge takes the place of opposite(h) in its face; opposite(h)
  //    and the new opposite become border halfedges.
  const typename GT::face_descriptor null_face = GT::null_face();
  for(const auto& ch : cut)
  {
    const halfedge_descriptor h = ch.second;
    const halfedge_descriptor ho = opposite(h, tm);
    const halfedge_descriptor p = surgery_detail::previous_in_cycle(ho, tm);
    const halfedge_descriptor n = next(ho, tm);
    const typename GT::face_descriptor f = face(ho, tm);
    const halfedge_descriptor nh = halfedge(add_edge(tm), tm);
    const halfedge_descriptor nho = opposite(nh, tm);
    set_target(nh, target(ho, tm), tm);
    set_face(nh, f, tm);
    set_next(p, nh, tm);
    set_next(nh, n, tm);
    if(halfedge(f, tm) == ho) set_halfedge(f, nh, tm);
    set_face(ho, null_face, tm);
    set_face(nho, null_face, tm);
    border_halfedges.push_back(ho);
    border_halfedges.push_back(nho);
    visitor.after_cut_edge(h, nh);
  }

  // 3. Border halfedges: target from the face on their other side, next by turning through the fan.
  for(halfedge_descriptor b : border_halfedges)
    set_target(b, target(surgery_detail::previous_in_cycle(opposite(b, tm), tm), tm), tm);
  for(halfedge_descriptor b : border_halfedges)
  {
    halfedge_descriptor y = surgery_detail::previous_in_cycle(opposite(b, tm), tm);
    while(!is_border(opposite(y, tm), tm))
      y = surgery_detail::previous_in_cycle(opposite(y, tm), tm);
    set_next(b, opposite(y, tm), tm);
  }
  for(halfedge_descriptor b : border_halfedges) set_halfedge(target(b, tm), b, tm);
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MESH_SURGERY_H
