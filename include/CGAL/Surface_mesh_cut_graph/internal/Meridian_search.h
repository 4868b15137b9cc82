// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MERIDIAN_SEARCH_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MERIDIAN_SEARCH_H

// The continuous choice of a meridian (section 2.1): along a handle, the level of f whose contour
// is shortest, found by a one-dimensional search over the level instead of among the sliced levels,
// so that two meshings of one surface pick nearly the same contour.
//
// The contours of one handle are found through a chain of vertices along which f increases
// strictly (steepest ascent from a crossing of a known contour, steepest descent the other way): the
// chain crosses every level of its range on exactly one edge. Inside the strips of one handle arc
// (cylinders between consecutive contours), a curve from one boundary of the strip to the other
// meets the contour that separates them an odd number of times and a contractible one an even
// number of times, so the component through the chain's crossing is the meridian of that level.

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Iso_contours.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// A contour found by `Meridian_level_search`.
template <class TriangleMesh>
struct Searched_contour
{
  Surface_curve<TriangleMesh> curve;
  double level = 0.;
  double length = std::numeric_limits<double>::infinity();
  bool found = false;
};

/// Finds short meridians of the handles of a scalar field f on a triangle mesh (see the file comment).
/// Cost: O(V + F) to build; each search O(k (c + log h)) for k evaluations (at most about 40), contours
/// of c faces and chains of h vertices.
template <class TriangleMesh, class VertexPointMap>
class Meridian_level_search
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type Vertex_index_map;

public:
  /// \pre `tm` is a triangle mesh with manifold vertices; `f` is finite at every vertex.
  template <class VertexScalarMap>
  Meridian_level_search(const TriangleMesh& tm, VertexScalarMap f, VertexPointMap vpm)
    : tm_(tm), vpm_(vpm), mesh_(tm), vim_(CGAL::get_initialized_vertex_index_map(tm))
  {
    const std::size_t nv = mesh_.number_of_vertices();
    values_.resize(nv);
    flat_of_.assign(num_vertices(tm), no_index);
    for(std::uint32_t v = 0; v < nv; ++v)
    {
      values_[v] = double(get(f, mesh_.vertex_handles[v]));
      flat_of_[get(vim_, mesh_.vertex_handles[v])] = v;
    }
    // Neighbours of each vertex (both directions of every slot), with a face that holds the edge.
    std::vector<std::uint32_t> count(nv + 1, 0);
    const std::uint32_t slots = std::uint32_t(3 * mesh_.number_of_faces());
    for(std::uint32_t s = 0; s < slots; ++s) { ++count[mesh_.slot_source(s) + 1]; ++count[mesh_.slot_target(s) + 1]; }
    for(std::size_t v = 0; v < nv; ++v) count[v + 1] += count[v];
    offsets_ = count;
    neighbors_.resize(count[nv]);
    for(std::uint32_t s = 0; s < slots; ++s)
    {
      const std::uint32_t a = mesh_.slot_source(s), b = mesh_.slot_target(s);
      neighbors_[count[a]++] = Neighbor{b, s / 3};
      neighbors_[count[b]++] = Neighbor{a, s / 3};
    }
    is_border_vertex_.assign(nv, false);
    visited_.assign(nv, false);
    for(std::uint32_t s : mesh_.border_slots)
    {
      is_border_vertex_[mesh_.slot_source(s)] = true;
      is_border_vertex_[mesh_.slot_target(s)] = true;
    }
  }

  /// The range of levels, within [`lower`, `upper`], over which the contour `contour` at `level`
  /// moves by an isotopy: from its vertices below, f decreases to the first critical or border
  /// vertex of the region swept (PL Morse theory: the level set changes its topology only there), and
  /// likewise upwards. A contour found by `shortest()` in that range is then isotopic to `contour`.
  /// Cost: O(r log r) for the r vertices swept.
  std::pair<double, double> regular_range(const Surface_curve<TriangleMesh>& contour, double level, double lower,
                                          double upper) const
  {
    std::vector<std::uint32_t> below, above;
    for(const Edge_point<TriangleMesh>& p : contour.points)
      for(vertex_descriptor v : {source(p.halfedge, tm_), target(p.halfedge, tm_)})
      {
        const std::uint32_t w = flat_of_[get(vim_, v)];
        (values_[w] < level ? below : above).push_back(w);
      }
    return std::make_pair((std::max)(lower, first_critical(below, lower, false)),
                          (std::min)(upper, first_critical(above, upper, true)));
  }

  /// The shortest contour, over the levels in [`lower`, `upper`], of the handle through the contour
  /// point `seed` (a point of the contour at some level in that range, on an edge whose ends lie on
  /// both sides of it). Only contours for which `accept(curve, is_closed)` holds compete.
  /// Golden-section search on the length, bracketed by the chain's range; the result is the contour
  /// half-way between the values of f at the vertices nearest to the shortest one evaluated, so that
  /// it passes no closer to a vertex than it must (`found` is false when none was accepted).
  template <class Accept>
  Searched_contour<TriangleMesh> shortest(halfedge_descriptor seed, double lower, double upper,
                                          const Accept& accept) const
  {
    Searched_contour<TriangleMesh> best;
    Chain chain;
    if(!make_chain(seed, lower, upper, chain)) return best;
    double a = (std::max)(lower, values_[chain.vertices.front()]);
    double b = (std::min)(upper, values_[chain.vertices.back()]);
    if(!(a < b)) return best;
    Contour_trace trace;
    auto evaluate = [&](double level) {
      Searched_contour<TriangleMesh> c = contour_at(chain, level, trace);
      if(c.found && accept(c.curve, c.curve.is_closed) && c.length < best.length) best = c;
      return c.found ? c.length : std::numeric_limits<double>::infinity();
    };
    const double ratio = 0.5 * (std::sqrt(5.) - 1.);
    double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
    double l1 = evaluate(x1), l2 = evaluate(x2);
    const double tolerance = 1e-6 * (b - a);
    for(int iteration = 0; iteration < 40 && b - a > tolerance; ++iteration)
    {
      if(l1 <= l2) { b = x2; x2 = x1; l2 = l1; x1 = b - ratio * (b - a); l1 = evaluate(x1); }
      else { a = x1; x1 = x2; l1 = l2; x2 = a + ratio * (b - a); l2 = evaluate(x2); }
    }
    if(!best.found) return best;
    // The length is smooth between the values of f at the vertices of the crossed edges and often
    // least at one of them, where the contour would pass next to a vertex: take the level half-way
    // between the nearest such values on either side, where it crosses the same edges.
    double below = -std::numeric_limits<double>::infinity(), above = std::numeric_limits<double>::infinity();
    for(const Edge_point<TriangleMesh>& p : best.curve.points)
      for(vertex_descriptor v : {source(p.halfedge, tm_), target(p.halfedge, tm_)})
      {
        const double value = values_[flat_of_[get(vim_, v)]];
        if(value < best.level) below = (std::max)(below, value);
        else above = (std::min)(above, value);
      }
    Searched_contour<TriangleMesh> centred = contour_at(chain, 0.5 * (below + above), trace);
    if(centred.found && accept(centred.curve, centred.curve.is_closed)) return centred;
    best.found = false;
    return best;
  }

