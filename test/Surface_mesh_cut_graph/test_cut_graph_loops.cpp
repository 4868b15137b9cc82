// `cut_graph loops`: the OBJ holds one closed polyline per loop in groups a_1, b_1, ..., h_1, ...,
// whose points lie on the input surface (measured here with an AABB tree of the input); the report
// has the symplectic intersection matrix and each loop's measures; bad input and usage errors give
// their exit codes. With --canonical, the curves of the canonical schema through one base point and
// the word of its disk.

#include <Surface_mesh_cut_graph_test/cut_graph_program.h>
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace Surface_mesh_cut_graph_test;

namespace {

struct Obj_loops
{
  std::vector<Point_3> points;
  std::vector<std::string> groups;
  std::vector<std::vector<std::size_t> > polylines; // OBJ vertex numbers, from 1
};

Obj_loops read_obj_loops(const std::string& path)
{
  Obj_loops result;
  std::ifstream in(path);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if(key == "v")
    {
      double x, y, z;
      words >> x >> y >> z;
      result.points.emplace_back(x, y, z);
    }
    else if(key == "g")
    {
      std::string name;
      words >> name;
      result.groups.push_back(name);
    }
    else if(key == "l")
    {
      result.polylines.emplace_back();
      for(std::size_t k; words >> k;) result.polylines.back().push_back(k);
    }
  }
  return result;
}

Program_run run_loops(const std::string& arguments)
{
  return run_program(SMCG_CUT_GRAPH_EXECUTABLE, "loops " + arguments, SMCG_TEST_OUTPUT_DIR);
}

// The program's OBJ and report files for `name`, in the test output folder.
struct Output_paths
{
  std::string obj, json;
  explicit Output_paths(const std::string& name)
    : obj(std::string(SMCG_TEST_OUTPUT_DIR) + "/" + name + ".obj"), json(std::string(SMCG_TEST_OUTPUT_DIR) + "/" + name + ".json")
  {
  }
  // `--out OBJ --report JSON`, quoted.
  std::string arguments() const { return "--out \"" + obj + "\" --report \"" + json + "\""; }
};

} // namespace

TEST(cut_graph_loops, LoopsOnTheSurfaceAndTheirReport)
{
  const std::string mesh = cgal_data_path("eight.off");
  const Output_paths out("loops_eight");
  const std::string &obj = out.obj, &json = out.json;
  const Program_run run = run_loops("\"" + mesh + "\" " + out.arguments());
  ASSERT_EQ(run.exit_code, 0) << run.err;

  Surface_mesh input;
  ASSERT_TRUE(read_mesh(mesh, input));
  const long genus = CGAL::Surface_mesh_cut_graph::compute_mesh_topology(input).genus;
  ASSERT_EQ(genus, 2);
  const Obj_loops loops = read_obj_loops(obj);
  ASSERT_EQ(loops.groups, (std::vector<std::string>{"a_1", "b_1", "a_2", "b_2"}));
  ASSERT_EQ(loops.polylines.size(), loops.groups.size());
  typedef CGAL::AABB_face_graph_triangle_primitive<Surface_mesh> Primitive;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> > tree(faces(input).first, faces(input).second, input);
  for(std::size_t k = 0; k < loops.polylines.size(); ++k)
  {
    const std::vector<std::size_t>& l = loops.polylines[k];
    ASSERT_GE(l.size(), 4u) << loops.groups[k];
    EXPECT_EQ(l.front(), l.back()) << loops.groups[k] << " is not closed";
    for(std::size_t v : l)
    {
      ASSERT_GE(v, 1u);
      ASSERT_LE(v, loops.points.size());
      EXPECT_LT(std::sqrt(CGAL::to_double(tree.squared_distance(loops.points[v - 1]))), 1e-9) << loops.groups[k];
    }
  }

  const nlohmann::json report = nlohmann::json::parse(file_contents(json));
  EXPECT_EQ(report["genus"], 2);
  EXPECT_TRUE(report["intersection_matrix_is_symplectic"].get<bool>());
  const std::vector<std::vector<int> > matrix = report["intersection_matrix"].get<std::vector<std::vector<int> > >();
  ASSERT_EQ(matrix.size(), 4u);
  for(std::size_t i = 0; i < 4; ++i)
    for(std::size_t j = 0; j < 4; ++j)
      EXPECT_EQ(matrix[i][j], (i / 2 != j / 2 || i == j) ? 0 : (i % 2 == 0 ? 1 : -1)) << i << " " << j;
  ASSERT_EQ(report["loops"].size(), 4u);
  for(const auto& loop : report["loops"])
  {
    EXPECT_GT(loop["length"].get<double>(), 0.);
    EXPECT_GE(loop["turning_per_diagonal"].get<double>(), 0.);
  }
}

TEST(cut_graph_loops, BadInputAndUsage)
{
  const std::string obj = std::string(SMCG_TEST_OUTPUT_DIR) + "/loops_missing.obj";
  const Program_run missing = run_loops("no_such_mesh.off --out \"" + obj + "\"");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no_such_mesh.off"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::ifstream(obj).good());
  EXPECT_EQ(run_loops("\"" + cgal_data_path("eight.off") + "\"").exit_code, 2);          // no --out
  EXPECT_EQ(run_loops("\"" + cgal_data_path("eight.off") + "\" --out x.off").exit_code, 2); // not .obj
  EXPECT_EQ(run_loops("--out \"" + obj + "\"").exit_code, 2);                               // no mesh
}

// --canonical: the curves a_1, b_1, a_2, b_2 of the canonical schema on the surface, all through
// one point, and the report's word with 4g sides and none redundant.
TEST(cut_graph_loops, CanonicalSchema)
{
  const std::string mesh = cgal_data_path("eight.off");
  const Output_paths out("loops_canonical_eight");
  const Program_run run = run_loops("\"" + mesh + "\" --canonical " + out.arguments());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Obj_loops loops = read_obj_loops(out.obj);
  ASSERT_EQ(loops.groups, (std::vector<std::string>{"a_1", "b_1", "a_2", "b_2"}));
  ASSERT_EQ(loops.polylines.size(), 4u);
  for(const std::vector<std::size_t>& l : loops.polylines)
  {
    ASSERT_GE(l.size(), 4u);
    EXPECT_EQ(l.front(), l.back());
    const Point_3& start = loops.points[l.front() - 1];
    const Point_3& base = loops.points[loops.polylines.front().front() - 1];
    EXPECT_EQ(start, base) << "a loop does not start at the base point";
  }
  const nlohmann::json report = nlohmann::json::parse(file_contents(out.json));
  EXPECT_EQ(report["word"], "a_1 b_1 a_1^-1 b_1^-1 a_2 b_2 a_2^-1 b_2^-1");
  EXPECT_EQ(report["sides"], 8);
  EXPECT_EQ(report["redundant_sides"], 0);
  EXPECT_EQ(run_loops("\"" + mesh + "\" --canonical --levels 8 " + out.arguments()).exit_code, 2);
}
