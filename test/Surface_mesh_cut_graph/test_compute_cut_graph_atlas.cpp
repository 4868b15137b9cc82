// Tests of compute_cut_graph_atlas.h: a mesh of several components (generated ones of genus 0, 1
// and 2 with and without boundary, one lone triangle; CGAL's blobby_3cc) becomes one chart per
// component, each a disk with the component's topology and no flipped triangle, packed into the
// unit square with the margin between charts, each chart scaled to its 3D area. On Surface_mesh and
// Polyhedron_3.

// The mesh types first: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph_atlas.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <tuple>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

// The union of `parts`, the k-th moved by (3 k times its size, 0, 0) so that they do not touch.
Surface_mesh disjoint_union(const std::vector<Surface_mesh>& parts)
{
  Surface_mesh all;
  double offset = 0.;
  for(const Surface_mesh& part : parts)
  {
    const CGAL::Bbox_3 box = PMP::bbox(part);
    const double shift = offset - box.xmin();
    Surface_mesh moved = part;
    for(auto v : vertices(moved))
      moved.point(v) = Point_3(moved.point(v).x() + shift, moved.point(v).y(), moved.point(v).z());
    CGAL::copy_face_graph(moved, all);
    offset += 2. * (box.xmax() - box.xmin()) + 1.;
  }
  return all;
}

Surface_mesh one_triangle()
{
  Surface_mesh mesh;
  mesh.add_face(mesh.add_vertex(Point_3(0, 0, 0)), mesh.add_vertex(Point_3(1, 0, 0)), mesh.add_vertex(Point_3(0, 2, 0.5)));
  return mesh;
}

struct Height_field
{
  template <class TriangleMesh, class FieldMap>
  void operator()(const TriangleMesh& component, FieldMap f, const std::vector<std::size_t>&) const
  {
    SMCG::height_function(component, f);
  }
};

// The faces of the atlas over its (vertex, UV) corners: one disk per chart means as many components
// as charts, each of Euler characteristic 1 with one boundary.
template <class TriangleMesh>
SMCG::Mesh_topology topology_over_uv(const SMCG::Cut_graph_atlas<TriangleMesh>& atlas)
{
  const TriangleMesh& mesh = atlas.refined_mesh;
  auto uv = get(CGAL::dynamic_halfedge_property_t<typename SMCG::Cut_graph_atlas<TriangleMesh>::Point_2>(), mesh);
  atlas.copy_uv(uv);
  auto vertex_index = CGAL::get_initialized_vertex_index_map(mesh);
  std::map<std::tuple<std::size_t, double, double>, std::size_t> corner_index;
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  for(auto f : faces(mesh))
  {
    std::vector<std::size_t> polygon;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
    {
      const auto p = get(uv, h);
      const auto key = std::make_tuple(std::size_t(get(vertex_index, target(h, mesh))), p.x(), p.y());
      auto it = corner_index.find(key);
      if(it == corner_index.end())
      {
        it = corner_index.emplace(key, points.size()).first;
        points.emplace_back(p.x(), p.y(), 0.);
      }
      polygon.push_back(it->second);
    }
    polygons.push_back(polygon);
  }
  Surface_mesh over_uv;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, over_uv);
  return SMCG::compute_mesh_topology(over_uv);
}

// Every invariant of an atlas of `input`: one disk per component with its topology, the refined
// surface keeps the area, no flipped triangle, the charts inside [margin, 1 - margin]^2 with disjoint
// boxes at least `margin` apart, and the same ratio of UV area to 3D area for every chart.
template <class TriangleMesh>
void check_atlas(const TriangleMesh& input, const SMCG::Cut_graph_atlas<TriangleMesh>& atlas, double margin)
{
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(input);
  ASSERT_EQ(atlas.charts.size(), topology.components);
  long genus = 0;
  for(const auto& chart : atlas.charts)
  {
    EXPECT_TRUE(chart->result.disk_topology.is_disk());
    EXPECT_EQ(chart->result.glued_schema.genus, chart->result.input_topology.genus);
    EXPECT_EQ(chart->result.unfolding.distortion.flipped_triangles, 0u);
    genus += chart->result.input_topology.genus;
  }
  EXPECT_EQ(genus, topology.genus);
  const SMCG::Mesh_topology refined = SMCG::compute_mesh_topology(atlas.refined_mesh);
  EXPECT_EQ(refined.components, topology.components);
  EXPECT_EQ(refined.genus, topology.genus);
  EXPECT_EQ(refined.boundaries, topology.boundaries);
  EXPECT_NEAR(PMP::area(atlas.refined_mesh), PMP::area(input), 1e-9 * PMP::area(input));
  const SMCG::Mesh_topology over_uv = topology_over_uv(atlas);
  EXPECT_EQ(over_uv.components, topology.components);
  EXPECT_EQ(over_uv.boundaries, topology.components);
  EXPECT_EQ(over_uv.euler_characteristic, static_cast<long>(topology.components));

  // Boxes, flips and area ratios from the packed UV.
  const TriangleMesh& mesh = atlas.refined_mesh;
  auto uv = get(CGAL::dynamic_halfedge_property_t<typename SMCG::Cut_graph_atlas<TriangleMesh>::Point_2>(), mesh);
  atlas.copy_uv(uv);
  std::vector<std::array<double, 4> > boxes;
  std::vector<double> ratios;
  auto face = faces(mesh).begin();
  for(const auto& chart : atlas.charts)
  {
    std::array<double, 4> box{{1e300, 1e300, -1e300, -1e300}};
    double uv_area = 0.;
    for(std::size_t k = 0; k < num_faces(chart->result.cut_graph.refined_mesh); ++k, ++face)
    {
      const auto h = halfedge(*face, mesh);
      const auto a = get(uv, h), b = get(uv, next(h, mesh)), c = get(uv, prev(h, mesh));
      const double area = 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
      EXPECT_GT(area, 0.);
      uv_area += area;
      for(const auto& p : {a, b, c})
        box = {{std::min(box[0], p.x()), std::min(box[1], p.y()), std::max(box[2], p.x()), std::max(box[3], p.y())}};
    }
    boxes.push_back(box);
    ratios.push_back(uv_area / chart->area);
  }
  const double tolerance = 1e-9;
  for(std::size_t i = 0; i < boxes.size(); ++i)
  {
    EXPECT_GE(boxes[i][0], margin - tolerance);
    EXPECT_GE(boxes[i][1], margin - tolerance);
    EXPECT_LE(boxes[i][2], 1. - margin + tolerance);
    EXPECT_LE(boxes[i][3], 1. - margin + tolerance);
    EXPECT_NEAR(ratios[i], ratios[0], 1e-6 * ratios[0]);
    for(std::size_t j = 0; j < i; ++j)
    {
      const double gap = std::max(std::max(boxes[j][0] - boxes[i][2], boxes[i][0] - boxes[j][2]),
                                  std::max(boxes[j][1] - boxes[i][3], boxes[i][1] - boxes[j][3]));
      EXPECT_GE(gap, margin - tolerance) << "charts " << j << " and " << i;
    }
  }
}

