// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A canonical system of loops traced directly, one handle after the other, on a triangle mesh by
// indices: the surface is cut progressively, and each new pair of loops a_i, b_i is routed on the
// surface cut by the earlier ones, from one corner of the base point back to it, so that the
// loops meet only at the base point and their ends interleave there (the reduced system of Lazarus,
// Pocchiola, Vegter and Verroust 2001, without its cut-and-paste). a_i comes from the greedy system
// of Erickson and Whittlesey 2005 on the cut surface, b_i is the shortest path from between the ends
// of a_i to outside them; then one path c_j from the corner to each boundary h_j.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CANONICAL_LOOP_TRACER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CANONICAL_LOOP_TRACER_H

#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Shortest_paths.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Thrown when the loops cannot be routed apart around the base point (the mesh is too coarse there).
struct Canonical_routing_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// One curve of the system: a closed loop (a_i, b_i, h_j, the last vertex followed by the first)
/// or an open path c_j from the base point to a boundary.
struct Traced_curve
{
  enum Kind { loop_a, loop_b, path_c, boundary_h };
  Kind kind = loop_a;
  std::vector<std::size_t> vertices;
  bool is_closed() const { return kind != path_c; }
};

/// Traces the curves of a canonical schema on a triangle mesh by indices, around one interior base
/// point: the state is the set of vertices and edges the curves so far use, and the corner of the
/// base point (its counter-clockwise neighbours) where the next curves may leave and return.
class Canonical_loop_tracer
{
  struct Pair_hash
  {
    std::size_t operator()(const std::pair<std::size_t, std::size_t>& p) const
    {
      return std::hash<std::size_t>()(p.first) * 1000003u ^ std::hash<std::size_t>()(p.second);
    }
  };

public:
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();

  /// \pre `base` is an interior vertex; the triangles form a connected oriented surface.
  Canonical_loop_tracer(const std::vector<std::array<double, 3> >& points,
                        const std::vector<std::array<std::size_t, 3> >& triangles, std::size_t base)
    : points_(points), triangles_(triangles), base_(base)
  {
    const std::size_t n = points.size();
    for(std::size_t t = 0; t < triangles.size(); ++t)
      for(int c = 0; c < 3; ++c) triangle_of_.emplace(key(triangles[t][c], triangles[t][(c + 1) % 3]), t);
    neighbours_.assign(n, {});
    on_border_.assign(n, false);
    for(const auto& e : triangle_of_)
    {
      const std::size_t u = std::size_t(e.first / n), v = std::size_t(e.first % n);
      neighbours_[u].push_back(v);
      if(!triangle_of_.count(key(v, u))) on_border_[u] = on_border_[v] = true;
    }
    used_.assign(n, false);
    crowded_.assign(n, false);
    // The ring of the base point, counter-clockwise: the neighbour after w is the third corner of
    // the triangle of the edge base -> w.
    if(neighbours_[base].empty() || on_border_[base]) throw std::invalid_argument("canonical schema: the base point is not an interior vertex");
    std::size_t w = neighbours_[base].front();
    do
    {
      ring_.push_back(w);
      const auto& t = triangles_[triangle_of_.at(key(base, w))];
      const int c = int(std::find(t.begin(), t.end(), base) - t.begin());
      w = t[(c + 2) % 3];
    } while(w != ring_.front() && ring_.size() <= neighbours_[base].size());
    corner_ = ring_;
    on_ring_.assign(n, false);
    for(std::size_t r : ring_) on_ring_[r] = true;
  }

