// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

/// \file compute_homology_basis.h
/// A homology basis a_1, b_1, ..., a_g, b_g of a mesh, with its boundary loops h_1, ..., h_b, as
/// closed curves on the surface: the meridians of the handle cuts (section 2.1 of Patanè,
/// Spagnuolo, Falcidieno) and, for each, a shortest dual loop across it on the genus-0 surface M*.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_HOMOLOGY_BASIS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_HOMOLOGY_BASIS_H

#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Homology_loop_tracer.h>

#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// A point of a loop on the refined surface of a `Homology_basis`: on its edge from point `source`
/// to point `target`, at `(1 - t) * source + t * target` (`t == 0` at `source`).
struct Loop_point
{
  /// The point of `Homology_basis::points` at the start of the edge.
  std::size_t source = 0;
  /// The point of `Homology_basis::points` at the end of the edge.
  std::size_t target = 0;
  /// Where the point lies along the edge, in [0, 1].
  double t = 0.;
};

/// One loop of a `Homology_basis`: a closed edge path of the refined surface (`vertices`, the loop
/// whose intersection numbers are those of the basis), and the curve drawn (`points`): the same
/// path, or for a dual loop b_i that path straightened through the faces (homotopic to it on the
/// surface cut along the meridians, and meeting no other b_j).
struct Homology_loop
{
  /// What the loop is.
  enum Kind
  {
    meridian, ///< a_i: the meridian of handle i
    dual,     ///< b_i: crosses a_i once, from its right to its left, and no other loop
    boundary  ///< h_j: the input boundary alpha_j
  };
  /// What the loop is.
  Kind kind = meridian;
  /// i for a_{i+1} and b_{i+1}, j for h_{j+1}.
  std::size_t index = 0;
  /// The vertices of `Homology_basis::points` along the loop; the last one is followed by the first.
  std::vector<std::size_t> vertices;
  /// The curve of the loop, closed (the last point is followed by the first), starting at `vertices[0]`;
  /// two consecutive points lie on a common triangle.
  std::vector<Loop_point> points;
  /// Whether `points` is straightened (else it runs along `vertices`).
  bool is_straightened = false;
  /// 3D length of the curve `points`.
  double length = 0.;
  /// Sum over the points of the curve of the turning angle (degrees, 0 where it goes straight on).
  double total_turning = 0.;
  /// `total_turning / (length / diagonal)`, the diagonal of the input's bounding box: the turning
  /// per diagonal of loop length, as for cuts (`Cut_measures`).
  double turning_per_diagonal = 0.;

  /// "a_1", "b_1", "h_1", ... (indices from 1).
  std::string name() const
  {
    const char* prefix = kind == meridian ? "a_" : (kind == dual ? "b_" : "h_");
    return prefix + std::to_string(index + 1);
  }
};

/// The result of `compute_homology_basis()`: the input surface refined along the meridians (a
/// triangle mesh by indices, every vertex with its place on the input) and the loops on it.
struct Homology_basis
{
  /// The points of the refined surface.
  std::vector<std::array<double, 3> > points;
  /// Where each point lies on the input (face index in the order of `faces(tm)`, barycentric coordinates).
  std::vector<Input_location> locations;
  /// The triangles of the refined surface, by point index, oriented like the input's faces.
  std::vector<std::array<std::size_t, 3> > triangles;
  /// a_1, b_1, a_2, b_2, ..., a_g, b_g, then h_1, ..., h_b: 2g + b loops.
  std::vector<Homology_loop> loops;
  /// The genus g of the input (sum over its components).
  std::size_t genus = 0;
  /// The diagonal of the input's bounding box.
  double diagonal = 0.;

  /// The total length of the loops of kind `kind`.
  double total_length(Homology_loop::Kind kind) const
  {
    double sum = 0.;
    for(const Homology_loop& loop : loops)
      if(loop.kind == kind) sum += loop.length;
    return sum;
  }
};

/// Options of `compute_homology_basis()`.
struct Homology_basis_options
{
  /// The Reeb graph of f.
  Reeb_graph_options reeb_graph_options;
  /// The handle cuts, whose meridians are the loops a_i.
  Handle_cutter_options handle_cutter_options;
  /// Start vertices tried along each meridian for its dual loop, besides the two ends of the
  /// shortest path between its sides: more give shorter loops b_i, at one Dijkstra each.
  std::size_t dual_loop_tries = 8;
  /// Whether the dual loops are straightened through the faces (each kept only where it then
  /// meets no other dual loop and turns less per diagonal of length than its edge path: crossing
  /// edges between faces at an angle turns a straightened curve too).
  bool straighten_dual_loops = true;
};

