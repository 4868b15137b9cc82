// cut_graph loops MESH [--function KIND[:ARGS]] [--levels N] --out LOOPS.obj [--report REPORT.json]
// A homology basis of MESH (compute_homology_basis): the meridians a_i of the handle cuts, their
// dual loops b_i and the boundaries h_j, as polylines in named groups; the report has the
// intersection matrix, the lengths and the smoothness of the loops.

#include "Arguments.h"
#include "Command_registry.h"
#include "Mesh_input.h"
#include "Output_files.h"
#include "Report_json.h"
#include "Scalar_field_option.h"

#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/compute_homology_basis.h>

#include <iostream>
#include <array>
#include <string>
#include <vector>

namespace cut_graph_tool {
namespace {

namespace SMCG = CGAL::Surface_mesh_cut_graph;

std::string loops_help()
{
  return "Usage: cut_graph loops MESH [--function KIND[:ARGS]] [--levels N] --out LOOPS.obj\n"
         "                            [--report REPORT.json]\n"
         "Computes a homology basis of the triangle mesh MESH: for each of its g handles the meridian\n"
         "a_i the handle cut follows (an iso-contour of the scalar field) and a dual loop b_i, the\n"
         "shortest path from one side of a_i to the other on the surface cut along all meridians,\n"
         "closed across a_i (the b_i pairwise disjoint), plus the b boundaries h_j. The intersection\n"
         "numbers are a_i . b_j = 1 when i = j, 0 otherwise, and 0 between two a or two b.\n"
         "  --function KIND[:ARGS]  the scalar field (default: height), one of:\n" +
         scalar_field_option_help("      ") +
         "  --levels N              levels of the Reeb graph before refinement (default 16)\n"
         "  --out LOOPS.obj         the loops as closed polylines (l), one group per loop: a_1, b_1,\n"
         "                          ..., a_g, b_g, h_1, ..., h_b\n"
         "  --report REPORT.json    each loop's length, turning (degrees) and turning per diagonal of\n"
         "                          length, and the intersection matrix of a_1, b_1, ..., a_g, b_g\n"
         "The outputs are written as one set: on a failure none of them is left.\n"
         "Exit codes: 0 success, 1 bad input (unreadable or non-manifold mesh, or no contour of the field\n"
         "can cut the handles: the message suggests another field), 2 usage error, 3 an output could\n"
         "not be written.\n";
}

// The loops as closed polylines (the curves drawn, `Homology_loop::points`), each closed by
// repeating its first point.
void write_loops_obj(std::ostream& out, const SMCG::Homology_basis& basis, const std::string& path)
{
  out << "# cut_graph loops " << path << ": homology basis, " << basis.loops.size() << " loops\n";
  for(const SMCG::Homology_loop& loop : basis.loops)
    for(const SMCG::Loop_point& p : loop.points)
    {
      const std::array<double, 3> x = SMCG::internal::position(basis.points, p);
      out << "v " << x[0] << " " << x[1] << " " << x[2] << "\n";
    }
  std::size_t first = 1;
  for(const SMCG::Homology_loop& loop : basis.loops)
  {
    out << "g " << loop.name() << "\nl";
    for(std::size_t k = 0; k < loop.points.size(); ++k) out << " " << first + k;
    out << " " << first << "\n";
    first += loop.points.size();
  }
}

Json loops_report(const std::string& path, const std::string& function, const SMCG::Mesh_topology& topology,
                  const SMCG::Homology_basis& basis)
{
  Json report = Json::object();
  report["schema_version"] = report_schema_version;
  report["file"] = path;
  report["function"] = function;
  report["genus"] = topology.genus;
  report["boundaries"] = topology.boundaries;
  report["diagonal"] = basis.diagonal;
  Json& loops = report["loops"] = Json::array();
  for(const SMCG::Homology_loop& loop : basis.loops)
  {
    Json l = Json::object();
    l["name"] = loop.name();
    l["points"] = loop.points.size();
    l["straightened"] = loop.is_straightened;
    l["length"] = loop.length;
    l["total_turning_degrees"] = loop.total_turning;
    l["turning_per_diagonal"] = loop.turning_per_diagonal;
    loops.push_back(l);
  }
  const std::vector<std::vector<int> > matrix = SMCG::intersection_matrix(basis);
  bool symplectic = true;
  for(std::size_t i = 0; i < matrix.size(); ++i)
    for(std::size_t j = 0; j < matrix.size(); ++j)
      if(matrix[i][j] != (i / 2 != j / 2 || i == j ? 0 : (i % 2 == 0 ? 1 : -1))) symplectic = false;
  report["intersection_matrix"] = matrix;
  report["intersection_matrix_is_symplectic"] = symplectic;
  report["total_length"] = basis.total_length(SMCG::Homology_loop::meridian) + basis.total_length(SMCG::Homology_loop::dual);
  return report;
}

int run_loops(const std::vector<std::string>& raw)
{
  Arguments arguments(raw, {"--function", "--levels", "--out", "--report"}, {}, {{"-o", "--out"}});
  if(arguments.positional().size() != 1)
    throw Usage_error("expected one mesh file");
  if(!arguments.has("--out"))
    throw Usage_error("--out LOOPS.obj is required");
  const std::string path = arguments.positional()[0];
  const std::string output = arguments.value("--out");
  if(file_extension(output) != "obj")
    throw Usage_error("--out must end in .obj, not '" + output + "'");
  const std::string function = arguments.value("--function", "height");
  const long levels = arguments.integer("--levels", 16);
  if(levels < 1)
    throw Usage_error("--levels needs a positive number of levels");

  Surface_mesh mesh;
  std::string error;
  if(!read_input_mesh(path, mesh, error))
  {
    std::cerr << "cut_graph loops: " << error << "\n";
    return bad_input;
  }
  const auto problems = SMCG::check_mesh(mesh, false, 3);
  if(!problems.empty())
  {
    std::cerr << "cut_graph loops: " << path << ": " << problems.front().message << "\n";
    return bad_input;
  }
  typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, double> Scalar_map;
  Scalar_map f;
  if(!compute_scalar_field_option(mesh, function, "v:loops_function", f, error))
  {
    std::cerr << "cut_graph loops: " << error << "\n";
    return bad_input;
  }
  SMCG::Homology_basis_options options;
  options.reeb_graph_options.number_of_levels = std::size_t(levels);
  try
  {
    const SMCG::Homology_basis basis = SMCG::compute_homology_basis(mesh, f, options);
    const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
    Output_files files;
    files.write(output, [&](std::ostream& out) { write_loops_obj(out, basis, path); });
    if(arguments.has("--report"))
      files.write(arguments.value("--report"),
                  [&](std::ostream& out) { out << dump_json(loops_report(path, function, topology, basis)) << "\n"; });
    files.commit();
    std::cout << path << ": genus " << topology.genus << ", " << topology.boundaries << " boundaries; "
              << basis.loops.size() << " loops written to " << output << "\n";
    for(const SMCG::Homology_loop& loop : basis.loops)
      std::cout << "  " << loop.name() << ": length " << loop.length << ", turning per diagonal "
                << loop.turning_per_diagonal << "\n";
    return success;
  }
  catch(const Output_error& e)
  {
    std::cerr << "cut_graph loops: " << e.what() << "\n";
    return could_not_write;
  }
  catch(const std::exception& e)
  {
    std::cerr << "cut_graph loops: " << path << ": " << e.what() << "\n";
    return bad_input;
  }
}

Command_registration loops_registration("loops", {"homology basis a_i, b_i and boundary loops h_j as polylines (OBJ)",
                                            loops_help(), run_loops});

} // namespace
} // namespace cut_graph_tool
