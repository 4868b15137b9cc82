// The family runner (issue 20): for each mesh, the default member (height function, shortest
// meridians, bifurcations, single schedule, mean-value weights and unfolding) and a family of N
// members (each handle's meridian on its own and the join varied, `Cut_graph_family::enumerate_members`),
// with the shortest and the least-distorted (L2) member, the family's time, and the cost of a
// further member against the first: one that keeps the handle cuts (other embedding weights) and one
// with a new meridian on one handle. One markdown row per mesh; then, with --search, the search
// (`Cut_graph_family::search`, L2, from the default member) beside the best L2 of 64 members with
// each handle's meridian drawn, each on a family of its own (nothing cached from the other).
//
//   family_table [--members N] [--search] [mesh ...]
// Default meshes: small CGAL data-set meshes of genus >= 1.

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Cut_graph_family.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, double> Function_map;
typedef SMCG::Cut_graph_family<Surface_mesh, Function_map> Family;

double milliseconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// One row of the table for the mesh at `path`, or a line that says why there is none.
void run(const std::string& path, std::size_t size)
{
  Surface_mesh mesh;
  const std::string name = path.substr(path.find_last_of('/') + 1);
  if(!read_mesh(path, mesh)) { std::printf("| %s | cannot be read |\n", name.c_str()); return; }
  Function_map f = mesh.add_property_map<Surface_mesh::Vertex_index, double>("v:f", 0.).first;
  try
  {
    const auto start = std::chrono::steady_clock::now();
    SMCG::compute_scalar_function(mesh, "height", f);
    Family family(mesh, f);
    SMCG::Cut_graph_result<Surface_mesh> scratch;
    const SMCG::Cut_graph_options base;
    const SMCG::Member_summary first = family.evaluate(base, scratch);
    const double first_ms = milliseconds_since(start); // field, Reeb graph, handle cuts, links, unfolding
    SMCG::Cut_graph_options same_cuts = base;
    same_cuts.weights = SMCG::Embedding_weights::floater_shape_preserving;
    const SMCG::Member_summary keeping = family.evaluate(same_cuts, scratch);
    const std::vector<std::vector<std::size_t> > candidates = family.meridian_candidates(base);
    SMCG::Cut_graph_options new_meridian = base;
    if(!candidates.empty() && candidates[0].size() > 1) new_meridian.handle_meridians = {candidates[0][1]};
    const SMCG::Member_summary moved = family.evaluate(new_meridian, scratch);

    SMCG::Family_variation vary;
    vary.join = true;
    const auto family_start = std::chrono::steady_clock::now();
    const std::vector<SMCG::Cut_graph_options> members = family.enumerate_members(base, vary, size);
    std::vector<SMCG::Member_summary> summaries;
    for(const SMCG::Cut_graph_options& member : members) summaries.push_back(family.evaluate(member, scratch));
    const double family_ms = milliseconds_since(family_start);
    SMCG::Member_selection by_length, by_l2;
    by_l2.criterion = SMCG::Member_criterion::l2_stretch;
    const std::size_t shortest = SMCG::select_member(summaries, by_length);
    const std::size_t least = SMCG::select_member(summaries, by_l2);
    std::size_t valid = 0;
    for(const SMCG::Member_summary& m : summaries) valid += m.valid ? 1 : 0;
    if(shortest == summaries.size()) { std::printf("| %s | no valid member |\n", name.c_str()); return; }
    std::printf("| %s | %zu | %ld | %.4g / %.3f | %.4g / %.3f | %.4g / %.3f | %zu (%zu valid) | %.0f | %.0f | "
                "%.0f (%.2fx) | %.0f (%.2fx) |\n",
                name.c_str(), std::size_t(num_vertices(mesh)), family.input_topology().genus, first.cut_length,
                first.l2_stretch, summaries[shortest].cut_length, summaries[shortest].l2_stretch,
                summaries[least].cut_length, summaries[least].l2_stretch, summaries.size(), valid, family_ms,
                first_ms, keeping.milliseconds, keeping.milliseconds / first_ms, moved.milliseconds,
                moved.milliseconds / first_ms);
  }
  catch(const std::exception& e)
  {
    std::printf("| %s | %s |\n", name.c_str(), e.what());
  }
  std::fflush(stdout);
}

// One row of the search table for the mesh at `path`.
void run_search(const std::string& path)
{
  Surface_mesh mesh;
  const std::string name = path.substr(path.find_last_of('/') + 1);
  if(!read_mesh(path, mesh)) return;
  Function_map f = mesh.add_property_map<Surface_mesh::Vertex_index, double>("v:f", 0.).first;
  try
  {
    SMCG::compute_scalar_function(mesh, "height", f);
    SMCG::Member_selection by_l2;
    by_l2.criterion = SMCG::Member_criterion::l2_stretch;
    Family sampled(mesh, f);
    const auto sample_start = std::chrono::steady_clock::now();
    std::vector<SMCG::Member_summary> summaries =
      sampled.evaluate_all(sampled.enumerate_members(SMCG::Cut_graph_options(), SMCG::Family_variation(), 64));
    const double sample_ms = milliseconds_since(sample_start);
    const std::size_t least = SMCG::select_member(summaries, by_l2);
    Family searched(mesh, f);
    SMCG::Cut_graph_result<Surface_mesh> best;
    std::vector<SMCG::Member_summary> visited;
    const auto search_start = std::chrono::steady_clock::now();
    const std::size_t found = searched.search(SMCG::Cut_graph_options(), by_l2, best, &visited);
    const double search_ms = milliseconds_since(search_start);
    if(least == summaries.size()) { std::printf("| %s | no valid member |\n", name.c_str()); return; }
    const double ratio = visited[found].l2_stretch / summaries[least].l2_stretch;
    std::printf("| %s | %.4g (%zu members, %.0f ms) | %.4g (%zu members, %.0f ms) | %.3f | %.2fx |\n", name.c_str(),
                summaries[least].l2_stretch, summaries.size(), sample_ms, visited[found].l2_stretch, visited.size(),
                search_ms, ratio, search_ms / sample_ms);
  }
  catch(const std::exception& e)
  {
    std::printf("| %s | %s |\n", name.c_str(), e.what());
  }
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t size = 32;
  bool search = false;
  std::vector<std::string> paths;
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--members") == 0 && i + 1 < argc) size = std::strtoul(argv[++i], nullptr, 10);
    else if(std::strcmp(argv[i], "--search") == 0) search = true;
    else paths.push_back(argv[i]);
  }
  if(size == 0) { std::fprintf(stderr, "family_table: --members needs a positive number\n"); return 2; }
  if(paths.empty())
    for(const char* name : {"rotor.off", "knot1.off", "elk.off", "eight.off", "femur.off", "helmet.off", "anchor.off",
                            "couplingdown.off"})
      paths.push_back(cgal_data_path(name));
  std::printf("| mesh | vertices | genus | default length / L2 | shortest member | least-distorted member | "
              "members | family ms | first member ms | further member, same cuts, ms | further member, new meridian, ms |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const std::string& path : paths) run(path, size);
  if(!search) return 0;
  std::printf("\n| mesh | best L2 of the sample | search (L2, from the default member) | search / best | "
              "search time / sample time |\n|---|---|---|---|---|\n");
  for(const std::string& path : paths) run_search(path);
  return 0;
}
