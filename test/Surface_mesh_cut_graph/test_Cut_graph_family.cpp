// Tests of Cut_graph_family.h, the family of cut-graphs: the selected member is the valid one with
// the smallest score of its criterion, it is a disk that glues back to the input, members that
// cannot be built are recorded, not fatal; on data-set meshes of genus >= 1 the enumerated members
// (the meridian of each handle, join, weights, linker, unfolding) are disks and differ, and the
// handle-by-handle search ends no worse than where it started; members run on two threads give what
// one thread gives.

// The mesh types first: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Cut_graph_family.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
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

Surface_mesh data_set_mesh(const std::string& name)
{
  Surface_mesh mesh;
  if(!read_mesh(cgal_data_path(name), mesh)) throw std::runtime_error("cannot read " + name);
  return mesh;
}

void expect_selected_is_best(const std::vector<SMCG::Member_summary>& members, std::size_t selected,
                             SMCG::Member_criterion criterion)
{
  ASSERT_LT(selected, members.size());
  ASSERT_TRUE(members[selected].valid);
  for(const SMCG::Member_summary& m : members)
    if(m.valid) EXPECT_LE(members[selected].value(criterion), m.value(criterion));
}

// The mix score recomputed from the listed measures, min-max normalised over the valid members.
double mix_score(const std::vector<SMCG::Member_summary>& members, const SMCG::Member_summary& m, double lambda)
{
  double low_length = std::numeric_limits<double>::infinity(), high_length = -low_length;
  double low_l2 = low_length, high_l2 = high_length;
  for(const SMCG::Member_summary& other : members)
    if(other.valid)
    {
      low_length = (std::min)(low_length, other.cut_length);
      high_length = (std::max)(high_length, other.cut_length);
      low_l2 = (std::min)(low_l2, other.l2_stretch);
      high_l2 = (std::max)(high_l2, other.l2_stretch);
    }
  const double length = high_length > low_length ? (m.cut_length - low_length) / (high_length - low_length) : 0.;
  const double l2 = high_l2 > low_l2 ? (m.l2_stretch - low_l2) / (high_l2 - low_l2) : 0.;
  return lambda * length + (1. - lambda) * l2;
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

TEST(Cut_graph_family_selection, EveryCriterionPicksTheSmallestValidMember)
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

TEST(Cut_graph_family_selection, AMemberThatCannotBeBuiltIsRecordedAndSkipped)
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

namespace {

// Every enumerated member of `family` around the default member: a disk that glues back to the input,
// its summary's measures those of its result, and the members pairwise different.
void check_members(Family& family, const std::vector<SMCG::Cut_graph_options>& members, const std::string& name)
{
  SMCG::Cut_graph_result<Surface_mesh> result;
  std::set<std::pair<long long, long long> > figures;
  std::size_t valid = 0;
  for(std::size_t k = 0; k < members.size(); ++k)
  {
    SCOPED_TRACE(name + " member " + std::to_string(k));
    const SMCG::Member_summary summary = family.evaluate(members[k], result);
    if(!summary.valid) continue;
    ++valid;
    expect_disk_of(result, family.input_topology());
    EXPECT_EQ(summary.schema_sides, result.schema.number_of_sides());
    EXPECT_EQ(summary.bifurcations, result.cut_graph.statistics.bifurcations);
    EXPECT_EQ(summary.meridian_positions.size(), result.handle_cuts.size());
    EXPECT_GT(summary.turning_per_diagonal, 0.);
    EXPECT_TRUE(std::isfinite(summary.turning_per_diagonal));
    figures.insert(std::make_pair(std::llround(summary.cut_length * 1e9), std::llround(summary.l2_stretch * 1e9)));
  }
  EXPECT_GE(valid, members.size() / 2) << name;
  // Members differ: most give a cut or an unfolding of their own (a clamped meridian may repeat one).
  EXPECT_GE(2 * figures.size(), valid) << name;
  EXPECT_GE(figures.size(), 2u) << name;
}

} // namespace

TEST(Cut_graph_family_enumeration, TheFirstMemberIsTheBaseAndTheDrawIsDeterministic)
{
  Surface_mesh mesh = data_set_mesh("eight.off");
  const Function_map f = height_field(mesh);
  Family family(mesh, f);
  const SMCG::Cut_graph_options base;
  SMCG::Family_variation vary;
  vary.join = vary.weights = vary.linker = vary.unfolding = true;
  const std::vector<std::vector<std::size_t> > candidates = family.meridian_candidates(base);
  ASSERT_EQ(candidates.size(), 2u); // eight.off: genus 2
  // joins (no source point given), weights, linkers (planar, Dijkstra, Dijkstra without parameterization,
  // Dijkstra along edges only), unfoldings
  std::size_t product = 3 * 5 * 4 * 7;
  for(const auto& handle : candidates)
  {
    ASSERT_GE(handle.size(), 2u);
    EXPECT_EQ(handle.front(), SMCG::Handle_cutter_options::rule_meridian);
    EXPECT_EQ(std::set<std::size_t>(handle.begin(), handle.end()).size(), handle.size());
    product *= handle.size();
  }
  const std::vector<SMCG::Cut_graph_options> sample = family.enumerate_members(base, vary, 24);
  ASSERT_EQ(sample.size(), 24u);
  EXPECT_TRUE(sample[0].handle_meridians.size() == 2 && sample[0].handle_meridians[0] == candidates[0][0] &&
              sample[0].handle_meridians[1] == candidates[1][0]);
  EXPECT_EQ(sample[0].weights, base.weights);
  EXPECT_EQ(sample[0].unfolding.method, base.unfolding.method);
  const std::vector<SMCG::Cut_graph_options> again = family.enumerate_members(base, vary, 24);
  for(std::size_t k = 0; k < sample.size(); ++k)
  {
    EXPECT_EQ(sample[k].handle_meridians, again[k].handle_meridians);
    EXPECT_EQ(sample[k].weights, again[k].weights);
    EXPECT_EQ(sample[k].linker, again[k].linker);
    EXPECT_EQ(sample[k].edges_only, again[k].edges_only);
    EXPECT_EQ(sample[k].unfolding.method, again[k].unfolding.method);
    EXPECT_EQ(sample[k].join, again[k].join);
  }
  // Small enough: the whole cross product of the meridians.
  SMCG::Family_variation meridians_only;
  EXPECT_EQ(family.enumerate_members(base, meridians_only, 100000).size(), candidates[0].size() * candidates[1].size());
  EXPECT_EQ(family.enumerate_members(base, vary, 100000).size(), product);
}

TEST(Cut_graph_family_enumeration, MembersOfDataSetMeshesAreDifferentDisks)
{
  for(const char* name : {"eight.off", "rotor.off"})
  {
    Surface_mesh mesh = data_set_mesh(name);
    const Function_map f = height_field(mesh);
    Family family(mesh, f);
    ASSERT_GE(family.input_topology().genus, 1) << name;
    SMCG::Family_variation vary;
    check_members(family, family.enumerate_members(SMCG::Cut_graph_options(), vary, 12), name);
    vary.meridian = false;
    vary.join = vary.weights = vary.linker = true;
    check_members(family, family.enumerate_members(SMCG::Cut_graph_options(), vary, 12), name);
  }
}

TEST(Cut_graph_family_enumeration, TheSelectedMemberIsTheBestOfTheListedMeasures)
{
  Surface_mesh mesh = data_set_mesh("eight.off");
  const Function_map f = height_field(mesh);
  Family family(mesh, f);
  SMCG::Family_variation vary;
  vary.join = true;
  const std::vector<SMCG::Cut_graph_options> members = family.enumerate_members(SMCG::Cut_graph_options(), vary, 16);
  SMCG::Cut_graph_result<Surface_mesh> best;
  std::vector<SMCG::Member_summary> summaries;
  std::size_t shortest = 0;
  for(SMCG::Member_criterion criterion : {SMCG::Member_criterion::cut_length, SMCG::Member_criterion::l2_stretch,
                                          SMCG::Member_criterion::linf_stretch})
  {
    const std::size_t selected = family.compute_best(members, criterion, best, &summaries);
    expect_selected_is_best(summaries, selected, criterion);
    expect_disk_of(best, family.input_topology());
    if(criterion == SMCG::Member_criterion::cut_length) shortest = selected;
  }
  for(double lambda : {1., 0.5, 0.})
  {
    SMCG::Member_selection mix;
    mix.criterion = SMCG::Member_criterion::mix;
    mix.lambda = lambda;
    const std::size_t selected = family.compute_best(members, mix, best, &summaries);
    ASSERT_TRUE(summaries[selected].valid);
    for(const SMCG::Member_summary& m : summaries)
      if(m.valid) EXPECT_LE(mix_score(summaries, summaries[selected], lambda), mix_score(summaries, m, lambda) + 1e-12);
    if(lambda == 1.) EXPECT_EQ(selected, shortest); // mix with lambda = 1 is the shortest
    EXPECT_DOUBLE_EQ(best.cut_graph.statistics.cut_length, summaries[selected].cut_length);
  }
}

TEST(Cut_graph_family_search, EndsNoWorseThanItsStartAndNoSingleChangeHelps)
{
  Surface_mesh mesh = data_set_mesh("eight.off");
  const Function_map f = height_field(mesh);
  Family family(mesh, f);
  SMCG::Member_selection selection;
  selection.criterion = SMCG::Member_criterion::l2_stretch;
  SMCG::Cut_graph_options start;
  start.meridian = SMCG::Meridian_choice::middle;
  SMCG::Cut_graph_result<Surface_mesh> best;
  std::vector<SMCG::Member_summary> visited;
  const std::size_t found = family.search(start, selection, best, &visited);
  ASSERT_LT(found, visited.size());
  ASSERT_TRUE(visited[0].valid);
  ASSERT_TRUE(visited[found].valid);
  EXPECT_LE(visited[found].l2_stretch, visited[0].l2_stretch);
  EXPECT_GT(visited.size(), 1u);
  expect_disk_of(best, family.input_topology());
  EXPECT_DOUBLE_EQ(best.unfolding.distortion.l2_stretch, visited[found].l2_stretch);
  // No member one meridian away from the result is better.
  const std::vector<std::vector<std::size_t> > candidates = family.meridian_candidates(start);
  ASSERT_EQ(visited[found].options.handle_meridians.size(), candidates.size());
  SMCG::Cut_graph_result<Surface_mesh> scratch;
  for(std::size_t k = 0; k < candidates.size(); ++k)
    for(std::size_t c : candidates[k])
    {
      SMCG::Cut_graph_options trial = visited[found].options;
      if(trial.handle_meridians[k] == c) continue;
      trial.handle_meridians[k] = c;
      const SMCG::Member_summary m = family.evaluate(trial, scratch);
      if(m.valid) EXPECT_GE(m.l2_stretch, visited[found].l2_stretch) << "handle " << k << " candidate " << c;
    }
}

TEST(Cut_graph_family_parallel, TheSameMembersAndSelectionOnOneAndTwoThreads)
{
  Surface_mesh mesh = data_set_mesh("eight.off");
  const Function_map f = height_field(mesh);
  Family serial(mesh, f), parallel(mesh, f);
  SMCG::Family_variation vary;
  vary.join = vary.weights = true;
  const std::vector<SMCG::Cut_graph_options> members = serial.enumerate_members(SMCG::Cut_graph_options(), vary, 16);
  SMCG::Member_selection selection;
  selection.criterion = SMCG::Member_criterion::mix;
  SMCG::Cut_graph_result<Surface_mesh> best_serial, best_parallel;
  std::vector<SMCG::Member_summary> one, two;
  const std::size_t selected_serial = serial.compute_best(members, selection, best_serial, &one, 1);
  const std::size_t selected_parallel = parallel.compute_best(members, selection, best_parallel, &two, 2);
  EXPECT_EQ(selected_serial, selected_parallel);
  ASSERT_EQ(one.size(), two.size());
  for(std::size_t k = 0; k < one.size(); ++k)
  {
    SCOPED_TRACE("member " + std::to_string(k));
    EXPECT_EQ(one[k].valid, two[k].valid);
    EXPECT_EQ(one[k].cut_length, two[k].cut_length);
    EXPECT_EQ(one[k].l2_stretch, two[k].l2_stretch);
    EXPECT_EQ(one[k].linf_stretch, two[k].linf_stretch);
    EXPECT_EQ(one[k].bifurcations, two[k].bifurcations);
    EXPECT_EQ(one[k].schema_sides, two[k].schema_sides);
    EXPECT_EQ(one[k].turning_per_diagonal, two[k].turning_per_diagonal);
    EXPECT_EQ(one[k].meridian_positions, two[k].meridian_positions);
  }
  expect_disk_of(best_parallel, parallel.input_topology());
  EXPECT_EQ(best_serial.cut_graph.statistics.cut_length, best_parallel.cut_graph.statistics.cut_length);
}

// One derivation of the stages' options: the snapping tolerance and the Reeb graph options reach the
// handle cutter (and the Reeb graphs it rebuilds after a merging cut), and changing either makes
// another M*.
TEST(Cut_graph_family_options, SnapToleranceAndReebOptionsReachTheStages)
{
  SMCG::Cut_graph_options options;
  options.snap_tolerance = 0.1;
  options.edges_only = true;
  options.handle_meridians = {3, SMCG::Handle_cutter_options::rule_meridian};
  SMCG::Reeb_graph_options reeb;
  reeb.number_of_levels = 7;
  const auto stages = SMCG::derive_stage_options<Surface_mesh>(options, reeb);
  EXPECT_EQ(stages.handle_cutter.snap_tolerance, 0.1);
  EXPECT_EQ(stages.builder.snap_tolerance, 0.1);
  EXPECT_EQ(stages.handle_cutter.reeb_graph_options.number_of_levels, 7u);
  EXPECT_TRUE(stages.handle_cutter.along_edges);
  EXPECT_TRUE(stages.builder.linker == SMCG::Linker::dijkstra);
  EXPECT_EQ(stages.handle_cutter.handle_meridians, std::vector<std::size_t>(1, 3));
  EXPECT_EQ(SMCG::Cut_graph_options().snap_tolerance, SMCG::default_snap_tolerance);
  EXPECT_EQ(SMCG::Handle_cutter_options().snap_tolerance, SMCG::default_snap_tolerance);
  EXPECT_EQ(SMCG::Cut_graph_builder_options<Surface_mesh>().snap_tolerance, SMCG::default_snap_tolerance);

  Surface_mesh mesh = generate_surface(2, 1, 5);
  const Function_map f = height_field(mesh);
  Family family(mesh, f, reeb);
  const Family::Cutter& loose = family.handle_cutter(SMCG::Meridian_choice::shortest, 0, 0.2);
  const Family::Cutter& tight = family.handle_cutter(SMCG::Meridian_choice::shortest, 0, 0.01);
  EXPECT_NE(&loose, &tight);
  EXPECT_EQ(&loose, &family.handle_cutter(SMCG::Meridian_choice::shortest, 0, 0.2)); // the same stage
  EXPECT_EQ(loose.options().snap_tolerance, 0.2);
  EXPECT_EQ(tight.options().snap_tolerance, 0.01);
  EXPECT_EQ(loose.options().reeb_graph_options.number_of_levels, 7u);
  SMCG::Reeb_graph_options other = reeb;
  other.number_of_levels = 9;
  Family other_family(mesh, f, other);
  EXPECT_EQ(other_family.handle_cutter(SMCG::Meridian_choice::shortest, 0, 0.2).options().reeb_graph_options.number_of_levels,
            9u);
}
