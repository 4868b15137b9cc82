// Tests of Surface_curve.h: the curves that the package hands out (the contours of
// Reeb_graph_2_manifold, on eight.off and on generated surfaces with boundaries, with Surface_mesh
// and Polyhedron_3) keep the contract of Surface_curve: every point on an edge with t in [0, 1],
// two consecutive points (and the last and the first of a closed curve) on a common face, an open
// curve starting and ending on border edges; the points lie on the contour's level and the curve is
// as long as its node says.

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

// The faces that hold an edge point: those around its vertex at t == 0 or 1, else those of its edge.
template <class TriangleMesh>
std::set<typename boost::graph_traits<TriangleMesh>::face_descriptor>
faces_holding(const TriangleMesh& tm, const SMCG::Edge_point<TriangleMesh>& p)
{
  std::set<typename boost::graph_traits<TriangleMesh>::face_descriptor> result;
  auto add = [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
    if(!is_border(h, tm)) result.insert(face(h, tm));
  };
  if(p.t == 0. || p.t == 1.)
  {
    for(auto h : CGAL::halfedges_around_target(p.t == 0. ? source(p.halfedge, tm) : target(p.halfedge, tm), tm))
      add(h);
  }
  else
  {
    add(p.halfedge);
    add(opposite(p.halfedge, tm));
  }
  return result;
}

template <class TriangleMesh>
void check_contours(const TriangleMesh& tm, const std::string& what)
{
  SCOPED_TRACE(what);
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  SMCG::height_function(tm, f);
  const SMCG::Reeb_graph_2_manifold<TriangleMesh, decltype(f)> graph(tm, f);
  auto point_of = [&](const SMCG::Edge_point<TriangleMesh>& p) {
    const Point_3 a = get(CGAL::vertex_point, tm, source(p.halfedge, tm)), b = get(CGAL::vertex_point, tm, target(p.halfedge, tm));
    return Point_3((1 - p.t) * a.x() + p.t * b.x(), (1 - p.t) * a.y() + p.t * b.y(), (1 - p.t) * a.z() + p.t * b.z());
  };
  std::size_t contours = 0, open = 0;
  for(std::size_t n = 0; n < graph.number_of_nodes(); ++n)
  {
    const auto& node = graph.node(n);
    if(!node.has_contour) continue;
    ++contours;
    const SMCG::Surface_curve<TriangleMesh>& curve = node.contour;
    ASSERT_GE(curve.size(), 2u) << "contour " << n;
    EXPECT_EQ(curve.size(), curve.points.size());
    EXPECT_EQ(curve.is_closed, node.is_closed) << "contour " << n;
    double length = 0.;
    for(std::size_t i = 0; i < curve.size(); ++i)
    {
      const auto& p = curve.points[i];
      ASSERT_NE(p.halfedge, boost::graph_traits<TriangleMesh>::null_halfedge()) << "contour " << n;
      EXPECT_GE(p.t, 0.);
      EXPECT_LE(p.t, 1.);
      const double value = (1 - p.t) * get(f, source(p.halfedge, tm)) + p.t * get(f, target(p.halfedge, tm));
      EXPECT_NEAR(value, node.level, 1e-9) << "contour " << n << " point " << i;
      if(i + 1 == curve.size() && !curve.is_closed) break;
      const auto& q = curve.points[(i + 1) % curve.size()];
      const auto faces_of_p = faces_holding(tm, p), faces_of_q = faces_holding(tm, q);
      bool share = false;
      for(auto face : faces_of_p) share = share || faces_of_q.count(face) > 0;
      EXPECT_TRUE(share) << "contour " << n << ": points " << i << " and " << i + 1 << " lie on no common face";
      length += std::sqrt(CGAL::squared_distance(point_of(p), point_of(q)));
    }
    EXPECT_NEAR(length, node.length, 1e-9 * node.length) << "contour " << n;
    if(!curve.is_closed)
    {
      ++open;
      EXPECT_TRUE(is_border_edge(curve.points.front().halfedge, tm)) << "open contour " << n << " starts inside";
      EXPECT_TRUE(is_border_edge(curve.points.back().halfedge, tm)) << "open contour " << n << " ends inside";
    }
  }
  EXPECT_GT(contours, 0u);
  if(CGAL::is_closed(tm)) EXPECT_EQ(open, 0u) << "an open contour on a closed surface";
}

} // namespace

TEST(Surface_curve, ReebGraphContoursOfAClosedSurfaceKeepTheContract)
{
  Surface_mesh eight;
  ASSERT_TRUE(read_mesh(cgal_data_path("eight.off"), eight));
  check_contours(eight, "eight.off");
  check_contours(convert<Polyhedron>(eight), "eight.off as Polyhedron_3");
}

TEST(Surface_curve, ReebGraphContoursOfABorderedSurfaceKeepTheContract)
{
  const Surface_mesh mesh = generate_surface(2, 3, 4);
  check_contours(mesh, "generated g 2 b 3");
  check_contours(convert<Polyhedron>(mesh), "generated g 2 b 3 as Polyhedron_3");
}
