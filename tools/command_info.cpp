// cut_graph info MESH [--json]: the topology of a mesh and whether the pipeline can take it.

#include "Command_registry.h"
#include "Report_json.h"
#include "Mesh_input.h"

#include <iostream>
#include <memory>

namespace cut_graph_tool {
namespace {

// The values of the options, filled by CLI11.
struct Info_job
{
  std::string path;
  bool json = false;
  Input_options options;
};

int run_info(const Info_job& job);

Command_run declare_info(CLI::App& app)
{
  auto job = std::make_shared<Info_job>();
  app.description("Prints the topology of MESH: vertices V, edges E, faces F, Euler characteristic V - E + F,\n"
                  "boundary components b, connected components, genus (per component and in all), and the\n"
                  "problems that keep the main job (cut_graph MESH) from taking it: non-manifold vertices, degenerate\n"
                  "faces, boundary vertices of two components at the same point (propose --weld). Faces of more\n"
                  "than three sides are counted; the main job triangulates them.");
  app.footer("Exit codes: 0 success, 1 the file cannot be read as an oriented 2-manifold (the message says why),\n"
             "2 usage error.");
  app.add_option("MESH", job->path, "the mesh file")->required();
  app.add_flag("--json", job->json, "print a JSON object instead of text");
  declare_weld_option(app, job->options, "merge coincident points first (--weld=TOLERANCE: closer than TOLERANCE times\n"
                      "the bounding-box diagonal), as the main job's --weld does");
  app.add_flag("--repair", job->options.repair,
               "split non-manifold edges, remove degenerate and needle faces, as the main\n"
               "job's --repair does (the topology is then the repaired mesh's)");
  return [job](const std::vector<std::string>&) { return run_info(*job); };
}

int run_info(const Info_job& job)
{
  const std::string& path = job.path;
  const Input_options& options = job.options;
  Surface_mesh mesh;
  std::string error;
  Input_notes notes;
  if(!read_input_mesh(path, mesh, error, &notes, options))
  {
    std::cerr << "cut_graph info: " << error << "\n";
    return bad_input;
  }
  // The main job's verdict, on a copy that it would triangulate (and repair).
  Surface_mesh triangulated = mesh;
  const std::vector<std::string> problems = pipeline_problems(triangulated, notes, 10, options);
  const auto topology = CGAL::Surface_mesh_cut_graph::compute_mesh_topology(options.repair ? triangulated : mesh);

  if(job.json)
  {
    Json report = Json::object();
    report["file"] = path;
    report["vertices"] = topology.vertices;
    report["edges"] = topology.edges;
    report["faces"] = topology.faces;
    report["euler_characteristic"] = topology.euler_characteristic;
    report["boundaries"] = topology.boundaries;
    report["components"] = topology.components;
    report["genus"] = topology.genus;
    Json& per_component = report["genus_per_component"] = Json::array();
    for(long g : topology.genus_per_component)
      per_component.push_back(g);
    report["unreferenced_vertices"] = notes.unreferenced_vertices;
    report["split_non_manifold_vertices"] = notes.split_non_manifold_vertices;
    report["reoriented"] = notes.reoriented;
    report["faces_to_triangulate"] = notes.triangulated_faces;
    if(options.repair)
    {
      report["split_non_manifold_edges"] = notes.split_non_manifold_edges;
      report["removed_degenerate_faces"] = notes.removed_faces;
    }
    if(options.weld)
    {
      report["welded_points"] = notes.welded_points;
      report["collapsed_faces"] = notes.collapsed_faces;
    }
    report["suitable_for_cut_graph"] = problems.empty();
    Json& list = report["problems"] = Json::array();
    for(const auto& problem : problems)
      list.push_back(problem);
    std::cout << dump_json(report) << "\n";
  }
  else
  {
    std::cout << path << "\n"
              << "  vertices " << topology.vertices << ", edges " << topology.edges << ", faces "
              << topology.faces << "\n"
              << "  Euler characteristic " << topology.euler_characteristic << ", boundaries "
              << topology.boundaries << ", components " << topology.components << ", genus "
              << topology.genus << "\n";
    if(topology.components > 1)
    {
      std::cout << "  genus per component:";
      for(long g : topology.genus_per_component)
        std::cout << " " << g;
      std::cout << "\n";
    }
    if(notes.unreferenced_vertices > 0)
      std::cout << "  " << notes.unreferenced_vertices << " vertices of the file are used by no face (ignored)\n";
    if(notes.split_non_manifold_vertices > 0)
      std::cout << "  " << notes.split_non_manifold_vertices
                << " copies of pinched (non-manifold) vertices were made, one per extra fan of faces\n";
    if(notes.reoriented)
      std::cout << "  faces were reoriented consistently\n";
    if(options.weld)
      std::cout << "  --weld merged " << notes.welded_points << " points and dropped " << notes.collapsed_faces
                << " faces whose vertices merged\n";
    if(options.repair)
      std::cout << "  --repair split " << notes.split_non_manifold_edges << " non-manifold edges and removed "
                << notes.removed_faces << " degenerate or needle faces\n";
    if(notes.triangulated_faces > 0)
      std::cout << "  " << notes.triangulated_faces << " faces have more than three sides (the main job "
                << "triangulates them)\n";
    if(problems.empty())
      std::cout << "  suitable for the cut-graph pipeline" << (topology.components > 1 ? " (one chart per component)" : "")
                << "\n";
    else
      for(const auto& problem : problems)
        std::cout << "  not suitable: " << problem << "\n";
  }
  return success;
}

Command_registration info_registration("info", {"topology summary of a mesh", declare_info});

} // namespace
} // namespace cut_graph_tool
