// Tests of Mesh_topology.h: counts, Euler characteristic, boundaries, components and genus on
// generated meshes of genus 0..5 with 0..4 boundaries (Surface_mesh and Polyhedron_3), and the
// checks for input the pipeline cannot take.

#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <limits>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

template <class TriangleMesh>
class Mesh_topology_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(Mesh_topology_typed, Mesh_types);

TYPED_TEST(Mesh_topology_typed, GeneratedMeshesHaveTheChosenGenusAndBoundaries)
{
  for(int genus = 0; genus <= 5; ++genus)
    for(int boundaries = 0; boundaries <= 4; ++boundaries)
    {
      const TypeParam mesh = convert<TypeParam>(generate_surface(genus, boundaries, 4));
      const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
      SCOPED_TRACE("genus " + std::to_string(genus) + ", boundaries " + std::to_string(boundaries));
      EXPECT_EQ(topology.genus, genus);
      EXPECT_EQ(topology.boundaries, std::size_t(boundaries));
      EXPECT_EQ(topology.components, 1u);
      EXPECT_EQ(topology.euler_characteristic, 2 - 2 * genus - boundaries);
      EXPECT_EQ(long(topology.vertices) - long(topology.edges) + long(topology.faces),
                topology.euler_characteristic);
      EXPECT_EQ(topology.vertices, std::size_t(num_vertices(mesh)));
      EXPECT_EQ(topology.faces, std::size_t(num_faces(mesh)));
      EXPECT_EQ(topology.is_closed(), boundaries == 0);
      EXPECT_TRUE(SMCG::check_mesh(mesh).empty()) << SMCG::check_mesh(mesh).front().message;
    }
}

TYPED_TEST(Mesh_topology_typed, SeveralComponentsAreCountedSeparately)
{
  TypeParam mesh = convert<TypeParam>(generate_surface(2, 1, 4));
  const TypeParam second = convert<TypeParam>(generate_surface(1, 3, 4));
  CGAL::copy_face_graph(second, mesh);
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
  EXPECT_EQ(topology.components, 2u);
  EXPECT_EQ(topology.genus, 3);
  EXPECT_EQ(topology.boundaries, 4u);
  ASSERT_EQ(topology.genus_per_component.size(), 2u);
  EXPECT_EQ(topology.genus_per_component[0] + topology.genus_per_component[1], 3);
  EXPECT_FALSE(topology.is_disk());
  const auto problems = SMCG::check_mesh(mesh);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].kind, SMCG::Mesh_problem::several_components);
  EXPECT_TRUE(SMCG::check_mesh(mesh, false).empty());
}

TYPED_TEST(Mesh_topology_typed, ASingleTriangleIsADisk)
{
  TypeParam mesh;
  CGAL::make_triangle(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), mesh);
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
  EXPECT_TRUE(topology.is_disk());
  EXPECT_EQ(topology.genus, 0);
}

TYPED_TEST(Mesh_topology_typed, UnsupportedInputIsReportedWithItsElement)
{
  {
    TypeParam empty;
    const auto problems = SMCG::check_mesh(empty);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, SMCG::Mesh_problem::empty_mesh);
  }
  {
    TypeParam quad;
    CGAL::make_quad(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0), quad);
    const auto problems = SMCG::check_mesh(quad);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, SMCG::Mesh_problem::non_triangle_face);
    EXPECT_NE(problems[0].message.find("face 0"), std::string::npos);
  }
  {
    TypeParam degenerate;
    CGAL::make_triangle(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(2, 0, 0), degenerate);
    const auto problems = SMCG::check_mesh(degenerate);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, SMCG::Mesh_problem::degenerate_face);
  }
  {
    TypeParam infinite;
    const double inf = std::numeric_limits<double>::infinity();
    CGAL::make_triangle(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, inf, 0), infinite);
    const auto problems = SMCG::check_mesh(infinite);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems[0].kind, SMCG::Mesh_problem::non_finite_coordinate);
  }
  {
    const Surface_mesh pinched = bow_tie();
    ASSERT_EQ(num_faces(pinched), 2u);
    const TypeParam mesh = convert<TypeParam>(pinched);
    const auto problems = SMCG::check_mesh(mesh);
    bool found = false;
    for(const auto& problem : problems)
      found = found || problem.kind == SMCG::Mesh_problem::non_manifold_vertex;
    EXPECT_TRUE(found);
  }
  {
    // A triangle abc beside a quad axcb on two of its edges; the quad split along its diagonal ac
    // (a valid halfedge mesh) gives a second edge between a and c.
    Surface_mesh twice;
    auto a = twice.add_vertex(Point_3(0, 0, 0)), b = twice.add_vertex(Point_3(1, 0, 0));
    auto c = twice.add_vertex(Point_3(1, 1, 0)), x = twice.add_vertex(Point_3(2, 2, 1));
    ASSERT_NE(twice.add_face(a, b, c), Surface_mesh::null_face());
    const auto quad = twice.add_face(a, x, c, b);
    ASSERT_NE(quad, Surface_mesh::null_face());
    Surface_mesh::Halfedge_index to_a = twice.halfedge(quad), to_c = to_a;
    while(twice.target(to_a) != a) to_a = twice.next(to_a);
    while(twice.target(to_c) != c) to_c = twice.next(to_c);
    CGAL::Euler::split_face(to_a, to_c, twice);
    ASSERT_TRUE(CGAL::is_valid_polygon_mesh(twice));
    const TypeParam mesh = convert<TypeParam>(twice);
    const auto problems = SMCG::check_mesh(mesh);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, SMCG::Mesh_problem::multiple_edge);
    EXPECT_NE(problems[0].message.find("joined by two edges"), std::string::npos) << problems[0].message;
  }
}
