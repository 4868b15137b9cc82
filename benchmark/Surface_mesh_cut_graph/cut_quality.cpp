// The cut-quality runner: the package's default cut (compute_cut_graph: height function, shortest
// meridians, bifurcations, single embedding, shortened link paths), its cut with the paper's choices
// (the shortest sliced contour, link paths along straight segments), its two Dijkstra linkers (edge
// paths weighted by length and stretch, λ = 1/2, and by length with no embedding), and the tree-cotree
// cut along edges (Tree_cotree_cut.h), all unfolded with unfold()'s defaults (mean-value on a circle).
// One row per mesh and method: cut length, turning per diagonal, near-straight share, smallest angle
// (of all faces and of the faces at the cut), stretch, flipped triangles, time.
//
//   cut_quality [--remesh] [--write DIR] [--methods M,...] [mesh ...]
//   --methods    a subset of paper,strip,package,curved-moves,dijkstra,dijkstra-no-param,edges-only,
//                edges-only-no-param,tree-cotree (curved-moves: the package with vertices also moved
//                onto the link paths where the surface is curved, Cut_graph_options::vertex_move_deviation
//                = 0.05, `cut_graph --move-deviation 0.05`) (default: paper,package,dijkstra,dijkstra-no-param,tree-cotree)
//   --remesh     also cut two other meshings of each surface (isotropic remeshing at about the same
//                vertex count, one Loop subdivision step) and print the distances between the cuts
//   --write DIR  write every unfolding as DIR/NAME-METHOD[-MESHING].obj (v, vt, f v/vt), and with
//                --remesh the other meshings as DIR/NAME-MESHING.off
// Default meshes: CGAL data-set triangle meshes of genus >= 1 (1 to 133, polygon_mesh with 14 boundaries).

#include <Surface_mesh_cut_graph_test/meshes.h>

#include "Tree_cotree_cut.h"
#include "Process_tuning.h"

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/measure_cut.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/unfold.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_obj.h>

#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <utility>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

typedef boost::graph_traits<Surface_mesh>::edge_descriptor edge_descriptor;
typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor halfedge_descriptor;

// One method's cut of one meshing: the mesh it lives on (the refined surface for the package),
// its seam edges, the unfolding's figures and UVs, and the time from mesh to unfolded disk.
struct Cut_run
{
  std::string method;
  bool ok = false;
  std::string error;
  Surface_mesh mesh;
  std::vector<edge_descriptor> seam;
  SMCG::Unfolding_result unfolding;
  std::vector<Kernel::Point_2> uv; // by halfedge index of `mesh`
  double cut_milliseconds = 0., total_milliseconds = 0.;
  std::string details; // the package's handle cuts and cut polylines, for --details
};

