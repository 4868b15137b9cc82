// Tests of internal/Source_tree_linker.h: every link path through a source point at once, as a
// shortest-path tree of the dual graph.

#include <Surface_mesh_cut_graph_test/working_disk.h>

#include <CGAL/Surface_mesh_cut_graph/internal/Source_tree_linker.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

#include <set>
#include <vector>

using namespace Surface_mesh_cut_graph_test;

TEST(Source_tree_linker, OnePathPerOtherBoundaryFromTheSource)
{
  for(int boundaries : {2, 4, 6})
  {
    SCOPED_TRACE(boundaries);
    Labelled_disk d(generate_surface(0, boundaries, 6));
    const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(d.mesh));
    const auto s = target(d.disk->loops()[0], d.mesh); // on the base loop
    d.disk->set_source(s);
    std::vector<SMCG::Surface_curve<Surface_mesh> > curves;
    SMCG::internal::Source_tree_linker<Surface_mesh, Labelled_disk::Label_map> tree(*d.disk, s);
    const std::size_t crossings = tree.link_paths(curves);
    ASSERT_NE(crossings, Labelled_disk::Disk::npos);
    ASSERT_EQ(curves.size(), std::size_t(boundaries - 1));
    // Each curve starts at s and ends at a vertex of its own boundary, not the base.
    const auto loop_of = d.disk->loop_marks();
    std::set<std::size_t> reached;
    std::size_t points = 0;
    for(const auto& curve : curves)
    {
      ASSERT_GE(curve.points.size(), 2u);
      EXPECT_EQ(target(curve.points.front().halfedge, d.mesh), s);
      const auto end = target(curve.points.back().halfedge, d.mesh);
      EXPECT_NE(get(loop_of, end), 0u);
      EXPECT_TRUE(reached.insert(get(loop_of, end)).second) << "two paths end on one boundary";
      for(std::size_t i = 1; i + 1 < curve.points.size(); ++i)
      {
        EXPECT_GT(curve.points[i].t, 0.);
        EXPECT_LT(curve.points[i].t, 1.);
      }
      points += curve.points.size() - 2;
    }
    EXPECT_EQ(points, crossings);
    SMCG::internal::Surgery_options surgery;
    surgery.open_curves_may_share_ends = true;
    d.disk->insert_and_cut(curves, surgery);
    const SMCG::Mesh_topology t = d.topology();
    EXPECT_TRUE(t.is_disk());
    EXPECT_NEAR(CGAL::to_double(CGAL::Polygon_mesh_processing::area(d.mesh)), area, 1e-9 * area);
    EXPECT_EQ(d.schema().number_of_sides(), std::size_t(3 * boundaries - 2)) << d.schema().to_string();
  }
}
