// The main job of the cut_graph program on real and generated meshes, for each join variant: the
// OBJ it writes is read back; its faces over `vt` form one disk with no flipped triangle, its faces
// over `v` form a surface with the input's genus, boundaries and area; the report holds every stage.
// Bad input and usage errors give their exit codes and never leave an output file.

#include <Surface_mesh_cut_graph_test/cut_graph_program.h>
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#ifndef SMCG_CUT_GRAPH_EXECUTABLE
// Configured without the tools (SMCG_BUILD_TOOLS=OFF): nothing to run.
TEST(cut_graph_main_job, needs_the_cut_graph_program) { GTEST_SKIP() << "built without the cut_graph program"; }
#else

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

const std::string output_directory = SMCG_TEST_OUTPUT_DIR;

int run_cut_graph(const std::string& arguments, std::string* err = nullptr)
{
  const std::string err_file = output_directory + "/cli_stderr.txt";
  const std::string command = std::string("\"") + SMCG_CUT_GRAPH_EXECUTABLE + "\" " + arguments + " > /dev/null 2> \"" +
                              err_file + "\"";
  const int status = std::system(command.c_str());
  if(err)
  {
    std::ifstream in(err_file);
    std::stringstream buffer;
    buffer << in.rdbuf();
    *err = buffer.str();
  }
  return WEXITSTATUS(status);
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

struct Unfolded_obj
{
  std::vector<Point_3> v;
  std::vector<std::array<double, 2>> vt;
  std::vector<std::array<std::size_t, 3>> faces_v, faces_vt;
};

Unfolded_obj read_unfolded_obj(const std::string& path)
{
  Unfolded_obj obj;
  std::ifstream in(path);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if(tag == "v") { double x, y, z; words >> x >> y >> z; obj.v.emplace_back(x, y, z); }
    else if(tag == "vt") { double u, w; words >> u >> w; obj.vt.push_back({u, w}); }
    else if(tag == "f")
    {
      std::array<std::size_t, 3> fv, ft;
      for(int i = 0; i < 3; ++i)
      {
        std::string corner;
        words >> corner;
        const std::size_t slash = corner.find('/');
        fv[i] = std::stoul(corner.substr(0, slash)) - 1;
        ft[i] = std::stoul(corner.substr(slash + 1)) - 1;
      }
      obj.faces_v.push_back(fv);
      obj.faces_vt.push_back(ft);
    }
  }
  return obj;
}

