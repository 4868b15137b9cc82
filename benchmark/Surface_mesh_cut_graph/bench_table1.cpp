// The Table 1 runner: Reeb graph + meridians + first cut-graph (and the unfolding) on meshes like
// those of the paper's Table 1 (generated at the paper's sizes and genera) and on CGAL's data set,
// for each join variant and both schedules. Prints a table; `--quick` runs the small meshes only.
//
//   bench_table1 [--quick] [--generated-only] [mesh.off ...]
//   bench_table1 --scaling      (mesh to unfolded disk, genus 1 and 10, 10k to 1M vertices, single schedule
//                               three times, then the paper's schedule once)
//   --symmetric-weights         embed M* with symmetric mean-value weights (Cholesky) instead of mean-value (LU)
//   --symmetric-unfolding       unfold the disk with symmetric mean-value weights (Cholesky) instead of
//                               mean-value (LU)

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Process_memory.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

struct Entry
{
  std::string name;
  Surface_mesh mesh;
  double paper_seconds; // Table 1 of the paper (Pentium IV 2.8 GHz), or < 0
};

std::string paper_column(double seconds)
{
  if(seconds <= 0) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f s", seconds);
  return text;
}

SMCG::Embedding_weights embedding_weights = SMCG::Embedding_weights::mean_value;
SMCG::Parameterization_method unfolding_method = SMCG::Parameterization_method::mean_value;

struct Member { SMCG::Link_variant join; SMCG::Embedding_schedule schedule; };

const std::vector<Member> all_members = {Member{SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::single},
                                         Member{SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::paper},
                                         Member{SMCG::Link_variant::no_bifurcations, SMCG::Embedding_schedule::paper},
                                         Member{SMCG::Link_variant::source_point, SMCG::Embedding_schedule::paper}};

void run(const Entry& entry, const std::vector<Member>& members)
{
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), entry.mesh);
  const auto field_start = std::chrono::steady_clock::now();
  SMCG::compute_scalar_function(entry.mesh, "height", f);
  const double field_ms = SMCG::internal::milliseconds_since(field_start);
  try
  {
    SMCG::Cut_graph_family<Surface_mesh, decltype(f)> family(entry.mesh, f);
    const SMCG::Mesh_topology& t = family.input_topology();
    for(const Member& member : members)
    {
      SMCG::Cut_graph_options options;
      options.join = member.join;
      options.schedule = member.schedule;
      options.source_vertex = 0;
      options.weights = embedding_weights;
      options.unfolding.method = unfolding_method;
      SMCG::Cut_graph_result<Surface_mesh> result;
      family.compute(options, result);
      const double first_cut_graph = family.reeb_graph_milliseconds() + result.timings.handle_cuts +
                                     result.timings.cut_graph;
      const double to_disk = field_ms + first_cut_graph + result.timings.unfolding;
      std::printf("%-26s %8zu %4ld %4zu  %-16s %-6s %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %8.2f %9.3g %5zu %s\n",
                  entry.name.c_str(), t.vertices, t.genus, t.boundaries, SMCG::link_variant_name(member.join),
                  SMCG::embedding_schedule_name(member.schedule), field_ms, family.reeb_graph_milliseconds(),
                  result.timings.handle_cuts, result.timings.cut_graph, first_cut_graph, result.timings.unfolding,
                  to_disk, result.cut_graph.statistics.cut_length, result.unfolding.distortion.l2_stretch,
                  result.unfolding.distortion.flipped_triangles,
                  paper_column(entry.paper_seconds).c_str());
    }
  }
  catch(const std::exception& e)
  {
    std::printf("%-26s failed: %s\n", entry.name.c_str(), e.what());
  }
}

} // namespace

