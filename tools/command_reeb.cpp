// cut_graph reeb MESH [--function KIND[:ARGS]] [--levels N] [--no-refine] [--json] [--obj OUT.obj]:
// the Reeb graph of a scalar field (section 2.1 of the paper), for people to read and to view.

#include "Command_registry.h"
#include "Report_json.h"

#include <CGAL/Surface_mesh_cut_graph/IO/write_reeb_graph_svg.h>
#include "Mesh_input.h"
#include "Output_files.h"
#include "Scalar_field_option.h"

#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace cut_graph_tool {
namespace {

namespace SMCG = CGAL::Surface_mesh_cut_graph;
typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, double> Scalar_map;
typedef SMCG::Reeb_graph_2_manifold<Surface_mesh, Scalar_map> Reeb_graph;

// The values of the options, filled by CLI11.
struct Reeb_job
{
  std::string path, function = "height", obj, svg;
  long levels = 16;
  bool json = false, no_refine = false;
};

int run_reeb(const Reeb_job& job);

Command_run declare_reeb(CLI::App& app)
{
  auto job = std::make_shared<Reeb_job>();
  app.description("Computes the Reeb graph of a scalar field on the triangle mesh MESH by slicing it at N levels\n"
                  "(default 16, uniform in the open range of the field), adding levels inside strips of positive\n"
                  "genus until none is left (so a closed mesh of genus g gives g loops), and prints its levels,\n"
                  "nodes (contour components and critical regions), arcs, loops and candidate handle arcs.");
  app.footer("Exit codes: 0 success, 1 bad input (unreadable mesh, non-triangle faces, bad field), 2 usage error,\n"
             "3 the OBJ file could not be written (nothing is left).");
  app.add_option("MESH", job->path, "the triangle mesh")->required();
  declare_function_option(app, job->function);
  app.add_option("--levels", job->levels, "number of uniform levels before refinement (default 16)")
    ->type_name("N")->check(whole_number(0));
  app.add_option("--svg", job->svg, "the graph as a picture: nodes at their level of f, by type, loops in blue")
    ->type_name("OUT.svg");
  app.add_flag("--no-refine", job->no_refine, "keep the given levels even if a strip hides a handle");
  app.add_flag("--json", job->json, "print a JSON object instead of text");
  app.add_option("--obj", job->obj,
                 "write the graph (nodes at their centroids, arcs as lines, group 'reeb_graph') and\n"
                 "the contours (one polyline group per contour node) as an OBJ file")
    ->type_name("OUT.obj");
  return [job](const std::vector<std::string>&) { return run_reeb(*job); };
}

const char* kind_name(Reeb_graph::Node_kind kind)
{
  switch(kind)
  {
    case Reeb_graph::Node_kind::terminal: return "terminal";
    case Reeb_graph::Node_kind::internal: return "internal";
    default: return "branching";
  }
}

std::array<double, 3> edge_point_position(const Surface_mesh& mesh, const SMCG::Edge_point<Surface_mesh>& p)
{
  const Point_3& a = mesh.point(source(p.halfedge, mesh));
  const Point_3& b = mesh.point(target(p.halfedge, mesh));
  return {(1 - p.t) * a.x() + p.t * b.x(), (1 - p.t) * a.y() + p.t * b.y(), (1 - p.t) * a.z() + p.t * b.z()};
}

// Writes the graph to `out` (see --obj).
void write_obj(std::ostream& out, const Surface_mesh& mesh, const Reeb_graph& rg)
{
  out << "# Reeb graph: " << rg.number_of_nodes() << " nodes, " << rg.number_of_arcs() << " arcs, "
      << rg.number_of_loops() << " loops, " << rg.levels().size() << " levels\n";
  out << "o reeb_graph\ng reeb_graph\n";
  for(std::size_t n = 0; n < rg.number_of_nodes(); ++n)
  {
    const Point_3& c = rg.node(n).centroid;
    out << "v " << c.x() << " " << c.y() << " " << c.z() << "\n";
  }
  for(std::size_t a = 0; a < rg.number_of_arcs(); ++a)
    out << "l " << rg.arc(a).source + 1 << " " << rg.arc(a).target + 1 << "\n";
  std::size_t next_vertex = rg.number_of_nodes() + 1;
  for(std::size_t n = 0; n < rg.number_of_nodes(); ++n)
  {
    const auto& node = rg.node(n);
    if(!node.has_contour)
      continue;
    out << "g contour_" << n << "_level_" << node.level_index << "\n";
    for(const auto& p : node.contour.points)
    {
      const auto x = edge_point_position(mesh, p);
      out << "v " << x[0] << " " << x[1] << " " << x[2] << "\n";
    }
    out << "l";
    for(std::size_t i = 0; i < node.contour.points.size(); ++i)
      out << " " << next_vertex + i;
    if(node.is_closed)
      out << " " << next_vertex;
    out << "\n";
    next_vertex += node.contour.points.size();
  }
}

// The graph as the JSON object of --json: the mesh's topology, the levels, nodes, arcs, strips and
// the arcs on cycles.
Json reeb_json(const std::string& path, const std::string& function, const SMCG::Mesh_topology& topology,
               const Reeb_graph& rg)
{
  const std::vector<std::size_t>& cycle_arcs = rg.cycle_arcs();
  Json report = Json::object();
  report["file"] = path;
  report["function"] = function;
  report["vertices"] = topology.vertices;
  report["faces"] = topology.faces;
  report["genus"] = topology.genus;
  report["boundaries"] = topology.boundaries;
  report["components"] = topology.components;
  report["loops"] = rg.number_of_loops();
  report["refinements"] = rg.number_of_refinements();
  report["unresolved_strips"] = rg.number_of_unresolved_strips();
  Json& level_list = report["levels"] = Json::array();
  for(double a : rg.levels())
    level_list.push_back(a);
  Json& node_list = report["nodes"] = Json::array();
  for(std::size_t n = 0; n < rg.number_of_nodes(); ++n)
  {
    const auto& node = rg.node(n);
    Json item = Json::object();
    item["index"] = n;
    item["type"] = node.has_contour ? "contour" : "strip";
    item["kind"] = kind_name(node.kind);
    item["degree"] = node.degree;
    item["level"] = node.level;
    item["level_index"] = node.level_index;
    if(node.has_contour)
    {
      item["closed"] = node.is_closed;
      item["length"] = node.length;
      item["points"] = node.contour.size();
    }
    else
      item["strip"] = node.strip;
    Json& c = item["centroid"] = Json::array();
    c.push_back(node.centroid.x());
    c.push_back(node.centroid.y());
    c.push_back(node.centroid.z());
    node_list.push_back(item);
  }
  Json& arc_list = report["arcs"] = Json::array();
  for(std::size_t a = 0; a < rg.number_of_arcs(); ++a)
  {
    Json item = Json::object();
    item["index"] = a;
    item["source"] = rg.arc(a).source;
    item["target"] = rg.arc(a).target;
    item["strip"] = rg.arc(a).strip;
    item["on_cycle"] = !rg.is_bridge(a);
    arc_list.push_back(item);
  }
  Json& strip_list = report["strips"] = Json::array();
  for(std::size_t s = 0; s < rg.number_of_strips(); ++s)
  {
    const auto& strip = rg.strip(s);
    Json item = Json::object();
    item["index"] = s;
    item["interval"] = strip.level_index;
    item["faces"] = strip.faces.size();
    item["contours"] = strip.contours.size();
    item["genus"] = strip.genus;
    item["euler_characteristic"] = strip.euler_characteristic;
    item["boundary_cycles"] = strip.number_of_boundary_cycles;
    strip_list.push_back(item);
  }
  Json& cycle_list = report["cycle_arcs"] = Json::array();
  for(std::size_t a : cycle_arcs)
    cycle_list.push_back(a);
  return report;
}

// The graph as text: the levels, the counts of each kind of node, every node and arc.
void print_reeb_graph(const std::string& path, const std::string& function, const SMCG::Mesh_topology& topology,
                      const Reeb_graph& rg)
{
  std::size_t closed = 0, open = 0, terminal = 0, branching = 0, strip_nodes = 0;
  for(const auto& node : rg.nodes())
  {
    if(node.has_contour)
      (node.is_closed ? closed : open) += 1;
    else
      ++strip_nodes;
    if(node.kind == Reeb_graph::Node_kind::terminal) ++terminal;
    if(node.kind == Reeb_graph::Node_kind::branching) ++branching;
  }
  const std::vector<std::size_t>& cycle_arcs = rg.cycle_arcs();
  std::cout << path << ": " << topology.vertices << " vertices, " << topology.faces << " faces, genus "
            << topology.genus << ", " << topology.boundaries << " boundaries, " << topology.components
            << " component(s)\n";
  std::cout << "function " << function << "; " << rg.levels().size() << " levels";
  if(rg.number_of_refinements() > 0)
    std::cout << " (after " << rg.number_of_refinements() << " refinement passes)";
  std::cout << ":";
  for(double a : rg.levels())
    std::cout << " " << a;
  std::cout << "\n";
  std::cout << "nodes " << rg.number_of_nodes() << " (contours: " << closed << " closed, " << open
            << " open; critical regions: " << strip_nodes << "; terminal " << terminal << ", branching "
            << branching << ")\n"
            << "arcs " << rg.number_of_arcs() << ", strips " << rg.number_of_strips() << ", loops "
            << rg.number_of_loops() << ", candidate handle arcs " << cycle_arcs.size() << "\n";
  if(rg.number_of_unresolved_strips() > 0)
    std::cout << "warning: " << rg.number_of_unresolved_strips()
              << " strip(s) of positive genus left (plateaus of the field, or --no-refine): the loops "
                 "may miss handles\n";
  for(std::size_t n = 0; n < rg.number_of_nodes(); ++n)
  {
    const auto& node = rg.node(n);
    std::cout << "  node " << n << ": ";
    if(node.has_contour)
      std::cout << (node.is_closed ? "closed" : "open") << " contour at level " << node.level_index << " ("
                << node.level << "), length " << node.length << ", " << node.contour.size() << " points";
    else
      std::cout << "critical region (strip " << node.strip << ", interval " << node.level_index << "), f ~ "
                << node.level;
    std::cout << ", " << kind_name(node.kind) << ", centroid (" << node.centroid << ")\n";
  }
  for(std::size_t a = 0; a < rg.number_of_arcs(); ++a)
    std::cout << "  arc " << a << ": " << rg.arc(a).source << " -> " << rg.arc(a).target << " (strip "
              << rg.arc(a).strip << ")" << (rg.is_bridge(a) ? "" : ", on a cycle") << "\n";
}

int run_reeb(const Reeb_job& job)
{
  const std::string& path = job.path;
  const std::string& function = job.function;
  const long levels = job.levels;

  Surface_mesh mesh;
  std::string error;
  if(!read_input_mesh(path, mesh, error))
  {
    std::cerr << "cut_graph reeb: " << error << "\n";
    return bad_input;
  }
  const auto topology = SMCG::compute_mesh_topology(mesh);

  Scalar_map f;
  if(!compute_scalar_field_option(mesh, function, "v:reeb_function", f, error))
  {
    std::cerr << "cut_graph reeb: " << path << ": " << error << "\n";
    return bad_input;
  }

  SMCG::Reeb_graph_options options;
  options.number_of_levels = std::size_t(levels);
  options.refine = !job.no_refine;
  const Reeb_graph rg(mesh, f, options);

  if(job.json)
    std::cout << dump_json(reeb_json(path, function, topology, rg)) << "\n";
  else
    print_reeb_graph(path, function, topology, rg);
  // Through temporary files renamed at the end; Output_error (exit code 3) if one cannot be written.
  Output_files files;
  if(!job.obj.empty())
    files.write(job.obj, [&](std::ostream& out) { write_obj(out, mesh, rg); }, 10);
  if(!job.svg.empty())
    files.write(job.svg, [&](std::ostream& out) {
      SMCG::IO::write_reeb_graph_svg(out, rg, {path + ": f = " + function + ", " + std::to_string(rg.number_of_nodes()) +
                                                 " nodes, " + std::to_string(rg.number_of_arcs()) + " arcs, " +
                                                 std::to_string(rg.number_of_loops()) + " loops (blue)",
                                               "black: minima and maxima, red: branchings, white: contours"});
    }, 6);
  files.commit();
  return success;
}

Command_registration reeb_registration("reeb", {"Reeb graph of a scalar field (nodes, arcs, loops)", declare_reeb});

} // namespace
} // namespace cut_graph_tool
