// Input and output of the cut_graph program on real meshes: read + check + build of the halfedge
// mesh (tools/Mesh_input.h, flat arrays) against CGAL's soup functions (read_polygon_soup,
// is_polygon_soup_a_polygon_mesh, orient, polygon_soup_to_polygon_mesh: the calls of the previous
// input path), and the unfolded OBJ written through IO::write_unfolded_obj against std::ostream
// with a std::map. Meshes: refined_elephant.off and its 1 and 2 Loop subdivisions, written once to
// /tmp. The counter `per_face` is the time per input face.
//
// Run: bench_mesh_io --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//                    --benchmark_report_aggregates_only=true

#include "../../tools/Mesh_input.h"

#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/reference_io.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_obj.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

typedef cut_graph_tool::Surface_mesh Surface_mesh;
typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_2 Point_2;

// refined_elephant.off after `steps` Loop subdivisions, written to /tmp on first use.
std::string mesh_path(int steps)
{
  const std::string original = Surface_mesh_cut_graph_test::cgal_data_path("refined_elephant.off");
  if(steps == 0)
    return original;
  const std::string path = "/tmp/smcg_refined_elephant_loop" + std::to_string(steps) + ".off";
  if(!std::filesystem::exists(path))
  {
    Surface_mesh mesh;
    std::string error;
    if(!cut_graph_tool::read_input_mesh(original, mesh, error))
      throw std::runtime_error(error);
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(steps));
    std::ofstream out(path);
    out.precision(17);
    CGAL::IO::write_OFF(out, mesh);
  }
  return path;
}

void set_per_face(benchmark::State& state, std::size_t faces)
{
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["per_face"] =
    benchmark::Counter(static_cast<double>(faces), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

void BM_read_check_build_flat(benchmark::State& state)
{
  const std::string path = mesh_path(static_cast<int>(state.range(0)));
  std::size_t faces = 0;
  for(auto _ : state)
  {
    Surface_mesh mesh;
    std::string error;
    if(!cut_graph_tool::read_input_mesh(path, mesh, error))
      state.SkipWithError(error.c_str());
    faces = num_faces(mesh);
  }
  set_per_face(state, faces);
}

void BM_read_check_build_cgal_soup(benchmark::State& state)
{
  const std::string path = mesh_path(static_cast<int>(state.range(0)));
  std::size_t faces = 0;
  for(auto _ : state)
  {
    Surface_mesh mesh;
    if(!Surface_mesh_cut_graph_test::read_with_cgal_soup_functions(path, mesh))
      state.SkipWithError("CGAL's soup functions cannot read the mesh");
    faces = num_faces(mesh);
  }
  set_per_face(state, faces);
}

// The mesh and a corner UV map (the corner's vertex x, y: one vt per vertex, as away from a seam).
struct Unfolded_mesh
{
  Surface_mesh mesh;
  Surface_mesh::Property_map<Surface_mesh::Halfedge_index, Point_2> uv;
};

Unfolded_mesh unfolded_mesh(int steps)
{
  Unfolded_mesh result;
  std::string error;
  if(!cut_graph_tool::read_input_mesh(mesh_path(steps), result.mesh, error))
    throw std::runtime_error(error);
  result.uv = result.mesh.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
  for(auto h : halfedges(result.mesh))
    if(!is_border(h, result.mesh))
    {
      const auto& p = result.mesh.point(target(h, result.mesh));
      result.uv[h] = Point_2(p.x(), p.y());
    }
  return result;
}

void BM_write_unfolded_obj_buffered(benchmark::State& state)
{
  const Unfolded_mesh unfolded = unfolded_mesh(static_cast<int>(state.range(0)));
  for(auto _ : state)
    CGAL::Surface_mesh_cut_graph::IO::write_unfolded_obj("/tmp/smcg_bench_unfolded.obj", unfolded.mesh, unfolded.uv);
  set_per_face(state, num_faces(unfolded.mesh));
}

void BM_write_unfolded_obj_streams(benchmark::State& state)
{
  const Unfolded_mesh unfolded = unfolded_mesh(static_cast<int>(state.range(0)));
  for(auto _ : state)
  {
    std::ofstream out("/tmp/smcg_bench_unfolded_streams.obj");
    out.precision(17);
    Surface_mesh_cut_graph_test::write_unfolded_obj_with_streams(out, unfolded.mesh, unfolded.uv);
  }
  set_per_face(state, num_faces(unfolded.mesh));
}

} // namespace

BENCHMARK(BM_read_check_build_flat)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_read_check_build_cgal_soup)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_write_unfolded_obj_buffered)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_write_unfolded_obj_streams)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
