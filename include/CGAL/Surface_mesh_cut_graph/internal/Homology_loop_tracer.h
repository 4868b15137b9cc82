// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The loops of a homology basis traced on the genus-0 surface M* of a Handle_cutter: the surface
// refined along the meridians (M* with the two sides of every cut welded back together), each
// meridian as the border cycle of its first side, each dual loop as a shortest edge path of M*
// from one side of its meridian to the other, and the input boundaries. Everything is by index.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_HOMOLOGY_LOOP_TRACER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_HOMOLOGY_LOOP_TRACER_H

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Curve_straightening.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Shortest_paths.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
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

/// Traces homology loops on the cut surface M* of `Cutter` (a `Handle_cutter`). M* is read once
/// into index arrays (O(n log n)); the refined surface R is M* with the vertices of the two sides of
/// every cut that lie at the same point welded into one. Loops are cycles of vertex indices of R.
template <class TriangleMesh, class Cutter>
class Homology_loop_tracer
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;

  struct Border_halfedge
  {
    std::size_t source, target, next;
    Boundary_label label;
  };

public:
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();
  /// A curve on M*, through its faces.
  typedef std::vector<Edge_point<TriangleMesh> > Curve;

  /// Reads `cutter.mesh()` and welds the sides of its cuts.
  /// \throws `std::runtime_error` if the welded surface does not have the Euler characteristic of the input.
  explicit Homology_loop_tracer(const Cutter& cutter) : cutter_(cutter)
  {
    read_mesh();
    weld();
  }

  /// The refined surface R: points, locations on the input, triangles (oriented like the input).
  const std::vector<std::array<double, 3> >& points() const { return points_; }
  const std::vector<Input_location>& locations() const { return locations_; }
  const std::vector<std::array<std::size_t, 3> >& triangles() const { return triangles_; }

  /// The meridians of the cuts `cuts` (indices of their labels gamma_i) as cycles of R. Each is its
  /// side gamma_i^+ welded back onto the surface: a cycle for a closed meridian; an open meridian,
  /// an arc between two points of the boundary of the surface it cut, is closed by a shortest path
  /// along that boundary, that is along the input boundaries and the other cuts of R (not in
  /// `cuts`), avoiding the other meridians and their closing paths. Cost O(k n log n) for k open
  /// meridians. \throws `std::runtime_error` when a side is not one simple curve, or an open
  /// meridian cannot be closed so.
  std::vector<std::vector<std::size_t> > meridian_loops(const std::vector<std::size_t>& cuts) const
  {
    std::vector<std::vector<std::size_t> > loops;
    std::vector<bool> avoid(points_.size(), false);
    for(std::size_t cut : cuts)
    {
      loops.push_back(side_curve(cut));
      for(std::size_t v : loops.back()) avoid[v] = true;
    }
    // The edges of R along which open meridians are closed: input boundaries and the other cuts.
    std::vector<std::vector<std::size_t> > along(points_.size());
    for(const Border_halfedge& b : border_)
      if(b.label.kind == Boundary_label::input_boundary ||
         (b.label.kind == Boundary_label::meridian && std::find(cuts.begin(), cuts.end(), b.label.index) == cuts.end()))
      {
        along[welded_[b.source]].push_back(welded_[b.target]);
        along[welded_[b.target]].push_back(welded_[b.source]);
      }
    for(std::size_t i = 0; i < cuts.size(); ++i)
    {
      std::vector<std::size_t>& loop = loops[i];
      const std::size_t start = loop.front(), end = loop.back();
      if(is_closed_side(cuts[i])) continue;
      std::vector<double> distance(points_.size(), std::numeric_limits<double>::infinity());
      std::vector<std::size_t> predecessor(points_.size(), npos);
      distance[end] = 0;
      auto expand = [&](std::size_t v, double d, const auto& relax) {
        for(std::size_t w : along[v])
          if((w == start || !avoid[w]) && relax(w, d + welded_distance(v, w))) predecessor[w] = v;
      };
      const std::size_t reached = search_shortest_paths(std::vector<std::size_t>{end},
        boost::make_iterator_property_map(distance.begin(), boost::typed_identity_property_map<std::size_t>()),
        npos, expand, [&](std::size_t v) { return v == start; });
      if(reached == npos)
        throw std::runtime_error("homology basis: meridian " + std::to_string(cuts[i] + 1) +
                                 " is an open contour that cannot be closed along the boundary without meeting another meridian");
      std::vector<std::size_t> closing;
      for(std::size_t v = predecessor[start]; v != end; v = predecessor[v]) closing.push_back(v);
      std::reverse(closing.begin(), closing.end());
      for(std::size_t v : closing) { avoid[v] = true; loop.push_back(v); }
    }
    return loops;
  }

  /// The dual loop of cut `cut`: the shortest edge path of M* from a vertex inside its side
  /// gamma_i^+ to the vertex of gamma_i^- at the same point, through vertices that are not `used`,
  /// closed across the meridian: inside M* where it can, else along input boundaries off the
  /// meridians (`on_meridian`, by vertex of M*, see `mark`), else through any vertex of the input
  /// boundaries along interior edges; as a cycle of R that crosses the meridian from gamma_i^+ to
  /// gamma_i^-. Its interior vertices are marked in `used`; `curve` gets the path on M* (from its
  /// end on gamma_i^- to its start on gamma_i^+), for `straighten`. Tried from `tries` start
  /// vertices spread along the side and from the two ends of the shortest path between the sides.
  /// Cost: O(tries n log n). \throws `std::runtime_error` when no such path exists.
  std::vector<std::size_t> dual_loop(std::size_t cut, const std::vector<bool>& on_meridian, std::vector<bool>& used,
                                     std::size_t tries, Curve& curve) const
  {
    // Vertices inside each side (both border halfedges at them on that side), by weld class.
    std::map<std::size_t, std::size_t> plus, minus;
    for(const Border_halfedge& b : border_)
      for(bool reversed : {false, true})
        if(is_side(b.label, cut, reversed) && is_side(border_[b.next].label, cut, reversed))
          (reversed ? minus : plus)[welded_[b.target]] = b.target;
    std::vector<std::pair<std::size_t, std::size_t> > ends; // (start on gamma+, end on gamma-)
    for(const auto& p : plus)
    {
      auto m = minus.find(p.first);
      if(m != minus.end()) ends.push_back({p.second, m->second});
    }
    if(ends.empty())
      throw std::runtime_error("homology basis: meridian " + std::to_string(cut + 1) + " has no vertex inside its sides");
    // Inside M* if it can; else along the input boundaries too where no meridian runs; else through
    // the vertices of meridians closed along the boundary, but never along a boundary edge
    // (touching such a meridian from inside does not cross it).
    std::vector<std::size_t> best =
      shortest_crossing(ends, [&](std::size_t w, std::size_t) { return !on_border_[w] && !used[w]; }, tries);
    if(best.empty())
      best = shortest_crossing(ends, [&](std::size_t w, std::size_t) { return !on_cut_side_[w] && !used[w] && !on_meridian[w]; }, tries);
    if(best.empty())
      best = shortest_crossing(ends, [&](std::size_t w, std::size_t e) { return !on_cut_side_[w] && !used[w] && !along_border_[e]; }, tries);
    if(best.empty())
      throw std::runtime_error("homology basis: no path across meridian " + std::to_string(cut + 1) +
                               " avoids the other loops (the mesh is too coarse around it)");
    // `best` runs from gamma- back to gamma+; its last vertex is welded to its first.
    std::vector<std::size_t> loop;
    for(std::size_t k = 0; k + 1 < best.size(); ++k)
    {
      loop.push_back(welded_[best[k]]);
      if(k > 0) used[best[k]] = true;
    }
    const TriangleMesh& mesh = cutter_.mesh();
    curve.clear();
    for(std::size_t k = 0; k + 1 < best.size(); ++k)
      curve.push_back({halfedge(by_index_[best[k]], by_index_[best[k + 1]], mesh).first, 0.});
    curve.push_back({curve.back().halfedge, 1.});
    return loop;
  }

  /// Straightens `curve` (a dual loop's path from `dual_loop`) on M* with its ends kept
  /// (`straighten_curve`, the geodesic of the strip of faces it crosses, then flips over interior
  /// vertices), unless it touches the border of M* between its ends; `occupied` are the faces of
  /// M* along the other curves (`faces_along`): the straightened curve is kept only if it runs
  /// through none of them. Returns whether `curve` was replaced. Cost O(m) per round for m points.
  bool straighten(Curve& curve, const std::set<face_descriptor>& occupied) const
  {
    const TriangleMesh& mesh = cutter_.mesh();
    for(std::size_t k = 1; k + 1 < curve.size(); ++k)
      if(on_border_[index_of(source(curve[k].halfedge, mesh))]) return false;
    Surface_curve<TriangleMesh> candidate;
    candidate.points = curve;
    if(!straighten_curve(mesh, get(CGAL::vertex_point, mesh), candidate)) return false;
    for(face_descriptor f : faces_along(candidate.points))
      if(occupied.count(f)) return false;
    curve = std::move(candidate.points);
    return true;
  }

  /// The faces of M* that `curve` runs through (both faces of an edge it runs along).
  std::set<face_descriptor> faces_along(const Curve& curve) const
  {
    const TriangleMesh& mesh = cutter_.mesh();
    auto around = [&](const Edge_point<TriangleMesh>& p) {
      std::set<face_descriptor> result;
      if(p.t <= 0. || p.t >= 1.)
      {
        const vertex_descriptor v = p.t <= 0. ? source(p.halfedge, mesh) : target(p.halfedge, mesh);
        for(halfedge_descriptor h : CGAL::halfedges_around_target(halfedge(v, mesh), mesh))
          if(!is_border(h, mesh)) result.insert(face(h, mesh));
      }
      else
        for(halfedge_descriptor h : {p.halfedge, opposite(p.halfedge, mesh)})
          if(!is_border(h, mesh)) result.insert(face(h, mesh));
      return result;
    };
    std::set<face_descriptor> faces;
    for(std::size_t k = 0; k + 1 < curve.size(); ++k)
    {
      const std::set<face_descriptor> here = around(curve[k]), next = around(curve[k + 1]);
      std::set_intersection(here.begin(), here.end(), next.begin(), next.end(), std::inserter(faces, faces.end()));
    }
    return faces;
  }

  /// `curve` (from `dual_loop`, possibly straightened) as a cycle on R: per point the two vertices
  /// of R of its edge and the parameter along it; the last point (welded to the first) left out.
  std::vector<std::pair<std::array<std::size_t, 2>, double> > points_on_refined_surface(const Curve& curve) const
  {
    const TriangleMesh& mesh = cutter_.mesh();
    std::vector<std::pair<std::array<std::size_t, 2>, double> > points;
    for(std::size_t k = 0; k + 1 < curve.size(); ++k)
    {
      const Edge_point<TriangleMesh>& p = curve[k];
      points.push_back({{{welded_[index_of(source(p.halfedge, mesh))], welded_[index_of(target(p.halfedge, mesh))]}}, p.t});
    }
    return points;
  }

  /// The input boundaries as cycles of R (border cycles of R, running like the border halfedges
  /// of M*), by increasing index j of their labels alpha_j.
  std::vector<std::vector<std::size_t> > boundary_loops() const
  {
    std::map<std::size_t, std::pair<std::size_t, std::size_t> > next; // R vertex -> (next R vertex, alpha index)
    for(const Border_halfedge& b : border_)
      if(b.label.kind == Boundary_label::input_boundary)
        next[welded_[b.source]] = {welded_[b.target], b.label.index};
    std::vector<std::pair<std::size_t, std::vector<std::size_t> > > loops;
    std::set<std::size_t> seen;
    for(const auto& start : next)
    {
      if(seen.count(start.first)) continue;
      std::vector<std::size_t> loop;
      std::size_t v = start.first;
      while(seen.insert(v).second)
      {
        loop.push_back(v);
        auto it = next.find(v);
        if(it == next.end()) throw std::runtime_error("homology basis: an input boundary is not closed on M*");
        v = it->second.first;
      }
      if(v != start.first) throw std::runtime_error("homology basis: an input boundary is not a simple cycle on M*");
      loops.push_back({start.second.second, loop});
    }
    std::stable_sort(loops.begin(), loops.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::vector<std::size_t> > result;
    for(auto& l : loops) result.push_back(std::move(l.second));
    return result;
  }

  /// Marks in `marks` (by vertex of M*) the vertices of M* on `loop` (a cycle of R).
  void mark(const std::vector<std::size_t>& loop, std::vector<bool>& marks) const
  {
    std::vector<bool> on_loop(points_.size(), false);
    for(std::size_t v : loop) on_loop[v] = true;
    for(std::size_t v = 0; v < welded_.size(); ++v)
      if(on_loop[welded_[v]]) marks[v] = true;
  }

  /// The number of vertices of M*, the size of `used` in `dual_loop`.
  std::size_t number_of_cut_surface_vertices() const { return m_points_.size(); }

private:
  // The side gamma_i^+ of cut `cut` as a path of R (from its start to its end), or as a cycle.
  std::vector<std::size_t> side_curve(std::size_t cut) const
  {
    const std::string name = "homology basis: meridian " + std::to_string(cut + 1);
    std::map<std::size_t, std::size_t> next, previous;
    for(const Border_halfedge& b : border_)
      if(is_side(b.label, cut, false))
      {
        next[welded_[b.source]] = welded_[b.target];
        previous[welded_[b.target]] = welded_[b.source];
      }
    if(next.empty()) throw std::runtime_error(name + " has no side on M*");
    std::size_t start = next.begin()->first;
    for(const auto& x : next)
      if(!previous.count(x.first)) start = x.first;
    std::vector<std::size_t> curve{start};
    for(auto it = next.find(start); it != next.end() && it->second != start && curve.size() <= next.size(); it = next.find(it->second))
      curve.push_back(it->second);
    const bool closed = next.count(curve.back()) && next.at(curve.back()) == start;
    if(curve.size() != next.size() + (closed ? 0 : 1)) throw std::runtime_error(name + " is not one simple curve");
    return curve;
  }

  // Whether the side gamma_i^+ of cut `cut` is a cycle of R.
  bool is_closed_side(std::size_t cut) const
  {
    std::set<std::size_t> sources, targets;
    for(const Border_halfedge& b : border_)
      if(is_side(b.label, cut, false)) { sources.insert(welded_[b.source]); targets.insert(welded_[b.target]); }
    return sources == targets;
  }

  static bool is_side(const Boundary_label& label, std::size_t cut, bool reversed)
  {
    return label.kind == Boundary_label::meridian && label.index == cut && label.is_reversed == reversed;
  }

  void read_mesh()
  {
    const TriangleMesh& mesh = cutter_.mesh();
    auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), mesh);
    auto vpm = get(CGAL::vertex_point, mesh);
    std::size_t n = 0;
    for(vertex_descriptor v : vertices(mesh))
    {
      put(index, v, n++);
      by_index_.push_back(v);
      index_of_.emplace(v, n - 1);
      const auto p = get(vpm, v);
      m_points_.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
      m_locations_.push_back(cutter_.input_location(v));
    }
    offset_.assign(n + 1, 0);
    for(vertex_descriptor v : vertices(mesh))
    {
      const std::size_t i = get(index, v);
      if(halfedge(v, mesh) != GT::null_halfedge())
        for(halfedge_descriptor h : CGAL::halfedges_around_target(halfedge(v, mesh), mesh))
        {
          neighbour_.push_back(get(index, source(h, mesh)));
          along_border_.push_back(is_border_edge(h, mesh));
        }
      offset_[i + 1] = neighbour_.size();
    }
    for(auto f : faces(mesh))
    {
      const halfedge_descriptor h = halfedge(f, mesh);
      mesh_triangles_.push_back({{get(index, source(h, mesh)), get(index, target(h, mesh)),
                                  get(index, target(next(h, mesh), mesh))}});
    }
    std::map<halfedge_descriptor, std::size_t> border_index;
    for(halfedge_descriptor h : halfedges(mesh))
      if(is_border(h, mesh))
      {
        border_index.emplace(h, border_.size());
        border_.push_back({get(index, source(h, mesh)), get(index, target(h, mesh)), npos, cutter_.label(h)});
      }
    for(const auto& b : border_index) border_[b.second].next = border_index.at(next(b.first, mesh));
    on_cut_side_.assign(n, false);
    on_border_.assign(n, false);
    for(const Border_halfedge& b : border_)
    {
      on_border_[b.source] = on_border_[b.target] = true;
      if(b.label.kind == Boundary_label::meridian) on_cut_side_[b.source] = on_cut_side_[b.target] = true;
    }
  }

  // Welds, for every cut, each vertex of its side gamma+ to the vertex of gamma- at the same point.
  void weld()
  {
    const std::size_t n = m_points_.size();
    Disjoint_sets sets(n);
    std::map<std::pair<std::size_t, std::array<double, 3> >, std::size_t> minus_side;
    for(const Border_halfedge& b : border_)
      if(b.label.kind == Boundary_label::meridian && b.label.is_reversed)
        for(std::size_t v : {b.source, b.target}) minus_side.emplace(std::make_pair(b.label.index, m_points_[v]), v);
    for(const Border_halfedge& b : border_)
      if(b.label.kind == Boundary_label::meridian && !b.label.is_reversed)
        for(std::size_t v : {b.source, b.target})
        {
          auto it = minus_side.find(std::make_pair(b.label.index, m_points_[v]));
          if(it != minus_side.end()) sets.unite(it->second, v);
        }
    welded_.assign(n, npos);
    for(std::size_t v = 0; v < n; ++v)
    {
      const std::size_t root = sets.find(v);
      if(welded_[root] == npos)
      {
        welded_[root] = points_.size();
        points_.push_back(m_points_[root]);
        locations_.push_back(m_locations_[root]);
      }
      welded_[v] = welded_[root];
    }
    std::set<std::pair<std::size_t, std::size_t> > edges;
    for(const auto& t : mesh_triangles_)
    {
      triangles_.push_back({{welded_[t[0]], welded_[t[1]], welded_[t[2]]}});
      for(int c = 0; c < 3; ++c)
        edges.insert(std::minmax(triangles_.back()[c], triangles_.back()[(c + 1) % 3]));
    }
    const long euler = long(points_.size()) - long(edges.size()) + long(triangles_.size());
    if(euler != cutter_.input_topology().euler_characteristic)
      throw std::runtime_error("homology basis: the cut surface welded along its cuts has Euler characteristic " +
                               std::to_string(euler) + ", not the input's " +
                               std::to_string(cutter_.input_topology().euler_characteristic));
  }

  // The shortest path from a start to its end among `ends` through `passable` vertices, from the
  // end back to the start (empty if there is none): tried from `tries` starts spread along the
  // side and from both ends of the shortest path between any start and any end.
  template <class Passable>
  std::vector<std::size_t> shortest_crossing(const std::vector<std::pair<std::size_t, std::size_t> >& ends,
                                             const Passable& passable, std::size_t tries) const
  {
    std::vector<bool> is_end(m_points_.size(), false);
    std::vector<std::size_t> starts;
    for(const auto& e : ends) { is_end[e.second] = true; starts.push_back(e.first); }
    std::set<std::size_t> tried;
    std::vector<std::size_t> predecessor;
    const std::size_t reached = shortest_path(starts, [&](std::size_t v) { return is_end[v]; }, passable, predecessor);
    if(reached == npos) return {};
    tried.insert(path_start(predecessor, reached));
    for(const auto& e : ends)
      if(e.second == reached) tried.insert(e.first);
    for(std::size_t t = 0; t < tries; ++t) tried.insert(ends[(t * ends.size()) / tries].first);

    std::vector<std::size_t> best;
    double best_length = std::numeric_limits<double>::infinity();
    for(const auto& e : ends)
    {
      if(!tried.count(e.first)) continue;
      const std::size_t end = e.second;
      if(shortest_path({e.first}, [&](std::size_t v) { return v == end; }, passable, predecessor) == npos) continue;
      std::vector<std::size_t> path;
      for(std::size_t v = end; v != npos; v = predecessor[v]) path.push_back(v);
      const double length = path_length(path);
      if(length < best_length) { best_length = length; best = path; }
    }
    return best;
  }

  // Dijkstra over the edges of M* from `starts` to the first vertex for which `is_target` holds,
  // entering only targets and vertices w that are `passable(w, e)` along the edge of neighbour
  // entry e (starts are left, never entered); returns the
  // target (npos if none is reached), with the predecessor of every reached vertex.
  template <class IsTarget, class Passable>
  std::size_t shortest_path(const std::vector<std::size_t>& starts, const IsTarget& is_target, const Passable& passable,
                            std::vector<std::size_t>& predecessor) const
  {
    const std::size_t n = m_points_.size();
    std::vector<double> distance(n, std::numeric_limits<double>::infinity());
    predecessor.assign(n, npos);
    for(std::size_t s : starts) distance[s] = 0;
    auto expand = [&](std::size_t v, double d, const auto& relax) {
      if(is_target(v)) return;
      for(std::size_t e = offset_[v]; e < offset_[v + 1]; ++e)
      {
        const std::size_t w = neighbour_[e];
        if((is_target(w) || passable(w, e)) && relax(w, d + distance_between(v, w))) predecessor[w] = v;
      }
    };
    return search_shortest_paths(starts, boost::make_iterator_property_map(distance.begin(), boost::typed_identity_property_map<std::size_t>()),
                                 npos, expand, [&](std::size_t v) { return is_target(v); });
  }

  std::size_t path_start(const std::vector<std::size_t>& predecessor, std::size_t v) const
  {
    while(predecessor[v] != npos) v = predecessor[v];
    return v;
  }

  std::size_t index_of(vertex_descriptor v) const { return index_of_.at(v); }

  double distance_between(std::size_t v, std::size_t w) const
  {
    double s = 0;
    for(int c = 0; c < 3; ++c) s += (m_points_[v][c] - m_points_[w][c]) * (m_points_[v][c] - m_points_[w][c]);
    return std::sqrt(s);
  }

  double welded_distance(std::size_t v, std::size_t w) const
  {
    double s = 0;
    for(int c = 0; c < 3; ++c) s += (points_[v][c] - points_[w][c]) * (points_[v][c] - points_[w][c]);
    return std::sqrt(s);
  }

  double path_length(const std::vector<std::size_t>& path) const
  {
    double length = 0;
    for(std::size_t k = 0; k + 1 < path.size(); ++k) length += distance_between(path[k], path[k + 1]);
    return length;
  }

  const Cutter& cutter_;
  // M* by index.
  std::vector<vertex_descriptor> by_index_;
  std::map<vertex_descriptor, std::size_t> index_of_;
  std::vector<std::array<double, 3> > m_points_;
  std::vector<Input_location> m_locations_;
  std::vector<std::size_t> offset_, neighbour_;
  std::vector<bool> along_border_; // of each neighbour: the edge to it is a border edge
  std::vector<bool> on_border_, on_cut_side_; // on a border halfedge, on one of a side of a cut
  std::vector<std::array<std::size_t, 3> > mesh_triangles_;
  std::vector<Border_halfedge> border_;
  // R, and the vertex of R of every vertex of M*.
  std::vector<std::size_t> welded_;
  std::vector<std::array<double, 3> > points_;
  std::vector<Input_location> locations_;
  std::vector<std::array<std::size_t, 3> > triangles_;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_HOMOLOGY_LOOP_TRACER_H
