// The Table 1 runner: Reeb graph + meridians + first cut-graph (and the unfolding) on meshes like
// those of the paper's Table 1 (generated at the paper's sizes and genera) and on CGAL's data set,
// for each join variant and both schedules. Prints a table; `--quick` runs the small meshes only.
//
//   bench_table1 [--quick] [--generated-only] [mesh.off ...]
//   bench_table1 --scaling      (mesh to unfolded disk, genus 1 and 10, 10k to 1M vertices, single schedule
//                               three times, then the paper's schedule once)
//   bench_table1 --whole-run [--quick] [SERIES ...]
//                               the cut_graph program, file to files, on a genus-10 plate and on data-set
//                               meshes and their Loop subdivisions (generated here, written to /tmp): each
//                               stage, input and output, the whole run, peak memory, beside one Cholesky
//                               factorization + solve of the same mesh's cotangent Laplacian and the
//                               tree-cotree cut; SERIES is MESH.off:STEPS,STEPS,... or plate-gG:VERTICES,...
//   --symmetric-weights         embed M* with symmetric mean-value weights (Cholesky) instead of mean-value (LU)
//   --symmetric-unfolding       unfold the disk with symmetric mean-value weights (Cholesky) instead of
//                               mean-value (LU)

#include <Surface_mesh_cut_graph_test/meshes.h>

#include "Process_tuning.h"
#include "Tree_cotree_cut.h"
#include "Whole_run.h"

#include <CGAL/IO/OFF.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

struct Entry
{
  std::string name;
  Surface_mesh mesh;
  std::string paper; // the seconds of Table 1 of the paper (Pentium IV 2.8 GHz) for this row, or "-"
};

// Table 1 of the paper: genus, boundaries, vertices and seconds (R+M+C) of each row.
struct Paper_row { int genus, boundaries; double vertices, seconds; };
const std::vector<Paper_row> paper_rows = {Paper_row{1, 0, 10044, 8.51}, Paper_row{2, 0, 12286, 1.14},
                                           Paper_row{9, 0, 15320, 14.12}, Paper_row{3, 0, 33233, 37.01},
                                           Paper_row{5, 0, 41160, 47.33}, Paper_row{2, 2, 49864, 51.12}};

std::string paper_column(const Paper_row& row, bool with_row)
{
  char text[96];
  if(with_row)
    std::snprintf(text, sizeof(text), "%.2f s (row g%d b%d, %.0f v)", row.seconds, row.genus, row.boundaries,
                  row.vertices);
  else
    std::snprintf(text, sizeof(text), "%.2f s", row.seconds);
  return text;
}

// Puts each paper row's seconds beside the data-set mesh closest to it: the same genus and number of
// boundaries if there is one, else the nearest genus, then the nearest vertex count (by ratio).
void mark_closest_to_paper_rows(std::vector<Entry>& entries, std::size_t first_data_set_entry)
{
  for(const Paper_row& row : paper_rows)
  {
    std::size_t best = entries.size();
    double best_distance = 0;
    for(std::size_t i = first_data_set_entry; i < entries.size(); ++i)
    {
      const SMCG::Mesh_topology t = SMCG::compute_mesh_topology(entries[i].mesh);
      const double distance = 100. * std::abs(double(t.genus - row.genus)) +
                              10. * std::abs(double(t.boundaries) - row.boundaries) +
                              std::abs(std::log(double(t.vertices) / row.vertices));
      if(best == entries.size() || distance < best_distance) { best = i; best_distance = distance; }
    }
    if(best == entries.size()) continue;
    std::string& paper = entries[best].paper;
    paper = (paper == "-" ? std::string() : paper + "; ") + paper_column(row, true);
  }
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
    // The reference: the tree-cotree cut along edges (no field, no solve, no unfolding).
    const auto tree_cotree_start = std::chrono::steady_clock::now();
    const std::size_t tree_cotree_edges =
      Surface_mesh_cut_graph_benchmark::compute_tree_cotree_cut(entry.mesh).seam_edges.size();
    const double tree_cotree_ms = tree_cotree_edges > 0 ? SMCG::internal::milliseconds_since(tree_cotree_start) : -1.;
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
      std::printf("%-26s %8zu %4ld %4zu  %-16s %-6s %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %8.2f %9.3g %5zu %9.1f %s\n",
                  entry.name.c_str(), t.vertices, t.genus, t.boundaries, SMCG::link_variant_name(member.join),
                  SMCG::embedding_schedule_name(member.schedule), field_ms, family.reeb_graph_milliseconds(),
                  result.timings.handle_cuts, result.timings.cut_graph, first_cut_graph, result.timings.unfolding,
                  to_disk, result.cut_graph.statistics.cut_length, result.unfolding.distortion.l2_stretch,
                  result.unfolding.distortion.flipped_triangles, tree_cotree_ms, entry.paper.c_str());
    }
  }
  catch(const std::exception& e)
  {
    std::printf("%-26s failed: %s\n", entry.name.c_str(), e.what());
  }
}

