// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

/// \file compute_canonical_schema.h
/// The canonical polygonal schema of a mesh: loops a_1, b_1, ..., a_g, b_g through one base point
/// that meet only there, and a path c_j from it to each boundary h_j, such that the surface cut
/// along them is a disk whose boundary word is a_1 b_1 a_1^-1 b_1^-1 ... a_g b_g a_g^-1 b_g^-1
/// c_1 h_1 c_1^-1 ... c_b h_b c_b^-1 (4g + 3b sides; Lazarus, Pocchiola, Vegter, Verroust 2001).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CANONICAL_SCHEMA_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CANONICAL_SCHEMA_H

#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/compute_homology_basis.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Canonical_loop_tracer.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Star_refinement.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// One curve of a `Canonical_schema`: an edge path of its refined surface.
struct Schema_curve
{
  /// What the curve is.
  enum Kind
  {
    a, ///< a_i, a loop through the base point
    b, ///< b_i, a loop through the base point that crosses a_i there
    c, ///< c_j, a path from the base point to a vertex of the boundary h_j
    h  ///< h_j, an input boundary
  };
  /// What the curve is.
  Kind kind = a;
  /// i for a_{i+1} and b_{i+1}, j for c_{j+1} and h_{j+1}.
  std::size_t index = 0;
  /// The vertices of `Canonical_schema::points` along the curve, oriented as the word reads it.
  /// A loop a_i, b_i starts at the base point and its last vertex is followed by the first; c_j runs
  /// from the base point to h_j; h_j starts where c_j ends and is closed.
  std::vector<std::size_t> vertices;
  /// 3D length (for a closed curve, with its closing edge).
  double length = 0.;
  /// Sum of the turning angles at its interior vertices (all of them for a closed curve), degrees.
  double total_turning = 0.;
  /// `total_turning / (length / diagonal)`, the diagonal of the input's bounding box.
  double turning_per_diagonal = 0.;

  /// Whether the last vertex is followed by the first.
  bool is_closed() const { return kind != c; }
  /// "a_1", "b_1", "c_1", "h_1", ... (indices from 1).
  std::string name() const { return std::string(1, "abch"[kind]) + "_" + std::to_string(index + 1); }
};

/// One side of the boundary word of the canonical disk: a curve, walked along its orientation or against it.
struct Schema_side
{
  /// The index of the curve in `Canonical_schema::curves`.
  std::size_t curve = 0;
  /// Whether the boundary of the disk runs along the curve's orientation.
  bool is_forward = true;
};

/// The result of `compute_canonical_schema()`: the input refined around the base point (a
/// triangle mesh by indices, every vertex with its place on the input), the curves on it, and the
/// disk the surface opens into when cut along them.
struct Canonical_schema
{
  /// The points of the refined surface.
  std::vector<std::array<double, 3> > points;
  /// Where each point lies on the input (face index in the order of `faces(tm)`, barycentric coordinates).
  std::vector<Input_location> locations;
  /// The triangles of the refined surface, by point index, oriented like the input's faces.
  std::vector<std::array<std::size_t, 3> > triangles;
  /// The point of the refined surface where the loops meet.
  std::size_t base_point = 0;
  /// The input vertex it is (index in the order of `vertices(tm)`).
  std::size_t input_base_point = 0;
  /// The rounds of 1-to-4 subdivision before the star of the base point became a fan (0: the input).
  std::size_t refinement_rounds = 0;
  /// The genus g of the input.
  std::size_t genus = 0;
  /// The number of boundaries b of the input.
  std::size_t boundaries = 0;
  /// The diagonal of the input's bounding box.
  double diagonal = 0.;
  /// a_1, b_1, ..., a_g, b_g, then c_1, h_1, ..., c_b, h_b.
  std::vector<Schema_curve> curves;
  /// The canonical disk: for each of its vertices, the point of the refined surface it is a copy of.
  std::vector<std::size_t> disk_points;
  /// The triangles of the disk, by disk vertex, in the order of `triangles`.
  std::vector<std::array<std::size_t, 3> > disk_triangles;
  /// The boundary word of the disk (walked with the disk on its left), starting at the side a_1
  /// (c_1 when g = 0): a_1 b_1 a_1^-1 b_1^-1 ... c_1 h_1 c_1^-1 ..., 4g + 3b sides.
  std::vector<Schema_side> word;

