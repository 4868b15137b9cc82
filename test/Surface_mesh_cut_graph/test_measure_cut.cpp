// Tests of measure_cut.h on analytic cuts (a regular polygon turns by 360 degrees, a straight cut by
// 0, a translated cut lies at the translation's distance), and of the benchmark's reference cut
// (benchmark/Surface_mesh_cut_graph/Tree_cotree_cut.h): on data-set and generated meshes it opens
// the surface into one disk that the package's unfold() maps without a flipped triangle.

// The mesh types come first: CGAL::Seam_mesh calls CGAL::num_edges(tm) etc. with qualified
// names, which only see the overloads declared before it.
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/measure_cut.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/unfold.h>

#include <CGAL/Polygon_mesh_processing/manifoldness.h>

#include "../../benchmark/Surface_mesh_cut_graph/Tree_cotree_cut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using namespace Surface_mesh_cut_graph_test;
using Surface_mesh_cut_graph_benchmark::compute_tree_cotree_cut;

namespace {

// A planar annulus around a fan: a centre, a ring of n vertices at radius 1 and one at radius 2.
Surface_mesh ring_mesh(int n, double z = 0.)
{
  Surface_mesh mesh;
  const auto centre = mesh.add_vertex(Point_3(0., 0., z));
  std::vector<Surface_mesh::Vertex_index> inner, outer;
  for(int k = 0; k < n; ++k)
  {
    const double a = 2. * CGAL_PI * k / n;
    inner.push_back(mesh.add_vertex(Point_3(std::cos(a), std::sin(a), z)));
    outer.push_back(mesh.add_vertex(Point_3(2. * std::cos(a), 2. * std::sin(a), z)));
  }
  for(int k = 0; k < n; ++k)
  {
    const int l = (k + 1) % n;
    mesh.add_face(centre, inner[k], inner[l]);
    mesh.add_face(inner[k], outer[k], outer[l]);
    mesh.add_face(inner[k], outer[l], inner[l]);
  }
  return mesh;
}

// The edges whose two ends both satisfy one of the predicates `lines` (so that a diagonal between
// two lines is not taken).
template <class TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::edge_descriptor>
edges_where(const TriangleMesh& tm, const std::vector<std::function<bool(const Point_3&)> >& lines)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::edge_descriptor> result;
  const auto vpm = get(CGAL::vertex_point, tm);
  for(auto e : edges(tm))
    for(const auto& on_line : lines)
      if(on_line(get(vpm, source(e, tm))) && on_line(get(vpm, target(e, tm)))) { result.push_back(e); break; }
  return result;
}

bool on_unit_circle(const Point_3& p) { return std::abs(p.x() * p.x() + p.y() * p.y() - 1.) < 1e-9; }
bool on_row_1(const Point_3& p) { return p.y() == 1.; }
bool on_row_2(const Point_3& p) { return p.y() == 2.; }
bool on_column_3(const Point_3& p) { return p.x() == 3.; }

template <class TriangleMesh>
class measure_cut_typed : public ::testing::Test {};

typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(measure_cut_typed, Mesh_types);

TYPED_TEST(measure_cut_typed, RegularPolygonTurnsOnceAround)
{
  const int n = 12;
  const TypeParam mesh = convert<TypeParam>(ring_mesh(n));
  const auto cut = edges_where(mesh, {on_unit_circle});
  ASSERT_EQ(cut.size(), std::size_t(n));
  const SMCG::Cut_measures m = SMCG::measure_cut(mesh, cut);
  EXPECT_NEAR(m.total_turning, 360., 1e-9);
  EXPECT_EQ(m.degree_two_vertices, std::size_t(n));
  EXPECT_EQ(m.branch_vertices, 0u);
  EXPECT_EQ(m.end_vertices, 0u);
  EXPECT_EQ(m.near_straight_share, 0.);
  EXPECT_NEAR(m.length, n * 2. * std::sin(CGAL_PI / n), 1e-12);
  EXPECT_NEAR(m.diagonal, 4. * std::sqrt(2.), 1e-12);
  EXPECT_NEAR(m.turning_per_diagonal, 360. * m.diagonal / m.length, 1e-9);
  // The fan's corners at the centre are 360 / n degrees; the annulus has smaller ones.
  EXPECT_GT(m.smallest_angle, 0.);
  EXPECT_LE(m.smallest_angle, 360. / n + 1e-9);
  // At the cut: the faces with a corner on the circle, counted here from the points.
  auto vpm = get(CGAL::vertex_point, mesh);
  double at_cut = 180.;
  for(auto f : faces(mesh))
  {
    bool touches = false;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) touches |= on_unit_circle(get(vpm, v));
    if(!touches) continue;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
    {
      const auto u = get(vpm, source(h, mesh)) - get(vpm, target(h, mesh));
      const auto w = get(vpm, target(next(h, mesh), mesh)) - get(vpm, target(h, mesh));
      at_cut = std::min(at_cut, std::acos(u * w / std::sqrt(u.squared_length() * w.squared_length())) * 180. / CGAL_PI);
    }
  }
  EXPECT_NEAR(m.smallest_angle_at_cut, at_cut, 1e-9);
  EXPECT_GE(m.smallest_angle_at_cut, m.smallest_angle);
  EXPECT_EQ(SMCG::measure_cut(mesh, std::vector<typename boost::graph_traits<TypeParam>::edge_descriptor>()).smallest_angle_at_cut, 180.);
}

