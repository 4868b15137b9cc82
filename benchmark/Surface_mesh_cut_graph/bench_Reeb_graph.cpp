// Benchmark of Reeb_graph_2_manifold: the Reeb graph of the height function on generated meshes of
// genus 4 at about 10k, 100k and 1M vertices (the aim: 200 ms or less at 1M vertices, growing
// no faster than n log n). The field is computed outside the timed region; the timed region is the
// whole constructor (flattening the mesh, slicing, strips, contours, refinement, graph).
//
//   bench_Reeb_graph [--benchmark_filter=...]

#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Iso_contours.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <vector>

namespace {

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, double> Scalar_map;

constexpr int genus = 4;

// One mesh per size, generated once (generation is far slower than the Reeb graph).
Surface_mesh& mesh_with_vertices(std::int64_t target)
{
  static std::map<std::int64_t, std::unique_ptr<Surface_mesh> > meshes;
  auto& slot = meshes[target];
  if(!slot)
    slot.reset(new Surface_mesh(generate_surface(genus, 0, resolution_for_vertices(genus, double(target)))));
  return *slot;
}

Scalar_map height_map(Surface_mesh& mesh, int axis)
{
  Scalar_map f = mesh.add_property_map<Surface_mesh::Vertex_index, double>("v:bench_height", 0.).first;
  for(auto v : mesh.vertices())
  {
    const Point_3& p = mesh.point(v);
    // A slightly tilted axis, so that no level meets a whole row of the regular grid at once.
    f[v] = axis == 0 ? p.x() + 0.01 * p.y() + 0.003 * p.z()
         : axis == 1 ? p.y() + 0.01 * p.x() + 0.003 * p.z()
                     : p.z() + 0.01 * p.x() + 0.003 * p.y();
  }
  return f;
}

void report(benchmark::State& state, const Surface_mesh& mesh,
            const SMCG::Reeb_graph_2_manifold<Surface_mesh, Scalar_map>& rg)
{
  state.counters["vertices"] = double(mesh.number_of_vertices());
  state.counters["nodes"] = double(rg.number_of_nodes());
  state.counters["arcs"] = double(rg.number_of_arcs());
  state.counters["loops"] = double(rg.number_of_loops());
  state.counters["levels"] = double(rg.levels().size());
  state.counters["refinements"] = double(rg.number_of_refinements());
  std::size_t points = 0;
  for(const auto& node : rg.nodes())
    points += node.contour.size();
  state.counters["contour_points"] = double(points);
  state.SetComplexityN(std::int64_t(mesh.number_of_vertices()));
}

// Height along an axis with the default 16 levels (refinement on, as in the pipeline).
void BM_Reeb_graph_height(benchmark::State& state, int axis)
{
  Surface_mesh& mesh = mesh_with_vertices(state.range(0));
  Scalar_map f = height_map(mesh, axis);
  std::unique_ptr<SMCG::Reeb_graph_2_manifold<Surface_mesh, Scalar_map> > last;
  for(auto _ : state)
  {
    last.reset(new SMCG::Reeb_graph_2_manifold<Surface_mesh, Scalar_map>(mesh, f));
    benchmark::DoNotOptimize(last->number_of_loops());
  }
  if(last->number_of_loops() != std::size_t(genus))
    state.SkipWithError("the Reeb graph does not have genus loops");
  report(state, mesh, *last);
  mesh.remove_property_map(f);
}

// The part of the constructor that copies the mesh into flat arrays (done once per graph).
void BM_flatten_mesh(benchmark::State& state)
{
  Surface_mesh& mesh = mesh_with_vertices(state.range(0));
  for(auto _ : state)
  {
    SMCG::internal::Flat_triangle_mesh<Surface_mesh> flat(mesh);
    benchmark::DoNotOptimize(flat.opposite_slots.data());
  }
  state.counters["vertices"] = double(mesh.number_of_vertices());
  state.SetComplexityN(std::int64_t(mesh.number_of_vertices()));
}

} // namespace

BENCHMARK_CAPTURE(BM_Reeb_graph_height, long_axis, 0)
  ->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);
BENCHMARK_CAPTURE(BM_Reeb_graph_height, short_axis, 1)
  ->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);
BENCHMARK_CAPTURE(BM_Reeb_graph_height, thickness, 2)
  ->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);
BENCHMARK(BM_flatten_mesh)
  ->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

BENCHMARK_MAIN();
