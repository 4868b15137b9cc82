// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

/// \file compute_cut_graph_atlas.h
/// The pipeline for a mesh of several connected components: each component is cut open into a disk
/// and unfolded on its own (`Cut_graph_family`, as `compute_cut_graph()` does for one), and the
/// charts are packed without overlap into the unit square, each scaled to its 3D area, with a margin
/// between them and to the square's sides, as texture-atlas generators do.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CUT_GRAPH_ATLAS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CUT_GRAPH_ATLAS_H

#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// The choices of `compute_cut_graph_atlas()`: the member of the family computed for every
/// component (or the best of several members), and the packing.
struct Cut_graph_atlas_options
{
  /// The member computed for every component when `members` is empty.
  Cut_graph_options cut;
  /// The levels of the Reeb graph of every component.
  Reeb_graph_options reeb;
  /// If not empty, each component computes these members and keeps the best by `criterion`
  /// (`Cut_graph_family::compute_best`); otherwise the single member `cut`.
  std::vector<Cut_graph_options> members;
  /// What "best" means when `members` is not empty.
  Member_criterion criterion = Member_criterion::cut_length;
  /// Gap between two charts and between a chart and the sides of the unit square, as a fraction
  /// of the square's side; in [0, 0.25).
  double margin = 0.01;
};

/// One chart of an atlas: a connected component of the input, its cut-graph and unfolding, and
/// where the packing put it (`packed = scale * R(uv) + translation`, R a rotation by 0 or 90
/// degrees, so orientation is kept).
template <class TriangleMesh>
struct Cut_graph_chart
{
  /// The scalar field's map on `component`.
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<double> >::type Field_map;
  /// The family of the component.
  typedef Cut_graph_family<TriangleMesh, Field_map> Family;
  /// A member's result.
  typedef Cut_graph_result<TriangleMesh> Result;
  /// The UV point type.
  typedef typename Result::Point_2 Point_2;

  /// The component, as a mesh of its own; its k-th vertex (in `vertices()` order) is vertex
  /// `input_vertices[k]` (an index in the order of `vertices(input)`) of the input.
  TriangleMesh component;
  /// The input index of each vertex of `component`.
  std::vector<std::size_t> input_vertices;
  /// The scalar field on `component` and the family built on it (its Reeb graph).
  Field_map field;
  /// The family built on `field` (its Reeb graph is shared by the members tried).
  std::unique_ptr<Family> family;
  /// The member kept, and the figures of every member tried (empty without a selection).
  Result result;
  /// The figures of every member tried (empty without a selection).
  std::vector<Member_summary> members;
  /// The index in `members` of the member kept.
  std::size_t selected_member = 0;
  ///@{
  /// The 3D area of the component and the area of its unfolding (before the packing).
  double area = 0., uv_area = 0.;
  ///@}
  /// The packing's scale of the chart's UVs.
  double scale = 1.;
  /// Whether the packing turned the chart by 90 degrees.
  bool rotated = false;
  /// The packing's translation.
  Point_2 translation = Point_2(0, 0);

  /// The packed position of an unfolded point `p` of `result`.
  Point_2 packed(const Point_2& p) const
  {
    const double u = rotated ? -CGAL::to_double(p.y()) : CGAL::to_double(p.x());
    const double v = rotated ? CGAL::to_double(p.x()) : CGAL::to_double(p.y());
    return Point_2(scale * u + CGAL::to_double(translation.x()), scale * v + CGAL::to_double(translation.y()));
  }
};

/// The result of `compute_cut_graph_atlas()`: one chart per connected component (in the order of
/// `PMP::connected_components`: by smallest face), and the packed atlas as one mesh.
template <class TriangleMesh>
struct Cut_graph_atlas
{
  /// A chart.
  typedef Cut_graph_chart<TriangleMesh> Chart;
  /// The UV point type.
  typedef typename Chart::Point_2 Point_2;
  /// The graph traits of the mesh.
  typedef boost::graph_traits<TriangleMesh> GT;
  /// Halfedge type of the mesh.
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  /// Edge type of the mesh.
  typedef typename GT::edge_descriptor edge_descriptor;