TYPED_TEST(measure_cut_typed, StraightCutDoesNotTurnAndBranchesAreCounted)
{
  const TypeParam mesh = convert<TypeParam>(generate_strip(6, 4));
  const auto row = edges_where(mesh, {on_row_2});
  const SMCG::Cut_measures straight = SMCG::measure_cut(mesh, row);
  EXPECT_EQ(straight.cut_edges, 6u);
  EXPECT_DOUBLE_EQ(straight.length, 6.);
  EXPECT_EQ(straight.total_turning, 0.);
  EXPECT_EQ(straight.turning_per_diagonal, 0.);
  EXPECT_EQ(straight.degree_two_vertices, 5u);
  EXPECT_EQ(straight.near_straight_share, 1.);
  EXPECT_EQ(straight.end_vertices, 2u);
  EXPECT_NEAR(straight.smallest_angle, 45., 1e-9);

  // A cross: the row and the column x = 3 meet at a vertex of cut-degree 4 and have 4 ends.
  const auto cross = edges_where(mesh, {on_row_2, on_column_3});
  const SMCG::Cut_measures branched = SMCG::measure_cut(mesh, cross);
  EXPECT_EQ(branched.cut_edges, 10u);
  EXPECT_EQ(branched.branch_vertices, 1u);
  EXPECT_EQ(branched.end_vertices, 4u);
  EXPECT_EQ(branched.total_turning, 0.);

  // An L-shaped cut turns once by 90 degrees: the column x = 0 up to y = 2, then the row y = 2.
  const auto corner = edges_where(mesh, {[](const Point_3& p) { return p.x() == 0. && p.y() <= 2.; }, on_row_2});
  const SMCG::Cut_measures turning = SMCG::measure_cut(mesh, corner);
  EXPECT_NEAR(turning.total_turning, 90., 1e-9);
  EXPECT_EQ(turning.end_vertices, 2u);
  EXPECT_EQ(turning.branch_vertices, 0u);
  auto marked = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  for(auto e : edges(mesh)) put(marked, e, false);
  for(auto e : corner) put(marked, e, true);
  EXPECT_EQ(SMCG::cut_edges_of(mesh, marked).size(), corner.size());
}

TYPED_TEST(measure_cut_typed, DistanceToItselfIsZeroAndToATranslateIsTheTranslation)
{
  const TypeParam mesh = convert<TypeParam>(ring_mesh(16));
  const auto cut = edges_where(mesh, {on_unit_circle});
  const SMCG::Cut_distance self = SMCG::cut_distance(mesh, cut, mesh, cut);
  EXPECT_LT(self.hausdorff, 1e-12); // the AABB tree's closest points are exact up to rounding
  EXPECT_LT(self.mean, 1e-12);
  EXPECT_GT(self.samples, 2000u); // dense: the loop is about 1.1 diagonals long

  // The same ring lifted by t along the normal of its plane: every point is at distance t.
  const double t = 0.25;
  const TypeParam lifted = convert<TypeParam>(ring_mesh(16, t));
  const auto lifted_cut = edges_where(lifted, {on_unit_circle});
  const SMCG::Cut_distance d = SMCG::cut_distance(mesh, cut, lifted, lifted_cut);
  EXPECT_NEAR(d.hausdorff * d.diagonal, t, 1e-9);
  EXPECT_NEAR(d.mean * d.diagonal, t, 1e-9);

  // Two parallel rows of a grid, one unit apart and of equal extent.
  const TypeParam grid = convert<TypeParam>(generate_strip(6, 4));
  const auto row1 = edges_where(grid, {on_row_1});
  const auto row2 = edges_where(grid, {on_row_2});
  const SMCG::Cut_distance rows = SMCG::cut_distance(grid, row1, grid, row2);
  EXPECT_NEAR(rows.hausdorff, 1. / std::sqrt(52.), 1e-12);
  EXPECT_NEAR(rows.mean, 1. / std::sqrt(52.), 1e-12);
  // A row against the cross through it: from the cross's column the farthest point is 2 away.
  const auto cross = edges_where(grid, {on_row_2, on_column_3});
  const SMCG::Cut_distance one_sided = SMCG::cut_distance(grid, row2, grid, cross);
  EXPECT_LT(one_sided.hausdorff_first_to_second, 1e-12);
  EXPECT_NEAR(one_sided.hausdorff_second_to_first * one_sided.diagonal, 2., 1e-12);
}

