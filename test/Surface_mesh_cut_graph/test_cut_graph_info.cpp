// `cut_graph info --json` on every mesh of CGAL's data set: the reported V, E, F, boundaries,
// components and genus equal an independent count made here from the raw polygon soup; every file it
// rejects gets exit code 1 and a message that names the file. Also the usage errors (exit code 2).

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

using namespace Surface_mesh_cut_graph_test;

namespace {

struct Run_result
{
  int exit_code;
  std::string out, err;
};

std::string read_file(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Run_result run_cut_graph(const std::string& arguments)
{
  const std::string out = std::string(SMCG_TEST_OUTPUT_DIR) + "/info_stdout.txt";
  const std::string err = std::string(SMCG_TEST_OUTPUT_DIR) + "/info_stderr.txt";
  const std::string command = std::string("\"") + SMCG_CUT_GRAPH_EXECUTABLE + "\" " + arguments + " > \"" +
                              out + "\" 2> \"" + err + "\"";
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), read_file(out), read_file(err)};
}

long json_integer(const std::string& json, const std::string& key)
{
  const std::regex pattern("\"" + key + "\": (-?[0-9]+)");
  std::smatch match;
  if(!std::regex_search(json, match, pattern))
    throw std::runtime_error("key " + key + " missing in " + json);
  return std::stol(match[1]);
}

// Topology counted directly on the polygon soup: vertices used by a face, unique undirected edges,
// boundary edges (in one face), components through shared vertices, boundary cycles through shared
// boundary vertices. `reliable_boundaries` is false where a vertex lies on several boundary cycles.
struct Soup_count
{
  long vertices = 0, edges = 0, faces = 0, boundaries = 0, components = 0, genus = 0;
  bool reliable_boundaries = true;
};

Soup_count count_soup(const std::string& path)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
    throw std::runtime_error("cannot read " + path);
  Soup_count count;
  count.faces = static_cast<long>(polygons.size());
  std::map<std::pair<std::size_t, std::size_t>, int> edge_use;
  std::set<std::size_t> used;
  CGAL::Surface_mesh_cut_graph::internal::Disjoint_sets pieces(points.size());
  for(const auto& polygon : polygons)
    for(std::size_t i = 0; i < polygon.size(); ++i)
    {
      std::size_t a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      used.insert(a);
      pieces.unite(a, b);
      ++edge_use[std::minmax(a, b)];
    }
  count.vertices = static_cast<long>(used.size());
  count.edges = static_cast<long>(edge_use.size());
  CGAL::Surface_mesh_cut_graph::internal::Disjoint_sets cycles(points.size());
  std::map<std::size_t, int> boundary_degree;
  std::set<std::size_t> boundary_vertices;
  for(const auto& entry : edge_use)
    if(entry.second == 1)
    {
      cycles.unite(entry.first.first, entry.first.second);
      boundary_vertices.insert(entry.first.first);
      boundary_vertices.insert(entry.first.second);
      if(++boundary_degree[entry.first.first] > 2 || ++boundary_degree[entry.first.second] > 2)
        count.reliable_boundaries = false;
    }
  std::map<std::size_t, long> chi, boundaries;
  for(std::size_t v : used)
    ++chi[pieces.find(v)];
  for(const auto& entry : edge_use)
    --chi[pieces.find(entry.first.first)];
  for(const auto& polygon : polygons)
    ++chi[pieces.find(polygon[0])];
  std::set<std::size_t> cycle_roots;
  for(std::size_t v : boundary_vertices)
    if(cycle_roots.insert(cycles.find(v)).second)
      ++boundaries[pieces.find(v)];
  count.components = static_cast<long>(chi.size());
  for(const auto& entry : chi)
  {
    count.boundaries += boundaries[entry.first];
    count.genus += (2 - entry.second - boundaries[entry.first]) / 2;
  }
  return count;
}

} // namespace