  /// The word as text, `a_1 b_1 a_1^-1 b_1^-1`.
  std::string word_string() const
  {
    std::string text;
    for(const Schema_side& side : word)
      text += (text.empty() ? "" : " ") + curves[side.curve].name() + (side.is_forward ? "" : "^-1");
    return text;
  }
  /// The total length of the curves of kind `kind`.
  double total_length(Schema_curve::Kind kind) const
  {
    double sum = 0.;
    for(const Schema_curve& curve : curves)
      if(curve.kind == kind) sum += curve.length;
    return sum;
  }
  /// The sides of the word beyond the canonical 4g + 3b (0 by construction).
  std::size_t redundant_sides() const { return word.size() - (4 * genus + 3 * boundaries); }
};

/// Options of `compute_canonical_schema()`.
struct Canonical_schema_options
{
  /// The input vertex (index in the order of `vertices(tm)`) the loops meet at; by default an interior
  /// vertex of largest degree.
  std::size_t base_point = (std::numeric_limits<std::size_t>::max)();
  /// The most rounds of 1-to-4 subdivision tried before the star of the base point becomes a fan
  /// with enough edges for the 4g + b ends of the curves: each round multiplies the size by 4.
  std::size_t maximum_refinement_rounds = 4;
};

namespace internal {

// The length and turning of a curve of vertices.
inline void measure_schema_curve(const std::vector<std::array<double, 3> >& points, double diagonal, Schema_curve& curve)
{
  const std::vector<std::size_t>& v = curve.vertices;
  const std::size_t n = v.size(), segments = curve.is_closed() ? n : n - 1;
  auto step = [&](std::size_t k) {
    const auto &p = points[v[k % n]], &q = points[v[(k + 1) % n]];
    return std::array<double, 3>{{q[0] - p[0], q[1] - p[1], q[2] - p[2]}};
  };
  auto norm = [](const std::array<double, 3>& d) { return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]); };
  curve.length = curve.total_turning = 0.;
  for(std::size_t k = 0; k < segments; ++k)
  {
    curve.length += norm(step(k));
    if(k + 1 == segments && !curve.is_closed()) break;
    const std::array<double, 3> before = step(k), after = step(k + 1);
    const double lengths = norm(before) * norm(after);
    if(lengths > 0.)
      curve.total_turning += std::acos((std::max)(-1., (std::min)(1., (before[0] * after[0] + before[1] * after[1] + before[2] * after[2]) / lengths))) *
                             180. / 3.14159265358979323846;
  }
  curve.turning_per_diagonal = curve.length > 0. ? curve.total_turning / (curve.length / diagonal) : 0.;
}

// The surface cut open along the edges of `curves`: corners of the triangles around a vertex are
// one disk vertex as long as they are joined across edges that are not cut.
inline void cut_open(Canonical_schema& schema, const std::vector<Traced_curve>& curves)
{
  const std::size_t n = schema.points.size(), m = schema.triangles.size();
  std::unordered_map<std::uint64_t, std::size_t> corner_of; // directed edge u -> v: the corner of u in its triangle
  for(std::size_t t = 0; t < m; ++t)
    for(int c = 0; c < 3; ++c)
      corner_of.emplace(std::uint64_t(schema.triangles[t][c]) * n + schema.triangles[t][(c + 1) % 3], 3 * t + std::size_t(c));
  std::unordered_map<std::uint64_t, bool> cut;
  for(const Traced_curve& curve : curves)
    for(std::size_t k = 0; k + (curve.is_closed() ? 0 : 1) < curve.vertices.size(); ++k)
    {
      const std::size_t u = curve.vertices[k], v = curve.vertices[(k + 1) % curve.vertices.size()];
      cut[std::uint64_t((std::min)(u, v)) * n + (std::max)(u, v)] = true;
    }
  Disjoint_sets sectors(3 * m);
  for(std::size_t t = 0; t < m; ++t)
    for(int c = 0; c < 3; ++c)
    {
      const std::size_t u = schema.triangles[t][c], v = schema.triangles[t][(c + 1) % 3];
      const auto twin = corner_of.find(std::uint64_t(v) * n + u);
      if(twin == corner_of.end() || cut.count(std::uint64_t((std::min)(u, v)) * n + (std::max)(u, v))) continue;
      // Corner of u in t with the corner of u (the second one of the twin) in the other triangle, and the same for v.
      const std::size_t other = twin->second / 3, at_v = twin->second % 3;
      sectors.unite(3 * t + std::size_t(c), 3 * other + (at_v + 1) % 3);
      sectors.unite(3 * t + std::size_t(c + 1) % 3, 3 * other + at_v);
    }
  std::unordered_map<std::size_t, std::size_t> disk_vertex;
  schema.disk_points.clear();
  schema.disk_triangles.assign(m, {{0, 0, 0}});
  for(std::size_t t = 0; t < m; ++t)
    for(std::size_t c = 0; c < 3; ++c)
    {
      const auto it = disk_vertex.emplace(sectors.find(3 * t + c), schema.disk_points.size()).first;
      if(it->second == schema.disk_points.size()) schema.disk_points.push_back(schema.triangles[t][c]);
      schema.disk_triangles[t][c] = it->second;
    }
}