template <class Point, class Faces>
Surface_mesh mesh_from(const std::vector<Point>& points, const Faces& faces)
{
  std::vector<std::vector<std::size_t>> polygons;
  for(const auto& f : faces) polygons.push_back({f[0], f[1], f[2]});
  Surface_mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

long json_integer(const std::string& json, const std::string& key)
{
  std::smatch match;
  if(!std::regex_search(json, match, std::regex("\"" + key + "\": (-?[0-9]+)")))
    throw std::runtime_error("no " + key + " in the report");
  return std::stol(match[1]);
}

void check_main_job(const std::string& mesh_path, const std::string& join, const std::string& name)
{
  SCOPED_TRACE(name + " --join " + join);
  Surface_mesh input;
  ASSERT_TRUE(read_mesh(mesh_path, input));
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(input);

  const std::string out = output_directory + "/" + name + "_unfolded.obj";
  const std::string cut = output_directory + "/" + name + "_cut.obj";
  const std::string report = output_directory + "/" + name + "_report.json";
  std::remove(out.c_str());
  std::string err;
  ASSERT_EQ(run_cut_graph("\"" + mesh_path + "\" --join " + join + " -o \"" + out + "\" --cut \"" + cut +
                          "\" --report \"" + report + "\" --svg \"" + output_directory + "/" + name + ".svg\"", &err), 0)
    << err;

  const Unfolded_obj obj = read_unfolded_obj(out);
  // Faces over v: the input surface, refined.
  const Surface_mesh surface = mesh_from(obj.v, obj.faces_v);
  const SMCG::Mesh_topology surface_topology = SMCG::compute_mesh_topology(surface);
  EXPECT_EQ(surface_topology.genus, topology.genus);
  EXPECT_EQ(surface_topology.boundaries, topology.boundaries);
  EXPECT_EQ(surface_topology.components, 1u);
  EXPECT_NEAR(PMP::area(surface), PMP::area(input), 1e-4 * PMP::area(input)); // OBJ written with 6 digits
  // Faces over vt: one disk, every triangle counter-clockwise.
  std::vector<CGAL::Epick::Point_3> uv_points;
  for(const auto& t : obj.vt) uv_points.emplace_back(t[0], t[1], 0.);
  const Surface_mesh disk = mesh_from(uv_points, obj.faces_vt);
  EXPECT_TRUE(SMCG::compute_mesh_topology(disk).is_disk());
  std::size_t flipped = 0;
  for(const auto& f : obj.faces_vt)
  {
    const auto &a = obj.vt[f[0]], &b = obj.vt[f[1]], &c = obj.vt[f[2]];
    if((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0) ++flipped;
  }
  EXPECT_EQ(flipped, 0u);

  std::ifstream report_in(report);
  std::stringstream buffer;
  buffer << report_in.rdbuf();
  const std::string json = buffer.str();
  for(const char* key : {"\"input\"", "\"reeb_graph\"", "\"handle_cuts\"", "\"genus0\"", "\"cut_graph\"",
                         "\"polygonal_schema\"", "\"disk\"", "\"parameterization\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(json_integer(json, "glued_genus"), topology.genus);
  EXPECT_EQ(json_integer(json, "flipped_triangles"), 0);
  EXPECT_TRUE(exists(cut));
}

} // namespace

TEST(cut_graph_main_job, bundled_and_real_meshes_for_each_join_variant)
{
  for(const std::string join : {"bifurcations", "no-bifurcations", "source:0"})
  {
    check_main_job(SMCG_DEFAULT_MESH, join, "genus2");
    check_main_job(cgal_data_path("elephant-with-holes.off"), join, "elephant_with_holes");
    check_main_job(cgal_data_path("mech-holes-shark.off"), join, "mech_holes_shark");
    check_main_job(cgal_data_path("sphere.off"), join, "sphere");
    check_main_job(cgal_data_path("couplingdown.off"), join, "couplingdown");
  }
}

namespace {

std::string read_text(const std::string& path)
{
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string json_string(const std::string& json, const std::string& key)
{
  std::smatch match;
  if(!std::regex_search(json, match, std::regex("\"" + key + "\": \"([^\"]*)\"")))
    throw std::runtime_error("no " + key + " in the report");
  return match[1];
}

// Triangles of the OBJ's faces over vt with a signed area <= 0.
std::size_t flipped_triangles(const Unfolded_obj& obj)
{
  std::size_t flipped = 0;
  for(const auto& f : obj.faces_vt)
  {
    const auto &a = obj.vt[f[0]], &b = obj.vt[f[1]], &c = obj.vt[f[2]];
    if((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0) ++flipped;
  }
  return flipped;
}

// Runs the main job on the bundled mesh with `options`; returns the report and the unfolded OBJ.
std::pair<std::string, Unfolded_obj> run_with(const std::string& options, const std::string& name)
{
  const std::string out = output_directory + "/options_" + name + ".obj";
  const std::string report = output_directory + "/options_" + name + ".json";
  std::remove(out.c_str());
  std::remove(report.c_str());
  std::string err;
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" " + options + " -o \"" + out + "\" --report \"" +
                          report + "\"", &err), 0) << options << ": " << err;
  return {read_text(report), read_unfolded_obj(out)};
}

} // namespace

TEST(cut_graph_main_job, other_options_are_recorded_and_change_the_result)
{
  // Each option is named in the report as given, changes the unfolding against the defaults, and
  // every unfolding is free of folds. An option wired to nothing fails here.
  const auto defaults = run_with("", "defaults");
  ASSERT_EQ(flipped_triangles(defaults.second), 0u);
  struct Case { std::string options, key, value; };
  const std::vector<Case> cases = {
    {"--function eigen", "function", "eigen"},
    {"--function harmonic", "function", "harmonic"},
    {"--levels 24 --meridian middle", "meridian", "middle"},
    {"--weights floater", "weights", "floater"},
    {"--weights uniform", "weights", "uniform"},
    {"--weights symmetric-mean-value", "weights", "symmetric-mean-value"},
    {"--schedule paper --join no-bifurcations", "schedule", "paper"},
    {"--unfold discrete-authalic", "unfold", "discrete-authalic"},
    {"--unfold tutte-barycentric", "unfold", "tutte-barycentric"}};
  for(std::size_t i = 0; i < cases.size(); ++i)
  {
    SCOPED_TRACE(cases[i].options);
    const auto run = run_with(cases[i].options, std::to_string(i));
    EXPECT_EQ(json_string(run.first, cases[i].key), cases[i].value);
    EXPECT_EQ(flipped_triangles(run.second), 0u);
    EXPECT_EQ(json_integer(run.first, "flipped_triangles"), 0);
    EXPECT_TRUE(run.second.vt != defaults.second.vt || run.second.v.size() != defaults.second.v.size())
      << "the unfolding is the default one";
  }
  const auto levels = run_with("--levels 24", "levels");
  EXPECT_EQ(json_integer(levels.first, "levels"), 24);

  // --select: the family is reported, and the selected member is the best by its criterion.
  for(const std::string criterion : {"length", "l2", "linf"})
  {
    SCOPED_TRACE(criterion);
    const auto run = run_with("--select " + criterion, "select_" + criterion);
    EXPECT_EQ(json_string(run.first, "criterion"), criterion);
    const std::string key = criterion == "length" ? "length" : criterion + "_stretch";
    const std::string members = run.first.substr(run.first.find("\"members\""));
    std::vector<double> values;
    const std::regex pattern("\"valid\": true,\\s*\"length\": ([-0-9.e+]+),\\s*\"l2_stretch\": ([-0-9.e+]+),\\s*"
                             "\"linf_stretch\": ([-0-9.e+]+)");
    const int group = criterion == "length" ? 1 : criterion == "l2" ? 2 : 3;
    for(std::sregex_iterator it(members.begin(), members.end(), pattern), last; it != last; ++it)
      values.push_back(std::stod((*it)[group]));
    ASSERT_GE(values.size(), 2u) << members;
    std::smatch selected;
    ASSERT_TRUE(std::regex_search(run.first, selected, std::regex("\"selected\": ([0-9]+)")));
    const double best = *std::min_element(values.begin(), values.end());
    const std::string section = criterion == "length" ? "cut_graph" : "parameterization";
    const std::string after = run.first.substr(run.first.find("\"" + section + "\""));
    std::smatch chosen;
    ASSERT_TRUE(std::regex_search(after, chosen, std::regex("\"" + key + "\": ([-0-9.e+]+)")));
    EXPECT_NEAR(std::stod(chosen[1]), best, 1e-6 * (1 + best)) << "member " << selected[1];
  }
}

namespace {

// One line per `--unfold` method on a disk the pipeline cut: a valid, unflipped map of the method
// itself, or the mean-value fallback named on standard error, in the summary and in the report.
void check_every_unfolding_method(const std::string& mesh_path, const std::string& name)
{
  for(const std::string method : {"mean-value", "symmetric-mean-value", "tutte-barycentric", "discrete-conformal",
                                  "discrete-authalic", "lscm", "arap"})
  {
    SCOPED_TRACE(name + " --unfold " + method);
    const std::string out = output_directory + "/unfold_" + name + "_" + method + ".obj";
    const std::string report = output_directory + "/unfold_" + name + "_" + method + ".json";
    const std::string summary = output_directory + "/unfold_" + name + "_" + method + ".txt";
    std::remove(out.c_str());
    std::string err;
    ASSERT_EQ(run_cut_graph("\"" + mesh_path + "\" --unfold " + method + " -o \"" + out + "\" --report \"" + report +
                            "\" --svg \"" + output_directory + "/unfold.svg\"", &err), 0) << err;
    const std::string json = read_text(report);
    const Unfolded_obj obj = read_unfolded_obj(out);
    EXPECT_EQ(flipped_triangles(obj), 0u);
    EXPECT_EQ(json_integer(json, "flipped_triangles"), 0);
    EXPECT_EQ(json_string(json, "requested_method"), method);
    const std::string used = json_string(json, "method");
    const std::string fallback = json_string(json, "fallback");
    if(used == method)
      EXPECT_EQ(fallback, "");
    else
    {
      EXPECT_EQ(used, "mean-value");
      EXPECT_NE(fallback.find(method + " unfolding folds"), std::string::npos) << fallback;
      EXPECT_NE(err.find(fallback), std::string::npos) << err;
    }
    std::cout << name << " --unfold " << method << ": " << (used == method ? "itself" : fallback) << "\n";
  }
}

} // namespace

TEST(cut_graph_main_job, edges_only_writes_the_input_mesh_cut_along_its_edges)
{
  // The bundled genus-2 mesh: the OBJ has the input's vertices and faces, its UVs form one disk
  // without folds, and the report says nothing was added. The planar linker cannot serve.
  Surface_mesh input;
  ASSERT_TRUE(read_mesh(SMCG_DEFAULT_MESH, input));
  const auto run = run_with("--edges-only", "edges_only");
  EXPECT_EQ(run.second.v.size(), std::size_t(num_vertices(input)));
  EXPECT_EQ(run.second.faces_v.size(), std::size_t(num_faces(input)));
  EXPECT_EQ(flipped_triangles(run.second), 0u);
  std::vector<CGAL::Epick::Point_3> uv_points;
  for(const auto& t : run.second.vt) uv_points.emplace_back(t[0], t[1], 0.);
  EXPECT_TRUE(SMCG::compute_mesh_topology(mesh_from(uv_points, run.second.faces_vt)).is_disk());
  EXPECT_EQ(json_integer(run.first, "refined_vertices_added"), 0);
  EXPECT_EQ(json_string(run.first, "linker"), "dijkstra");
  std::string err;
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" --edges-only --linker planar -o \"" +
                          output_directory + "/edges_only_planar.obj\"", &err), 2);
  EXPECT_NE(err.find("--edges-only"), std::string::npos) << err;
  EXPECT_FALSE(exists(output_directory + "/edges_only_planar.obj"));
}

TEST(cut_graph_main_job, every_unfolding_method_on_a_pipeline_disk)
{
  check_every_unfolding_method(SMCG_DEFAULT_MESH, "genus2");
  check_every_unfolding_method(cgal_data_path("eight.off"), "eight");
}

TEST(cut_graph_main_job, the_cotangent_fallback_is_said)
{
  const std::string out = output_directory + "/cotangent.obj";
  const std::string report = output_directory + "/cotangent.json";
  std::string err;
  ASSERT_EQ(run_cut_graph("\"" + cgal_data_path("eight.off") + "\" --weights cotangent -o \"" + out + "\" --report \"" +
                          report + "\"", &err), 0) << err;
  const std::string json = read_text(report);
  if(json_integer(json, "cotangent_fallbacks") > 0)
  {
    EXPECT_NE(err.find("the cotangent embedding folded"), std::string::npos) << err;
    EXPECT_NE(json_string(json, "cotangent_fallback").find("mean-value weights were used"), std::string::npos);
  }
  else
    EXPECT_EQ(err.find("cotangent"), std::string::npos) << err;
}

TEST(cut_graph_main_job, polygonal_faces_are_triangulated_and_said_so)
{
  // cube_quad.off: a closed cube of six quadrilaterals (genus 0), cut by one slit after triangulation.
  const std::string out = output_directory + "/cube_quad.obj";
  std::string err;
  EXPECT_EQ(run_cut_graph("\"" + cgal_data_path("cube_quad.off") + "\" -o \"" + out + "\"", &err), 0) << err;
  EXPECT_NE(err.find("6 faces with more than three sides were triangulated"), std::string::npos) << err;
  std::ifstream in(out);
  EXPECT_TRUE(in.good());
}

TEST(cut_graph_main_job, bad_input_and_usage_errors_write_nothing)
{
  const std::string out = output_directory + "/must_not_exist.obj";
  std::remove(out.c_str());
  std::string err;
  // Usage errors: exit code 2.
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\""), 2); // no -o
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" --join sideways -o \"" + out + "\""), 2);
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" --levels many -o \"" + out + "\""), 2);
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" --weights heavy -o \"" + out + "\""), 2);
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" --select shortest -o \"" + out + "\""), 2);
  // Bad input: exit code 1, a message naming the file, no output.
  EXPECT_EQ(run_cut_graph("/nonexistent.off -o \"" + out + "\"", &err), 1);
  EXPECT_NE(err.find("/nonexistent.off"), std::string::npos);
  EXPECT_EQ(run_cut_graph("\"" + cgal_data_path("quads_to_stitch.off") + "\" -o \"" + out + "\"", &err), 1);
  EXPECT_NE(err.find("--weld"), std::string::npos) << err;
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" --function file:/nonexistent.txt -o \"" + out + "\"", &err), 1);
  EXPECT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" --join source:99999999 -o \"" + out + "\"", &err), 1);
  EXPECT_NE(err.find("99999999"), std::string::npos) << err;
  EXPECT_FALSE(exists(out));
}

