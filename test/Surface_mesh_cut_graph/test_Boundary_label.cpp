// Tests of Boundary_label.h: the names of the labels (alpha_j, gamma_i+-, Gamma_k+-, indices from 1),
// an unset label, equality on every field; and the labels of the disk's border after
// compute_cut_graph() on generated surfaces with and without boundaries: every border halfedge is
// labelled, the two sides of each meridian and link path are as long as each other, an input
// boundary has one side, and there are as many meridians as handle cuts, link paths as the
// statistics count and input boundaries as the input has.

// The mesh types first: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <utility>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

SMCG::Boundary_label make_label(SMCG::Boundary_label::Kind kind, std::size_t index, bool is_reversed)
{
  SMCG::Boundary_label label;
  label.kind = kind;
  label.index = index;
  label.is_reversed = is_reversed;
  return label;
}

} // namespace

TEST(Boundary_label, NamesCountFromOneAndTellTheSide)
{
  EXPECT_EQ(make_label(SMCG::Boundary_label::input_boundary, 0, false).name(), "alpha_1");
  EXPECT_EQ(make_label(SMCG::Boundary_label::meridian, 2, false).name(), "gamma_3+");
  EXPECT_EQ(make_label(SMCG::Boundary_label::meridian, 2, true).name(), "gamma_3-");
  EXPECT_EQ(make_label(SMCG::Boundary_label::link_path, 11, false).name(), "Gamma_12+");
  EXPECT_EQ(make_label(SMCG::Boundary_label::link_path, 11, true).name(), "Gamma_12-");
}

TEST(Boundary_label, DefaultLabelIsUnsetInputBoundary)
{
  const SMCG::Boundary_label unset;
  EXPECT_FALSE(unset.is_set());
  EXPECT_EQ(unset.index, SMCG::Boundary_label::no_index);
  EXPECT_EQ(unset.kind, SMCG::Boundary_label::input_boundary);
  EXPECT_FALSE(unset.is_reversed);
  EXPECT_EQ(unset.name(), "unlabelled");
  EXPECT_TRUE(make_label(SMCG::Boundary_label::meridian, 0, true).is_set());
}

TEST(Boundary_label, EqualityComparesEveryField)
{
  const SMCG::Boundary_label label = make_label(SMCG::Boundary_label::meridian, 4, false);
  EXPECT_TRUE(label == make_label(SMCG::Boundary_label::meridian, 4, false));
  EXPECT_FALSE(label != make_label(SMCG::Boundary_label::meridian, 4, false));
  EXPECT_NE(label, make_label(SMCG::Boundary_label::link_path, 4, false));
  EXPECT_NE(label, make_label(SMCG::Boundary_label::meridian, 5, false));
  EXPECT_NE(label, make_label(SMCG::Boundary_label::meridian, 4, true));
}

TEST(Boundary_label, DiskBorderHasBothSidesOfEveryCutCurve)
{
  for(const std::pair<int, int>& surface : {std::make_pair(2, 0), std::make_pair(1, 3), std::make_pair(0, 2)})
  {
    const int genus = surface.first, boundaries = surface.second;
    SCOPED_TRACE("generated g " + std::to_string(genus) + " b " + std::to_string(boundaries));
    const Surface_mesh mesh = generate_surface(genus, boundaries, 4);
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
    SMCG::height_function(mesh, f);
    Surface_mesh refined;
    auto seam = refined.add_property_map<Surface_mesh::Edge_index, bool>("e:seam", false).first;
    const auto result = SMCG::compute_cut_graph(mesh, f, refined, seam);
    const auto& cut_graph = result.cut_graph;

    std::map<std::pair<int, std::size_t>, std::size_t> forward, backward; // halfedges of each side
    std::set<std::string> names;
    std::size_t border = 0;
    for(auto h : halfedges(cut_graph.disk))
    {
      if(!is_border(h, cut_graph.disk)) continue;
      ++border;
      const SMCG::Boundary_label label = get(cut_graph.labels, h);
      ASSERT_TRUE(label.is_set()) << "an unlabelled border halfedge";
      ++(label.is_reversed ? backward : forward)[{int(label.kind), label.index}];
      names.insert(label.name());
      if(label.kind == SMCG::Boundary_label::input_boundary) EXPECT_FALSE(label.is_reversed) << label.name();
    }
    EXPECT_EQ(border, cut_graph.disk_boundary.size());
    std::set<std::size_t> meridians, links, inputs, expected_meridians;
    for(const auto& side : forward)
    {
      const auto kind = SMCG::Boundary_label::Kind(side.first.first);
      if(kind == SMCG::Boundary_label::input_boundary)
      {
        inputs.insert(side.first.second);
        continue;
      }
      (kind == SMCG::Boundary_label::meridian ? meridians : links).insert(side.first.second);
      EXPECT_EQ(backward[side.first], side.second) << "the two sides of a curve differ in length";
    }
    EXPECT_EQ(backward.size(), meridians.size() + links.size()) << "a curve with only its reversed side";
    for(const auto& cut : result.handle_cuts) expected_meridians.insert(cut.meridian);
    EXPECT_EQ(meridians, expected_meridians);
    EXPECT_EQ(links.size(), cut_graph.statistics.link_paths);
    EXPECT_EQ(inputs.size(), std::size_t(boundaries));
    EXPECT_EQ(names.size(), inputs.size() + 2 * (meridians.size() + links.size())) << "two labels share a name";
  }
}
