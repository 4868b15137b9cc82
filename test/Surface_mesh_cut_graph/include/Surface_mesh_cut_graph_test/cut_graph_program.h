// Running the cut_graph program from a test, and reading back the atlas it writes (OBJ with v, vt,
// f v/vt): the topology over v and over vt, the flips and the chart boxes in UV, computed here from
// the file alone.

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_CUT_GRAPH_PROGRAM_H
#define SURFACE_MESH_CUT_GRAPH_TEST_CUT_GRAPH_PROGRAM_H

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace Surface_mesh_cut_graph_test {

struct Program_run
{
  int exit_code = -1;
  std::string out, err;
};

inline std::string file_contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// Runs `program arguments` with standard output and error captured in files of `scratch_directory`.
inline Program_run run_program(const std::string& program, const std::string& arguments,
                               const std::string& scratch_directory)
{
  const std::string out = scratch_directory + "/program_stdout.txt", err = scratch_directory + "/program_stderr.txt";
  const std::string command = "\"" + program + "\" " + arguments + " > \"" + out + "\" 2> \"" + err + "\"";
  const int status = std::system(command.c_str());
  Program_run run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = file_contents(out);
  run.err = file_contents(err);
  return run;
}

/// What an unfolded OBJ holds, judged from the file: the surface over v, the charts over vt (their
/// count, whether each is a disk), flipped UV triangles, the boxes of the charts and whether two overlap.
struct Atlas_check
{
  CGAL::Surface_mesh_cut_graph::Mesh_topology surface, charts;
  std::size_t faces = 0, flipped = 0, overlapping_boxes = 0;
  double uv_min = 1e300, uv_max = -1e300;

  bool charts_are_disks() const
  {
    return charts.components > 0 && charts.boundaries == charts.components &&
           charts.euler_characteristic == static_cast<long>(charts.components) && charts.genus == 0;
  }
};

inline Atlas_check check_unfolded_obj(const std::string& path)
{
  std::vector<Point_3> v, vt;
  std::vector<std::vector<std::size_t> > faces_v, faces_vt;
  std::ifstream in(path);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    double x = 0, y = 0, z = 0;
    if(tag == "v" && (words >> x >> y >> z)) v.emplace_back(x, y, z);
    else if(tag == "vt" && (words >> x >> y)) vt.emplace_back(x, y, 0.);
    else if(tag == "f")
    {
      faces_v.emplace_back();
      faces_vt.emplace_back();
      std::string corner;
      while(words >> corner)
      {
        const std::size_t slash = corner.find('/');
        faces_v.back().push_back(std::stoul(corner.substr(0, slash)) - 1);
        faces_vt.back().push_back(std::stoul(corner.substr(slash + 1)) - 1);
      }
    }
  }
  Atlas_check check;
  check.faces = faces_v.size();
  Surface_mesh surface, over_uv;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(v, faces_v, surface);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(vt, faces_vt, over_uv);
  check.surface = CGAL::Surface_mesh_cut_graph::compute_mesh_topology(surface);
  check.charts = CGAL::Surface_mesh_cut_graph::compute_mesh_topology(over_uv);
  // Chart of each vt: union of the vts of a face.
  std::vector<std::size_t> chart(vt.size());
  for(std::size_t i = 0; i < chart.size(); ++i) chart[i] = i;
  auto find = [&](std::size_t i) { while(chart[i] != i) i = chart[i] = chart[chart[i]]; return i; };
  for(const auto& f : faces_vt)
    for(std::size_t k = 1; k < f.size(); ++k) chart[find(f[k])] = find(f[0]);
  std::vector<std::array<double, 4> > boxes(vt.size(), {{1e300, 1e300, -1e300, -1e300}});
  for(const auto& f : faces_vt)
  {
    const Point_3 &a = vt[f[0]], &b = vt[f[1]], &c = vt[f[2]];
    if((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()) <= 0) ++check.flipped;
    std::array<double, 4>& box = boxes[find(f[0])];
    for(const std::size_t t : f)
    {
      box = {{std::min(box[0], vt[t].x()), std::min(box[1], vt[t].y()), std::max(box[2], vt[t].x()),
              std::max(box[3], vt[t].y())}};
      check.uv_min = std::min({check.uv_min, vt[t].x(), vt[t].y()});
      check.uv_max = std::max({check.uv_max, vt[t].x(), vt[t].y()});
    }
  }
  std::vector<std::array<double, 4> > used;
  for(std::size_t i = 0; i < vt.size(); ++i)
    if(find(i) == i && boxes[i][0] <= boxes[i][2]) used.push_back(boxes[i]);
  for(std::size_t i = 0; i < used.size(); ++i)
    for(std::size_t j = 0; j < i; ++j)
      if(used[i][0] < used[j][2] && used[j][0] < used[i][2] && used[i][1] < used[j][3] && used[j][1] < used[i][3])
        ++check.overlapping_boxes;
  return check;
}

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_CUT_GRAPH_PROGRAM_H