  /// Held by pointer: a result is not moved (its label maps refer to the meshes it holds).
  std::vector<std::unique_ptr<Chart> > charts;
  /// The refined surfaces of the charts, chart after chart, as one mesh; its seam edges (γ of every
  /// chart); and the packed UV of each corner in the convention of `Cut_graph_result::uv`:
  /// `uv[k]` belongs to the k-th halfedge of `halfedges(refined_mesh)`, border halfedges get (0, 0).
  TriangleMesh refined_mesh;
  /// The seam edges of `refined_mesh` (the cut-graph of every chart).
  std::vector<edge_descriptor> seam_edges;
  /// The packed UV of each corner of `refined_mesh`, by halfedge index.
  std::vector<Point_2> uv;
  /// The charts' cut-graphs as 3D polylines, chart after chart.
  std::vector<std::vector<typename Cut_graph_result<TriangleMesh>::Point_3> > polylines;

  /// Copies `uv` into a writable halfedge property map of `refined_mesh`. O(n).
  template <class CornerUVMap>
  void copy_uv(CornerUVMap uv_map) const
  {
    std::size_t k = 0;
    for(halfedge_descriptor h : halfedges(refined_mesh))
      put(uv_map, h, uv.at(k++));
  }
};

namespace internal {

// Splits `tm` into one mesh per connected component, with the input index of each vertex. O(n).
template <class TriangleMesh>
void split_into_charts(const TriangleMesh& tm, std::vector<std::unique_ptr<Cut_graph_chart<TriangleMesh> > >& charts)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename Cut_graph_result<TriangleMesh>::Point_3 Point_3;
  namespace PMP = CGAL::Polygon_mesh_processing;
  auto face_component = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  const std::size_t count = PMP::connected_components(tm, face_component);
  auto vertex_index = CGAL::get_initialized_vertex_index_map(tm);
  auto vpm = get(CGAL::vertex_point, tm);
  const std::size_t unset = std::size_t(-1);
  std::vector<std::size_t> local(num_vertices(tm), unset);
  std::vector<std::vector<Point_3> > points(count);
  std::vector<std::vector<std::vector<std::size_t> > > polygons(count);
  charts.clear();
  for(std::size_t c = 0; c < count; ++c)
    charts.emplace_back(new Cut_graph_chart<TriangleMesh>());
  for(typename GT::face_descriptor f : faces(tm))
  {
    const std::size_t c = get(face_component, f);
    std::vector<std::size_t> polygon;
    for(typename GT::vertex_descriptor v : vertices_around_face(halfedge(f, tm), tm))
    {
      const std::size_t i = get(vertex_index, v);
      if(local[i] == unset)
      {
        local[i] = points[c].size();
        points[c].push_back(get(vpm, v));
        charts[c]->input_vertices.push_back(i);
      }
      polygon.push_back(local[i]);
    }
    polygons[c].push_back(std::move(polygon));
  }
  for(std::size_t c = 0; c < count; ++c)
  {
    PMP::polygon_soup_to_polygon_mesh(points[c], polygons[c], charts[c]->component);
    std::vector<Point_3>().swap(points[c]);
    std::vector<std::vector<std::size_t> >().swap(polygons[c]);
  }
}

// The area of the unfolding of `result` (the sum of its UV triangles' signed areas).
template <class TriangleMesh>
double unfolded_area(const Cut_graph_result<TriangleMesh>& result)
{
  const TriangleMesh& refined = result.cut_graph.refined_mesh;
  auto uv = get(CGAL::dynamic_halfedge_property_t<typename Cut_graph_result<TriangleMesh>::Point_2>(), refined);
  result.copy_uv(uv);
  double area = 0.;
  for(auto f : faces(refined))
  {
    const auto h = halfedge(f, refined);
    const auto a = get(uv, h), b = get(uv, next(h, refined)), c = get(uv, prev(h, refined));
    area += 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
  }
  return area;
}

