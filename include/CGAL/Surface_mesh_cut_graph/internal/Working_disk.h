// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The surface that the linkers of the cut-graph builder cut into a disk, with everything they
// share: the labels of its border halfedges, the planar coordinates, the uncut point each vertex
// stands for, the current boundary loops. It alone inserts curves, cuts along them and labels the
// new sides; the linkers only decide where the link paths run.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_WORKING_DISK_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_WORKING_DISK_H

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Flat_edge_flips.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Mesh_surgery.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

typedef std::array<double, 2> Uv;

/// Wall-clock milliseconds since `start` (the stage times of the linkers and the facade).
inline double milliseconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// The working disk: a mesh being cut (initially a copy of M*) and its maps. Every map is kept up
/// to date through the surgery by the disk's own visitor, so a vertex or halfedge that the surgery
/// creates is labelled, placed in the plane and tied to its uncut point like the old ones.
///
/// The boundary loops are kept as one border halfedge each (`loops`); `base` is the loop that holds
/// the outer boundary (or the source point), `npos` while an interior source point is unlinked.
/// \tparam LabelMap a read/write halfedge property map of `TriangleMesh`, value `Boundary_label`.
template <class TriangleMesh, class LabelMap>
class Working_disk
{
public:
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef LabelMap Label_map;
  typedef std::pair<std::size_t, std::size_t> Stamp; // (path + 1, position along it); (0, 0): none
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type Vertex_point_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Uv> >::type Uv_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::type Id_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Stamp> >::type Stamp_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<bool> >::type Flag_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<bool> >::type Vertex_flag_map;
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  /// Over `tm` (kept by reference; its border halfedges are all unlabelled and every vertex is its
  /// own uncut point until the caller says otherwise), labels in `labels`.
  Working_disk(TriangleMesh& tm, LabelMap labels)
    : m_tm(tm), m_vpm(get(CGAL::vertex_point, tm)), m_labels(labels),
      m_uv(get(CGAL::dynamic_vertex_property_t<Uv>(), tm)),
      m_uncut(get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm)),
      m_stamp(get(CGAL::dynamic_vertex_property_t<Stamp>(), tm)),
      m_labelled(get(CGAL::dynamic_halfedge_property_t<bool>(), tm)),
      m_is_source(get(CGAL::dynamic_vertex_property_t<bool>(), tm))
  {
    for(halfedge_descriptor h : halfedges(tm)) put(m_labelled, h, false);
    for(vertex_descriptor v : vertices(tm))
    {
      put(m_uncut, v, m_next_uncut_id++);
      put(m_stamp, v, Stamp(0, 0));
      put(m_is_source, v, false);
    }
  }

  Working_disk(const Working_disk&) = delete;
  Working_disk& operator=(const Working_disk&) = delete;

  TriangleMesh& mesh() const { return m_tm; }
  Vertex_point_map vertex_point_map() const { return m_vpm; }
  const LabelMap& labels() const { return m_labels; }

  // Set-up.
  void set_label(halfedge_descriptor h, const Boundary_label& label) { put(m_labels, h, label); put(m_labelled, h, true); }
  /// Vertices with equal ids are one point of the uncut surface; ids must be below `id_count`.
  void set_uncut_point(vertex_descriptor v, std::size_t id) { put(m_uncut, v, id); }
  void set_number_of_uncut_points(std::size_t id_count) { m_next_uncut_id = id_count; }
  void set_source(vertex_descriptor s) { put(m_is_source, s, true); }
  void set_loops(std::vector<halfedge_descriptor> loops, std::size_t base) { m_loops = std::move(loops); m_base = base; }

  // Queries.
  const Boundary_label& label(halfedge_descriptor h) const { return get(m_labels, h); }
  bool is_labelled(halfedge_descriptor h) const { return get(m_labelled, h); }
  std::size_t uncut_point(vertex_descriptor v) const { return get(m_uncut, v); }
  std::size_t number_of_uncut_points() const { return m_next_uncut_id; }
  bool is_source(vertex_descriptor v) const { return get(m_is_source, v); }
  const Uv& uv(vertex_descriptor v) const { return get(m_uv, v); }
  void set_uv(vertex_descriptor v, const Uv& p) { put(m_uv, v, p); }
  const std::vector<halfedge_descriptor>& loops() const { return m_loops; }
  std::size_t base() const { return m_base; }
  void set_base(std::size_t base) { m_base = base; }
  /// While there is no base (an interior source point s not linked yet): once s is on a boundary,
  /// its loop becomes the base.
  void set_base_at(vertex_descriptor s)
  {
    if(m_base != npos || s == GT::null_vertex() || !is_border(s, m_tm)) return;
    for(std::size_t r = 0; r < m_loops.size(); ++r)
      for(halfedge_descriptor b : halfedges_around_face(m_loops[r], m_tm))
        if(target(b, m_tm) == s) m_base = r;
  }
  /// The planar point (1 - t) * uv(source(e)) + t * uv(target(e)).
  Uv uv_on_edge(halfedge_descriptor e, double t) const
  {
    const Uv a = uv(source(e, m_tm)), b = uv(target(e, m_tm));
    return Uv{(1. - t) * a[0] + t * b[0], (1. - t) * a[1] + t * b[1]};
  }
  /// Vertices moved onto link paths by the surgery (`Surgery_options::move_tolerance`).
  std::size_t number_of_moved_vertices() const { return m_vertices_moved; }
  /// Link paths inserted so far, and their summed 3D length.
  std::size_t number_of_link_paths() const { return m_step; }
  double link_path_length() const { return m_link_path_length; }

  std::array<double, 3> point(vertex_descriptor v) const
  {
    const auto& p = get(m_vpm, v);
    return std::array<double, 3>{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  static double length(const std::array<double, 3>& x, const std::array<double, 3>& y)
  {
    return std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]));
  }
  double distance(vertex_descriptor a, vertex_descriptor b) const { return length(point(a), point(b)); }
  /// The mean 3D edge length. O(E).
  double mean_edge_length() const
  {
    double total = 0.;
    for(edge_descriptor e : edges(m_tm)) total += distance(source(halfedge(e, m_tm), m_tm), target(halfedge(e, m_tm), m_tm));
    return total / double((std::max)(std::size_t(1), std::size_t(num_edges(m_tm))));
  }
  std::array<double, 3> edge_midpoint(halfedge_descriptor h) const
  {
    const std::array<double, 3> a = point(source(h, m_tm)), b = point(target(h, m_tm));
    return std::array<double, 3>{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
  }
  bool is_interior_edge(halfedge_descriptor h) const
  {
    return !is_border(h, m_tm) && !is_border(opposite(h, m_tm), m_tm);
  }
  /// A vertex on a link path already cut (a border edge at it is labelled Γ).
  bool is_link_junction(vertex_descriptor v) const
  {
    for(halfedge_descriptor h : halfedges_around_target(v, m_tm))
    {
      if(is_border(h, m_tm) && label(h).kind == Boundary_label::link_path) return true;
      const halfedge_descriptor o = opposite(h, m_tm);
      if(is_border(o, m_tm) && label(o).kind == Boundary_label::link_path) return true;
    }
    return false;
  }
  /// The index in `loops()` of every border vertex, `npos` for interior vertices. O(n).
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::type loop_marks() const
  {
    auto loop_of = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m_tm);
    for(vertex_descriptor v : vertices(m_tm)) put(loop_of, v, npos);
    for(std::size_t r = 0; r < m_loops.size(); ++r)
      for(halfedge_descriptor b : halfedges_around_face(m_loops[r], m_tm)) put(loop_of, target(b, m_tm), r);
    return loop_of;
  }

  /// Inserts `curves` as edges (`internal::insert_curves`), cuts along them and labels the new
  /// sides Γ_k^± (`cut_and_label`). With `share_ends`, the curves all start at the source point.
  /// \throws std::runtime_error if a curve gives no edge.
  void insert_and_cut(const std::vector<Surface_curve<TriangleMesh> >& curves, const Surgery_options& options)
  {
    const std::vector<std::vector<halfedge_descriptor> > paths = insert_curves(m_tm, curves, m_vpm, options, m_visitor);
    for(const std::vector<halfedge_descriptor>& path : paths)
      if(path.empty())
        throw std::runtime_error("Cut_graph_builder: link path " + std::to_string(m_step) + " has no edge");
    cut_and_label(paths);
  }

  /// Cuts along the chains of halfedges `paths` (each from its start to its end), then labels the
  /// new border halfedges Γ_k^± by the direction along their path, k counting from the paths
  /// inserted so far. Several paths are cut at once only when they all start at one vertex (the
  /// source point) and are disjoint elsewhere: an edge at a copy of that vertex (`is_source`, not
  /// its partner across a meridian, which may end a path) takes its path from its other end.
  /// \pre the paths end on boundaries, so that after the cut they all lie on one boundary.
  void cut_and_label(const std::vector<std::vector<halfedge_descriptor> >& paths)
  {
    const std::size_t first = m_step + 1, last = m_step + paths.size(); // stamps of the new paths
    std::vector<edge_descriptor> cut_edges;
    for(std::size_t k = 0; k < paths.size(); ++k)
      for(std::size_t i = 0; i < paths[k].size(); ++i)
      {
        const vertex_descriptor x = source(paths[k][i], m_tm), y = target(paths[k][i], m_tm);
        put(m_stamp, x, Stamp(first + k, i));
        put(m_stamp, y, Stamp(first + k, i + 1));
        m_link_path_length += distance(x, y);
        cut_edges.push_back(edge(paths[k][i], m_tm));
      }
    const vertex_descriptor start = source(paths.front().front(), m_tm);
    cut_along_edges(m_tm, cut_edges, m_vpm, m_visitor);
    const std::size_t new_sides = label_new_sides(start, first, last, paths.size() > 1);
    if(new_sides != 2 * cut_edges.size())
      throw std::runtime_error("Cut_graph_builder: internal error, the link paths do not all lie on one boundary after the cut");
    m_step += paths.size();
  }

  /// After a link from the base loop to loop `target_loop`: the two are one loop now (a slit from
  /// an interior source point makes `target_loop` the base).
  void merge_into_base(std::size_t target_loop)
  {
    if(m_base == npos) { m_base = target_loop; return; }
    m_loops.erase(m_loops.begin() + static_cast<std::ptrdiff_t>(target_loop));
    if(target_loop < m_base) --m_base;
  }

  /// Splits the faces that a map fixing the border would flatten: a face whose three corners are on
  /// the border (an ear where the cut turns round it, or a face across a narrow part of the disk)
  /// has all its corners fixed on the circle, close together, so the unfolding squeezes it (the
  /// largest stretch of a mean-value unfolding is there). Its longest interior edge is split at its
  /// midpoint and both faces at that edge are split towards the new vertex, which is free. The
  /// surface does not change (the new faces lie in the old ones). Returns the number of splits.
  /// Cost: O(n).
  std::size_t split_border_faces()
  {
    auto only_border_corners = [&](face_descriptor f) {
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, m_tm), m_tm))
        if(!is_border(target(h, m_tm), m_tm)) return false;
      return true;
    };
    std::vector<face_descriptor> squeezed;
    for(face_descriptor f : faces(m_tm))
      if(only_border_corners(f)) squeezed.push_back(f);
    std::size_t splits = 0;
    for(face_descriptor f : squeezed)
    {
      if(!only_border_corners(f)) continue; // an earlier split gave it a free corner
      halfedge_descriptor longest = GT::null_halfedge();
      double longest_length = -1.;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, m_tm), m_tm))
      {
        if(is_border(opposite(h, m_tm), m_tm)) continue;
        const double l = CGAL::to_double(CGAL::squared_distance(get(m_vpm, source(h, m_tm)), get(m_vpm, target(h, m_tm))));
        if(l > longest_length) { longest_length = l; longest = h; }
      }
      if(longest == GT::null_halfedge()) continue; // a lone face: nothing to split
      split_interior_edge(longest);
      ++splits;
    }
    return splits;
  }

  /// Raises the smallest angle of the refined faces without moving the surface: flips the
  /// interior edges between coplanar faces (`flip_flat_edges`), never making a face whose three
  /// corners lie on the border. Labels, uncut points and the border are unchanged. Returns the
  /// number of flips. Cost: O(m).
  std::size_t flip_flat_edges()
  {
    auto keep = [&](vertex_descriptor a, vertex_descriptor b, vertex_descriptor c) {
      return !(is_border(a, m_tm) && is_border(b, m_tm) && is_border(c, m_tm));
    };
    return internal::flip_flat_edges(m_tm, m_vpm, keep);
  }

