// Tests of internal/Closed_surface_slit.h: the slit that opens a closed genus-0 working disk.

#include <Surface_mesh_cut_graph_test/working_disk.h>

#include <CGAL/Surface_mesh_cut_graph/internal/Closed_surface_slit.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_graph.h>

#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

using namespace Surface_mesh_cut_graph_test;

namespace {

// The slit is a simple edge path; cut open, the sphere is a disk whose word is Γ₁Γ₁⁻¹.
void check_slit(const Surface_mesh& sphere, std::size_t minimum_edges)
{
  Labelled_disk d(sphere);
  const auto path = SMCG::internal::closed_surface_slit(*d.disk, boost::graph_traits<Surface_mesh>::null_vertex());
  ASSERT_GE(path.size(), minimum_edges);
  std::set<Surface_mesh::Vertex_index> seen{source(path.front(), d.mesh)};
  for(std::size_t i = 0; i < path.size(); ++i)
  {
    if(i + 1 < path.size()) { EXPECT_EQ(target(path[i], d.mesh), source(path[i + 1], d.mesh)); }
    EXPECT_TRUE(seen.insert(target(path[i], d.mesh)).second) << "the slit passes twice through a vertex";
  }
  d.disk->cut_and_label(std::vector<std::vector<Surface_mesh::Halfedge_index> >(1, path));
  const SMCG::Mesh_topology t = d.topology();
  EXPECT_TRUE(t.is_disk());
  EXPECT_EQ(t.boundaries, 1u);
  EXPECT_EQ(d.schema().number_of_sides(), 2u) << d.schema().to_string();
  EXPECT_EQ(d.disk->number_of_link_paths(), 1u);
}

} // namespace

TEST(Closed_surface_slit, SphereOpensIntoADisk) { check_slit(generate_surface(0, 0, 4), 2); }

// A tetrahedron's farthest pair is one edge apart: the slit goes round through a third vertex, so
// that the disk has four border edges.
TEST(Closed_surface_slit, TetrahedronGetsATwoEdgeSlit)
{
  Surface_mesh tetrahedron;
  CGAL::make_tetrahedron(Kernel::Point_3(0, 0, 0), Kernel::Point_3(1, 0, 0), Kernel::Point_3(0, 1, 0),
                         Kernel::Point_3(0, 0, 1), tetrahedron);
  check_slit(tetrahedron, 2);
}

// The slit ends at the vertex farthest from its start, by an independent edge-graph Dijkstra, and
// its length is that distance.
TEST(Closed_surface_slit, EndsAtTheFarthestVertexByAShortestPath)
{
  Surface_mesh sphere = generate_surface(0, 0, 5);
  Labelled_disk d(sphere);
  const auto path = SMCG::internal::closed_surface_slit(*d.disk, boost::graph_traits<Surface_mesh>::null_vertex());
  ASSERT_FALSE(path.empty());
  std::vector<Surface_mesh::Vertex_index> by_index(vertices(d.mesh).begin(), vertices(d.mesh).end());
  const SMCG::internal::Edge_graph graph(d.mesh, get(CGAL::vertex_point, d.mesh), get(CGAL::vertex_index, d.mesh), by_index);
  const std::vector<double> distance = graph.distances({std::size_t(source(path.front(), d.mesh))});
  double length = 0.;
  for(auto h : path) length += d.disk->distance(source(h, d.mesh), target(h, d.mesh));
  const double farthest = *std::max_element(distance.begin(), distance.end());
  EXPECT_NEAR(distance[std::size_t(target(path.back(), d.mesh))], farthest, 1e-12 * farthest);
  EXPECT_NEAR(length, farthest, 1e-9 * farthest);
}
