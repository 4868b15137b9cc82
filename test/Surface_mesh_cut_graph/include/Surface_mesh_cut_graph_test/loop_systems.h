// Loops on the surfaces of the tests of compute_homology_basis.h and compute_canonical_schema.h:
// the halfedge between two vertices given by number, a loop's curve along its vertices, and the
// reference of length, the greedy shortest system of loops of Erickson and Whittlesey (through one
// base point, along the input's edges, with the package's Dijkstra).

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_LOOP_SYSTEMS_H
#define SURFACE_MESH_CUT_GRAPH_TEST_LOOP_SYSTEMS_H

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/compute_homology_basis.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_graph.h>

#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace Surface_mesh_cut_graph_test {

// The halfedge from a to b, or null.
inline Surface_mesh::Halfedge_index halfedge_between(const Surface_mesh& m, std::size_t a, std::size_t b)
{
  typedef Surface_mesh::Vertex_index Vertex;
  return CGAL::halfedge(Vertex(Surface_mesh::size_type(a)), Vertex(Surface_mesh::size_type(b)), m).first;
}

// The loop's curve along its vertices.
inline void run_along_vertices(CGAL::Surface_mesh_cut_graph::Homology_loop& loop)
{
  loop.points.clear();
  for(std::size_t k = 0; k < loop.vertices.size(); ++k)
    loop.points.push_back({loop.vertices[k], loop.vertices[(k + 1) % loop.vertices.size()], 0.});
}

// Length and turning of a system of loops.
struct System_measures
{
  std::size_t loops = 0;
  double length = 0., turning = 0.;
  // Total turning per diagonal of total length (degrees).
  double turning_per_diagonal(double diagonal) const { return length > 0. ? turning / (length / diagonal) : 0.; }
};

// The greedy shortest system of loops through `root` (Erickson and Whittlesey 2005) on a closed
// mesh, along its edges: a shortest-path tree T from the root, a maximum spanning tree of the dual
// graph over the edges not in T (weighed by the loop each closes through T), and the 2g edges left
// in neither, each closing one loop through T.
inline System_measures greedy_system(const Surface_mesh& tm, std::size_t root, double diagonal)
{
  const std::size_t n = tm.number_of_vertices();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, n);
  auto length = [&](Surface_mesh::Edge_index e) { return std::sqrt(CGAL::squared_distance(tm.point(tm.vertex(e, 0)), tm.point(tm.vertex(e, 1)))); };
  CGAL::Surface_mesh_cut_graph::internal::lower_distances({root}, distance, [&](std::size_t v, const auto& relax) {
    for(Surface_mesh::Halfedge_index h : CGAL::halfedges_around_source(Surface_mesh::Vertex_index(Surface_mesh::size_type(v)), tm))
    {
      const std::size_t w = std::size_t(tm.target(h));
      const double before = distance[w];
      relax(w, length(tm.edge(h)));
      if(distance[w] < before) parent[w] = v;
    }
  }, [](std::size_t) {});
  auto in_tree = [&](Surface_mesh::Edge_index e) {
    const std::size_t x = std::size_t(tm.vertex(e, 0)), y = std::size_t(tm.vertex(e, 1));
    return parent[x] == y || parent[y] == x;
  };
  auto loop_length = [&](Surface_mesh::Edge_index e) {
    return distance[std::size_t(tm.vertex(e, 0))] + distance[std::size_t(tm.vertex(e, 1))] + length(e);
  };
  std::vector<Surface_mesh::Edge_index> others;
  for(auto e : edges(tm))
    if(!in_tree(e)) others.push_back(e);
  std::sort(others.begin(), others.end(), [&](auto x, auto y) { return loop_length(x) > loop_length(y); });
  CGAL::Surface_mesh_cut_graph::internal::Disjoint_sets dual(tm.number_of_faces());
  std::vector<std::array<double, 3> > points;
  for(Surface_mesh::Vertex_index v : vertices(tm)) points.push_back({{tm.point(v).x(), tm.point(v).y(), tm.point(v).z()}});
  System_measures result;
  for(auto e : others)
    if(!dual.unite(std::size_t(tm.face(tm.halfedge(e, 0))), std::size_t(tm.face(tm.halfedge(e, 1)))))
    {
      CGAL::Surface_mesh_cut_graph::Homology_loop loop; // root .. x, then y .. back to the root
      for(std::size_t v = std::size_t(tm.vertex(e, 0)); v != n; v = parent[v]) loop.vertices.push_back(v);
      std::reverse(loop.vertices.begin(), loop.vertices.end());
      for(std::size_t v = std::size_t(tm.vertex(e, 1)); v != root; v = parent[v]) loop.vertices.push_back(v);
      run_along_vertices(loop);
      CGAL::Surface_mesh_cut_graph::internal::measure_loop(points, diagonal, loop);
      EXPECT_NEAR(loop.length, loop_length(e), 1e-9 * loop.length);
      ++result.loops;
      result.length += loop.length;
      result.turning += loop.total_turning;
    }
  return result;
}

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_LOOP_SYSTEMS_H