template <class TriangleMesh>
class compute_cut_graph_atlas_typed : public ::testing::Test {};

typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(compute_cut_graph_atlas_typed, Mesh_types);

} // namespace

TYPED_TEST(compute_cut_graph_atlas_typed, GeneratedComponentsOfGenusZeroOneTwoAndALoneTriangle)
{
  typedef TypeParam Mesh;
  const Surface_mesh parts = disjoint_union({generate_surface(1, 0, 4), generate_surface(2, 1, 4),
                                             generate_surface(0, 0, 3), one_triangle(), generate_surface(0, 2, 4)});
  const Mesh input = convert<Mesh>(parts);
  ASSERT_EQ(SMCG::compute_mesh_topology(input).components, 5u);
  for(double margin : {0.01, 0.05})
  {
    SMCG::Cut_graph_atlas<Mesh> atlas;
    SMCG::Cut_graph_atlas_options options;
    options.margin = margin;
    SMCG::compute_cut_graph_atlas(input, Height_field(), atlas, options);
    check_atlas(input, atlas, margin);
  }
}

TYPED_TEST(compute_cut_graph_atlas_typed, BlobbyWithThreeComponentsAndAFieldGivenOnTheWholeMesh)
{
  typedef TypeParam Mesh;
  Mesh input;
  ASSERT_TRUE(read_mesh(cgal_data_path("blobby_3cc.off"), input));
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), input);
  SMCG::height_function(input, f);
  SMCG::Cut_graph_atlas<Mesh> atlas;
  SMCG::compute_cut_graph_atlas_from_field(input, f, atlas);
  check_atlas(input, atlas, SMCG::Cut_graph_atlas_options().margin);
  // Each component's field holds the values of its vertices in the input.
  std::vector<double> values;
  for(auto v : vertices(input)) values.push_back(get(f, v));
  for(const auto& chart : atlas.charts)
  {
    std::size_t k = 0;
    for(auto v : vertices(chart->component))
      EXPECT_EQ(get(chart->field, v), values[chart->input_vertices[k++]]);
  }
}

TEST(compute_cut_graph_atlas, ABadMarginAndAFailingComponentAreNamed)
{
  const Surface_mesh input = disjoint_union({generate_surface(1, 0, 3), one_triangle()});
  SMCG::Cut_graph_atlas<Surface_mesh> atlas;
  SMCG::Cut_graph_atlas_options options;
  options.margin = 0.3;
  EXPECT_THROW(SMCG::compute_cut_graph_atlas(input, Height_field(), atlas, options), std::invalid_argument);
  // A component whose field cannot be computed: the message names it.
  auto failing = [](const Surface_mesh& component, auto f, const std::vector<std::size_t>&) {
    if(num_faces(component) == 1) throw std::invalid_argument("no field on a triangle");
    SMCG::height_function(component, f);
  };
  try
  {
    SMCG::compute_cut_graph_atlas(input, failing, atlas);
    ADD_FAILURE() << "the failing field was not reported";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()), "component 1: no field on a triangle");
  }
}

TEST(compute_cut_graph_atlas, AMeshItsComponentsCannotBeSplitFromIsRefusedWithTheVertex)
{
  // Two triangles on one vertex (a bow tie): the vertex belongs to two fans, which a component
  // rebuilt from its polygons cannot hold.
  const Surface_mesh pinched = bow_tie();
  ASSERT_EQ(num_faces(pinched), 2u);
  SMCG::Cut_graph_atlas<Surface_mesh> atlas;
  try
  {
    SMCG::compute_cut_graph_atlas(pinched, Height_field(), atlas);
    ADD_FAILURE() << "the pinched vertex was not reported";
  }
  catch(const std::invalid_argument& error)
  {
    EXPECT_EQ(std::string(error.what()), "the mesh cannot be cut: vertex 0 is non-manifold (pinched)");
  }
}
