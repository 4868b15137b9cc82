// cut_graph loops MESH [--function KIND[:ARGS]] [--levels N] [--canonical] --out LOOPS.obj [--report REPORT.json]
// A homology basis of MESH (compute_homology_basis): the meridians a_i of the handle cuts, their
// dual loops b_i and the boundaries h_j, as polylines in named groups; the report has the
// intersection matrix, the lengths and the smoothness of the loops. With --canonical, the
// canonical polygonal schema (compute_canonical_schema): loops a_i, b_i through one base point and
// paths c_j to the boundaries h_j; the report has the boundary word of the disk they cut.

#include "Command_registry.h"
#include "Mesh_input.h"
#include "Output_files.h"
#include "Report_json.h"
#include "Scalar_field_option.h"

#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/compute_canonical_schema.h>
#include <CGAL/Surface_mesh_cut_graph/compute_homology_basis.h>

#include <iostream>
#include <memory>
#include <array>
#include <string>
#include <vector>

namespace cut_graph_tool {
namespace {

namespace SMCG = CGAL::Surface_mesh_cut_graph;

// The values of the options, filled by CLI11.
struct Loops_job
{
  std::string path, function = "height", output, report;
  long levels = 16;
  bool canonical = false;
  bool field_given = false; // --function or --levels given (refused with --canonical)
};

int run_loops(const Loops_job& job);

Command_run declare_loops(CLI::App& app)
{
  auto job = std::make_shared<Loops_job>();
  app.description("Computes a homology basis of the triangle mesh MESH: for each of its g handles the meridian\n"
                  "a_i the handle cut follows (an iso-contour of the scalar field) and a dual loop b_i, the\n"
                  "shortest path from one side of a_i to the other on the surface cut along all meridians,\n"
                  "closed across a_i (the b_i pairwise disjoint), plus the b boundaries h_j. The intersection\n"
                  "numbers are a_i . b_j = 1 when i = j, 0 otherwise, and 0 between two a or two b.");
  app.footer("The outputs are written as one set: on a failure none of them is left.\n"
             "Exit codes: 0 success, 1 bad input (unreadable or non-manifold mesh, or no contour of the field\n"
             "can cut the handles: the message suggests another field), 2 usage error, 3 an output could\n"
             "not be written.");
  app.add_option("MESH", job->path, "the triangle mesh")->required();
  CLI::Option* function = declare_function_option(app, job->function);
  CLI::Option* levels = app.add_option("--levels", job->levels, "levels of the Reeb graph before refinement (default 16)")
                          ->type_name("N")->check(whole_number(1));
  app.add_flag("--canonical", job->canonical,
               "the canonical polygonal schema instead (no scalar field): loops\n"
               "a_i, b_i through one base point that meet only there and paths c_j\n"
               "from it to the boundaries h_j, cutting MESH into a disk whose word is\n"
               "a_1 b_1 a_1^-1 b_1^-1 ... c_1 h_1 c_1^-1 ... (4g + 3b sides); the\n"
               "groups are a_1, b_1, ..., c_1, h_1, ..., c_j an open polyline");
  app.add_option("-o,--out", job->output,
                 "the loops as closed polylines (l), one group per loop: a_1, b_1,\n"
                 "..., a_g, b_g, h_1, ..., h_b")
    ->type_name("LOOPS.obj")->required()
    ->check(checked_by([](const std::string& output) {
      if(file_extension(output) != "obj") throw Usage_error("must end in .obj, not '" + output + "'");
    }, ""));
  app.add_option("--report", job->report,
                 "each loop's length, turning (degrees) and turning per diagonal of\n"
                 "length, and the intersection matrix of a_1, b_1, ..., a_g, b_g")
    ->type_name("REPORT.json");
  return [job, function, levels](const std::vector<std::string>&) {
    job->field_given = function->count() > 0 || levels->count() > 0;
    return run_loops(*job);
  };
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

// Runs `compute` (which writes the outputs and returns the exit code), turning its failures into
// messages and exit codes: an output not written, or bad input.
template <class Compute>
int run_guarded(const std::string& path, const Compute& compute)
{
  try
  {
    return compute();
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

// The fields every report of the command starts with.
Json report_header(const std::string& path, long genus, std::size_t boundaries, double diagonal)
{
  Json report = Json::object();
  report["schema_version"] = report_schema_version;
  report["file"] = path;
  report["genus"] = genus;
  report["boundaries"] = boundaries;
  report["diagonal"] = diagonal;
  return report;
}

// A curve's entry in the report: its name, points, length, turning (degrees) and turning per diagonal.
Json curve_entry(const std::string& name, std::size_t points, double length, double turning, double turning_per_diagonal)
{
  return Json{{"name", name}, {"points", points}, {"length", length}, {"total_turning_degrees", turning},
              {"turning_per_diagonal", turning_per_diagonal}};
}

// The curves of a canonical schema as polylines, closed ones closed by repeating their first point.
void write_schema_obj(std::ostream& out, const SMCG::Canonical_schema& schema, const std::string& path)
{
  out << "# cut_graph loops --canonical " << path << ": " << schema.word_string() << "\n";
  for(const SMCG::Schema_curve& curve : schema.curves)
    for(std::size_t v : curve.vertices)
      out << "v " << schema.points[v][0] << " " << schema.points[v][1] << " " << schema.points[v][2] << "\n";
  std::size_t first = 1;
  for(const SMCG::Schema_curve& curve : schema.curves)
  {
    out << "g " << curve.name() << "\nl";
    for(std::size_t k = 0; k < curve.vertices.size(); ++k) out << " " << first + k;
    if(curve.is_closed()) out << " " << first;
    out << "\n";
    first += curve.vertices.size();
  }
}

Json schema_report(const std::string& path, const SMCG::Canonical_schema& schema)
{
  Json report = report_header(path, long(schema.genus), schema.boundaries, schema.diagonal);
  report["word"] = schema.word_string();
  report["sides"] = schema.word.size();
  report["redundant_sides"] = schema.redundant_sides();
  report["refinement_rounds"] = schema.refinement_rounds;
  report["refined_points"] = schema.points.size();
  Json& curves = report["loops"] = Json::array();
  for(const SMCG::Schema_curve& curve : schema.curves)
  {
    curves.push_back(curve_entry(curve.name(), curve.vertices.size(), curve.length, curve.total_turning, curve.turning_per_diagonal));
  }
  report["total_length"] = schema.total_length(SMCG::Schema_curve::a) + schema.total_length(SMCG::Schema_curve::b);
  return report;
}

// --canonical: the schema, written as one set of outputs.
int run_canonical(const Loops_job& job, const Surface_mesh& mesh)
{
  const std::string& path = job.path;
  const std::string& output = job.output;
  return run_guarded(path, [&]() {
    const SMCG::Canonical_schema schema = SMCG::compute_canonical_schema(mesh);
    Output_files files;
    files.write(output, [&](std::ostream& out) { write_schema_obj(out, schema, path); });
    if(!job.report.empty())
      files.write(job.report, [&](std::ostream& out) { out << dump_json(schema_report(path, schema)) << "\n"; });
    files.commit();
    std::cout << path << ": genus " << schema.genus << ", " << schema.boundaries << " boundaries; canonical word "
              << schema.word_string() << " (" << schema.word.size() << " sides), " << schema.curves.size()
              << " curves written to " << output << "\n";
    return success;
  });
}

Json loops_report(const std::string& path, const std::string& function, const SMCG::Mesh_topology& topology,
                  const SMCG::Homology_basis& basis)
{
  Json report = report_header(path, topology.genus, topology.boundaries, basis.diagonal);
  report["function"] = function;
  Json& loops = report["loops"] = Json::array();
  for(const SMCG::Homology_loop& loop : basis.loops)
  {
    Json l = curve_entry(loop.name(), loop.points.size(), loop.length, loop.total_turning, loop.turning_per_diagonal);
    l["straightened"] = loop.is_straightened;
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

int run_loops(const Loops_job& job)
{
  if(job.canonical && job.field_given)
    throw Usage_error("--canonical takes no scalar field (--function, --levels)");
  const std::string& path = job.path;
  const std::string& output = job.output;
  const std::string& function = job.function;
  const long levels = job.levels;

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
  if(job.canonical)
    return run_canonical(job, mesh);
  typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, double> Scalar_map;
  Scalar_map f;
  if(!compute_scalar_field_option(mesh, function, "v:loops_function", f, error))
  {
    std::cerr << "cut_graph loops: " << error << "\n";
    return bad_input;
  }
  SMCG::Homology_basis_options options;
  options.reeb_graph_options.number_of_levels = std::size_t(levels);
  return run_guarded(path, [&]() {
    const SMCG::Homology_basis basis = SMCG::compute_homology_basis(mesh, f, options);
    const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
    Output_files files;
    files.write(output, [&](std::ostream& out) { write_loops_obj(out, basis, path); });
    if(!job.report.empty())
      files.write(job.report,
                  [&](std::ostream& out) { out << dump_json(loops_report(path, function, topology, basis)) << "\n"; });
    files.commit();
    std::cout << path << ": genus " << topology.genus << ", " << topology.boundaries << " boundaries; "
              << basis.loops.size() << " loops written to " << output << "\n";
    for(const SMCG::Homology_loop& loop : basis.loops)
      std::cout << "  " << loop.name() << ": length " << loop.length << ", turning per diagonal "
                << loop.turning_per_diagonal << "\n";
    return success;
  });
}

Command_registration loops_registration("loops", {"homology basis a_i, b_i and boundary loops h_j as polylines (OBJ)",
                                            declare_loops});

} // namespace
} // namespace cut_graph_tool