private:
  struct Neighbor { std::uint32_t vertex, face; };

  // Symbolic perturbation: ties in f are broken by the flat index.
  bool is_higher(std::uint32_t a, std::uint32_t b) const
  {
    return values_[a] > values_[b] || (values_[a] == values_[b] && a > b);
  }

  // A vertex is regular when it is interior and the corners opposite it in its faces change side
  // (above / below it) exactly twice around it: its lower and upper links are both one arc.
  bool is_regular(std::uint32_t v) const
  {
    if(is_border_vertex_[v]) return false;
    std::size_t changes = 0;
    for(std::uint32_t k = offsets_[v]; k < offsets_[v + 1]; ++k)
    {
      // Each face appears twice among v's neighbours (once per edge at v): count it at the entry
      // whose neighbour is its corner after v.
      const std::uint32_t f = neighbors_[k].face;
      std::uint32_t c = 0;
      while(mesh_.corner_vertices[3 * f + c] != v) ++c;
      const std::uint32_t x = mesh_.corner_vertices[3 * f + (c + 1) % 3], y = mesh_.corner_vertices[3 * f + (c + 2) % 3];
      if(neighbors_[k].vertex != x) continue;
      if(is_higher(x, v) != is_higher(y, v)) ++changes;
    }
    return changes == 2;
  }

  // From `seeds`, visits the vertices beyond them (downwards, or upwards with `ascending`) in order
  // of f, and returns the value of the first one that is not regular, or `bound` if f passes it first.
  double first_critical(const std::vector<std::uint32_t>& seeds, double bound, bool ascending) const
  {
    auto later = [&](std::uint32_t a, std::uint32_t b) { return ascending ? is_higher(a, b) : is_higher(b, a); };
    std::vector<std::uint32_t> heap, visited;
    auto push = [&](std::uint32_t v) {
      if(visited_[v]) return;
      visited_[v] = true;
      visited.push_back(v);
      heap.push_back(v);
      std::push_heap(heap.begin(), heap.end(), later);
    };
    for(std::uint32_t v : seeds) push(v);
    double result = bound;
    while(!heap.empty())
    {
      std::pop_heap(heap.begin(), heap.end(), later);
      const std::uint32_t v = heap.back();
      heap.pop_back();
      if(ascending ? values_[v] >= bound : values_[v] <= bound) break;
      if(!is_regular(v)) { result = values_[v]; break; }
      for(std::uint32_t k = offsets_[v]; k < offsets_[v + 1]; ++k)
        if(later(neighbors_[k].vertex, v)) push(neighbors_[k].vertex);
    }
    for(std::uint32_t v : visited) visited_[v] = false;
    return result;
  }
  struct Chain { std::vector<std::uint32_t> vertices, faces; };

  // Steepest ascent from `from` while below `bound` (or steepest descent while above it), strictly
  // monotone; appends the vertices after `from` and, for each, a face holding the edge into it.
  void walk(std::uint32_t from, double bound, bool ascending, std::vector<std::uint32_t>& vertices,
            std::vector<std::uint32_t>& faces) const
  {
    std::uint32_t v = from;
    while(ascending ? values_[v] < bound : values_[v] > bound)
    {
      std::uint32_t best = no_index, face = no_index;
      double best_value = values_[v];
      for(std::uint32_t k = offsets_[v]; k < offsets_[v + 1]; ++k)
      {
        const Neighbor& n = neighbors_[k];
        if(ascending ? values_[n.vertex] > best_value : values_[n.vertex] < best_value)
        {
          best = n.vertex;
          face = n.face;
          best_value = values_[n.vertex];
        }
      }
      if(best == no_index) return; // a local extremum: the chain ends short of the bound
      vertices.push_back(best);
      faces.push_back(face);
      v = best;
    }
  }

  // The chain through the seed edge, from its lowest vertex to its highest: `vertices` with f
  // strictly increasing, `faces[k]` a face holding the edge (vertices[k], vertices[k + 1]).
  // False if the seed edge does not join two different values.
  bool make_chain(halfedge_descriptor seed, double lower, double upper, Chain& chain) const
  {
    std::uint32_t a = flat_of_[get(vim_, source(seed, tm_))], b = flat_of_[get(vim_, target(seed, tm_))];
    if(values_[a] == values_[b]) return false;
    if(values_[a] > values_[b]) std::swap(a, b);
    std::uint32_t seed_face = no_index;
    for(std::uint32_t k = offsets_[a]; k < offsets_[a + 1]; ++k)
      if(neighbors_[k].vertex == b) seed_face = neighbors_[k].face;
    if(seed_face == no_index) return false;
    std::vector<std::uint32_t> down_vertices, down_faces;
    walk(a, lower, false, down_vertices, down_faces);
    chain.vertices.assign(down_vertices.rbegin(), down_vertices.rend());
    chain.faces.assign(down_faces.rbegin(), down_faces.rend());
    chain.vertices.push_back(a);
    chain.vertices.push_back(b);
    chain.faces.push_back(seed_face);
    walk(b, upper, true, chain.vertices, chain.faces);
    return true;
  }

  // The contour component at `level` through the chain's crossing edge.
  Searched_contour<TriangleMesh> contour_at(const Chain& chain, double level, Contour_trace& trace) const
  {
    Searched_contour<TriangleMesh> result;
    // The chain rises strictly: the crossing is the edge from the last vertex below the level.
    std::size_t lo = 0, hi = chain.vertices.size() - 1;
    if(!(values_[chain.vertices[lo]] < level && values_[chain.vertices[hi]] >= level)) return result;
    while(hi - lo > 1)
    {
      const std::size_t mid = (lo + hi) / 2;
      (values_[chain.vertices[mid]] < level ? lo : hi) = mid;
    }
    auto is_above = [&](std::uint32_t v) { return values_[v] >= level; };
    trace_contour(mesh_, chain.faces[lo], is_above, [](std::uint32_t) {}, trace);
    std::array<double, 3> centroid;
    make_contour_curve(tm_, mesh_, values_, vpm_, level, trace, result.curve, result.length, centroid);
    result.level = level;
    result.found = true;
    return result;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  Flat_triangle_mesh<TriangleMesh> mesh_;
  std::vector<double> values_;
  std::vector<std::uint32_t> offsets_;
  std::vector<Neighbor> neighbors_;
  std::vector<bool> is_border_vertex_;
  mutable std::vector<bool> visited_; // all false between calls
  Vertex_index_map vim_;
  std::vector<std::uint32_t> flat_of_; // vertex index -> flat vertex
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MERIDIAN_SEARCH_H