// The boundary word of the disk, side by side, read with the disk on its left from a side start.
inline std::vector<Schema_side> boundary_word(const Canonical_schema& schema, const std::vector<Traced_curve>& curves)
{
  const std::size_t n = schema.points.size(), d = schema.disk_points.size();
  std::unordered_map<std::uint64_t, Schema_side> label; // directed edge of the refined surface -> side
  for(std::size_t i = 0; i < curves.size(); ++i)
  {
    const std::vector<std::size_t>& v = curves[i].vertices;
    for(std::size_t k = 0; k + (curves[i].is_closed() ? 0 : 1) < v.size(); ++k)
    {
      label[std::uint64_t(v[k]) * n + v[(k + 1) % v.size()]] = {i, true};
      label[std::uint64_t(v[(k + 1) % v.size()]) * n + v[k]] = {i, false};
    }
  }
  std::unordered_map<std::uint64_t, bool> edges;
  for(const auto& t : schema.disk_triangles)
    for(int c = 0; c < 3; ++c) edges[std::uint64_t(t[c]) * d + t[(c + 1) % 3]] = true;
  std::unordered_map<std::size_t, std::size_t> next;
  for(const auto& e : edges)
    if(!edges.count((e.first % d) * d + e.first / d)) next[std::size_t(e.first / d)] = std::size_t(e.first % d);
  std::vector<Schema_side> sides;
  if(next.empty()) return sides;
  std::size_t p = next.begin()->first;
  for(std::size_t count = 0; count < next.size(); ++count, p = next.at(p))
  {
    const auto it = label.find(std::uint64_t(schema.disk_points[p]) * n + schema.disk_points[next.at(p)]);
    if(it == label.end()) throw std::logic_error("canonical schema: a border edge of the disk is on no curve");
    if(sides.empty() || sides.back().curve != it->second.curve || sides.back().is_forward != it->second.is_forward)
      sides.push_back(it->second);
  }
  while(sides.size() > 1 && sides.front().curve == sides.back().curve && sides.front().is_forward == sides.back().is_forward)
    sides.pop_back(); // the walk started inside a side
  return sides;
}

// Reads `sides` as X Y X^-1 Y^-1 blocks of loops then C H C^-1 blocks from some rotation; returns
// the rotation (npos if none), with the blocks' first sides.
inline std::size_t canonical_rotation(const std::vector<Schema_side>& sides, const std::vector<Traced_curve>& curves,
                                      std::size_t genus, std::size_t boundaries)
{
  const std::size_t m = sides.size();
  if(m != 4 * genus + 3 * boundaries) return Canonical_loop_tracer::npos;
  auto is_loop = [&](const Schema_side& s) { return curves[s.curve].kind == Traced_curve::loop_a || curves[s.curve].kind == Traced_curve::loop_b; };
  auto inverse = [](const Schema_side& x, const Schema_side& y) { return x.curve == y.curve && x.is_forward != y.is_forward; };
  for(std::size_t r = 0; r < m; ++r)
  {
    auto at = [&](std::size_t k) { return sides[(r + k) % m]; };
    std::size_t k = 0;
    bool ok = true;
    for(std::size_t i = 0; i < genus && ok; ++i, k += 4)
      ok = is_loop(at(k)) && is_loop(at(k + 1)) && at(k).curve != at(k + 1).curve && inverse(at(k), at(k + 2)) && inverse(at(k + 1), at(k + 3));
    for(std::size_t j = 0; j < boundaries && ok; ++j, k += 3)
      ok = curves[at(k).curve].kind == Traced_curve::path_c && at(k).is_forward &&
           curves[at(k + 1).curve].kind == Traced_curve::boundary_h && inverse(at(k), at(k + 2));
    if(ok) return r;
  }
  return Canonical_loop_tracer::npos;
}