int main(int argc, char** argv)
{
  SMCG::internal::restart_with_huge_pages(argv); // as the cut_graph program does
  bool quick = false;
  bool data_set = true;
  bool scaling = false;
  if(!std::getenv("SMCG_DEFAULT_MALLOC")) SMCG::internal::keep_freed_memory_for_reuse();
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if(argument == "--quick") quick = true;
    else if(argument == "--generated-only") data_set = false;
    else if(argument == "--scaling") scaling = true;
    else if(argument == "--symmetric-weights") embedding_weights = SMCG::Embedding_weights::symmetric_mean_value;
    else if(argument == "--symmetric-unfolding") unfolding_method = SMCG::Parameterization_method::symmetric_mean_value;
    else if(argument == "--help" || argument == "-h")
    {
      std::printf("usage: bench_table1 [--quick] [--generated-only] [--symmetric-weights] [--symmetric-unfolding] [MESH ...]\n"
                  "       bench_table1 --scaling [--symmetric-weights] [--symmetric-unfolding]\n"
                  "  --quick                the small meshes only\n"
                  "  --generated-only       not CGAL's data set\n"
                  "  --scaling              mesh to unfolded disk, genus 1 and 10, 10k to 1M vertices\n"
                  "  --symmetric-weights    embed M* with symmetric mean-value weights (Cholesky)\n"
                  "  --symmetric-unfolding  unfold with symmetric mean-value weights (Cholesky)\n");
      return 0;
    }
    else if(argument.size() > 1 && argument[0] == '-')
    {
      std::fprintf(stderr, "bench_table1: unknown option '%s' (see --help)\n", argument.c_str());
      return 2;
    }
    else files.push_back(argument);
  }
  std::printf("%-26s %8s %4s %4s  %-16s %-6s %9s %9s %9s %9s %9s %9s %9s %8s %9s %5s %s\n", "mesh", "V", "g", "b",
              "join", "sched", "f ms", "Reeb ms", "cuts ms", "links ms", "R+M+C ms", "unfold ms", "total ms", "|cut|",
              "L2", "flip", "paper (R+M+C)");
  if(scaling)
  {
    // Mesh to unfolded disk with both schedules (the aims, single schedule: genus 1 at 10k
    // under 50 ms, genus 10 at 1M under 10 s); the mesh generation is not timed.
    for(int genus : {1, 10})
      for(double vertices : {1e4, 1e5, 1e6})
      {
        Entry entry{"generated g" + std::to_string(genus) + " b0",
                    generate_surface(genus, 0, resolution_for_vertices(genus, vertices)), -1};
        // Three runs below 1M (each from the mesh: a new family, nothing cached); the first one of
        // the process also pays for mapping fresh memory. Then the paper's schedule once (it
        // re-embeds M* after each of its 2g - 1 links).
        for(int repetition = 0; repetition < (vertices < 5e5 ? 3 : 1); ++repetition)
        {
          run(entry, {all_members[0]});
          std::fflush(stdout);
        }
        run(entry, {all_members[1]});
        std::fflush(stdout);
      }
    return 0;
  }

  std::vector<Entry> entries;
  // The paper's Table 1 sizes and genera, generated (height field, as in the paper's figures).
  struct Paper_row { int genus, boundaries; double vertices, seconds; };
  for(const Paper_row& row : {Paper_row{1, 0, 10044, 8.51}, Paper_row{2, 0, 12286, 1.14}, Paper_row{9, 0, 15320, 14.12}, Paper_row{3, 0, 33233, 37.01},
                              Paper_row{5, 0, 41160, 47.33}, Paper_row{2, 2, 49864, 51.12}})
  {
    if(quick && row.vertices > 20000) continue;
    Surface_mesh mesh = generate_surface(row.genus, row.boundaries, resolution_for_vertices(row.genus, row.vertices));
    entries.push_back({"generated g" + std::to_string(row.genus) + " b" + std::to_string(row.boundaries), mesh,
                       row.seconds});
  }
  std::vector<std::string> names = {"eight.off", "elephant.off", "couplingdown.off", "anchor_dense.off",
                                    "femur.off", "turbine.off", "polygon_mesh.off", "elephant-with-holes.off",
                                    "mech-holes-shark.off", "cheese.off"};
  if(!quick) names.push_back("refined_elephant.off");
  if(!data_set) names.clear();
  for(const std::string& name : names)
  {
    Surface_mesh mesh;
    if(read_mesh(cgal_data_path(name), mesh)) entries.push_back({name, mesh, -1});
  }
  for(const std::string& file : files)
  {
    Surface_mesh mesh;
    if(read_mesh(file, mesh)) entries.push_back({file, mesh, -1});
    else std::printf("%s: cannot read\n", file.c_str());
  }
  for(const Entry& entry : entries)
    run(entry, all_members);
  return 0;
}