  /// Traces g pairs a_i, b_i, then one path c_j to each boundary h_j. Returns the curves in the
  /// order traced, a_i before b_i and c_j before h_j.
  /// \throws `Canonical_routing_error` when a loop cannot be routed.
  std::vector<Traced_curve> trace(std::size_t genus)
  {
    std::vector<Traced_curve> curves;
    std::vector<std::vector<std::size_t> > boundaries = boundary_cycles();
    const std::size_t steps = genus + boundaries.size();
    // Each step starts in its share of the corner, so that the later ones keep room.
    auto restrict_corner = [&](std::size_t step) {
      std::vector<std::size_t> whole = corner_;
      const std::size_t share = (std::max)((corner_.size() + steps - step - 1) / (steps - step), std::size_t(8));
      corner_.resize((std::min)(corner_.size(), share));
      return whole;
    };
    for(std::size_t i = 0; i < genus; ++i)
    {
      const std::vector<std::size_t> whole = restrict_corner(i);
      std::pair<Traced_curve, Traced_curve> pair = handle_pair();
      corner_ = whole;
      const std::vector<std::size_t>&a = pair.first.vertices, &b = pair.second.vertices;
      update_corner({a[1], a.back(), b[1], b.back()});
      curves.push_back(std::move(pair.first));
      curves.push_back(std::move(pair.second));
    }
    for(std::size_t j = 0; j < boundaries.size(); ++j)
    {
      const std::vector<std::size_t> whole = restrict_corner(genus + j);
      Traced_curve c{Traced_curve::path_c, path_to(boundaries[j])};
      corner_ = whole;
      mark(c);
      update_corner({c.vertices[1]});
      curves.push_back(std::move(c));
      curves.push_back({Traced_curve::boundary_h, std::move(boundaries[j])});
    }
    return curves;
  }

  /// The border cycles of the surface, each running with the surface on its left.
  std::vector<std::vector<std::size_t> > boundary_cycles() const
  {
    const std::size_t n = points_.size();
    std::unordered_map<std::size_t, std::size_t> next;
    for(const auto& e : triangle_of_)
    {
      const std::size_t u = std::size_t(e.first / n), v = std::size_t(e.first % n);
      if(!triangle_of_.count(key(v, u))) next[u] = v;
    }
    std::vector<bool> seen(n, false);
    std::vector<std::vector<std::size_t> > cycles;
    for(std::size_t start = 0; start < n; ++start)
    {
      if(seen[start] || !next.count(start)) continue;
      cycles.emplace_back();
      for(std::size_t v = start; !seen[v]; v = next.at(v))
      {
        seen[v] = true;
        cycles.back().push_back(v);
      }
    }
    return cycles;
  }

private:
  std::uint64_t key(std::size_t u, std::size_t v) const { return std::uint64_t(u) * points_.size() + v; }

  double distance(std::size_t u, std::size_t v) const
  {
    double s = 0.;
    for(int c = 0; c < 3; ++c) s += (points_[u][c] - points_[v][c]) * (points_[u][c] - points_[v][c]);
    return std::sqrt(s);
  }

  // Whether a loop may run through v: not on an earlier curve, the border or the base point.
  bool is_free(std::size_t v) const { return v != base_ && !used_[v] && !on_border_[v]; }

  void mark(const Traced_curve& curve)
  {
    const std::vector<std::size_t>& v = curve.vertices;
    for(std::size_t k = 0; k < v.size(); ++k)
    {
      used_[v[k]] = true;
      if(k + 1 < v.size() || curve.is_closed()) cut_.insert(std::minmax(v[k], v[(k + 1) % v.size()]));
    }
    used_[base_] = false;
    update_crowding();
  }

  // The vertices next to a curve, where a path is dearer: paths that keep off the curves leave
  // room between them for the later ones.
  void update_crowding()
  {
    crowded_.assign(points_.size(), false);
    for(std::size_t v = 0; v < points_.size(); ++v)
      if(used_[v] && v != base_)
        for(std::size_t w : neighbours_[v]) crowded_[w] = true;
  }

  void unmark(const Traced_curve& curve)
  {
    const std::vector<std::size_t>& v = curve.vertices;
    for(std::size_t k = 0; k < v.size(); ++k)
    {
      used_[v[k]] = false;
      cut_.erase(std::minmax(v[k], v[(k + 1) % v.size()]));
    }
    update_crowding();
  }