// The bounding box {min u, min v, max u, max v} of a chart's unfolding after its rotation.
template <class Chart>
std::array<double, 4> rotated_box(const Chart& chart)
{
  std::array<double, 4> box{{1e300, 1e300, -1e300, -1e300}};
  const auto& refined = chart.result.cut_graph.refined_mesh;
  std::size_t k = 0;
  for(auto h : halfedges(refined))
  {
    const auto& p = chart.result.uv[k++];
    if(is_border(h, refined)) continue;
    const double u = chart.rotated ? -p.y() : p.x(), v = chart.rotated ? p.x() : p.y();
    box = {{(std::min)(box[0], u), (std::min)(box[1], v), (std::max)(box[2], u), (std::max)(box[3], v)}};
  }
  return box;
}

// Shelf packing of boxes of sizes (width, height), sorted by decreasing height, in rows about
// `row_width` wide, with `gap` between boxes. Writes each box's lower-left corner; returns the
// extent {width, height} of the layout. Deterministic (ties by index).
inline std::array<double, 2> pack_shelves(const std::vector<std::array<double, 2> >& sizes, double gap,
                                          std::vector<std::array<double, 2> >& corners)
{
  std::vector<std::size_t> order(sizes.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sizes[a][1] > sizes[b][1]; });
  double total = 0., widest = 0.;
  for(const auto& s : sizes)
  {
    total += (s[0] + gap) * (s[1] + gap);
    widest = (std::max)(widest, s[0]);
  }
  const double row_width = (std::max)(widest, std::sqrt(total));
  corners.assign(sizes.size(), {{0., 0.}});
  double x = 0., y = 0., shelf_height = 0., width = 0.;
  for(std::size_t i : order)
  {
    if(x > 0. && x + sizes[i][0] > row_width)
    {
      y += shelf_height + gap;
      x = 0.;
      shelf_height = 0.;
    }
    corners[i] = {{x, y}};
    width = (std::max)(width, x + sizes[i][0]);
    shelf_height = (std::max)(shelf_height, sizes[i][1]);
    x += sizes[i][0] + gap;
  }
  return {{width, y + shelf_height}};
}

// Packs the charts into the unit square: each scaled so that its UV area is its 3D area, turned
// so that it is wider than tall, shelf-packed, then all scaled together to fit [margin, 1 - margin]^2
// with at least `margin` between two charts (when that is possible at all: with k charts to a shelf,
// k margins must fit in the side; otherwise the gap is what 64 rounds of the fixed point reach).
template <class TriangleMesh>
void pack_charts(std::vector<std::unique_ptr<Cut_graph_chart<TriangleMesh> > >& charts, double margin)
{
  typedef typename Cut_graph_chart<TriangleMesh>::Point_2 Point_2;
  std::vector<std::array<double, 2> > sizes, corners;
  std::vector<std::array<double, 4> > boxes;
  for(auto& chart : charts)
  {
    chart->scale = std::sqrt(chart->area / chart->uv_area);
    chart->rotated = false;
    std::array<double, 4> box = rotated_box(*chart);
    if(box[3] - box[1] > box[2] - box[0])
    {
      chart->rotated = true;
      box = rotated_box(*chart);
    }
    boxes.push_back(box);
    sizes.push_back({{chart->scale * (box[2] - box[0]), chart->scale * (box[3] - box[1])}});
  }
  // The gap in layout units must be margin / k, k = (1 - 2 margin) / side the final scale: a fixed
  // point in the gap, reached from below since the side grows with the gap.
  double gap = 0.;
  std::array<double, 2> extent = pack_shelves(sizes, gap, corners);
  for(int iteration = 0; iteration < 64; ++iteration)
  {
    const double wanted = margin * (std::max)(extent[0], extent[1]) / (1. - 2. * margin);
    if(gap >= wanted) break;
    gap = wanted * (1. + 1e-9) + 1e-300;
    extent = pack_shelves(sizes, gap, corners);
  }
  const double side = (std::max)(extent[0], extent[1]);
  const double k = (1. - 2. * margin) / side;
  for(std::size_t i = 0; i < charts.size(); ++i)
  {
    Cut_graph_chart<TriangleMesh>& chart = *charts[i];
    chart.translation = Point_2(margin + k * corners[i][0] - k * chart.scale * boxes[i][0],
                                margin + k * corners[i][1] - k * chart.scale * boxes[i][1]);
    chart.scale *= k;
  }
}