TEST(cut_graph_info, matches_an_independent_count_on_every_mesh_of_the_data_set)
{
  std::size_t accepted = 0, rejected = 0;
  for(const std::string& name : cgal_mesh_names())
  {
    SCOPED_TRACE(name);
    const std::string path = cgal_data_path(name);
    const Run_result result = run_cut_graph("info --json \"" + path + "\"");
    if(result.exit_code != 0)
    {
      ++rejected;
      EXPECT_EQ(result.exit_code, 1);
      EXPECT_NE(result.err.find(path), std::string::npos) << "the message must name the file: " << result.err;
      EXPECT_GT(result.err.size(), path.size() + 20) << "the message must say what is wrong";
      continue;
    }
    ++accepted;
    const Soup_count expected = count_soup(path);
    const long split = json_integer(result.out, "split_non_manifold_vertices");
    EXPECT_EQ(json_integer(result.out, "vertices"), expected.vertices + split);
    EXPECT_EQ(json_integer(result.out, "faces"), expected.faces);
    EXPECT_EQ(json_integer(result.out, "edges"), expected.edges);
    EXPECT_EQ(json_integer(result.out, "euler_characteristic"),
              expected.vertices + split - expected.edges + expected.faces);
    if(split == 0 && expected.reliable_boundaries)
    {
      EXPECT_EQ(json_integer(result.out, "boundaries"), expected.boundaries);
      EXPECT_EQ(json_integer(result.out, "components"), expected.components);
      EXPECT_EQ(json_integer(result.out, "genus"), expected.genus);
    }
  }
  std::cout << "cut_graph info: " << accepted << " meshes accepted, " << rejected << " rejected\n";
  EXPECT_GT(accepted, 100u);
}

TEST(cut_graph_info, known_meshes_have_their_known_topology)
{
  struct Expected { const char* name; long genus, boundaries; };
  for(const Expected& e : {Expected{"cheese.off", 133, 0}, Expected{"couplingdown.off", 9, 0},
                           Expected{"turbine.off", 11, 0}, Expected{"elephant-with-holes.off", 3, 106},
                           Expected{"mech-holes-shark.off", 0, 4}, Expected{"elephant.off", 3, 0}})
  {
    SCOPED_TRACE(e.name);
    const Run_result result = run_cut_graph(std::string("info --json \"") + cgal_data_path(e.name) + "\"");
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(json_integer(result.out, "genus"), e.genus);
    EXPECT_EQ(json_integer(result.out, "boundaries"), e.boundaries);
  }
}

TEST(cut_graph_info, bad_input_and_usage_errors_have_their_exit_codes)
{
  EXPECT_EQ(run_cut_graph("info").exit_code, 2);
  EXPECT_EQ(run_cut_graph("info a.off b.off").exit_code, 2);
  EXPECT_EQ(run_cut_graph("info --no-such-option x.off").exit_code, 2);
  EXPECT_EQ(run_cut_graph("no-such-command-or-option --x").exit_code, 2);
  EXPECT_EQ(run_cut_graph("--help").exit_code, 0);
  EXPECT_EQ(run_cut_graph("info --help").exit_code, 0);

  const Run_result missing = run_cut_graph("info /nonexistent/mesh.off");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/nonexistent/mesh.off"), std::string::npos);

  const std::string directory = SMCG_TEST_OUTPUT_DIR;
  std::ofstream(directory + "/bad_index.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  const Run_result bad_index = run_cut_graph("info \"" + directory + "/bad_index.off\"");
  EXPECT_EQ(bad_index.exit_code, 1);
  EXPECT_NE(bad_index.err.find("bad_index.off"), std::string::npos) << bad_index.err;

  std::ofstream(directory + "/non_manifold_edge.off")
    << "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  const Run_result fin = run_cut_graph("info \"" + directory + "/non_manifold_edge.off\"");
  EXPECT_EQ(fin.exit_code, 1);
  EXPECT_NE(fin.err.find("non-manifold edge"), std::string::npos) << fin.err;

  std::ofstream(directory + "/nan.off") << "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(run_cut_graph("info \"" + directory + "/nan.off\"").exit_code, 1);

  std::ofstream(directory + "/garbage.off") << "this is not a mesh\n";
  EXPECT_EQ(run_cut_graph("info \"" + directory + "/garbage.off\"").exit_code, 1);

  EXPECT_EQ(run_cut_graph("info \"" + directory + "/mesh.xyz\"").exit_code, 1);
}