  // `loop` with its second half traced again away from its first (so that a loop b_i finds room
  // between them), if that keeps it non-separating: within a few edges of the second half (to keep
  // its course), off the vertices next to the first half.
  std::vector<std::size_t> with_second_half_apart(const std::vector<std::size_t>& loop)
  {
    const std::size_t middle = loop.size() / 2, end = loop[middle + 1];
    const Traced_curve first{Traced_curve::path_c, std::vector<std::size_t>(loop.begin(), loop.begin() + std::ptrdiff_t(middle) + 1)};
    std::vector<std::size_t> hops(points_.size(), npos), queue(loop.begin() + std::ptrdiff_t(middle) + 1, loop.end());
    for(std::size_t v : queue) hops[v] = 0;
    for(std::size_t q = 0; q < queue.size(); ++q)
      for(std::size_t w : neighbours_[queue[q]])
        if(hops[w] == npos && is_free(w) && hops[queue[q]] < tube_radius) { hops[w] = hops[queue[q]] + 1; queue.push_back(w); }
    std::vector<bool> next_to_first(points_.size(), false);
    for(std::size_t k = 1; k < first.vertices.size(); ++k)
      for(std::size_t w : neighbours_[first.vertices[k]]) next_to_first[w] = true;
    mark(first);
    std::vector<std::size_t> barred;
    for(std::size_t v = 0; v < points_.size(); ++v)
      if(is_free(v) && v != end && (hops[v] == npos || next_to_first[v])) { used_[v] = true; barred.push_back(v); }
    const std::size_t reached = search(corner_, [&](std::size_t v) { return v == end; });
    std::vector<std::size_t> result = loop;
    if(reached != npos)
    {
      std::vector<std::size_t> back = path_from_base(end);
      result.assign(loop.begin(), loop.begin() + std::ptrdiff_t(middle) + 1);
      result.insert(result.end(), back.rbegin(), back.rend() - 1);
    }
    for(std::size_t v : barred) used_[v] = false;
    unmark(first);
    return result == loop || separates(result) ? loop : result;
  }

  // Dijkstra from the free neighbours of the base point in `starts` through free vertices off the
  // ring of the base point (and into `is_target` vertices, where it stops); returns the target reached or npos, with the
  // distance, predecessor (npos at a start) and start of every reached vertex.
  template <class IsTarget>
  std::size_t search(const std::vector<std::size_t>& starts, const IsTarget& is_target)
  {
    const std::size_t n = points_.size();
    distance_.assign(n, std::numeric_limits<double>::infinity());
    predecessor_.assign(n, npos);
    branch_.assign(n, npos);
    std::vector<std::size_t> sources;
    for(std::size_t w : starts)
      if(is_free(w))
      {
        distance_[w] = distance(base_, w) * (crowded_[w] ? crowding_penalty : 1.);
        branch_[w] = w;
        sources.push_back(w);
      }
    auto expand = [&](std::size_t v, double d, const auto& relax) {
      for(std::size_t w : neighbours_[v])
        if((is_target(w) || (is_free(w) && !on_ring_[w])) && relax(w, d + distance(v, w) * (crowded_[w] ? crowding_penalty : 1.)))
        {
          predecessor_[w] = v;
          branch_[w] = branch_[v];
        }
    };
    return search_shortest_paths(sources, boost::make_iterator_property_map(distance_.begin(), boost::typed_identity_property_map<std::size_t>()),
                                 npos, expand, [&](std::size_t v) { return is_target(v); });
  }

  // The path from the base point to v along the predecessors of the last search.
  std::vector<std::size_t> path_from_base(std::size_t v) const
  {
    std::vector<std::size_t> path;
    for(; v != npos; v = predecessor_[v]) path.push_back(v);
    path.push_back(base_);
    std::reverse(path.begin(), path.end());
    return path;
  }