// The curves named and oriented by the word read from rotation `r`, and the word in those names.
inline void name_by_word(Canonical_schema& schema, const std::vector<Schema_side>& sides, std::size_t r,
                         const std::vector<Traced_curve>& curves)
{
  const std::size_t m = sides.size();
  schema.curves.clear();
  schema.word.clear();
  std::map<std::size_t, std::size_t> named; // traced curve -> index in schema.curves
  for(std::size_t k = 0; k < m; ++k)
  {
    const Schema_side& side = sides[(r + k) % m];
    auto it = named.find(side.curve);
    if(it == named.end())
    {
      Schema_curve curve;
      const bool in_commutators = k < 4 * schema.genus;
      curve.kind = in_commutators ? (k % 4 == 0 ? Schema_curve::a : Schema_curve::b)
                                  : ((k - 4 * schema.genus) % 3 == 0 ? Schema_curve::c : Schema_curve::h);
      curve.index = in_commutators ? k / 4 : (k - 4 * schema.genus) / 3;
      curve.vertices = curves[side.curve].vertices;
      if(!side.is_forward)
      {
        if(curve.kind == Schema_curve::c) throw std::logic_error("canonical schema: a path c_j is read towards the base point first");
        std::reverse(curve.vertices.begin() + 1, curve.vertices.end()); // the same first vertex
      }
      if(curve.kind == Schema_curve::h) // start where c_j ends
      {
        const std::size_t end = schema.curves.back().vertices.back();
        std::rotate(curve.vertices.begin(), std::find(curve.vertices.begin(), curve.vertices.end(), end), curve.vertices.end());
      }
      internal::measure_schema_curve(schema.points, schema.diagonal, curve);
      it = named.emplace(side.curve, schema.curves.size()).first;
      schema.curves.push_back(std::move(curve));
      schema.word.push_back({it->second, true});
    }
    else
      schema.word.push_back({it->second, false});
  }
}

// The input as an indexed surface, and the degree of each vertex (0 on the border).
template <class TriangleMesh>
Indexed_surface indexed_input(const TriangleMesh& tm, std::vector<std::size_t>& interior_degree)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  Indexed_surface s;
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  for(typename GT::vertex_descriptor v : vertices(tm))
  {
    put(index, v, s.points.size());
    const auto p = get(vpm, v);
    s.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
    interior_degree.push_back(CGAL::is_border(v, tm) ? 0 : std::size_t(CGAL::halfedges_around_target(v, tm).size()));
  }
  s.locations.resize(s.points.size());
  for(typename GT::face_descriptor f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    const std::array<std::size_t, 3> t = {{get(index, source(h, tm)), get(index, target(h, tm)), get(index, target(next(h, tm), tm))}};
    for(int c = 0; c < 3; ++c)
    {
      s.locations[t[c]].face = s.triangles.size();
      s.locations[t[c]].barycentric = {{c == 0 ? 1. : 0., c == 1 ? 1. : 0., c == 2 ? 1. : 0.}};
    }
    s.triangle_face.push_back(s.triangles.size());
    s.corner_barycentric.push_back({{{{1., 0., 0.}}, {{0., 1., 0.}}, {{0., 0., 1.}}}});
    s.triangles.push_back(t);
  }
  return s;
}

// The input refined by `rounds` subdivisions and the fan around the base point (none for 0 rounds).
inline Indexed_surface refined_around(const Indexed_surface& input, std::size_t base, std::size_t rounds, std::size_t& new_base)
{
  new_base = base;
  if(rounds == 0) return input;
  std::unordered_map<std::size_t, int> corner_of_base;
  for(std::size_t t = 0; t < input.triangles.size(); ++t)
    for(int c = 0; c < 3; ++c)
      if(input.triangles[t][c] == base) corner_of_base[t] = c;
  Indexed_surface s = input;
  for(std::size_t k = 0; k < rounds; ++k) s = subdivided(s);
  new_base = fan_around(s, base, corner_of_base);
  return s;
}

} // namespace internal

