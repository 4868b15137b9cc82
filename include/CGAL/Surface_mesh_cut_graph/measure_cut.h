// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_MEASURE_CUT_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_MEASURE_CUT_H

/// \file measure_cut.h
/// Quality measures of a cut given as edges of a mesh (the seam that `unfold()` opens): its length,
/// its smoothness (turning angle along the cut, per bounding-box diagonal of cut length, so that it
/// does not depend on the number of edges), its branch vertices, the smallest corner angle of the
/// mesh, and the distance between the cuts of two meshes (two meshings of one surface).

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// What `measure_cut()` returns. Angles are in degrees; the cut-degree of a vertex is the number of
/// cut edges incident to it.
struct Cut_measures
{
  double length = 0.;                ///< total length of the cut edges
  double diagonal = 0.;              ///< bounding-box diagonal of the mesh
  /// Sum over the vertices of cut-degree 2 of the angle between the incoming and the outgoing cut
  /// edge directions (0 where the cut goes straight on, 180 where it folds back).
  double total_turning = 0.;
  /// `total_turning / (length / diagonal)`: turning per diagonal of cut length (0 for an empty cut).
  /// A closed convex planar loop turns by 360 in all, so a cut made of loops has a floor set by its shape.
  double turning_per_diagonal = 0.;
  /// Share of the cut-degree-2 vertices that turn by less than 1 degree (0 when there are none).
  double near_straight_share = 0.;
  /// Number of cut edges.
  std::size_t cut_edges = 0;
  /// Vertices of cut-degree 2 (where the cut passes through).
  std::size_t degree_two_vertices = 0;
  std::size_t branch_vertices = 0;   ///< vertices of cut-degree >= 3
  std::size_t end_vertices = 0;      ///< vertices of cut-degree 1
  double smallest_angle = 0.;        ///< smallest corner angle of the mesh's faces (slivers show here)
  /// Smallest corner angle of the faces with a corner on the cut (180 for an empty cut): the faces
  /// that a refinement along the cut made, apart from the input's own thin faces.
  double smallest_angle_at_cut = 180.;
};

/// The distance between two cuts, measured on points sampled along each cut's edges against the
/// segments of the other cut, relative to the bounding-box diagonal of the first mesh.
struct Cut_distance
{
  double hausdorff = 0.;        ///< max of the two one-sided maxima
  double mean = 0.;             ///< average of the two one-sided means (each over its samples)
  /// Largest distance from a sample of the first cut to the second cut.
  double hausdorff_first_to_second = 0.;
  /// Largest distance from a sample of the second cut to the first cut.
  double hausdorff_second_to_first = 0.;
  double diagonal = 0.;         ///< bounding-box diagonal of the first mesh (the unit of the above)
  std::size_t samples = 0;      ///< points sampled on both cuts together
};