  // a_i: over the shortest-path tree T from the corner, a spanning tree of the faces across the
  // edges not cut, not in T and (first) not between two reached free vertices, then by decreasing
  // length of the loop they close; an edge left over closes a non-separating loop (the faces stay
  // connected off it). By increasing length: an edge whose ends lie in different branches of T
  // closes a simple loop through the base point; otherwise its loop is a stem to a simple cycle Z,
  // which two disjoint paths from the corner turn into a loop through the base point. a_i is the
  // first of those loops that a loop b_i can cross (`crossing_loop`), b_i with it.
  std::pair<Traced_curve, Traced_curve> handle_pair()
  {
    search(corner_, [](std::size_t) { return false; });
    const std::size_t n = points_.size();
    auto in_tree = [&](std::size_t u, std::size_t v) {
      return predecessor_[v] == u || predecessor_[u] == v || (u == base_ && branch_[v] == v) || (v == base_ && branch_[u] == u);
    };
    auto reached = [&](std::size_t v) { return v != base_ && branch_[v] != npos; };
    std::vector<std::tuple<double, std::size_t, std::size_t> > edges; // (-priority, u, v)
    for(const auto& e : triangle_of_)
    {
      const std::size_t u = std::size_t(e.first / n), v = std::size_t(e.first % n);
      if(u > v || !triangle_of_.count(key(v, u)) || cut_.count({u, v}) || in_tree(u, v)) continue;
      const bool candidate = reached(u) && reached(v);
      edges.emplace_back(candidate ? -(distance_[u] + distance_[v] + distance(u, v)) : -std::numeric_limits<double>::infinity(), u, v);
    }
    std::sort(edges.begin(), edges.end());
    Disjoint_sets faces(triangles_.size());
    std::vector<std::tuple<double, std::size_t, std::size_t> > left_over;
    for(const auto& e : edges)
      if(!faces.unite(triangle_of_.at(key(std::get<1>(e), std::get<2>(e))), triangle_of_.at(key(std::get<2>(e), std::get<1>(e)))) &&
         !std::isinf(std::get<0>(e)))
        left_over.push_back(e);
    std::reverse(left_over.begin(), left_over.end());
    // The candidate loops, from the tree of this search (the crossing searches replace it).
    std::vector<std::vector<std::size_t> > loops, cycles;
    for(const auto& e : left_over)
    {
      const std::size_t u = std::get<1>(e), v = std::get<2>(e);
      if(branch_[u] != branch_[v])
      {
        loops.push_back(path_from_base(u));
        const std::vector<std::size_t> back = path_from_base(v);
        loops.back().insert(loops.back().end(), back.rbegin(), back.rend() - 1); // without the base point again
      }
      else
        cycles.push_back(tree_cycle(u, v));
    }
    for(const std::vector<std::size_t>& cycle : cycles)
    {
      if(loops.size() >= maximum_candidates) break;
      std::vector<std::size_t> loop = loop_through_cycle(cycle);
      if(!loop.empty()) loops.push_back(std::move(loop));
    }
    // The first one that a loop b_i can cross at the base point alone.
    for(std::size_t k = 0; k < loops.size() && k < maximum_candidates; ++k)
    {
      std::vector<std::size_t> reversed(loops[k].rbegin(), loops[k].rend() - 1);
      reversed.insert(reversed.begin(), base_);
      std::vector<std::size_t> apart = with_second_half_apart(loops[k]);
      if(apart == loops[k]) apart = with_second_half_apart(reversed); // the other half kept
      Traced_curve a{Traced_curve::loop_a, apart == reversed ? loops[k] : apart};
      mark(a);
      Traced_curve b{Traced_curve::loop_b, crossing_loop(a.vertices)};
      if(!b.vertices.empty())
      {
        mark(b);
        return {std::move(a), std::move(b)};
      }
      unmark(a);
    }
    throw Canonical_routing_error(loops.empty() ? "canonical schema: no simple non-separating loop leaves the base point in its corner"
                                                : "canonical schema: no loop crosses a loop a_i at the base point alone");
  }

  // The cycle of T + (u, v): from the lowest common ancestor down to u, then from v back up.
  std::vector<std::size_t> tree_cycle(std::size_t u, std::size_t v) const
  {
    std::vector<std::size_t> up_u;
    for(std::size_t w = u; w != npos; w = predecessor_[w]) up_u.push_back(w);
    std::vector<std::size_t> up_v;
    std::size_t w = v;
    for(; std::find(up_u.begin(), up_u.end(), w) == up_u.end(); w = predecessor_[w]) up_v.push_back(w);
    std::vector<std::size_t> cycle(up_u.begin(), std::find(up_u.begin(), up_u.end(), w) + 1);
    std::reverse(cycle.begin(), cycle.end());
    cycle.insert(cycle.end(), up_v.begin(), up_v.end());
    return cycle;
  }

  // A non-separating loop through the base point from two vertex-disjoint paths P1, P2 from the
  // corner to the cycle Z (Menger): P1, one of the two arcs of Z between their ends, P2 back.
  // Empty if there is no such pair, or both loops separate the surface.
  std::vector<std::size_t> loop_through_cycle(const std::vector<std::size_t>& cycle) const
  {
    std::vector<std::vector<std::size_t> > paths = disjoint_paths_to(cycle);
    if(paths.size() < 2) return {};
    const std::size_t m = cycle.size();
    const std::size_t i1 = std::size_t(std::find(cycle.begin(), cycle.end(), paths[0].back()) - cycle.begin());
    const std::size_t i2 = std::size_t(std::find(cycle.begin(), cycle.end(), paths[1].back()) - cycle.begin());
    for(std::size_t direction : {std::size_t(1), m - 1})
    {
      std::vector<std::size_t> loop = paths[0];
      for(std::size_t k = (i1 + direction) % m; k != i2; k = (k + direction) % m) loop.push_back(cycle[k]);
      loop.insert(loop.end(), paths[1].rbegin(), paths[1].rend() - 1);
      if(!separates(loop)) return loop;
    }
    return {};
  }

