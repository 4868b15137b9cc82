// The cut_graph program's outputs read back, and its sub-commands' options checked by their effects:
// the SVG picture and the cut OBJ against the report, the whole pipeline run twice in separate
// processes giving the same bytes, the `reeb` sub-command against the topology (loops = genus), the
// `handles` sub-command's M* read back (genus 0, 2g + b boundaries; nothing written on a failure),
// and `handles --snap` and `--meridian index:K` against what they promise.

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <regex>
#include <set>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#ifndef SMCG_CUT_GRAPH_EXECUTABLE
// Configured without the tools (SMCG_BUILD_TOOLS=OFF): nothing to run.
TEST(cut_graph_outputs, needs_the_cut_graph_program) { GTEST_SKIP() << "built without the cut_graph program"; }
#else

namespace {

const std::string output_directory = SMCG_TEST_OUTPUT_DIR;
const std::string data_directory = SMCG_CGAL_DATA_DIR;

std::string read_text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs cut_graph with `arguments`; returns its exit code, standard output in `out`.
int run_cut_graph(const std::string& arguments, std::string* out = nullptr)
{
  const std::string out_file = output_directory + "/outputs_stdout.txt";
  const std::string command = std::string("\"") + SMCG_CUT_GRAPH_EXECUTABLE + "\" " + arguments + " > \"" + out_file +
                              "\" 2> \"" + output_directory + "/outputs_stderr.txt\"";
  const int status = std::system(command.c_str());
  if(out) *out = read_text(out_file);
  return WEXITSTATUS(status);
}

double json_number(const std::string& json, const std::string& key, std::size_t from = 0)
{
  std::smatch match;
  const std::string tail = json.substr(from);
  if(!std::regex_search(tail, match, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)")))
    throw std::runtime_error("no number " + key + " in " + json.substr(0, 200));
  return std::stod(match[1]);
}

std::vector<double> json_numbers(const std::string& json, const std::string& key)
{
  std::vector<double> values;
  const std::regex pattern("\"" + key + "\": (-?[0-9.eE+-]+)");
  for(std::sregex_iterator it(json.begin(), json.end(), pattern), end; it != end; ++it)
    values.push_back(std::stod((*it)[1]));
  return values;
}

std::size_t count(const std::string& text, const std::string& word)
{
  std::size_t n = 0;
  for(std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

// The total length of the `l` polylines of an OBJ file, over its `v` lines.
double polyline_length(const std::string& obj, std::size_t& polylines)
{
  std::istringstream in(obj);
  std::vector<std::array<double, 3>> points;
  std::string line;
  double length = 0.;
  polylines = 0;
  while(std::getline(in, line))
  {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if(tag == "v")
    {
      std::array<double, 3> p;
      words >> p[0] >> p[1] >> p[2];
      points.push_back(p);
    }
    else if(tag == "l")
    {
      ++polylines;
      std::vector<std::size_t> chain;
      std::size_t i;
      while(words >> i) chain.push_back(i - 1);
      for(std::size_t k = 0; k + 1 < chain.size(); ++k)
      {
        const auto &a = points.at(chain[k]), &b = points.at(chain[k + 1]);
        length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      }
    }
  }
  return length;
}

struct Pipeline_outputs { std::string obj, cut, svg, report; };

Pipeline_outputs run_pipeline(const std::string& mesh, const std::string& options, const std::string& name)
{
  const std::string stem = output_directory + "/outputs_" + name;
  for(const char* extension : {".obj", "_cut.obj", ".svg", ".json"}) std::remove((stem + extension).c_str());
  EXPECT_EQ(run_cut_graph("\"" + mesh + "\" " + options + " -o \"" + stem + ".obj\" --cut \"" + stem + "_cut.obj\" --svg \"" +
                          stem + ".svg\" --report \"" + stem + ".json\""), 0) << name;
  return {read_text(stem + ".obj"), read_text(stem + "_cut.obj"), read_text(stem + ".svg"), read_text(stem + ".json")};
}

} // namespace

// The text between `<g id="NAME"` and the group's end.
std::string svg_group(const std::string& svg, const std::string& name)
{
  const std::size_t start = svg.find("<g id=\"" + name + "\"");
  if(start == std::string::npos) return std::string();
  return svg.substr(start, svg.find("</g>", start) - start);
}

TEST(cut_graph_outputs, svg_and_cut_agree_with_the_unfolding_and_the_report)
{
  for(const std::string mesh : {std::string(SMCG_DEFAULT_MESH), data_directory + "/mech-holes-shark.off"})
  {
    SCOPED_TRACE(mesh);
    const Pipeline_outputs run = run_pipeline(mesh, "", "contents");
    // The SVG: one polygon per triangle of the unfolding, inside the picture, each seam edge drawn
    // once on each of its two sides of the disk, each input boundary edge once (dashed, apart).
    std::istringstream obj(run.obj);
    std::size_t faces = 0;
    for(std::string line; std::getline(obj, line);) faces += line.rfind("f ", 0) == 0 ? 1 : 0;
    ASSERT_GT(faces, 0u);
    EXPECT_EQ(count(run.svg, "<polygon"), faces);
    EXPECT_EQ(count(svg_group(run.svg, "seam"), "<line"), 2 * std::size_t(json_number(run.report, "seam_edges")));
    const std::string boundaries = svg_group(run.svg, "input_boundaries");
    EXPECT_EQ(json_number(run.report, "boundaries") > 0, count(boundaries, "<line") > 0);
    EXPECT_NE(boundaries.find("stroke-dasharray"), std::string::npos);
    // The names: each meridian gamma_i as two sides gamma_i and gamma_i^-1 (Unicode), each in the colour
    // of its partner; the legend names the genus and the schema.
    const std::string names = svg_group(run.svg, "side_names");
    const std::size_t meridians = count(run.report, "\"kind\": \"genus-lowering\"") + count(run.report, "\"kind\": \"merging\"");
    EXPECT_EQ(count(names, "\u03b3"), 2 * meridians) << names;
    EXPECT_EQ(count(names, "\u03b3\u2081\u207b\u00b9"), meridians > 0 ? 1u : 0u) << names;
    const std::string legend = svg_group(run.svg, "legend");
    EXPECT_NE(legend.find("genus " + std::to_string(int(json_number(run.report, "genus")))), std::string::npos) << legend;
    EXPECT_NE(legend.find("schema ("), std::string::npos) << legend;
    std::smatch box;
    ASSERT_TRUE(std::regex_search(run.svg, box, std::regex("viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\"")));
    const double width = std::stod(box[1]), height = std::stod(box[2]);
    const std::regex coordinate("([-0-9.e]+),([-0-9.e]+)");
    std::size_t outside = 0;
    for(std::sregex_iterator it(run.svg.begin(), run.svg.end(), coordinate), end; it != end; ++it)
    {
      const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
      if(x < 0 || x > width || y < 0 || y > height) ++outside;
    }
    EXPECT_EQ(outside, 0u);
    // The cut OBJ: one group per meridian and link path, polylines whose total length is the
    // report's cut length, a material per group.
    std::size_t polylines = 0;
    const double length = polyline_length(run.cut, polylines);
    EXPECT_GT(polylines, 0u);
    const double reported = json_number(run.report, "length", run.report.find("\"cut_graph\""));
    EXPECT_NEAR(length, reported, 1e-6 * reported);
    EXPECT_EQ(count(run.cut, "\ng meridian_"), meridians);
    EXPECT_EQ(count(run.cut, "\ng link_"), std::size_t(json_number(run.report, "link_paths")));
    EXPECT_NE(run.cut.find("mtllib outputs_contents_cut.mtl"), std::string::npos);
    const std::string materials = read_text(output_directory + "/outputs_contents_cut.mtl");
    EXPECT_EQ(count(materials, "newmtl "), meridians + std::size_t(json_number(run.report, "link_paths")));
  }
}

TEST(cut_graph_outputs, png_seam_ply_and_stretch_colours)
{
  const std::string stem = output_directory + "/views";
  const std::string mesh = data_directory + "/mech-holes-shark.off";
  ASSERT_EQ(run_cut_graph("\"" + mesh + "\" --quiet --svg-stretch -o \"" + stem + ".obj\" --svg \"" + stem +
                          ".svg\" --png \"" + stem + ".png\" --seam-ply \"" + stem + "_seam.ply\" --report \"" + stem +
                          ".json\" --svg-reeb \"" + stem + "_reeb.svg\" --view-svg \"" + stem + "_view.svg\""), 0);
  const std::string svg = read_text(stem + ".svg"), report = read_text(stem + ".json");
  // The PNG: the picture's size (big-endian width and height of the IHDR chunk).
  const std::string png = read_text(stem + ".png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (std::size_t(std::uint8_t(png[at])) << 24) | (std::size_t(std::uint8_t(png[at + 1])) << 16) |
           (std::size_t(std::uint8_t(png[at + 2])) << 8) | std::size_t(std::uint8_t(png[at + 3]));
  };
  std::smatch size;
  ASSERT_TRUE(std::regex_search(svg, size, std::regex("width=\"([0-9.]+)\" height=\"([0-9.]+)\"")));
  EXPECT_EQ(be32(16), std::size_t(std::stod(size[1]) + 0.5));
  EXPECT_EQ(be32(20), std::size_t(std::stod(size[2]) + 0.5));
  // Stretch colours: more than one fill among the faces.
  std::set<std::string> fills;
  const std::regex fill("<polygon fill=\"(#[0-9a-f]+)\"");
  for(std::sregex_iterator it(svg.begin(), svg.end(), fill), end; it != end; ++it) fills.insert((*it)[1]);
  EXPECT_GT(fills.size(), 3u);
  // The seam PLY: every vertex and face of the refined surface, one edge per seam edge and per input
  // boundary edge, coloured; vertex colours vary with f.
  const std::string ply = read_text(stem + "_seam.ply");
  std::smatch element;
  ASSERT_TRUE(std::regex_search(ply, element, std::regex("element edge ([0-9]+)")));
  const std::size_t seam_edges = std::size_t(json_number(report, "seam_edges"));
  EXPECT_GT(std::stoul(element[1]), seam_edges); // the shark has input boundaries too
  ASSERT_TRUE(std::regex_search(ply, element, std::regex("element face ([0-9]+)")));
  EXPECT_EQ(std::stoul(element[1]), std::size_t(json_number(report, "faces", report.find("\"disk\""))));
  std::istringstream in(ply.substr(ply.find("end_header\n") + 11));
  std::set<int> reds;
  std::string line;
  for(std::size_t i = 0; i < 200 && std::getline(in, line); ++i)
  {
    std::istringstream words(line);
    double x, y, z;
    int r;
    if(words >> x >> y >> z >> r) reds.insert(r);
  }
  EXPECT_GT(reds.size(), 5u);
  // The Reeb graph's picture: a mark per node of the report's graph.
  const std::string reeb = read_text(stem + "_reeb.svg");
  const std::size_t nodes = std::size_t(json_number(report, "nodes", report.find("\"reeb_graph\"")));
  EXPECT_EQ(count(svg_group(reeb, "nodes"), "<circle") + count(svg_group(reeb, "nodes"), "<rect"), nodes);
  // The 3D view: three viewpoints, each with every face and every edge of the PLY's cut and boundaries.
  const std::string view = read_text(stem + "_view.svg");
  ASSERT_TRUE(std::regex_search(ply, element, std::regex("element edge ([0-9]+)")));
  for(const char* name : {"view_0", "view_1", "view_2"})
  {
    EXPECT_EQ(count(svg_group(view, name), "<polygon"), std::size_t(json_number(report, "faces", report.find("\"disk\""))));
    EXPECT_EQ(count(svg_group(view, name), "<line"), std::stoul(element[1]));
  }
}

TEST(cut_graph_outputs, the_pipeline_gives_the_same_bytes_in_two_processes)
{
  // The unfolded mesh, the cut, the picture and the report (without --timings, it has no times and
  // no peak memory).
  const std::string options = "--function integral-geodesic:8 --select l2";
  const Pipeline_outputs first = run_pipeline(std::string(SMCG_DEFAULT_MESH), options, "first");
  const Pipeline_outputs second = run_pipeline(std::string(SMCG_DEFAULT_MESH), options, "second");
  ASSERT_FALSE(first.obj.empty());
  // The OBJ files name their .mtl after their own names, which differ here.
  auto without_material_library = [](const std::string& obj) {
    return std::regex_replace(obj, std::regex("mtllib [^\n]*\n"), "");
  };
  EXPECT_NE(first.obj.find("mtllib outputs_first.mtl\n"), std::string::npos);
  EXPECT_TRUE(without_material_library(first.obj) == without_material_library(second.obj));
  EXPECT_TRUE(without_material_library(first.cut) == without_material_library(second.cut));
  EXPECT_TRUE(read_text(output_directory + "/outputs_first_checker.png") ==
              read_text(output_directory + "/outputs_second_checker.png"));
  EXPECT_TRUE(first.svg == second.svg);
  EXPECT_TRUE(first.report == second.report);
  EXPECT_EQ(first.report.find("milliseconds"), std::string::npos);
  EXPECT_EQ(first.report.find("peak_resident_bytes"), std::string::npos);
}

TEST(cut_graph_outputs, reeb_has_genus_loops_and_a_connected_graph)
{
  for(const std::string mesh : {std::string(SMCG_DEFAULT_MESH), data_directory + "/eight.off", data_directory + "/sphere.off",
                                data_directory + "/elephant-with-holes.off"})
  {
    SCOPED_TRACE(mesh);
    std::string json;
    ASSERT_EQ(run_cut_graph("reeb \"" + mesh + "\" --json --obj \"" + output_directory + "/reeb.obj\" --svg \"" +
                            output_directory + "/reeb.svg\"", &json), 0);
    const double genus = json_number(json, "genus");
    const double loops = json_number(json, "loops");
    const double nodes = double(count(json, "\"degree\""));
    const double arcs = double(count(json, "\"on_cycle\""));
    // Proposition 1: a closed surface gives g loops; a bordered one at most its first Betti number
    // 2g + b - 1; the graph of one surface is connected: loops = arcs - nodes + 1.
    const double boundaries = json_number(json, "boundaries");
    if(boundaries == 0)
      EXPECT_EQ(loops, genus);
    else
      EXPECT_LE(loops, 2 * genus + boundaries - 1);
    EXPECT_EQ(loops, arcs - nodes + 1);
    EXPECT_EQ(count(json, "\"on_cycle\": true") > 0, loops > 0);
    // The picture: a mark per node, a line per arc, the arcs on a cycle in blue.
    const std::string svg = read_text(output_directory + "/reeb.svg");
    EXPECT_EQ(double(count(svg_group(svg, "nodes"), "<circle") + count(svg_group(svg, "nodes"), "<rect")), nodes);
    EXPECT_EQ(double(count(svg_group(svg, "arcs"), "<line")), arcs);
    EXPECT_EQ(count(svg_group(svg, "arcs"), "#1f4fbf"), count(json, "\"on_cycle\": true"));
    // The OBJ: one vertex per node and one line per arc in the graph's group.
    const std::string obj = read_text(output_directory + "/reeb.obj");
    EXPECT_NE(obj.find("reeb_graph"), std::string::npos);
    std::string text;
    ASSERT_EQ(run_cut_graph("reeb \"" + mesh + "\"", &text), 0);
    EXPECT_NE(text.find("loops " + std::to_string(int(loops))), std::string::npos) << text;
  }
  EXPECT_EQ(run_cut_graph("reeb \"" + std::string(SMCG_DEFAULT_MESH) + "\" --levels none"), 2);
  EXPECT_EQ(run_cut_graph("reeb /nonexistent.off"), 1);
}

TEST(cut_graph_outputs, handles_writes_a_genus_0_surface_and_nothing_on_failure)
{
  const std::string out = output_directory + "/handles_eight.off";
  std::remove(out.c_str());
  ASSERT_EQ(run_cut_graph("handles \"" + data_directory + "/eight.off\" --meridian middle --out \"" + out + "\" --json"), 0);
  Surface_mesh_cut_graph_test::Surface_mesh m;
  ASSERT_TRUE(Surface_mesh_cut_graph_test::read_mesh(out, m));
  const CGAL::Surface_mesh_cut_graph::Mesh_topology t = CGAL::Surface_mesh_cut_graph::compute_mesh_topology(m);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.boundaries, 4u);
  EXPECT_EQ(t.components, 1u);

  const std::string missing = output_directory + "/handles_missing.off";
  std::remove(missing.c_str());
  EXPECT_EQ(run_cut_graph("handles \"" + output_directory + "/no_such_mesh.off\" --out \"" + missing + "\""), 1);
  EXPECT_EQ(std::fopen(missing.c_str(), "r"), nullptr);
}

TEST(cut_graph_outputs, handles_meridian_index_and_snap_have_their_effect)
{
  const std::string mesh = std::string(SMCG_DEFAULT_MESH);
  const std::string out = "\"" + output_directory + "/handles.off\"";
  // --meridian index:K: every cut is the K-th contour of its path, clamped to the path.
  for(int k : {0, 1, 5})
  {
    SCOPED_TRACE(k);
    std::string json;
    ASSERT_EQ(run_cut_graph("handles \"" + mesh + "\" --meridian index:" + std::to_string(k) + " --json -o " + out, &json),
              0);
    const std::vector<double> positions = json_numbers(json, "path_position");
    const std::vector<double> sizes = json_numbers(json, "path_size");
    ASSERT_EQ(positions.size(), 2u);
    for(std::size_t i = 0; i < positions.size(); ++i)
      EXPECT_EQ(positions[i], std::min<double>(k, sizes[i] - 1));
    EXPECT_EQ(json_number(json, "genus", json.find("\"genus0\"")), 0);
  }
  // --snap T: crossings within T of a vertex land on it, so a larger T adds fewer vertices.
  std::vector<double> added;
  for(const char* t : {"0", "0.2", "0.45"})
  {
    std::string json;
    ASSERT_EQ(run_cut_graph(std::string("handles \"") + mesh + "\" --snap " + t + " --json -o " + out, &json), 0) << t;
    EXPECT_EQ(json_number(json, "genus", json.find("\"genus0\"")), 0) << t;
    added.push_back(json_number(json, "vertices", json.find("\"genus0\"")) - json_number(json, "vertices"));
  }
  EXPECT_GT(added[0], added[1]);
  EXPECT_GT(added[1], added[2]);
  EXPECT_EQ(run_cut_graph("handles \"" + mesh + "\" --snap 0.7 -o " + out), 2);
  EXPECT_EQ(run_cut_graph("handles \"" + mesh + "\" --meridian index:-1 -o " + out), 2);
}

TEST(cut_graph_outputs, batch_writes_one_line_per_mesh_and_resumes)
{
  const std::string directory = output_directory + "/batch";
  const std::string list = output_directory + "/batch_list.txt", results = directory + "/results.jsonl";
  std::remove(results.c_str());
  {
    std::ofstream out(list);
    out << "# three meshes, one of them missing\n" << SMCG_DEFAULT_MESH << "\n/nonexistent.off\n\n"
        << data_directory << "/sphere.off\n";
  }
  auto lines = [&]() {
    std::vector<std::string> result;
    std::istringstream in(read_text(results));
    for(std::string line; std::getline(in, line);) result.push_back(line);
    return result;
  };
  ASSERT_EQ(run_cut_graph("batch \"" + list + "\" --jobs 2 --output-dir \"" + directory + "\" -- --levels 12"), 1);
  std::vector<std::string> first = lines();
  ASSERT_EQ(first.size(), 3u);
  std::size_t failed = 0;
  for(const std::string& line : first)
  {
    EXPECT_EQ(line.rfind("{\"mesh\":", 0), 0u) << line;
    EXPECT_EQ(count(line, "\n"), 0u);
    if(line.find("/nonexistent.off") != std::string::npos)
    {
      ++failed;
      EXPECT_NE(line.find("\"exit_code\":1"), std::string::npos) << line;
      EXPECT_NE(line.find("\"error\":"), std::string::npos) << line;
    }
    else
    {
      EXPECT_NE(line.find("\"exit_code\":0"), std::string::npos) << line.substr(0, 300);
      EXPECT_NE(line.find("\"levels\":12"), std::string::npos) << "the main-job options reach every mesh";
      EXPECT_NE(line.find("\"schema_version\":2"), std::string::npos);
    }
  }
  EXPECT_EQ(failed, 1u);
  // Resumed: only the failed mesh runs again.
  EXPECT_EQ(run_cut_graph("batch \"" + list + "\" --output-dir \"" + directory + "\""), 1);
  const std::vector<std::string> second = lines();
  ASSERT_EQ(second.size(), 4u);
  EXPECT_NE(second[3].find("/nonexistent.off"), std::string::npos) << second[3];
  // A shard of a job array: ranks 1, 3, ... of the list only.
  const std::string shard = directory + "/shard.jsonl";
  std::remove(shard.c_str());
  EXPECT_EQ(run_cut_graph("batch \"" + list + "\" --shard 1/2 --output-dir \"" + directory + "\" --results \"" + shard +
                          "\""), 1);
  const std::string shard_text = read_text(shard);
  EXPECT_EQ(count(shard_text, "\n"), 1u);
  EXPECT_NE(shard_text.find("/nonexistent.off"), std::string::npos);
  EXPECT_EQ(run_cut_graph("batch \"" + list + "\" --shard 2/2"), 2);
}

#endif // SMCG_CUT_GRAPH_EXECUTABLE