// The whole-run series of `bench_table1 --whole-run` when none is given: a generated plate, and data-set
// meshes and their Loop subdivisions (about 60k to 1.3M vertices).
const std::vector<std::string> default_series = {"plate-g10:1e4,1e5,1e6", "refined_elephant.off:0,1,2",
                                                 "mech-holes-shark.off:2,3,4", "femur.off:2,3,4"};

struct Whole_run_size { double vertices = 0., milliseconds = 0.; };

std::string number_or_dash(double value, const char* format)
{
  if(!std::isfinite(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

// Writes `mesh` to a file, runs the cut_graph program on it (-o, --cut, --report as a user does, and --timings
// for the report's stage timings and peak memory) between
// two Cholesky floors of the same mesh (the smaller one is kept: the ratio is then an upper bound), times
// the tree-cotree cut, and prints one row; `previous` is the previous size of the series (growth exponent).
void whole_run_row(const std::string& name, const Surface_mesh& mesh, const std::vector<std::string>& program,
                   Whole_run_size& previous)
{
  namespace fs = std::filesystem;
  const fs::path folder = fs::temp_directory_path() / ("smcg_whole_run_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const std::string input = (folder / "input.off").string(), report = (folder / "report.json").string();
  {
    std::ofstream out(input);
    out.precision(17);
    CGAL::IO::write_OFF(out, mesh);
  }
  const double floor_before = Surface_mesh_cut_graph_benchmark::cholesky_floor_milliseconds(mesh);
  std::vector<std::string> arguments = {input, "-o", (folder / "unfolded.obj").string(), "--cut",
                                        (folder / "cut.obj").string(), "--report", report, "--timings", "--quiet"};
  arguments.insert(arguments.end(), program.begin() + 1, program.end());
  const Surface_mesh_cut_graph_benchmark::Program_run run =
    Surface_mesh_cut_graph_benchmark::run_program(program.front(), arguments, report);
  const double floor = std::min(floor_before, Surface_mesh_cut_graph_benchmark::cholesky_floor_milliseconds(mesh));
  const auto tree_cotree_start = std::chrono::steady_clock::now();
  double tree_cotree_ms = std::numeric_limits<double>::quiet_NaN();
  try
  {
    Surface_mesh_cut_graph_benchmark::compute_tree_cotree_cut(mesh);
    tree_cotree_ms = SMCG::internal::milliseconds_since(tree_cotree_start);
  }
  catch(const std::exception&) {} // printed as NaN
  std::error_code ignored;
  fs::remove_all(folder, ignored);
  const double vertices = double(num_vertices(mesh));
  if(run.exit_code != 0)
  {
    std::printf("%-28s %8.0f  cut_graph exited with %d\n", name.c_str(), vertices, run.exit_code);
    return;
  }
  auto timing = [&](const char* key) { return Surface_mesh_cut_graph_benchmark::report_number(run.report, "timings_ms", key); };
  const double library = timing("function") + timing("reeb_graph") + timing("handle_cuts") + timing("cut_graph") +
                         timing("schema") + timing("unfolding");
  const double peak = Surface_mesh_cut_graph_benchmark::report_number(run.report, "memory", "peak_resident_bytes");
  const double growth = previous.vertices > 0 && vertices > 1.5 * previous.vertices
    ? Surface_mesh_cut_graph_benchmark::growth_exponent(previous.milliseconds, previous.vertices,
                                                        run.wall_milliseconds, vertices)
    : std::numeric_limits<double>::quiet_NaN();
  previous = Whole_run_size{vertices, run.wall_milliseconds};
  // other: the process, the checks, the report and measures, freeing (the whole run less the parts)
  const double other = run.wall_milliseconds - timing("read_input") - library - timing("write_outputs");
  std::printf("%-28s %8.0f %8.1f %7.1f %7.1f %7.1f %8.1f %6.1f %8.1f %7.1f %7.1f %9.1f %9.1f %8.1f %6.2f %6.2f %7.0f %5.2f %7.1f %6s\n",
              name.c_str(), vertices, timing("read_input"), timing("function"), timing("reeb_graph"),
              timing("handle_cuts"), timing("cut_graph"), timing("schema"), timing("unfolding"), timing("write_outputs"),
              other, run.wall_milliseconds, library, floor, run.wall_milliseconds / floor, library / floor, peak / 1e6,
              peak / vertices / 1e3, tree_cotree_ms, number_or_dash(growth, "%.2f").c_str());
  std::fflush(stdout);
}

// Runs each series (MESH.off:STEPS,... for a data-set mesh after that many Loop subdivisions, or
// plate-gG:VERTICES,... for generated plates of genus G), one mesh at a time.
// `program`: the cut_graph program's path, then options added to each run.
void run_whole_runs(const std::vector<std::string>& series, bool quick, const std::vector<std::string>& program)
{
  std::printf("%-28s %8s %8s %7s %7s %7s %8s %6s %8s %7s %7s %9s %9s %8s %6s %6s %7s %5s %7s %6s\n", "mesh", "V",
              "read ms", "f ms", "Reeb", "cuts", "links", "schema", "unfold", "write", "other", "whole ms", "library",
              "Cholesky", "whole/", "lib/", "peak MB", "KB/V", "t-c ms", "growth");
  for(const std::string& one : series)
  {
    const std::size_t colon = one.rfind(':');
    const std::string base = one.substr(0, colon);
    std::vector<double> sizes;
    for(std::size_t at = colon; at != std::string::npos && at + 1 < one.size(); at = one.find(',', at + 1))
      sizes.push_back(std::atof(one.c_str() + at + 1));
    Whole_run_size previous;
    if(base.rfind("plate-g", 0) == 0)
    {
      const int genus = std::atoi(base.c_str() + 7);
      for(double vertices : sizes)
        if(!quick || vertices < 5e5)
          whole_run_row(base + " " + number_or_dash(vertices, "%.0e"),
                        generate_surface(genus, 0, resolution_for_vertices(genus, vertices)), program, previous);
      continue;
    }
    Surface_mesh mesh;
    if(colon == std::string::npos || !read_mesh(std::filesystem::exists(base) ? base : cgal_data_path(base), mesh))
    {
      std::printf("%s: cannot read (expected MESH.off:STEPS,... or plate-gG:VERTICES,...)\n", one.c_str());
      continue;
    }
    int steps_done = 0;
    for(double steps : sizes)
    {
      if(quick && double(num_vertices(mesh)) * std::pow(4., steps - steps_done) > 5e5) break;
      if(int(steps) > steps_done)
        CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(int(steps) - steps_done));
      steps_done = std::max(steps_done, int(steps));
      whole_run_row(std::filesystem::path(base).stem().string() + (steps_done > 0 ? " + " + std::to_string(steps_done) +
                      " Loop" : std::string()), mesh, program, previous);
    }
  }
}
} // namespace

int main(int argc, char** argv)
{
  Surface_mesh_cut_graph_tools::tune_process(argv); // as the cut_graph program does
  bool quick = false;
  bool data_set = true;
  bool scaling = false;
  bool whole_run = false;
  std::vector<std::string> program = {SMCG_CUT_GRAPH_EXECUTABLE};
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if(argument == "--quick") quick = true;
    else if(argument == "--generated-only") data_set = false;
    else if(argument == "--scaling") scaling = true;
    else if(argument == "--whole-run") whole_run = true;
    else if(argument == "--program" && i + 1 < argc) program.front() = argv[++i];
    else if(argument == "--program-option" && i + 1 < argc) program.push_back(argv[++i]);
    else if(argument == "--symmetric-weights") embedding_weights = SMCG::Embedding_weights::symmetric_mean_value;
    else if(argument == "--symmetric-unfolding") unfolding_method = SMCG::Parameterization_method::symmetric_mean_value;
    else if(argument == "--help" || argument == "-h")
    {
      std::printf("usage: bench_table1 [--quick] [--generated-only] [--symmetric-weights] [--symmetric-unfolding] [MESH ...]\n"
                  "       bench_table1 --scaling [--symmetric-weights] [--symmetric-unfolding]\n"
                  "       bench_table1 --whole-run [--quick] [--program CUT_GRAPH] [--program-option OPTION ...] [SERIES ...]\n"
                  "  --quick                the small meshes only\n"
                  "  --generated-only       not CGAL's data set\n"
                  "  --scaling              mesh to unfolded disk, genus 1 and 10, 10k to 1M vertices\n"
                  "  --whole-run            the cut_graph program, file to files, beside a Cholesky floor;\n"
                  "                         SERIES: MESH.off:STEPS,... (Loop subdivisions) or plate-gG:VERTICES,...\n"
                  "                         (--quick: below 500k vertices)\n"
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
  if(whole_run)
  {
    run_whole_runs(files.empty() ? default_series : files, quick, program);
    return 0;
  }
  std::printf("%-26s %8s %4s %4s  %-16s %-6s %9s %9s %9s %9s %9s %9s %9s %8s %9s %5s %9s %s\n", "mesh", "V", "g", "b",
              "join", "sched", "f ms", "Reeb ms", "cuts ms", "links ms", "R+M+C ms", "unfold ms", "total ms", "|cut|",
              "L2", "flip", "t-c ms", "paper (R+M+C)");
  if(scaling)
  {
    // Mesh to unfolded disk with both schedules (the aims, single schedule: genus 1 at 10k
    // under 50 ms, genus 10 at 1M under 10 s); the mesh generation is not timed.
    for(int genus : {1, 10})
      for(double vertices : {1e4, 1e5, 1e6})
      {
        Entry entry{"generated g" + std::to_string(genus) + " b0",
                    generate_surface(genus, 0, resolution_for_vertices(genus, vertices)), "-"};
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
  for(const Paper_row& row : paper_rows)
  {
    if(quick && row.vertices > 20000) continue;
    Surface_mesh mesh = generate_surface(row.genus, row.boundaries, resolution_for_vertices(row.genus, row.vertices));
    entries.push_back({"generated g" + std::to_string(row.genus) + " b" + std::to_string(row.boundaries), mesh,
                       paper_column(row, false)});
  }
  std::vector<std::string> names = {"eight.off", "elephant.off", "couplingdown.off", "anchor_dense.off",
                                    "femur.off", "turbine.off", "polygon_mesh.off", "elephant-with-holes.off",
                                    "mech-holes-shark.off", "cheese.off"};
  if(!quick) names.push_back("refined_elephant.off");
  if(!data_set) names.clear();
  const std::size_t first_data_set_entry = entries.size();
  for(const std::string& name : names)
  {
    Surface_mesh mesh;
    if(read_mesh(cgal_data_path(name), mesh)) entries.push_back({name, mesh, "-"});
  }
  for(const std::string& file : files)
  {
    Surface_mesh mesh;
    if(read_mesh(file, mesh)) entries.push_back({file, mesh, "-"});
    else std::printf("%s: cannot read\n", file.c_str());
  }
  mark_closest_to_paper_rows(entries, first_data_set_entry);
  for(const Entry& entry : entries)
    run(entry, all_members);
  return 0;
}