// The package's cut with its defaults ("package": geodesic link paths), with the link paths kept in
// the faces they cross ("strip"), with the paper's choices ("paper": the shortest of the sliced
// contours, link paths as pre-images of straight segments), or with a Dijkstra linker.
Cut_run run_package(const Surface_mesh& input, const std::string& method)
{
  Cut_run run;
  run.method = method;
  SMCG::Cut_graph_options options;
  if(method == "paper")
  {
    options.meridian = SMCG::Meridian_choice::sliced_shortest;
    options.straighten_links = false;
  }
  if(method == "strip") options.geodesic_links = false;
  if(method == "curved-moves") options.vertex_move_deviation = 0.05;
  if(method == "dijkstra") options.linker = SMCG::Linker::dijkstra;
  if(method == "dijkstra-no-param") options.linker = SMCG::Linker::dijkstra_without_parameterization;
  if(method == "edges-only" || method == "edges-only-no-param")
  {
    options.edges_only = true;
    options.linker = method == "edges-only" ? SMCG::Linker::dijkstra : SMCG::Linker::dijkstra_without_parameterization;
  }
  const auto start = std::chrono::steady_clock::now();
  try
  {
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), input);
    SMCG::compute_scalar_function(input, "height", f);
    Surface_mesh refined;
    auto seam_map = refined.add_property_map<Surface_mesh::Edge_index, bool>("e:seam", false).first;
    SMCG::Cut_graph_result<Surface_mesh> result = SMCG::compute_cut_graph(input, f, refined, seam_map, options);
    run.total_milliseconds = SMCG::internal::milliseconds_since(start);
    run.cut_milliseconds = run.total_milliseconds - result.timings.unfolding;
    run.unfolding = result.unfolding;
    run.ok = result.unfolding.ok();
    if(!run.ok) { run.error = result.unfolding.message; return run; }
    // The result's own refined mesh, which its UVs are indexed by (a Surface_mesh copy keeps indices).
    run.mesh = std::move(result.cut_graph.refined_mesh);
    run.seam = result.cut_graph.seam_edges;
    run.uv = std::move(result.uv);
    char line[160];
    for(const SMCG::Handle_cut& cut : result.handle_cuts)
    {
      std::snprintf(line, sizeof(line), "  meridian %zu: level %.5g, length %.4g, node %zu of %zu on its path\n",
                    cut.meridian, cut.level, cut.length, cut.path_position, cut.path_size);
      run.details += line;
    }
    for(const auto& polyline : result.cut_graph.polylines)
    {
      double length = 0., turning = 0.;
      for(std::size_t k = 1; k < polyline.size(); ++k)
      {
        length += std::sqrt(CGAL::squared_distance(polyline[k - 1], polyline[k]));
        if(k + 1 < polyline.size())
        {
          const auto u = polyline[k] - polyline[k - 1], w = polyline[k + 1] - polyline[k];
          turning += SMCG::internal::angle_degrees(SMCG::internal::Measure_kernel::Vector_3(u.x(), u.y(), u.z()),
                                                   SMCG::internal::Measure_kernel::Vector_3(w.x(), w.y(), w.z()));
        }
      }
      std::snprintf(line, sizeof(line), "  polyline (%.4g %.4g %.4g) to (%.4g %.4g %.4g), %zu points, length %.4g, turning %.1f\n",
                    polyline.front().x(), polyline.front().y(), polyline.front().z(), polyline.back().x(),
                    polyline.back().y(), polyline.back().z(), polyline.size(), length, turning);
      run.details += line;
    }
  }
  catch(const std::exception& e) { run.error = e.what(); }
  return run;
}

Cut_run run_tree_cotree(const Surface_mesh& input)
{
  Cut_run run;
  run.method = "tree-cotree";
  run.mesh = input;
  const auto start = std::chrono::steady_clock::now();
  run.seam = Surface_mesh_cut_graph_benchmark::compute_tree_cotree_cut(run.mesh).seam_edges;
  run.cut_milliseconds = SMCG::internal::milliseconds_since(start);
  auto seam_map = get(CGAL::dynamic_edge_property_t<bool>(), run.mesh);
  for(edge_descriptor e : edges(run.mesh)) put(seam_map, e, false);
  for(edge_descriptor e : run.seam) put(seam_map, e, true);
  auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), run.mesh);
  run.unfolding = SMCG::unfold(run.mesh, seam_map, uv);
  run.total_milliseconds = SMCG::internal::milliseconds_since(start);
  run.ok = run.unfolding.ok();
  if(!run.ok) { run.error = run.unfolding.message; return run; }
  for(halfedge_descriptor h : halfedges(run.mesh))
    run.uv.push_back(is_border(h, run.mesh) ? Kernel::Point_2(0, 0) : get(uv, h));
  return run;
}

void print_header()
{
  std::printf("%-22s %-12s %8s %10s %10s %8s %9s %9s %9s %10s %6s %9s %9s\n", "mesh", "method", "V", "cut length",
              "turn/diag", "straight", "min angle", "at cut", "L2", "Linf", "flips", "cut ms", "total ms");
}