// Cuts `mesh` with the tree-cotree cut and unfolds it; checks the disk, the unfolding and the
// number of leftover edges against the topology.
template <class TriangleMesh>
void expect_tree_cotree_cut_opens_a_disk(const TriangleMesh& mesh, const std::string& name)
{
  SCOPED_TRACE(name);
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
  ASSERT_EQ(topology.components, 1u);
  const auto cut = compute_tree_cotree_cut(mesh);
  const std::size_t b = topology.boundaries, g = std::size_t(topology.genus);
  EXPECT_EQ(cut.leftover_edges, b == 0 ? 2 * g : 2 * g + b - 1);
  auto seam = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  for(auto e : edges(mesh)) put(seam, e, false);
  for(auto e : cut.seam_edges) put(seam, e, true);
  auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), mesh);
  const SMCG::Unfolding_result unfolding = SMCG::unfold(mesh, seam, uv);
  ASSERT_TRUE(unfolding.ok()) << unfolding.message;
  EXPECT_TRUE(unfolding.topology.is_disk());
  EXPECT_EQ(unfolding.topology.euler_characteristic, 1);
  EXPECT_EQ(unfolding.topology.boundaries, 1u);
  EXPECT_EQ(unfolding.distortion.flipped_triangles, 0u);

  // No dangling edge: every seam vertex off the boundary has cut-degree >= 2, except the two
  // ends of the slit of a closed genus-0 surface.
  const SMCG::Cut_measures measures = SMCG::measure_cut(mesh, cut.seam_edges);
  EXPECT_NEAR(measures.length, cut.length, 1e-9 * cut.length);
  if(b == 0) EXPECT_EQ(measures.end_vertices, g == 0 ? 2u : 0u);
}

TEST(Tree_cotree_cut, DataSetMeshesOfGenusOneToMoreThanFourOpenIntoOneDisk)
{
  // Triangle meshes; polygon_mesh also has 14 boundaries, two of which touch at a vertex as CGAL's
  // reader builds it: that vertex is split (the tree-cotree cut needs a manifold mesh).
  const std::vector<std::pair<std::string, long> > meshes = {
    {"pinion.off", 1}, {"eight.off", 2}, {"elephant.off", 3}, {"polygon_mesh.off", 4}, {"couplingdown.off", 9},
    {"cheese.off", 133}};
  for(const auto& entry : meshes)
  {
    Surface_mesh mesh;
    ASSERT_TRUE(read_mesh(cgal_data_path(entry.first), mesh)) << entry.first;
    CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices(mesh);
    ASSERT_EQ(SMCG::compute_mesh_topology(mesh).genus, entry.second) << entry.first;
    expect_tree_cotree_cut_opens_a_disk(mesh, entry.first);
  }
}

template <class TriangleMesh>
class Tree_cotree_cut_typed : public ::testing::Test {};
TYPED_TEST_SUITE(Tree_cotree_cut_typed, Mesh_types);

TYPED_TEST(Tree_cotree_cut_typed, GeneratedSurfacesWithBoundariesOpenIntoOneDisk)
{
  for(int genus : {0, 1, 2, 5})
    for(int boundaries : {0, 1, 3})
      expect_tree_cotree_cut_opens_a_disk(convert<TypeParam>(generate_surface(genus, boundaries, 4)),
                                          "generated genus " + std::to_string(genus) + ", " +
                                          std::to_string(boundaries) + " boundaries");
}

} // namespace