// Appends every chart's refined mesh, seam edges, packed UVs and polylines to `atlas`. O(n).
template <class TriangleMesh>
void assemble_atlas(Cut_graph_atlas<TriangleMesh>& atlas)
{
  typedef Cut_graph_atlas<TriangleMesh> Atlas;
  typedef typename Atlas::halfedge_descriptor halfedge_descriptor;
  typedef typename Atlas::Point_2 Point_2;
  auto packed_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), atlas.refined_mesh);
  for(const auto& chart : atlas.charts)
  {
    const TriangleMesh& refined = chart->result.cut_graph.refined_mesh;
    auto chart_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), refined);
    chart->result.copy_uv(chart_uv);
    std::vector<std::pair<halfedge_descriptor, halfedge_descriptor> > h2h;
    CGAL::copy_face_graph(refined, atlas.refined_mesh,
                          parameters::halfedge_to_halfedge_output_iterator(std::back_inserter(h2h)));
    auto seam = get(CGAL::dynamic_edge_property_t<bool>(), refined);
    chart->result.cut_graph.mark_seam_edges(seam);
    for(const auto& pair : h2h)
    {
      put(packed_uv, pair.second, is_border(pair.first, refined) ? Point_2(0, 0)
                                                                   : chart->packed(get(chart_uv, pair.first)));
      if(pair.first == halfedge(edge(pair.first, refined), refined) && get(seam, edge(pair.first, refined)))
        atlas.seam_edges.push_back(edge(pair.second, atlas.refined_mesh));
    }
    atlas.polylines.insert(atlas.polylines.end(), chart->result.cut_graph.polylines.begin(),
                           chart->result.cut_graph.polylines.end());
  }
  atlas.uv.reserve(num_halfedges(atlas.refined_mesh));
  for(halfedge_descriptor h : halfedges(atlas.refined_mesh))
    atlas.uv.push_back(get(packed_uv, h));
}

} // namespace internal