void print_row(const std::string& name, const Cut_run& run)
{
  if(!run.ok)
  {
    std::printf("%-22s %-12s failed: %s\n", name.c_str(), run.method.c_str(), run.error.c_str());
    return;
  }
  const SMCG::Cut_measures m = SMCG::measure_cut(run.mesh, run.seam);
  const SMCG::Distortion& d = run.unfolding.distortion;
  std::printf("%-22s %-12s %8zu %10.4g %10.1f %7.1f%% %9.3f %9.3f %9.4g %10.4g %6zu %9.1f %9.1f\n", name.c_str(),
              run.method.c_str(), std::size_t(num_vertices(run.mesh)), m.length, m.turning_per_diagonal,
              100. * m.near_straight_share, m.smallest_angle, m.smallest_angle_at_cut, d.l2_stretch, d.linf_stretch, d.flipped_triangles,
              run.cut_milliseconds, run.total_milliseconds);
  std::fflush(stdout);
}

void write_run(const std::string& directory, const std::string& name, const Cut_run& run)
{
  if(directory.empty() || !run.ok) return;
  auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), run.mesh);
  std::size_t k = 0;
  for(halfedge_descriptor h : halfedges(run.mesh)) put(uv, h, run.uv[k++]);
  SMCG::IO::write_unfolded_obj(directory + "/" + name + "-" + run.method + ".obj", run.mesh, uv);
}

// The other meshings of a surface: isotropic remeshing at about the same vertex count (the target
// edge length starts at the mean edge length, which suits near-equilateral meshes, and is rescaled
// once by the square root of the vertex ratio when that is more than 10% off, as on CAD meshes with
// long thin triangles) and one Loop subdivision step.
Surface_mesh isotropic_twin(const Surface_mesh& mesh)
{
  double total = 0.;
  for(edge_descriptor e : edges(mesh))
    total += std::sqrt(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh))));
  auto remeshed = [&](double target) {
    Surface_mesh twin = mesh;
    PMP::isotropic_remeshing(faces(twin), target, twin, CGAL::parameters::number_of_iterations(3));
    twin.collect_garbage();
    return twin;
  };
  const double mean = total / double(num_edges(mesh));
  Surface_mesh twin = remeshed(mean);
  const double ratio = double(num_vertices(twin)) / double(num_vertices(mesh));
  if(std::abs(ratio - 1.) > 0.1) twin = remeshed(mean * std::sqrt(ratio));
  return twin;
}

Surface_mesh loop_twin(const Surface_mesh& mesh)
{
  Surface_mesh twin = mesh;
  CGAL::Subdivision_method_3::Loop_subdivision(twin, CGAL::parameters::number_of_iterations(1));
  return twin;
}

// The line of the distance table for one method's cuts of two meshings.
std::string distance_line(const std::string& name, const std::string& meshing, const Surface_mesh& twin,
                          const Cut_run& original, const Cut_run& other)
{
  char line[256];
  if(!original.ok || !other.ok)
    std::snprintf(line, sizeof(line), "%-22s %-10s %8zu %-12s no distance: a cut failed\n", name.c_str(),
                  meshing.c_str(), std::size_t(num_vertices(twin)), original.method.c_str());
  else
  {
    const SMCG::Cut_distance d = SMCG::cut_distance(original.mesh, original.seam, other.mesh, other.seam);
    std::snprintf(line, sizeof(line), "%-22s %-10s %8zu %-12s %9.3f%% %9.3f%%\n", name.c_str(), meshing.c_str(),
                  std::size_t(num_vertices(twin)), original.method.c_str(), 100. * d.hausdorff, 100. * d.mean);
  }
  return line;
}

std::string stem(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

std::vector<Cut_run> run_methods(const Surface_mesh& mesh, const std::vector<std::string>& methods)
{
  std::vector<Cut_run> runs;
  for(const std::string& method : methods)
    runs.push_back(method == "tree-cotree" ? run_tree_cotree(mesh) : run_package(mesh, method));
  return runs;
}

} // namespace