  // Two paths from the base point through the corner and free vertices to vertices of `cycle`,
  // disjoint but for the base point (fewer if there are none): two augmenting paths of unit
  // vertex capacities, each vertex v split into 2v (in) and 2v + 1 (out).
  std::vector<std::vector<std::size_t> > disjoint_paths_to(const std::vector<std::size_t>& cycle) const
  {
    const std::size_t n = points_.size(), source = 2 * n, sink = 2 * n + 1;
    std::vector<bool> on_cycle(n, false), in_corner(n, false);
    for(std::size_t v : cycle) on_cycle[v] = true;
    for(std::size_t w : corner_) in_corner[w] = is_free(w);
    std::unordered_set<std::uint64_t> flow; // arcs x -> y carrying one unit, key x * (2n + 2) + y
    const std::uint64_t nodes = 2 * n + 2;
    auto has_flow = [&](std::size_t x, std::size_t y) { return flow.count(std::uint64_t(x) * nodes + y) > 0; };
    // The residual arcs out of node x.
    auto residual = [&](std::size_t x, std::vector<std::size_t>& out) {
      out.clear();
      if(x == source)
      {
        for(std::size_t w : corner_) if(in_corner[w] && !has_flow(source, 2 * w)) out.push_back(2 * w);
        return;
      }
      const std::size_t v = x / 2;
      if(x % 2 == 0) // in(v): through v, or to the sink from the cycle; back along the arc it was entered by
      {
        if(on_cycle[v]) { if(!has_flow(x, sink)) out.push_back(sink); }
        else if(!has_flow(x, x + 1)) out.push_back(x + 1);
        if(in_corner[v] && has_flow(source, x)) out.push_back(source);
        for(std::size_t u : neighbours_[v]) if(has_flow(2 * u + 1, x)) out.push_back(2 * u + 1);
        return;
      }
      for(std::size_t w : neighbours_[v]) // out(v)
        if((on_cycle[w] || (is_free(w) && !on_ring_[w])) && !has_flow(x, 2 * w)) out.push_back(2 * w);
      if(has_flow(x - 1, x)) out.push_back(x - 1);
    };
    auto augment = [&]() {
      std::vector<std::size_t> from(nodes, npos), queue{source}, out;
      from[source] = source;
      for(std::size_t q = 0; q < queue.size() && from[sink] == npos; ++q)
      {
        residual(queue[q], out);
        for(std::size_t y : out) if(from[y] == npos) { from[y] = queue[q]; queue.push_back(y); }
      }
      if(from[sink] == npos) return false;
      for(std::size_t y = sink; y != source; y = from[y])
      {
        const std::size_t x = from[y];
        if(has_flow(y, x)) flow.erase(std::uint64_t(y) * nodes + x); // cancels a unit
        else flow.insert(std::uint64_t(x) * nodes + y);
      }
      return true;
    };
    std::vector<std::vector<std::size_t> > paths;
    if(!augment() || !augment()) return paths;
    for(std::size_t w : corner_)
    {
      if(!in_corner[w] || !has_flow(source, 2 * w)) continue;
      std::vector<std::size_t> path{base_, w};
      while(!on_cycle[path.back()])
        for(std::size_t u : neighbours_[path.back()])
          if(has_flow(2 * path.back() + 1, 2 * u)) { path.push_back(u); break; }
      paths.push_back(path);
    }
    return paths;
  }

  // Whether the faces fall apart across the cut edges and those of the closed `loop`.
  bool separates(const std::vector<std::size_t>& loop) const
  {
    std::unordered_set<std::pair<std::size_t, std::size_t>, Pair_hash> blocked = cut_;
    for(std::size_t k = 0; k < loop.size(); ++k) blocked.insert(std::minmax(loop[k], loop[(k + 1) % loop.size()]));
    std::vector<bool> seen(triangles_.size(), false);
    std::vector<std::size_t> stack{0};
    seen[0] = true;
    std::size_t count = 1;
    while(!stack.empty())
    {
      const std::size_t t = stack.back();
      stack.pop_back();
      for(int c = 0; c < 3; ++c)
      {
        const std::size_t u = triangles_[t][c], v = triangles_[t][(c + 1) % 3];
        const auto twin = triangle_of_.find(key(v, u));
        if(twin == triangle_of_.end() || blocked.count(std::minmax(u, v)) || seen[twin->second]) continue;
        seen[twin->second] = true;
        ++count;
        stack.push_back(twin->second);
      }
    }
    return count < triangles_.size();
  }

