// The main job of the cut_graph program on CGAL's data set, every file as it comes: each run ends
// either in a verified atlas or in one of the refusals listed below, and none crashes or passes the
// time bound. Verified: the OBJ the program writes, read back here, has over v the input's topology
// and area (counted from the file by CGAL's own soup reader, not by the program) and over vt one disk
// per component with no flipped or degenerate UV triangle. Refused: exit code 1, a message that names
// the file and says what is wrong (proposing the flag that fixes it), and no output left behind.
//
// `data_set.every_file_but_the_slowest` (ctest test_cut_graph_data_set, in CI) runs 142 files;
// `data_set.every_file` (ctest test_cut_graph_data_set_full, label `full`) runs all 143.

#include <Surface_mesh_cut_graph_test/cut_graph_program.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#ifndef SMCG_CUT_GRAPH_EXECUTABLE
TEST(data_set, needs_the_cut_graph_program) { GTEST_SKIP() << "built without the cut_graph program"; }
#else

using namespace Surface_mesh_cut_graph_test;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

const std::string output_directory = std::string(SMCG_TEST_OUTPUT_DIR) + "/data_set";


// The files the main job refuses as they come, and a phrase of each message: the fix it proposes.
const std::map<std::string, std::string> expected_refusals = {
  {"b9.ply", "the mesh is empty (no faces)"},                      // a point cloud
  {"boeing.off", "--weld"},                                          // CAD patches with their own vertices
  {"quads_to_stitch.off", "--weld"},                                 // the same
  {"degtri_sliding.off", "--repair removes degenerate faces"}};      // zero-area faces

// Left out of the default run for its time: cheese.off (genus 133) spends about 60 s of CPU in the
// linking stage; the other 142 files take about 25 s together (2-core machine).
const std::set<std::string> slow_files = {"cheese.off"};

// Wall-clock bound of one run: every file but the slow ones takes under 2 s on a busy 2-core
// machine, cheese.off about 190 s.
int seconds_allowed(const std::string& name) { return slow_files.count(name) ? 900 : 120; }

std::string quoted(const std::string& path) { return "\"" + path + "\""; }

// The input as CGAL reads it: the soup, its unused points dropped, oriented (a pinched vertex gets
// one copy per fan of faces, as the program does), as a mesh; the area of each face is its vector
// area |sum of p_i x p_i+1| / 2, exact for a planar polygon even when it is not convex (every polygon
// face of the data set is planar; a fan of triangles would overcount the L-shaped faces of
// corner_poly.off).
struct Input_reference
{
  bool readable = false;
  CGAL::Surface_mesh_cut_graph::Mesh_topology topology;
  double area = 0.;
};

Input_reference read_reference(const std::string& path)
{
  Input_reference reference;
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons) || polygons.empty()) return reference;
  PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  for(const auto& polygon : polygons)
  {
    Kernel::Vector_3 twice_area(0, 0, 0);
    for(std::size_t k = 0; k < polygon.size(); ++k)
      twice_area = twice_area + CGAL::cross_product(points[polygon[k]] - CGAL::ORIGIN,
                                                    points[polygon[(k + 1) % polygon.size()]] - CGAL::ORIGIN);
    reference.area += std::sqrt(twice_area.squared_length()) / 2;
  }
  PMP::orient_polygon_soup(points, polygons);
  Surface_mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  reference.topology = CGAL::Surface_mesh_cut_graph::compute_mesh_topology(mesh);
  reference.readable = true;
  return reference;
}

double area_over_v(const std::string& obj)
{
  Surface_mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(obj, mesh)) return -1.;
  return PMP::area(mesh);
}

enum class Outcome { verified, refused, failed };

// Failures recorded so far by the running test.
int failures_so_far() { return ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count(); }