TEST(cut_graph_main_job, usage_errors_are_one_line_and_found_before_the_mesh_is_read)
{
  const std::string out = output_directory + "/must_not_exist_either.obj";
  std::remove(out.c_str());
  // A nonexistent mesh: exit code 2, not 1, shows that the options were checked first.
  for(const std::string options : {"--function heigth", "--bogus", "--levels", "--quiet=1", "--unfold lcsm",
                                   "--join sideways"})
  {
    SCOPED_TRACE(options);
    std::string err;
    EXPECT_EQ(run_cut_graph("/nonexistent.off " + options + " -o \"" + out + "\"", &err), 2);
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("(run with --help)\n"), std::string::npos) << err;
  }
  std::string err;
  EXPECT_EQ(run_cut_graph("/nonexistent.off --function heigth -o \"" + out + "\"", &err), 2);
  EXPECT_NE(err.find("heigth"), std::string::npos) << err;
  EXPECT_EQ(run_cut_graph("", &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(exists(out));
  // --version on standard output, exit code 0.
  const std::string version = output_directory + "/version.txt";
  const int status = std::system(("\"" + std::string(SMCG_CUT_GRAPH_EXECUTABLE) + "\" --version > \"" + version + "\"").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(read_text(version).rfind("cut_graph (Surface_mesh_cut_graph) ", 0), 0u) << read_text(version);
}

TEST(cut_graph_main_job, the_report_says_which_options_took_their_defaults)
{
  const std::string report = output_directory + "/defaults_report.json";
  std::string err;
  ASSERT_EQ(run_cut_graph(std::string("\"") + SMCG_DEFAULT_MESH + "\" --unfold lscm --levels 20 --quiet -o \"" +
                          output_directory + "/defaults.obj\" --report \"" + report + "\"", &err), 0) << err;
  const std::string json = read_text(report);
  std::smatch list;
  ASSERT_TRUE(std::regex_search(json, list, std::regex("\"defaults_used\": \\[([^\\]]*)\\]"))) << json;
  const std::string defaults = list[1];
  for(const char* given : {"\"unfold\"", "\"levels\""})
    EXPECT_EQ(defaults.find(given), std::string::npos) << defaults;
  for(const char* left : {"\"function\"", "\"meridian\"", "\"join\"", "\"weights\"", "\"schedule\"", "\"linker\""})
    EXPECT_NE(defaults.find(left), std::string::npos) << left << " in " << defaults;
  EXPECT_EQ(json.find("mean-value unfolding"), std::string::npos);
  EXPECT_EQ(json_string(json, "unfold"), "lscm");
  EXPECT_EQ(json_string(json, "requested_method"), "lscm");
  EXPECT_FALSE(json_string(json, "version").empty());
  EXPECT_EQ(json_integer(json, "schema_version"), 2);
}

namespace {

Program_run run_program_with(const std::string& arguments)
{
  return run_program(SMCG_CUT_GRAPH_EXECUTABLE, arguments, output_directory);
}

// A usage error: exit code 2, one line on standard error that ends "(run with --help)", nothing on
// standard output.
void expect_usage_error(const Program_run& run)
{
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_GE(run.err.size(), 18u);
  EXPECT_EQ(run.err.rfind("(run with --help)\n"), run.err.size() - 18) << run.err;
  EXPECT_EQ(run.out, "");
}

} // namespace

TEST(cut_graph_usage, every_sub_command_checks_its_options_before_it_reads_the_mesh)
{
  // The mesh does not exist: the message is the option's, never the file's, and the code is 2, not 1.
  const std::string mesh = "/nonexistent_mesh.off", out = " -o \"" + output_directory + "/never.off\"";
  struct Case { std::string arguments, named; };
  const std::vector<Case> cases = {
    {"info " + mesh + " --bogus", "--bogus"},
    {"reeb " + mesh + " --function heigth", "heigth"},
    {"reeb " + mesh + " --levels -3", "--levels"},
    {"handles " + mesh + " --meridian longest" + out, "longest"},
    {"handles " + mesh + " --snap 0.7" + out, "--snap"},
    {"loops " + mesh + " --function heigth -o \"" + output_directory + "/never.obj\"", "heigth"},
    {"loops " + mesh + " -o \"" + output_directory + "/never.off\"", ".obj"},
    {mesh + " --function heigth -o x.obj", "heigth"},
    {mesh + " --weights heavy -o x.obj", "heavy"},
    {mesh + " --linker dijkstra:2 -o x.obj", "[0, 1]"},
    {mesh + " --levels 0 -o x.obj", "--levels"},
    {mesh + " --threads two -o x.obj", "--threads"},
    {mesh + " --weld=2 -o x.obj", "--weld"},
    {mesh + " -o x.stl", ".obj, .ply, .gltf, .glb"},
    {"cut " + mesh + " --select fastest -o x.obj", "fastest"},
    {"batch " + mesh + " --jobs 0", "--jobs"},
    {"batch " + mesh + " --shard 3/2", "3/2"}};
  for(const Case& c : cases)
  {
    SCOPED_TRACE(c.arguments);
    const Program_run run = run_program_with(c.arguments);
    expect_usage_error(run);
    EXPECT_NE(run.err.find(c.named), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("nonexistent_mesh"), std::string::npos) << run.err;
  }
  // Options of the sub-commands apart: --json is info's, not the main job's.
  expect_usage_error(run_program_with(std::string("\"") + SMCG_DEFAULT_MESH + "\" --json -o x.obj"));
  expect_usage_error(run_program_with("--bogus"));
  expect_usage_error(run_program_with(std::string("info \"") + SMCG_DEFAULT_MESH + "\" -- --json"));
}

TEST(cut_graph_usage, each_sub_command_has_a_help_made_from_its_options)
{
  struct Case { std::string command; std::vector<std::string> listed; };
  const std::vector<Case> cases = {
    {"info", {"--json", "print a JSON object instead of text", "--weld", "--repair", "Exit codes"}},
    {"reeb", {"--function", "integral-geodesic", "--levels", "--no-refine", "--svg", "--obj"}},
    {"handles", {"--meridian", "index:K", "--snap", "--edges-only", "-o,--out", "MSTAR.off"}},
    {"loops", {"--canonical", "--report", "-o,--out"}},
    {"batch", {"--jobs", "--shard", "--results", "--output-dir", "After --"}},
    {"cut", {"--function", "--unfold", "lscm", "--select", "--family", "--weld", "--margin", "-o,--output",
             "--svg-reeb", "--seam-ply", "--quiet"}}};
  for(const Case& c : cases)
  {
    SCOPED_TRACE(c.command);
    const Program_run run = run_program_with(c.command + " --help");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.out.rfind("Usage:", 0), std::string::npos) << "the description comes first";
    EXPECT_NE(run.out.find("Usage: cut_graph " + c.command), std::string::npos) << run.out;
    for(const std::string& item : c.listed)
      EXPECT_NE(run.out.find(item), std::string::npos) << item << " in\n" << run.out;
    EXPECT_EQ(run_program_with("help " + c.command).out, run.out) << "cut_graph help " << c.command;
  }
  // The main job's help also after a mesh, and the program's help lists every sub-command.
  EXPECT_EQ(run_program_with(std::string("\"") + SMCG_DEFAULT_MESH + "\" --help").out, run_program_with("cut --help").out);
  const Program_run program = run_program_with("--help");
  EXPECT_EQ(program.exit_code, 0);
  for(const char* command : {"info", "reeb", "handles", "loops", "batch", "cut", "--version"})
    EXPECT_NE(program.out.find(command), std::string::npos) << command << " in\n" << program.out;
}

TEST(cut_graph_usage, version)
{
  for(const char* flag : {"--version", "-V"})
  {
    const Program_run run = run_program_with(flag);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.out, std::string("cut_graph (Surface_mesh_cut_graph) ") + SMCG_VERSION + "\n");
  }
}

#endif // SMCG_CUT_GRAPH_EXECUTABLE
