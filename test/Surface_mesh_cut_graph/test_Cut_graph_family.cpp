// Selection of the best member of a family of cut-graphs (Cut_graph_family::compute_best): the
// selected member is the valid one with the smallest value of the criterion, it is a disk that
// glues back to the input, and members that cannot be built are recorded, not fatal.

// The mesh types first: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, double> Function_map;
typedef SMCG::Cut_graph_family<Surface_mesh, Function_map> Family;

Function_map height_field(Surface_mesh& mesh)
{
  Function_map f = mesh.add_property_map<Surface_mesh::Vertex_index, double>("v:f", 0.).first;
  SMCG::compute_scalar_function(mesh, "height", f);
  return f;
}

void expect_selected_is_best(const std::vector<SMCG::Member_summary>& members, std::size_t selected,
                             SMCG::Member_criterion criterion)
{
  ASSERT_LT(selected, members.size());
  ASSERT_TRUE(members[selected].valid);
  for(const SMCG::Member_summary& m : members)
    if(m.valid) EXPECT_LE(members[selected].value(criterion), m.value(criterion));
}

void expect_disk_of(const SMCG::Cut_graph_result<Surface_mesh>& result, const SMCG::Mesh_topology& input)
{
  EXPECT_EQ(result.disk_topology.euler_characteristic, 1);
  EXPECT_EQ(result.disk_topology.boundaries, 1u);
  EXPECT_EQ(result.unfolding.status, SMCG::Unfolding_status::ok);
  EXPECT_EQ(result.unfolding.distortion.flipped_triangles, 0u);
  EXPECT_EQ(result.glued_schema.genus, input.genus);
  EXPECT_EQ(result.glued_schema.boundaries, input.boundaries);
}

} // namespace

TEST(Cut_graph_family_selection, every_criterion_picks_the_smallest_valid_member)
{
  Surface_mesh mesh = generate_surface(2, 1, 5);
  const Function_map f = height_field(mesh);
  Family family(mesh, f);
  const std::vector<SMCG::Cut_graph_options> members = SMCG::standard_family_members();
  ASSERT_EQ(members.size(), 8u);
  for(SMCG::Member_criterion criterion : {SMCG::Member_criterion::cut_length, SMCG::Member_criterion::l2_stretch,
                                          SMCG::Member_criterion::linf_stretch})
  {
    SMCG::Cut_graph_result<Surface_mesh> best;
    std::vector<SMCG::Member_summary> summaries;
    const std::size_t selected = family.compute_best(members, criterion, best, &summaries);
    ASSERT_EQ(summaries.size(), members.size());
    expect_selected_is_best(summaries, selected, criterion);
    expect_disk_of(best, family.input_topology());
    // The result is the selected member's: its figures are the summary's.
    EXPECT_DOUBLE_EQ(best.cut_graph.statistics.cut_length, summaries[selected].cut_length);
    EXPECT_DOUBLE_EQ(best.unfolding.distortion.l2_stretch, summaries[selected].l2_stretch);
  }
}

TEST(Cut_graph_family_selection, a_member_that_cannot_be_built_is_recorded_and_skipped)
{
  Surface_mesh mesh = generate_surface(1, 0, 5);
  const Function_map f = height_field(mesh);
  Family family(mesh, f);
  std::vector<SMCG::Cut_graph_options> members(2);
  members[0].join = SMCG::Link_variant::source_point;
  members[0].source_vertex = num_vertices(mesh) + 10; // no such vertex
  members[1].join = SMCG::Link_variant::no_bifurcations;
  SMCG::Cut_graph_result<Surface_mesh> best;
  std::vector<SMCG::Member_summary> summaries;
  EXPECT_EQ(family.compute_best(members, SMCG::Member_criterion::cut_length, best, &summaries), 1u);
  EXPECT_FALSE(summaries[0].valid);
  EXPECT_FALSE(summaries[0].error.empty());
  expect_disk_of(best, family.input_topology());

  members.resize(1);
  EXPECT_THROW(family.compute_best(members, SMCG::Member_criterion::cut_length, best), std::runtime_error);
  EXPECT_THROW(family.compute_best({}, SMCG::Member_criterion::cut_length, best), std::invalid_argument);
}