// Runs the main job on one file with `options` and judges it (verified or refused as listed); every
// failure is a gtest failure naming the file. `unrefined` (if given) tells whether the unfolded mesh
// has the input's vertices.
Outcome judge_file(const std::string& name, const std::string& options = "", bool* unrefined = nullptr)
{
  SCOPED_TRACE(name);
  const std::string input = cgal_data_path(name), out = output_directory + "/" + name + ".obj";
  std::filesystem::remove(out);
  const auto start = std::chrono::steady_clock::now();
  const Program_run run = run_program("timeout", "-k 10 " + std::to_string(seconds_allowed(name)) + " " +
                                        quoted(SMCG_CUT_GRAPH_EXECUTABLE) + " " + quoted(input) + " " + options +
                                        " --quiet -o " + quoted(out), output_directory);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << name << ": exit " << run.exit_code << ", " << seconds << " s" << (run.exit_code == 1 ? ": " + run.err : "\n");
  const auto refusal = expected_refusals.find(name);
  if(run.exit_code == 124 || run.exit_code == 137)
    ADD_FAILURE() << "over the time bound of " << seconds_allowed(name) << " s";
  else if(run.exit_code != 0 && run.exit_code != 1)
    ADD_FAILURE() << "exit code " << run.exit_code << " (a crash?): " << run.err;
  else if(refusal != expected_refusals.end())
  {
    EXPECT_EQ(run.exit_code, 1) << "refusal expected (\"" << refusal->second << "\")";
    EXPECT_NE(run.err.find(input), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(refusal->second), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    return Outcome::refused;
  }
  else if(run.exit_code == 1)
    ADD_FAILURE() << "refused, and not listed in expected_refusals: " << run.err;
  if(run.exit_code != 0) return Outcome::failed;

  const Input_reference reference = read_reference(input);
  const Atlas_check check = check_unfolded_obj(out);
  EXPECT_TRUE(reference.readable) << "CGAL cannot read " << input;
  EXPECT_EQ(check.surface.components, reference.topology.components);
  EXPECT_EQ(check.surface.genus, reference.topology.genus);
  EXPECT_EQ(check.surface.boundaries, reference.topology.boundaries);
  EXPECT_EQ(check.surface.euler_characteristic, reference.topology.euler_characteristic);
  const double area = area_over_v(out);
  EXPECT_NEAR(area, reference.area, 1e-6 * reference.area);
  EXPECT_EQ(check.charts.components, check.surface.components);
  EXPECT_TRUE(check.charts_are_disks()) << check.charts.components << " charts, " << check.charts.boundaries
                                        << " boundaries, Euler characteristic " << check.charts.euler_characteristic;
  EXPECT_EQ(check.flipped, 0u) << "flipped or degenerate UV triangles";
  EXPECT_EQ(check.overlapping_boxes, 0u);
  if(unrefined) *unrefined = check.surface.vertices == reference.topology.vertices;
  std::filesystem::remove(out);
  return Outcome::verified;
}

// Judges every file of `names` with `options`; returns how many verified outputs have the input's vertices.
std::size_t check_files(const std::vector<std::string>& names, const std::string& options = "")
{
  std::filesystem::create_directories(output_directory);
  std::size_t counts[3] = {0, 0, 0}, unrefined = 0;
  for(const std::string& name : names)
  {
    const int before = failures_so_far();
    bool same_vertices = false;
    const Outcome outcome = judge_file(name, options, &same_vertices);
    ++counts[failures_so_far() > before ? static_cast<int>(Outcome::failed) : static_cast<int>(outcome)];
    unrefined += outcome == Outcome::verified && same_vertices ? 1 : 0;
  }
  std::cout << names.size() << " files: " << counts[0] << " verified (" << unrefined << " with the input's vertices), "
            << counts[1] << " refused as listed, " << counts[2] << " failed\n";
  EXPECT_EQ(counts[2], 0u);
  EXPECT_EQ(counts[0] + counts[1], names.size());
  return unrefined;
}

} // namespace

TEST(data_set, every_file_but_the_slowest)
{
  std::vector<std::string> names;
  for(const std::string& name : cgal_mesh_names())
    if(!slow_files.count(name)) names.push_back(name);
  EXPECT_EQ(names.size() + slow_files.size(), 143u) << "CGAL 5.5's data set has 143 mesh files";
  check_files(names);
}

// The whole cut along input edges: every file verified as with the defaults, cheese.off included (no
// planar embedding to solve), and most outputs are the input mesh itself (127 of the 139 verified
// files when this test was written: handles that crowd a coarse mesh, as on cheese.off, are cut
// through faces).
TEST(data_set, every_file_along_edges_only)
{
  const std::vector<std::string> names = cgal_mesh_names();
  const std::size_t unrefined = check_files(names, "--edges-only");
  EXPECT_GE(unrefined, 120u);
}

TEST(data_set, every_file)
{
  const std::vector<std::string> names = cgal_mesh_names();
  EXPECT_EQ(names.size(), 143u) << "CGAL 5.5's data set has 143 mesh files";
  check_files(names);
}

#endif // SMCG_CUT_GRAPH_EXECUTABLE