  // Where w lies in the corner (npos if not there).
  std::size_t corner_position(std::size_t w) const
  {
    const auto it = std::find(corner_.begin(), corner_.end(), w);
    return it == corner_.end() ? npos : std::size_t(it - corner_.begin());
  }

  // b_i: the shortest path from a neighbour of the base point between the two ends of `a` in the
  // corner to one outside them (the two sides of a_i), back to the base point; empty if none.
  std::vector<std::size_t> crossing_loop(const std::vector<std::size_t>& a)
  {
    std::size_t first = corner_position(a[1]), last = corner_position(a.back());
    if(first > last) std::swap(first, last);
    std::vector<std::size_t> between(corner_.begin() + std::ptrdiff_t(first) + 1, corner_.begin() + std::ptrdiff_t(last));
    std::vector<bool> is_outside(points_.size(), false);
    for(std::size_t k = 0; k < corner_.size(); ++k)
      if((k < first || k > last) && is_free(corner_[k])) is_outside[corner_[k]] = true;
    const std::size_t reached = search(between, [&](std::size_t v) { return is_outside[v]; });
    return reached == npos ? std::vector<std::size_t>() : path_from_base(reached);
  }

  // c_j: the shortest path from the corner to the boundary `h`.
  std::vector<std::size_t> path_to(const std::vector<std::size_t>& h)
  {
    std::vector<bool> on_h(points_.size(), false);
    for(std::size_t v : h) on_h[v] = true;
    const std::size_t reached = search(corner_, [&](std::size_t v) { return on_h[v]; });
    if(reached == npos) throw Canonical_routing_error("canonical schema: no path from the base point reaches a boundary");
    return path_from_base(reached);
  }

  // The corner for the next curves: after the first curves, the widest gap of the ring between
  // their ends; later, the wider of the gaps before and after the new ends (each lies between the
  // new curves and the earlier ones in the boundary word, so the word stays canonical).
  void update_corner(const std::vector<std::size_t>& ends)
  {
    std::vector<std::size_t> at;
    for(std::size_t w : ends) at.push_back(corner_position(w));
    std::sort(at.begin(), at.end());
    std::vector<std::size_t> next;
    if(is_first_)
    {
      for(std::size_t k = 0; k < at.size(); ++k)
      {
        std::vector<std::size_t> gap;
        for(std::size_t p = (at[k] + 1) % corner_.size(); p != at[(k + 1) % at.size()]; p = (p + 1) % corner_.size())
          gap.push_back(corner_[p]);
        if(gap.size() > next.size() || k == 0) next = gap;
      }
    }
    else
    {
      std::vector<std::size_t> before(corner_.begin(), corner_.begin() + std::ptrdiff_t(at.front()));
      std::vector<std::size_t> after(corner_.begin() + std::ptrdiff_t(at.back()) + 1, corner_.end());
      next = before.size() > after.size() ? before : after;
    }
    corner_ = next;
    is_first_ = false;
  }


  const std::vector<std::array<double, 3> >& points_;
  const std::vector<std::array<std::size_t, 3> >& triangles_;
  std::size_t base_;
  std::unordered_map<std::uint64_t, std::size_t> triangle_of_; // directed edge -> its triangle
  std::vector<std::vector<std::size_t> > neighbours_;
  std::vector<bool> on_border_, used_, crowded_;
  std::vector<bool> on_ring_; // the neighbours of the base point: curves leave or reach it there, never pass
  std::vector<std::size_t> ring_, corner_; // counter-clockwise neighbours of the base point
  bool is_first_ = true;
  static constexpr std::size_t maximum_candidates = 8; // loops a_i tried per handle
  static constexpr std::size_t tube_radius = 8;        // edges from the second half of a loop a_i where it is traced again
  static constexpr double crowding_penalty = 4.;       // the length factor of an edge into a crowded vertex
  std::unordered_set<std::pair<std::size_t, std::size_t>, Pair_hash> cut_; // edges of the curves
  std::vector<double> distance_;
  std::vector<std::size_t> predecessor_, branch_;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CANONICAL_LOOP_TRACER_H