int main(int argc, char** argv)
{
  Surface_mesh_cut_graph_tools::tune_process(argv); // as the cut_graph program does
  bool remesh = false, details = false;
  std::string directory;
  std::vector<std::string> paths;
  std::vector<std::string> methods = {"paper", "package", "dijkstra", "dijkstra-no-param", "tree-cotree"};
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--remesh") == 0) remesh = true;
    else if(std::strcmp(argv[i], "--details") == 0) details = true;
    else if(std::strcmp(argv[i], "--write") == 0 && i + 1 < argc) directory = argv[++i];
    else if(std::strcmp(argv[i], "--methods") == 0 && i + 1 < argc)
    {
      methods.clear();
      std::string list = argv[++i];
      for(std::size_t start = 0, comma; start <= list.size(); start = comma + 1)
      {
        comma = list.find(',', start);
        if(comma == std::string::npos) comma = list.size();
        methods.push_back(list.substr(start, comma - start));
      }
    }
    else if(argv[i][0] == '-')
    {
      std::fprintf(stderr, "usage: cut_quality [--remesh] [--details] [--write DIR] [--methods M,...] [mesh ...]\n");
      return 2;
    }
    else paths.push_back(argv[i]);
  }
  if(paths.empty())
    for(const char* name : {"pinion.off", "rotor.off", "knot1.off", "eight.off", "elephant.off",
                            "polygon_mesh.off", "couplingdown.off", "turbine.off", "cheese.off"})
      paths.push_back(cgal_data_path(name));

  std::vector<std::pair<std::string, std::vector<Cut_run> > > originals;
  print_header();
  for(const std::string& path : paths)
  {
    Surface_mesh mesh;
    if(!read_mesh(path, mesh))
    {
      std::printf("%s: cannot be read as a polygon mesh\n", path.c_str());
      continue;
    }
    // A vertex where two boundaries touch (polygon_mesh.off) is split into manifold ones.
    PMP::duplicate_non_manifold_vertices(mesh);
    const std::string name = stem(path);
    std::vector<Cut_run> runs = run_methods(mesh, methods);
    for(const Cut_run& run : runs)
    {
      print_row(name, run);
      if(details) std::fputs(run.details.c_str(), stdout);
      write_run(directory, name, run);
    }
    if(remesh) originals.emplace_back(path, std::move(runs));
  }
  if(!remesh) return 0;

  std::printf("\nThe other meshings (isotropic remeshing at about the same vertex count, one Loop step)\n");
  print_header();
  std::vector<std::string> distances;
  for(const auto& original : originals)
  {
    Surface_mesh mesh;
    read_mesh(original.first, mesh);
    PMP::duplicate_non_manifold_vertices(mesh);
    const std::string name = stem(original.first);
    for(const std::string meshing : {"isotropic", "loop"})
    {
      const Surface_mesh twin = meshing == "isotropic" ? isotropic_twin(mesh) : loop_twin(mesh);
      if(!directory.empty())
        CGAL::IO::write_polygon_mesh(directory + "/" + name + "-" + meshing + ".off", twin,
                                     CGAL::parameters::stream_precision(17));
      const std::vector<Cut_run> runs = run_methods(twin, methods);
      for(std::size_t k = 0; k < runs.size(); ++k)
      {
        print_row(name + "-" + meshing, runs[k]);
        if(details) std::fputs(runs[k].details.c_str(), stdout);
        write_run(directory, name + "-" + meshing, runs[k]);
        distances.push_back(distance_line(name, meshing, twin, original.second[k], runs[k]));
      }
    }
  }
  std::printf("\nDistances between the cuts of two meshings, relative to the diagonal of the first\n");
  std::printf("%-22s %-10s %8s %-12s %10s %10s\n", "mesh", "meshing", "V", "method", "Hausdorff", "mean");
  for(const std::string& line : distances) std::fputs(line.c_str(), stdout);
  return 0;
}