namespace internal {

typedef CGAL::Simple_cartesian<double> Measure_kernel;

template <class Point>
Measure_kernel::Point_3 to_measure_point(const Point& p)
{
  return Measure_kernel::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <class TriangleMesh, class VertexPointMap>
double bounding_box_diagonal(const TriangleMesh& tm, const VertexPointMap& vpm)
{
  double low[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()};
  double high[3] = {-low[0], -low[1], -low[2]};
  for(auto v : vertices(tm))
  {
    const Measure_kernel::Point_3 p = to_measure_point(get(vpm, v));
    for(int k = 0; k < 3; ++k) { low[k] = (std::min)(low[k], p[k]); high[k] = (std::max)(high[k], p[k]); }
  }
  if(!(low[0] <= high[0])) return 0.;
  return std::sqrt(CGAL::square(high[0] - low[0]) + CGAL::square(high[1] - low[1]) + CGAL::square(high[2] - low[2]));
}

// The angle in degrees between two nonzero vectors (0 for a zero vector).
inline double angle_degrees(const Measure_kernel::Vector_3& a, const Measure_kernel::Vector_3& b)
{
  const double norms = std::sqrt(a.squared_length() * b.squared_length());
  if(norms <= 0.) return 0.;
  const double c = (std::max)(-1., (std::min)(1., (a * b) / norms));
  return std::acos(c) * 180. / CGAL_PI;
}

// The smallest corner angle over the faces `f` of `tm` with `counts(f)`, in degrees (180 when
// there is none).
template <class TriangleMesh, class VertexPointMap, class FacePredicate>
double smallest_corner_angle(const TriangleMesh& tm, const VertexPointMap& vpm, const FacePredicate& counts)
{
  double smallest = 180.;
  for(auto f : faces(tm))
  {
    if(!counts(f)) continue;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const Measure_kernel::Point_3 corner = to_measure_point(get(vpm, target(h, tm)));
      const Measure_kernel::Point_3 before = to_measure_point(get(vpm, source(h, tm)));
      const Measure_kernel::Point_3 after = to_measure_point(get(vpm, target(next(h, tm), tm)));
      smallest = (std::min)(smallest, angle_degrees(before - corner, after - corner));
    }
  }
  return smallest;
}

// The smallest corner angle over all faces of `tm`.
template <class TriangleMesh, class VertexPointMap>
double smallest_corner_angle(const TriangleMesh& tm, const VertexPointMap& vpm)
{
  return smallest_corner_angle(tm, vpm, [](typename boost::graph_traits<TriangleMesh>::face_descriptor) { return true; });
}

// The segments of the cut edges `cut`, in double precision.
template <class TriangleMesh, class EdgeRange, class VertexPointMap>
std::vector<Measure_kernel::Segment_3> cut_segments(const TriangleMesh& tm, const EdgeRange& cut,
                                                    const VertexPointMap& vpm)
{
  std::vector<Measure_kernel::Segment_3> segments;
  for(auto e : cut)
    segments.emplace_back(to_measure_point(get(vpm, source(e, tm))), to_measure_point(get(vpm, target(e, tm))));
  return segments;
}

// One-sided distances from points sampled along `from` (both ends of every segment, and inner points
// at most `spacing` apart) to the segments `to`: adds the distances to `sum`, the count to `count`,
// and returns the largest. Cost O(s log m) for s samples and m segments of `to`.
inline double one_sided_distance(const std::vector<Measure_kernel::Segment_3>& from,
                                 const std::vector<Measure_kernel::Segment_3>& to, double spacing,
                                 double& sum, std::size_t& count)
{
  typedef std::vector<Measure_kernel::Segment_3>::const_iterator Iterator;
  typedef CGAL::AABB_segment_primitive<Measure_kernel, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Measure_kernel, Primitive> > Tree;
  Tree tree(to.begin(), to.end());
  tree.accelerate_distance_queries();
  double largest = 0.;
  for(const Measure_kernel::Segment_3& s : from)
  {
    const double length = std::sqrt(s.squared_length());
    const std::size_t pieces = (std::max)(std::size_t(1), std::size_t(std::ceil(length / spacing)));
    for(std::size_t k = 0; k <= pieces; ++k)
    {
      const double t = double(k) / double(pieces);
      const Measure_kernel::Point_3 p = s.source() + t * (s.target() - s.source());
      const double d = std::sqrt(tree.squared_distance(p));
      sum += d;
      ++count;
      largest = (std::max)(largest, d);
    }
  }
  return largest;
}

} // namespace internal

/// Measures the cut made of the edges `cut_edges` of `tm` (see `Cut_measures`). The turning at a
/// vertex of cut-degree 2 is the angle between the directions of its two cut edges, both oriented
/// along the path through it; vertices of other cut-degrees (ends, branches) do not turn.
///
/// \pre every edge of `cut_edges` is an edge of `tm`, given once.
/// Cost: O(V + E + F).
///
/// \tparam EdgeRange a range of `edge_descriptor` (see `cut_edges_of()` for an edge map).
/// \param tm the mesh.
/// \param cut_edges the edges of the cut.
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class EdgeRange, class NamedParameters = parameters::Default_named_parameters>
Cut_measures measure_cut(const TriangleMesh& tm, const EdgeRange& cut_edges,
                         const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef internal::Measure_kernel::Point_3 Point;
  typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type vpm =
    choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));

  Cut_measures result;
  result.diagonal = internal::bounding_box_diagonal(tm, vpm);
  result.smallest_angle = internal::smallest_corner_angle(tm, vpm);

  // Per vertex: its cut-degree and the far ends of its first two cut edges.
  auto degree = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  auto neighbours = get(CGAL::dynamic_vertex_property_t<std::array<vertex_descriptor, 2> >(), tm);
  for(vertex_descriptor v : vertices(tm)) put(degree, v, 0);
  auto add_neighbour = [&](vertex_descriptor v, vertex_descriptor w) {
    const std::size_t d = get(degree, v);
    if(d < 2)
    {
      std::array<vertex_descriptor, 2> n = get(neighbours, v);
      n[d] = w;
      put(neighbours, v, n);
    }
    put(degree, v, d + 1);
  };
  for(auto e : cut_edges)
  {
    const vertex_descriptor a = source(e, tm), b = target(e, tm);
    result.length += std::sqrt(CGAL::squared_distance(internal::to_measure_point(get(vpm, a)),
                                                      internal::to_measure_point(get(vpm, b))));
    ++result.cut_edges;
    add_neighbour(a, b);
    add_neighbour(b, a);
  }

  std::size_t near_straight = 0;
  for(vertex_descriptor v : vertices(tm))
  {
    const std::size_t d = get(degree, v);
    if(d == 1) ++result.end_vertices;
    if(d >= 3) ++result.branch_vertices;
    if(d != 2) continue;
    ++result.degree_two_vertices;
    const Point p = internal::to_measure_point(get(vpm, v));
    const Point before = internal::to_measure_point(get(vpm, get(neighbours, v)[0]));
    const Point after = internal::to_measure_point(get(vpm, get(neighbours, v)[1]));
    const double turning = internal::angle_degrees(p - before, after - p);
    result.total_turning += turning;
    if(turning < 1.) ++near_straight;
  }
  if(result.degree_two_vertices > 0)
    result.near_straight_share = double(near_straight) / double(result.degree_two_vertices);
  if(result.length > 0.)
    result.turning_per_diagonal = result.total_turning / (result.length / result.diagonal);
  result.smallest_angle_at_cut = internal::smallest_corner_angle(tm, vpm, [&](typename GT::face_descriptor f) {
    for(vertex_descriptor v : vertices_around_face(halfedge(f, tm), tm))
      if(get(degree, v) > 0) return true;
    return false;
  });
  return result;
}