private:
  // Labels the unlabelled border halfedges of the boundary through `start`; returns their number.
  std::size_t label_new_sides(vertex_descriptor start, std::size_t first, std::size_t last, bool shared_start)
  {
    halfedge_descriptor b = halfedge(start, m_tm);
    if(!is_border(b, m_tm))
      for(halfedge_descriptor h : halfedges_around_target(start, m_tm))
        if(is_border(h, m_tm)) { b = h; break; }
    if(!is_border(b, m_tm))
      throw std::runtime_error("Cut_graph_builder: internal error, the cut left its first vertex inside");
    std::size_t new_sides = 0;
    for(halfedge_descriptor h : halfedges_around_face(b, m_tm))
    {
      if(is_labelled(h)) continue;
      Stamp ps = get(m_stamp, source(h, m_tm)), pt = get(m_stamp, target(h, m_tm));
      if(shared_start && is_source(source(h, m_tm))) ps = Stamp(pt.first, 0);
      if(shared_start && is_source(target(h, m_tm))) pt = Stamp(ps.first, 0);
      if(ps.first != pt.first || ps.first < first || ps.first > last)
        throw std::runtime_error("Cut_graph_builder: internal error, an unlabelled border edge off the link paths");
      Boundary_label side;
      side.kind = Boundary_label::link_path;
      side.index = ps.first - 1;
      side.is_reversed = pt.second < ps.second;
      set_label(h, side);
      ++new_sides;
    }
    return new_sides;
  }

  // Keeps the maps up to date through the surgery.
  struct Visitor : public Surgery_visitor_base<TriangleMesh>
  {
    Working_disk& disk;
    explicit Visitor(Working_disk& d) : disk(d) {}
    void after_split_edge(vertex_descriptor v, vertex_descriptor a, vertex_descriptor b, double t)
    {
      const Uv ua = disk.uv(a), ub = disk.uv(b);
      disk.set_uv(v, Uv{(1. - t) * ua[0] + t * ub[0], (1. - t) * ua[1] + t * ub[1]});
      put(disk.m_uncut, v, disk.m_next_uncut_id++);
      put(disk.m_stamp, v, Stamp(0, 0));
      put(disk.m_is_source, v, false);
      // A split border edge (not expected: link ends are snapped to vertices): both halves keep
      // the label of the old edge.
      for(halfedge_descriptor h : halfedges_around_target(v, disk.m_tm))
      {
        if(!is_border(h, disk.m_tm)) continue;
        const halfedge_descriptor n = next(h, disk.m_tm);
        if(disk.is_labelled(h) && !disk.is_labelled(n)) disk.set_label(n, disk.label(h));
        else if(!disk.is_labelled(h) && disk.is_labelled(n)) disk.set_label(h, disk.label(n));
      }
    }
    // A vertex moves onto a link path only if its faces keep their orientation in the plane too.
    bool allow_vertex_move(vertex_descriptor v, halfedge_descriptor e, double t) const
    {
      const Uv p = disk.uv_on_edge(e, t);
      for(halfedge_descriptor h : halfedges_around_target(v, disk.m_tm))
      {
        if(is_border(h, disk.m_tm)) return false;
        const Uv a = disk.uv(source(h, disk.m_tm)), b = disk.uv(target(next(h, disk.m_tm), disk.m_tm)), o = disk.uv(v);
        auto area = [&](const Uv& x) { return (x[0] - a[0]) * (b[1] - a[1]) - (x[1] - a[1]) * (b[0] - a[0]); };
        if(!(area(o) * area(p) > 0.)) return false;
      }
      return true;
    }
    void before_vertex_move(vertex_descriptor v, halfedge_descriptor e, double t)
    {
      disk.set_uv(v, disk.uv_on_edge(e, t));
      ++disk.m_vertices_moved;
    }
    void after_vertex_duplicated(vertex_descriptor original, vertex_descriptor copy)
    {
      disk.set_uv(copy, disk.uv(original));
      put(disk.m_uncut, copy, get(disk.m_uncut, original));
      put(disk.m_stamp, copy, get(disk.m_stamp, original));
      put(disk.m_is_source, copy, get(disk.m_is_source, original));
    }
  };

  // Splits the interior edge of h at its midpoint, and its two faces towards the new vertex.
  void split_interior_edge(halfedge_descriptor h)
  {
    const vertex_descriptor a = source(h, m_tm), b = target(h, m_tm);
    const halfedge_descriptor to_middle = CGAL::Euler::split_edge(h, m_tm); // a -> m, then h: m -> b
    const vertex_descriptor m = target(to_middle, m_tm);
    put(m_vpm, m, CGAL::midpoint(get(m_vpm, a), get(m_vpm, b)));
    m_visitor.after_split_edge(m, a, b, 0.5);
    CGAL::Euler::split_face(to_middle, next(h, m_tm), m_tm);
    CGAL::Euler::split_face(opposite(h, m_tm), next(opposite(to_middle, m_tm), m_tm), m_tm);
    for(halfedge_descriptor g : halfedges_around_target(m, m_tm))
    {
      put(m_labelled, g, false);
      put(m_labelled, opposite(g, m_tm), false);
    }
  }

  TriangleMesh& m_tm;
  Vertex_point_map m_vpm;
  LabelMap m_labels;
  Uv_map m_uv;
  Id_map m_uncut;
  Stamp_map m_stamp;
  Flag_map m_labelled;
  Vertex_flag_map m_is_source;
  std::size_t m_next_uncut_id = 0;
  std::size_t m_step = 0;
  std::size_t m_vertices_moved = 0;
  double m_link_path_length = 0.;
  std::vector<halfedge_descriptor> m_loops;
  std::size_t m_base = npos;
  Visitor m_visitor{*this};
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_WORKING_DISK_H
