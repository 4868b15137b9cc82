// cut_graph handles MESH [--function KIND[:ARGS]] [--levels N] [--meridian shortest|sliced|middle|index:K]
//                        [--snap T] --out MSTAR.off [--json]
// Cuts the handles of MESH along meridian iso-contours (Handle_cutter, section 2.1), writes the
// genus-0 surface M* and reports the cuts.

#include "Command_registry.h"
#include "Report_json.h"
#include "Mesh_input.h"
#include "Scalar_field_option.h"

#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace cut_graph_tool {
namespace {

namespace SMCG = CGAL::Surface_mesh_cut_graph;

// The values of the options, filled by CLI11.
struct Handles_job
{
  std::string path, function = "height", meridian = "shortest", output;
  long levels = 16;
  bool json = false;
  SMCG::Handle_cutter_options options;
};

// shortest | sliced | middle | index:K into `options`. \throws Usage_error for another value.
void parse_handle_meridian(const std::string& meridian, SMCG::Handle_cutter_options& options)
{
  if(meridian == "shortest") options.meridian = SMCG::Meridian_choice::shortest;
  else if(meridian == "sliced") options.meridian = SMCG::Meridian_choice::sliced_shortest;
  else if(meridian == "middle") options.meridian = SMCG::Meridian_choice::middle;
  else if(meridian.compare(0, 6, "index:") == 0)
  {
    options.meridian = SMCG::Meridian_choice::index;
    std::size_t used = 0;
    long k = -1;
    try { k = std::stol(meridian.substr(6), &used); } catch(...) { used = 0; }
    if(used == 0 || used != meridian.size() - 6 || k < 0)
      throw Usage_error("index:K needs a non-negative integer K, not '" + meridian.substr(6) + "'");
    options.meridian_index = std::size_t(k);
  }
  else
    throw Usage_error("must be shortest, sliced, middle or index:K, not '" + meridian + "'");
}

int run_handles(Handles_job& job);

Command_run declare_handles(CLI::App& app)
{
  auto job = std::make_shared<Handles_job>();
  app.description("Cuts the g handles of the triangle mesh MESH along meridian iso-contours of a scalar field\n"
                  "(section 2.1 of the paper): the Reeb graph of the field is walked from its branching nodes,\n"
                  "and on each handle path one contour whose cut keeps the surface connected and lowers the\n"
                  "genus is inserted into the mesh and cut open. On bordered meshes, when no such contour is\n"
                  "left, an open contour between two different boundaries is cut (it merges them) and the Reeb\n"
                  "graph is rebuilt on the cut surface. Writes the genus-0 surface M* (2g + b boundaries when\n"
                  "every meridian is closed) and prints the cuts: kind, closed or open, level, length.");
  app.footer("Exit codes: 0 success, 1 bad input (unreadable mesh, or no contour of the field can cut\n"
             "the handles: the message suggests another field), 2 usage error, 3 the output could not be\n"
             "written (nothing is left).");
  app.add_option("MESH", job->path, "the triangle mesh")->required();
  declare_function_option(app, job->function);
  app.add_option("--levels", job->levels, "levels of the Reeb graph before refinement (default 16)")
    ->type_name("N")->check(whole_number(1));
  app.add_option("--meridian", job->meridian,
                 "contour of each handle path: shortest (default), middle, sliced, or\n"
                 "index:K (the K-th contour along the path, from 0, clamped)")
    ->type_name("CHOICE")
    ->check(checked_by([](const std::string& text) { SMCG::Handle_cutter_options o; parse_handle_meridian(text, o); },
                       "shortest|sliced|middle|index:K"));
  app.add_option("--snap", job->options.snap_tolerance,
                 "crossings closer than T (relative, along an edge) to a vertex\n"
                 "snap to it (default 0.05)")
    ->type_name("T")->check(half_open_interval(0., 0.5));
  app.add_flag("--edges-only", job->options.along_edges,
               "cut each handle along the mesh edges beside its contour (the\n"
               "faces are not refined where every contour has such a walk)");
  app.add_option("-o,--out", job->output, "the cut surface (.off, .obj or .ply), written atomically")
    ->type_name("MSTAR.off")->required()
    ->check(checked_by([](const std::string& output) {
      const std::string extension = file_extension(output);
      if(extension != "off" && extension != "obj" && extension != "ply")
        throw Usage_error("must end in .off, .obj or .ply, not '" + output + "'");
    }, ""));
  app.add_flag("--json", job->json, "print a JSON report instead of text");
  return [job](const std::vector<std::string>&) { return run_handles(*job); };
}

// Writes the mesh to a temporary file next to `path`, then renames it: a failure never leaves a
// half-written output.
bool write_mesh_atomically(const std::string& path, const Surface_mesh& mesh, std::string& error)
{
  const std::string extension = file_extension(path);
  if(extension != "off" && extension != "obj" && extension != "ply")
  {
    error = path + ": unsupported output format '" + extension + "' (expected .off, .obj or .ply)";
    return false;
  }
  const std::string temporary = path + ".tmp" + std::to_string(::getpid()) + "." + extension;
  bool written = false;
  try
  {
    written = CGAL::IO::write_polygon_mesh(temporary, mesh, CGAL::parameters::stream_precision(17));
  }
  catch(const std::exception& e)
  {
    error = path + ": cannot write (" + e.what() + ")";
  }
  if(!written)
  {
    std::remove(temporary.c_str());
    if(error.empty()) error = path + ": cannot write the file";
    return false;
  }
  if(std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    error = path + ": cannot move the written file into place";
    return false;
  }
  return true;
}

typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, double> Scalar_map;
typedef SMCG::Reeb_graph_2_manifold<Surface_mesh, Scalar_map> Reeb_graph;
typedef SMCG::Handle_cutter<Surface_mesh, Scalar_map> Cutter;

// The sides along each boundary cycle of M*, as runs of labels.
std::vector<std::vector<std::string> > boundary_sides(const Cutter& cutter)
{
  const Surface_mesh& result = cutter.mesh();
  std::vector<std::vector<std::string> > cycles;
  std::set<Surface_mesh::Halfedge_index> seen;
  for(auto h : halfedges(result))
  {
    if(!is_border(h, result) || seen.count(h)) continue;
    std::vector<std::string> names;
    for(auto b : CGAL::halfedges_around_face(h, result))
    {
      seen.insert(b);
      const std::string name = cutter.label(b).name();
      if(names.empty() || names.back() != name) names.push_back(name);
    }
    if(names.size() > 1 && names.front() == names.back()) names.pop_back();
    cycles.push_back(names);
  }
  return cycles;
}

// The report of --json: the input, the Reeb graph, every cut and M* with the sides of its boundaries.
Json handles_json(const Handles_job& job, const Reeb_graph& reeb, const Cutter& cutter)
{
  const std::string& path = job.path;
  const std::string& function = job.function;
  const std::string& output = job.output;
  const SMCG::Mesh_topology& in = cutter.input_topology();
  const SMCG::Mesh_topology& out = cutter.result_topology();
  const std::vector<std::vector<std::string> > cycles = boundary_sides(cutter);
  Json report = Json::object();
  report["file"] = path;
  report["function"] = function;
  report["meridian"] = job.meridian;
  Json& input = report["input"] = Json::object();
  input["vertices"] = in.vertices;
  input["faces"] = in.faces;
  input["boundaries"] = in.boundaries;
  input["components"] = in.components;
  input["genus"] = in.genus;
  Json& rg = report["reeb_graph"] = Json::object();
  rg["nodes"] = reeb.number_of_nodes();
  rg["arcs"] = reeb.number_of_arcs();
  rg["loops"] = reeb.number_of_loops();
  rg["levels"] = reeb.levels().size();
  rg["rebuilds"] = cutter.number_of_rebuilds();
  Json& cuts = report["handle_cuts"] = Json::array();
  for(const auto& cut : cutter.cuts())
  {
    Json c = Json::object();
    c["meridian"] = cut.meridian + 1;
    c["kind"] = cut.kind == SMCG::Handle_cut::merging ? "merging" : "genus-lowering";
    c["closed"] = cut.is_closed;
    c["level"] = cut.level;
    c["length"] = cut.length;
    c["edges"] = cut.number_of_edges;
    c["along_edges"] = cut.along_edges;
    c["round"] = cut.round;
    c["path_position"] = cut.path_position;
    c["path_size"] = cut.path_size;
    c["choice"] = SMCG::to_string(cut.choice);
    cuts.push_back(c);
  }
  Json& genus0 = report["genus0"] = Json::object();
  genus0["vertices"] = out.vertices;
  genus0["faces"] = out.faces;
  genus0["boundaries"] = out.boundaries;
  genus0["expected_boundaries"] = cutter.expected_number_of_boundaries();
  genus0["components"] = out.components;
  genus0["genus"] = out.genus;
  genus0["euler_characteristic"] = out.euler_characteristic;
  Json& boundary_list = genus0["boundary_sides"] = Json::array();
  for(const auto& names : cycles)
  {
    Json sides = Json::array();
    for(const auto& n : names) sides.push_back(n);
    boundary_list.push_back(sides);
  }
  report["output"] = output;
  return report;
}

int run_handles(Handles_job& job)
{
  const std::string& path = job.path;
  const std::string& output = job.output;
  const std::string& function = job.function;
  SMCG::Handle_cutter_options& options = job.options;
  parse_handle_meridian(job.meridian, options);
  options.reeb_graph_options.number_of_levels = std::size_t(job.levels);

  Surface_mesh mesh;
  std::string error;
  if(!read_input_mesh(path, mesh, error))
  {
    std::cerr << "cut_graph handles: " << error << "\n";
    return bad_input;
  }
  // Several components are fine (each is cut on its own); everything else the pipeline refuses.
  const auto problems = SMCG::check_mesh(mesh, false, 3);
  if(!problems.empty())
  {
    std::cerr << "cut_graph handles: " << path << ": " << problems.front().message << "\n";
    return bad_input;
  }

  Scalar_map f;
  if(!compute_scalar_field_option(mesh, function, "v:handles_function", f, error))
  {
    std::cerr << "cut_graph handles: " << error << "\n";
    return bad_input;
  }

  try
  {
    const Reeb_graph reeb(mesh, f, options.reeb_graph_options);
    const Cutter cutter(reeb, options);
    Surface_mesh result = cutter.mesh();
    if(!write_mesh_atomically(output, result, error))
    {
      std::cerr << "cut_graph handles: " << error << "\n";
      return could_not_write;
    }

    const SMCG::Mesh_topology& in = cutter.input_topology();
    const SMCG::Mesh_topology& out = cutter.result_topology();
    if(job.json)
      std::cout << dump_json(handles_json(job, reeb, cutter)) << "\n";
    else
    {
      std::cout << path << ": " << in.vertices << " vertices, genus " << in.genus << ", " << in.boundaries
                << " boundaries; function " << function << "; Reeb graph " << reeb.number_of_nodes() << " nodes, "
                << reeb.number_of_loops() << " loops\n";
      for(const auto& cut : cutter.cuts())
        std::cout << "  cut " << cut.meridian + 1 << ": "
                  << (cut.kind == SMCG::Handle_cut::merging ? "merging" : "genus-lowering") << ", "
                  << (cut.is_closed ? "closed" : "open") << ", level " << cut.level << ", length " << cut.length
                  << ", " << cut.number_of_edges << " edges (contour " << cut.path_position + 1 << " of "
                  << cut.path_size << " on its path, " << SMCG::to_string(cut.choice) << ")\n";
      std::cout << "M*: " << out.vertices << " vertices, genus " << out.genus << ", " << out.boundaries
                << " boundaries, " << out.components << " component(s); written to " << output << "\n";
    }
    return success;
  }
  catch(const SMCG::No_handle_cut_error& e)
  {
    std::cerr << "cut_graph handles: " << path << ": " << e.what() << "\n";
    return bad_input;
  }
  catch(const std::invalid_argument& e)
  {
    std::cerr << "cut_graph handles: " << path << ": " << e.what() << "\n";
    return bad_input;
  }
}

Command_registration handles_registration("handles", {"cut the handles along meridian iso-contours (genus-0 surface M*)",
                                              declare_handles});

} // namespace
} // namespace cut_graph_tool