/// The edges `e` of `tm` with `get(cut, e) == true`, in the order of `edges(tm)`. Cost: O(E).
/// \tparam CutEdgeMap readable property map, key `edge_descriptor`, value `bool`.
template <class TriangleMesh, class CutEdgeMap>
std::vector<typename boost::graph_traits<TriangleMesh>::edge_descriptor>
cut_edges_of(const TriangleMesh& tm, const CutEdgeMap& cut)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::edge_descriptor> result;
  for(auto e : edges(tm))
    if(get(cut, e)) result.push_back(e);
  return result;
}

/// The symmetric Hausdorff and mean distances between the cut `first_cut` of `first` and the cut
/// `second_cut` of `second` (two meshings of one surface, say), relative to the bounding-box
/// diagonal D of `first` (see `Cut_distance`). Points are sampled along every cut edge at most
/// `relative_spacing * D` apart, ends included, and their distance is taken to the nearest segment of
/// the other cut (an AABB tree of its segments), so the error is at most half the spacing.
///
/// \pre both cuts are non-empty; `relative_spacing > 0`.
/// Cost: O((s + m) log m) for s samples and m cut edges.
///
/// \tparam EdgeRange, SecondEdgeRange ranges of the `edge_descriptor`s of the two meshes.
/// \param first, second the two meshes.
/// \param first_cut, second_cut the edges of the cut of each.
/// \param relative_spacing the largest distance between consecutive samples, relative to the diagonal of
/// `first`.
/// \param first_np, second_np optional `vertex_point_map` of each mesh.
template <class TriangleMesh, class EdgeRange, class SecondTriangleMesh, class SecondEdgeRange,
          class FirstNamedParameters = parameters::Default_named_parameters,
          class SecondNamedParameters = parameters::Default_named_parameters>
Cut_distance cut_distance(const TriangleMesh& first, const EdgeRange& first_cut,
                          const SecondTriangleMesh& second, const SecondEdgeRange& second_cut,
                          double relative_spacing = 1. / 2000.,
                          const FirstNamedParameters& first_np = parameters::default_values(),
                          const SecondNamedParameters& second_np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typename GetVertexPointMap<TriangleMesh, FirstNamedParameters>::const_type first_vpm =
    choose_parameter(get_parameter(first_np, internal_np::vertex_point), get_const_property_map(vertex_point, first));
  typename GetVertexPointMap<SecondTriangleMesh, SecondNamedParameters>::const_type second_vpm =
    choose_parameter(get_parameter(second_np, internal_np::vertex_point), get_const_property_map(vertex_point, second));
  CGAL_precondition(relative_spacing > 0.);

  const std::vector<internal::Measure_kernel::Segment_3> a = internal::cut_segments(first, first_cut, first_vpm);
  const std::vector<internal::Measure_kernel::Segment_3> b = internal::cut_segments(second, second_cut, second_vpm);
  CGAL_precondition(!a.empty() && !b.empty());
  Cut_distance result;
  result.diagonal = internal::bounding_box_diagonal(first, first_vpm);
  if(a.empty() || b.empty() || !(result.diagonal > 0.))
  {
    result.hausdorff = result.mean = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  const double spacing = relative_spacing * result.diagonal;
  double sum_ab = 0., sum_ba = 0.;
  std::size_t count_ab = 0, count_ba = 0;
  result.hausdorff_first_to_second = internal::one_sided_distance(a, b, spacing, sum_ab, count_ab) / result.diagonal;
  result.hausdorff_second_to_first = internal::one_sided_distance(b, a, spacing, sum_ba, count_ba) / result.diagonal;
  result.hausdorff = (std::max)(result.hausdorff_first_to_second, result.hausdorff_second_to_first);
  result.mean = 0.5 * (sum_ab / double(count_ab) + sum_ba / double(count_ba)) / result.diagonal;
  result.samples = count_ab + count_ba;
  return result;
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_MEASURE_CUT_H
