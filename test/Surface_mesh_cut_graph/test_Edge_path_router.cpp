// Tests of internal/Edge_path_router.h: link paths routed by shortest paths on the working disk.

#include <Surface_mesh_cut_graph_test/working_disk.h>

#include <CGAL/Surface_mesh_cut_graph/internal/Edge_path_router.h>

#include <gtest/gtest.h>

#include <limits>
#include <vector>

using namespace Surface_mesh_cut_graph_test;

namespace {

typedef Labelled_disk::Disk Disk;
typedef SMCG::internal::Edge_path_router<Surface_mesh, Labelled_disk::Label_map> Router;

std::vector<Surface_mesh::Vertex_index> base_vertices(const Labelled_disk& d)
{
  std::vector<Surface_mesh::Vertex_index> starts;
  for(auto b : CGAL::halfedges_around_face(d.disk->loops()[0], d.mesh)) starts.push_back(target(b, d.mesh));
  return starts;
}

// The distance from the base loop to the nearest vertex of another loop through interior vertices
// and interior edges, by relaxing every edge until nothing changes (Bellman-Ford, independent of
// the router's Dijkstra).
double nearest_other_loop(const Labelled_disk& d)
{
  const auto loop_of = d.disk->loop_marks();
  std::vector<double> distance(num_vertices(d.mesh), std::numeric_limits<double>::infinity());
  for(auto v : base_vertices(d)) distance[std::size_t(v)] = 0.;
  for(bool changed = true; changed;)
  {
    changed = false;
    for(auto h : halfedges(d.mesh))
    {
      if(!d.disk->is_interior_edge(h)) continue;
      const auto u = source(h, d.mesh), w = target(h, d.mesh);
      const bool expandable = get(loop_of, u) == Disk::npos || get(loop_of, u) == 0;
      const double candidate = distance[std::size_t(u)] + d.disk->distance(u, w);
      if(expandable && !(get(loop_of, u) == 0 && distance[std::size_t(u)] > 0.) && candidate < distance[std::size_t(w)])
      {
        distance[std::size_t(w)] = candidate;
        changed = true;
      }
    }
  }
  double nearest = std::numeric_limits<double>::infinity();
  for(auto v : vertices(d.mesh))
    if(get(loop_of, v) != Disk::npos && get(loop_of, v) != 0) nearest = (std::min)(nearest, distance[std::size_t(v)]);
  return nearest;
}

void check_linked(Labelled_disk& d, const SMCG::Surface_curve<Surface_mesh>& curve, const Router::Route& route,
                  std::size_t boundaries)
{
  EXPECT_EQ(target(curve.points.front().halfedge, d.mesh), route.start);
  EXPECT_EQ(target(curve.points.back().halfedge, d.mesh), route.end);
  EXPECT_NE(route.reached_loop, 0u);
  EXPECT_LT(route.reached_loop, boundaries);
  d.disk->insert_and_cut(std::vector<SMCG::Surface_curve<Surface_mesh> >(1, curve), SMCG::internal::Surgery_options());
  EXPECT_EQ(d.topology().boundaries, boundaries - 1);
  EXPECT_EQ(d.topology().genus, 0);
}

} // namespace

TEST(Edge_path_router, InteriorEdgePathIsTheShortestChord)
{
  for(int boundaries : {2, 3, 5})
  {
    SCOPED_TRACE(boundaries);
    Labelled_disk d(generate_surface(0, boundaries, 6));
    const double expected = nearest_other_loop(d);
    SMCG::Surface_curve<Surface_mesh> curve;
    Router::Route route;
    ASSERT_TRUE(Router(*d.disk).interior_edge_path(base_vertices(d), false, curve, route));
    double length = 0.;
    for(std::size_t i = 0; i + 1 < curve.points.size(); ++i)
    {
      const auto a = target(curve.points[i].halfedge, d.mesh), b = target(curve.points[i + 1].halfedge, d.mesh);
      EXPECT_EQ(curve.points[i + 1].t, 1.);
      if(i > 0) { EXPECT_FALSE(is_border(a, d.mesh)) << "the chord touches a boundary"; }
      length += d.disk->distance(a, b);
    }
    EXPECT_NEAR(length, expected, 1e-9 * expected);
    check_linked(d, curve, route, std::size_t(boundaries));
  }
}

TEST(Edge_path_router, SourceRouteReachesAnotherBoundary)
{
  Labelled_disk d(generate_surface(0, 4, 6));
  const auto s = target(d.disk->loops()[0], d.mesh);
  SMCG::Surface_curve<Surface_mesh> curve;
  Router::Route route;
  ASSERT_TRUE(Router(*d.disk).source_route(std::vector<Surface_mesh::Vertex_index>(1, s), 0.1, curve, route));
  EXPECT_EQ(route.start, s);
  check_linked(d, curve, route, 4);
}