/// \brief Computes the canonical polygonal schema of `tm`: loops a_1, b_1, ..., a_g, b_g through one
/// base point that meet only there, crossing pairwise (a_i with b_i), and paths c_j from it to each
/// boundary h_j, so that `tm` cut along them is one disk whose boundary word is
/// a_1 b_1 a_1^-1 b_1^-1 ... a_g b_g a_g^-1 b_g^-1 c_1 h_1 c_1^-1 ... c_b h_b c_b^-1.
///
/// The loops are traced directly as a reduced system (section 2 of Lazarus, Pocchiola, Vegter and
/// Verroust 2001), without their cut-and-paste: the surface is cut progressively, and each pair is
/// routed on the surface cut by the earlier ones, leaving and returning to the base point in the
/// corner between the earlier pairs and the rest, which keeps the word canonical. a_i is a shortest
/// loop of the greedy system of Erickson and Whittlesey 2005 on that surface (a loop of a
/// shortest-path tree and an edge left over by a spanning tree of the faces, or its cycle joined to
/// the corner by two disjoint paths), its second half traced again apart from the first where b_i
/// needs room; b_i is the shortest path from one side of a_i to the other at the base point, c_j the
/// shortest path to h_j. Paths pay four times the length next to earlier curves, to leave room. The
/// 4g + b ends need that many edges at the base point: when it has fewer (or the loops cannot be
/// routed apart near it), the input is subdivided 1-to-4 and the star of the base point becomes a
/// fan to its subdivided ring, round after round (`Canonical_schema::refinement_rounds`); the
/// surface keeps its shape. The word is read back from the disk and checked.
///
/// Cost: O(g n log n) per attempt, n the size of the refined surface (4^r times the input's after r rounds).
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles (`Surface_mesh`, `Polyhedron_3`).
/// \pre `tm` is a connected, orientable, combinatorial 2-manifold.
/// \throws `std::invalid_argument` if `tm` is not a triangle mesh, is a sphere, has several components, or the
/// base point asked for is not an interior vertex; `std::runtime_error` when the loops cannot be
/// routed apart even after `Canonical_schema_options::maximum_refinement_rounds` rounds.
template <class TriangleMesh>
Canonical_schema compute_canonical_schema(const TriangleMesh& tm, const Canonical_schema_options& options = Canonical_schema_options())
{
  if(!CGAL::is_triangle_mesh(tm)) throw std::invalid_argument("canonical schema: the mesh is not a triangle mesh");
  const Mesh_topology topology = compute_mesh_topology(tm);
  if(topology.components != 1)
    throw std::invalid_argument("canonical schema: the mesh has " + std::to_string(topology.components) + " components, not one");
  std::vector<std::size_t> degree;
  const internal::Indexed_surface input = internal::indexed_input(tm, degree);
  std::size_t base = options.base_point;
  if(base == (std::numeric_limits<std::size_t>::max)())
    base = std::size_t(std::max_element(degree.begin(), degree.end()) - degree.begin());
  if(base >= degree.size() || degree[base] == 0)
    throw std::invalid_argument("canonical schema: the base point is not an interior vertex of the mesh");
  const std::size_t genus = std::size_t(topology.genus), boundaries = std::size_t(topology.boundaries);
  if(genus == 0 && boundaries == 0) throw std::invalid_argument("canonical schema: a sphere has no loop to cut it into a disk");
  std::size_t rounds = 0;
  while(degree[base] << rounds < 4 * genus + boundaries) ++rounds;
  std::string failure;
  for(; rounds <= options.maximum_refinement_rounds; ++rounds)
  {
    Canonical_schema schema;
    std::size_t refined_base = base;
    internal::Indexed_surface s = internal::refined_around(input, base, rounds, refined_base);
    schema.points = std::move(s.points);
    schema.locations = std::move(s.locations);
    schema.triangles = std::move(s.triangles);
    schema.base_point = refined_base;
    schema.input_base_point = base;
    schema.refinement_rounds = rounds;
    schema.genus = genus;
    schema.boundaries = boundaries;
    schema.diagonal = internal::input_diagonal(tm);
    std::vector<internal::Traced_curve> curves;
    try
    {
      internal::Canonical_loop_tracer tracer(schema.points, schema.triangles, refined_base);
      curves = tracer.trace(genus);
    }
    catch(const internal::Canonical_routing_error& e)
    {
      failure = e.what();
      continue;
    }
    internal::cut_open(schema, curves);
    const std::vector<Schema_side> sides = internal::boundary_word(schema, curves);
    const std::size_t r = internal::canonical_rotation(sides, curves, genus, boundaries);
    if(r == internal::Canonical_loop_tracer::npos)
      throw std::logic_error("canonical schema: the cut disk has " + std::to_string(sides.size()) +
                             " sides, not a canonical word of " + std::to_string(4 * genus + 3 * boundaries));
    internal::name_by_word(schema, sides, r, curves);
    return schema;
  }
  throw std::runtime_error(failure + " after " + std::to_string(options.maximum_refinement_rounds) + " rounds of refinement");
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CANONICAL_SCHEMA_H