namespace internal {

// The position of a loop point.
inline std::array<double, 3> position(const std::vector<std::array<double, 3> >& points, const Loop_point& p)
{
  const auto& a = points[p.source];
  const auto& b = points[p.target];
  return {{(1. - p.t) * a[0] + p.t * b[0], (1. - p.t) * a[1] + p.t * b[1], (1. - p.t) * a[2] + p.t * b[2]}};
}

// Fills the length and the turning of the curve of `loop` (closed) from the points.
inline void measure_loop(const std::vector<std::array<double, 3> >& points, double diagonal, Homology_loop& loop)
{
  const std::size_t n = loop.points.size();
  auto difference = [&](std::size_t k) {
    const std::array<double, 3> p = position(points, loop.points[k % n]), q = position(points, loop.points[(k + 1) % n]);
    return std::array<double, 3>{{q[0] - p[0], q[1] - p[1], q[2] - p[2]}};
  };
  auto norm = [](const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  loop.length = loop.total_turning = 0.;
  for(std::size_t k = 0; k < n; ++k)
  {
    const std::array<double, 3> before = difference(k), after = difference(k + 1);
    loop.length += norm(before);
    const double lengths = norm(before) * norm(after);
    if(lengths > 0.)
    {
      const double c = (before[0] * after[0] + before[1] * after[1] + before[2] * after[2]) / lengths;
      loop.total_turning += std::acos((std::max)(-1., (std::min)(1., c))) * 180. / 3.14159265358979323846;
    }
  }
  loop.turning_per_diagonal = loop.length > 0. ? loop.total_turning / (loop.length / diagonal) : 0.;
}

template <class TriangleMesh>
double input_diagonal(const TriangleMesh& tm)
{
  std::array<double, 3> low, high;
  low.fill((std::numeric_limits<double>::max)());
  high.fill(-(std::numeric_limits<double>::max)());
  const auto vpm = get(CGAL::vertex_point, tm);
  for(auto v : vertices(tm))
  {
    const auto p = get(vpm, v);
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for(int i = 0; i < 3; ++i) { low[i] = (std::min)(low[i], c[i]); high[i] = (std::max)(high[i], c[i]); }
  }
  double s = 0.;
  for(int i = 0; i < 3; ++i) s += (high[i] - low[i]) * (high[i] - low[i]);
  return std::sqrt(s);
}

} // namespace internal

/// \brief Computes a homology basis of `tm` from the scalar field `f`: for each handle, its
/// meridian a_i (the handle cut of `Handle_cutter`; an open contour is closed by a shortest path
/// along the boundary of the surface it cut) and a dual loop b_i, plus the input boundaries h_j.
///
/// b_i is the shortest edge path of the cut surface M* from one side of a_i to the point of the
/// other side where it started, tried from `Homology_basis_options::dual_loop_tries` start points
/// and through interior vertices of M* (where there is no such path, along the input boundaries
/// where no a_j runs, then through any of their vertices), so that it crosses no other a_j. The
/// loops b_i are traced one after the other, each avoiding the vertices of the earlier ones, so
/// that they are pairwise disjoint: a_i . b_j = δ_ij and a_i . a_j = b_i . b_j = 0 (algebraic
/// intersection numbers, b_i crossing a_i from its right to its left, the surface oriented by its
/// faces). The loops are edge cycles of the input refined along the meridians
/// (`Homology_basis::triangles`), every vertex with its place on the input; with
/// `Homology_basis_options::straighten_dual_loops`, each b_i is also drawn straightened through the
/// faces (`Homology_loop::points`, the curve the lengths and turnings measure) where that keeps it
/// off the other b_j and makes it no less smooth.
///
/// Cost: one Reeb graph and one `Handle_cutter` (see there), then O(g t n log n) for the dual loops
/// (t the number of tries, n the size of M*) and O(g m) for their straightening (m their sizes).
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` whose faces are triangles (`Surface_mesh`,
/// `Polyhedron_3`).
/// \tparam VertexScalarMap a readable vertex property map with value `double`.
/// \throws `No_handle_cut_error` when f cannot cut every handle (see `Handle_cutter`);
/// `std::runtime_error` when a meridian's side runs along another cut on M* (open meridians that
/// share a boundary with later cuts), or when no dual loop avoids the earlier ones (a mesh too
/// coarse around a meridian): the message names the meridian.
template <class TriangleMesh, class VertexScalarMap>
Homology_basis compute_homology_basis(const TriangleMesh& tm, VertexScalarMap f,
                                      const Homology_basis_options& options = Homology_basis_options())
{
  typedef Handle_cutter<TriangleMesh, VertexScalarMap> Cutter;
  const Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap> reeb_graph(tm, f, options.reeb_graph_options);
  const Cutter cutter(reeb_graph, options.handle_cutter_options);
  const internal::Homology_loop_tracer<TriangleMesh, Cutter> tracer(cutter);

  Homology_basis result;
  result.points = tracer.points();
  result.locations = tracer.locations();
  result.triangles = tracer.triangles();
  result.diagonal = internal::input_diagonal(tm);
  result.genus = static_cast<std::size_t>(cutter.input_topology().genus);
  std::vector<std::size_t> meridians;
  for(const Handle_cut& cut : cutter.cuts())
    if(cut.kind == Handle_cut::genus_lowering) meridians.push_back(cut.meridian);
  std::vector<std::vector<std::size_t> > a = tracer.meridian_loops(meridians);
  std::vector<bool> on_meridian(tracer.number_of_cut_surface_vertices(), false);
  for(const std::vector<std::size_t>& loop : a) tracer.mark(loop, on_meridian);
  std::vector<bool> used(tracer.number_of_cut_surface_vertices(), false); // by the dual loops so far
  typedef typename internal::Homology_loop_tracer<TriangleMesh, Cutter>::Curve Curve;
  std::vector<Curve> curves(meridians.size());
  for(std::size_t i = 0; i < meridians.size(); ++i)
  {
    Homology_loop meridian, dual;
    meridian.kind = Homology_loop::meridian;
    dual.kind = Homology_loop::dual;
    meridian.index = dual.index = i;
    meridian.vertices = std::move(a[i]);
    dual.vertices = tracer.dual_loop(meridians[i], on_meridian, used, options.dual_loop_tries, curves[i]);
    result.loops.push_back(std::move(meridian));
    result.loops.push_back(std::move(dual));
  }
  auto draw_dual = [&](std::size_t i) {
    Homology_loop& dual = result.loops[2 * i + 1];
    dual.points.clear();
    for(const auto& p : tracer.points_on_refined_surface(curves[i])) dual.points.push_back({p.first[0], p.first[1], p.second});
    internal::measure_loop(result.points, result.diagonal, dual);
  };
  for(std::size_t i = 0; i < curves.size(); ++i) draw_dual(i);
  for(std::size_t i = 0; i < curves.size() && options.straighten_dual_loops; ++i)
  {
    std::set<typename boost::graph_traits<TriangleMesh>::face_descriptor> occupied;
    for(std::size_t j = 0; j < curves.size(); ++j)
      if(j != i)
      {
        const auto faces = tracer.faces_along(curves[j]);
        occupied.insert(faces.begin(), faces.end());
      }
    const Curve path = curves[i];
    const double turning = result.loops[2 * i + 1].turning_per_diagonal;
    if(!tracer.straighten(curves[i], occupied)) continue;
    draw_dual(i);
    result.loops[2 * i + 1].is_straightened = result.loops[2 * i + 1].turning_per_diagonal <= turning;
    if(result.loops[2 * i + 1].is_straightened) continue;
    curves[i] = path; // the path turns less per length: keep it
    draw_dual(i);
  }
  std::size_t j = 0;
  for(std::vector<std::size_t>& cycle : tracer.boundary_loops())
  {
    Homology_loop h;
    h.kind = Homology_loop::boundary;
    h.index = j++;
    h.vertices = std::move(cycle);
    result.loops.push_back(std::move(h));
  }
  for(Homology_loop& loop : result.loops)
    if(loop.points.empty())
      for(std::size_t k = 0; k < loop.vertices.size(); ++k)
        loop.points.push_back({loop.vertices[k], loop.vertices[(k + 1) % loop.vertices.size()], 0.});
  for(Homology_loop& loop : result.loops) internal::measure_loop(result.points, result.diagonal, loop);
  return result;
}

namespace internal {

// The neighbours of every vertex of a triangle mesh by indices, counter-clockwise (the faces being
// counter-clockwise), a border vertex's fan from its first to its last neighbour.
inline std::vector<std::vector<std::size_t> > counterclockwise_rings(std::size_t number_of_points,
                                                                     const std::vector<std::array<std::size_t, 3> >& triangles)
{
  std::vector<std::map<std::size_t, std::size_t> > after(number_of_points); // v -> (a -> the neighbour after a)
  for(const auto& t : triangles)
    for(int c = 0; c < 3; ++c) after[t[c]][t[(c + 1) % 3]] = t[(c + 2) % 3];
  std::vector<std::vector<std::size_t> > rings(number_of_points);
  for(std::size_t v = 0; v < number_of_points; ++v)
  {
    if(after[v].empty()) continue;
    std::set<std::size_t> followers;
    for(const auto& x : after[v]) followers.insert(x.second);
    std::size_t first = after[v].begin()->first; // on a fan, the neighbour no one is followed by
    for(const auto& x : after[v])
      if(!followers.count(x.first)) first = x.first;
    std::size_t w = first;
    do
    {
      rings[v].push_back(w);
      auto it = after[v].find(w);
      if(it == after[v].end()) break;
      w = it->second;
    } while(w != first && rings[v].size() <= after[v].size());
  }
  return rings;
}

} // namespace internal

/// \brief The algebraic intersection numbers of the loops a_1, b_1, ..., a_g, b_g of `basis`, in that
/// order (entry (i, j) is loop i . loop j), computed from the loops' edges on the refined surface:
/// at every vertex the two loops share, +1 where loop j comes from the right of loop i and leaves
/// to its left, -1 the other way, 0 where it stays on one side. The boundary loops h_j are left out:
/// their intersection number with any closed curve is 0 (pushed off the boundary, they meet none).
/// For a basis from `compute_homology_basis()` the matrix is the symplectic identity: entries
/// (2i, 2i + 1) are 1, (2i + 1, 2i) are -1, the others 0.
/// Cost: O(m log m) for the rings of the refined surface (m its triangles), plus the loops' sizes.
/// \pre the loops a_i, b_i share no edge, and each visits a vertex at most once.
inline std::vector<std::vector<int> > intersection_matrix(const Homology_basis& basis)
{
  std::vector<const Homology_loop*> loops;
  for(const Homology_loop& loop : basis.loops)
    if(loop.kind != Homology_loop::boundary) loops.push_back(&loop);
  const std::vector<std::vector<std::size_t> > rings = internal::counterclockwise_rings(basis.points.size(), basis.triangles);
  std::vector<std::map<std::size_t, std::size_t> > place(loops.size()); // vertex -> position along the loop
  for(std::size_t i = 0; i < loops.size(); ++i)
    for(std::size_t k = 0; k < loops[i]->vertices.size(); ++k) place[i][loops[i]->vertices[k]] = k;
  auto around = [](const std::vector<std::size_t>& cycle, std::size_t k, long step) {
    return cycle[(k + cycle.size() + step) % cycle.size()];
  };
  std::vector<std::vector<int> > matrix(loops.size(), std::vector<int>(loops.size(), 0));
  for(std::size_t i = 0; i < loops.size(); ++i)
    for(std::size_t j = 0; j < loops.size(); ++j)
    {
      if(i == j) continue;
      for(const auto& shared : place[i])
      {
        auto other = place[j].find(shared.first);
        if(other == place[j].end()) continue;
        const std::vector<std::size_t>& ring = rings[shared.first];
        auto turn = [&](std::size_t w) { return std::size_t(std::find(ring.begin(), ring.end(), w) - ring.begin()); };
        // Positions counter-clockwise from where loop i leaves; its left is strictly before where it came from.
        const std::size_t leaves = turn(around(loops[i]->vertices, shared.second, 1));
        auto from_leaving = [&](std::size_t w) { return (turn(w) + ring.size() - leaves) % ring.size(); };
        const std::size_t came = from_leaving(around(loops[i]->vertices, shared.second, -1));
        auto is_left = [&](std::size_t w) { const std::size_t r = from_leaving(w); return r > 0 && r < came; };
        matrix[i][j] += int(is_left(around(loops[j]->vertices, other->second, 1))) -
                        int(is_left(around(loops[j]->vertices, other->second, -1)));
      }
    }
  return matrix;
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_HOMOLOGY_BASIS_H