/// \brief Cuts every connected component of `tm` open into a disk along a cut-graph, unfolds it,
/// and packs the charts into the unit square: the pipeline of `compute_cut_graph()` for a mesh of
/// any number of components.
///
/// Each component becomes a mesh of its own (`Cut_graph_chart::component`) on which
/// `field(component, f, input_vertices)` computes the scalar field (`f`: a writable vertex property
/// map of the component, value `double`; `input_vertices`: `Cut_graph_chart::input_vertices`); then the member `options.cut` of its `Cut_graph_family` (or the best
/// of `options.members`) is computed. A closed genus-0 component gets the slit of
/// `compute_cut_graph()`; a component that is already a disk (one triangle, say) is unfolded as it
/// is. The charts are packed as `internal::pack_charts` says: scaled to their 3D areas, disjoint
/// bounding boxes, `options.margin` apart and from the sides of the unit square.
/// A mesh of one component gives one chart, packed the same way.
///
/// Cost: the split O(n), the pipeline of each component, the packing O(n + k log k) for k charts.
/// \tparam FieldFunction a functor
///         `void(const TriangleMesh& component, Field_map f, const std::vector<std::size_t>& input_vertices)`.
/// \throws std::invalid_argument if `options.margin` is outside [0, 0.25), if `tm` has invalid
///         connectivity, a pinched vertex or two edges between the same vertices (`check_mesh()`;
///         the message starts with "the mesh cannot be cut: "), or (from the family) a
///         component is not a manifold triangle mesh without degenerate faces; the message of a
///         component's failure starts with "component K: ".
/// \throws std::runtime_error if a component's unfolding fails ("component K: the unfolding failed: ...").
template <class TriangleMesh, class FieldFunction>
void compute_cut_graph_atlas(const TriangleMesh& tm, FieldFunction field, Cut_graph_atlas<TriangleMesh>& atlas,
                             const Cut_graph_atlas_options& options = Cut_graph_atlas_options())
{
  typedef Cut_graph_chart<TriangleMesh> Chart;
  if(!(options.margin >= 0. && options.margin < 0.25))
    throw std::invalid_argument("compute_cut_graph_atlas: the margin must be in [0, 0.25), not " +
                                std::to_string(options.margin));
  atlas = Cut_graph_atlas<TriangleMesh>();
  if(faces(tm).empty())
    throw std::invalid_argument("the mesh cannot be cut: the mesh has no faces");
  // The split rebuilds each component from its polygons, which must form a polygon mesh.
  for(const Mesh_problem& problem : check_mesh(tm, false))
    if(problem.kind == Mesh_problem::invalid_connectivity || problem.kind == Mesh_problem::non_manifold_vertex ||
       problem.kind == Mesh_problem::multiple_edge)
      throw std::invalid_argument("the mesh cannot be cut: " + problem.message);
  internal::split_into_charts(tm, atlas.charts);
  for(std::size_t c = 0; c < atlas.charts.size(); ++c)
  {
    Chart& chart = *atlas.charts[c];
    const std::string prefix = "component " + std::to_string(c) + ": ";
    try
    {
      chart.field = get(CGAL::dynamic_vertex_property_t<double>(), chart.component);
      field(static_cast<const TriangleMesh&>(chart.component), chart.field,
            static_cast<const std::vector<std::size_t>&>(chart.input_vertices));
      chart.family.reset(new typename Chart::Family(chart.component, chart.field, options.reeb));
      if(options.members.empty())
        chart.family->compute(options.cut, chart.result);
      else
        chart.selected_member = chart.family->compute_best(options.members, options.criterion, chart.result,
                                                            &chart.members);
    }
    catch(const std::invalid_argument& e) { throw std::invalid_argument(prefix + e.what()); }
    catch(const std::exception& e) { throw std::runtime_error(prefix + e.what()); }
    if(chart.result.unfolding.status != Unfolding_status::ok)
      throw std::runtime_error(prefix + "the unfolding failed: " + chart.result.unfolding.message);
    chart.area = CGAL::Polygon_mesh_processing::area(chart.result.cut_graph.refined_mesh);
    chart.uv_area = internal::unfolded_area(chart.result);
    if(!(chart.area > 0. && chart.uv_area > 0.))
      throw std::runtime_error(prefix + "the chart has no area (3D area " + std::to_string(chart.area) +
                               ", unfolded area " + std::to_string(chart.uv_area) + ")");
  }
  internal::pack_charts(atlas.charts, options.margin);
  internal::assemble_atlas(atlas);
}

/// The same, with the scalar field given on `tm` (`f`: a readable vertex property map of `tm`,
/// value `double`): each component takes the values of its vertices.
template <class TriangleMesh, class VertexScalarMap>
void compute_cut_graph_atlas_from_field(const TriangleMesh& tm, VertexScalarMap f, Cut_graph_atlas<TriangleMesh>& atlas,
                                        const Cut_graph_atlas_options& options = Cut_graph_atlas_options())
{
  std::vector<double> values;
  for(auto v : vertices(tm)) values.push_back(get(f, v));
  auto field = [&values](const TriangleMesh& component, auto component_f, const std::vector<std::size_t>& input) {
    std::size_t k = 0;
    for(auto v : vertices(component))
      put(component_f, v, values[input[k++]]);
  };
  compute_cut_graph_atlas(tm, field, atlas, options);
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_COMPUTE_CUT_GRAPH_ATLAS_H
