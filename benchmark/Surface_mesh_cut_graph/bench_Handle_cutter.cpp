// Benchmark of Handle_cutter: the handle cuts of genus-10 meshes (generate_surface(10, 0, r)) at
// about 10 k, 100 k and 1 M vertices, with the height function. The Reeb graph is built outside the
// timed loop (its own benchmark is bench_Reeb_graph_2_manifold); the timed part is the copy of the
// mesh, the walk, the insertion of the g meridians and the cut.

#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using namespace Surface_mesh_cut_graph_test;

namespace {

typedef boost::property_map<Surface_mesh, CGAL::dynamic_vertex_property_t<double> >::const_type Height_map;

struct Fixture
{
  Surface_mesh mesh;
  Height_map f;
  std::unique_ptr<SMCG::Reeb_graph_2_manifold<Surface_mesh, Height_map> > reeb;
};

// One mesh per size, built once (generation of the 1 M mesh takes a while).
Fixture& fixture(int target_vertices)
{
  static std::map<int, std::unique_ptr<Fixture> > cache;
  std::unique_ptr<Fixture>& entry = cache[target_vertices];
  if(!entry)
  {
    entry.reset(new Fixture);
    entry->mesh = generate_surface(10, 0, resolution_for_vertices(10, target_vertices));
    entry->f = get(CGAL::dynamic_vertex_property_t<double>(), static_cast<const Surface_mesh&>(entry->mesh));
    for(auto v : vertices(entry->mesh)) put(entry->f, v, entry->mesh.point(v).x()); // along the plate
    entry->reeb.reset(new SMCG::Reeb_graph_2_manifold<Surface_mesh, Height_map>(entry->mesh, entry->f));
  }
  return *entry;
}

void BM_handle_cuts(benchmark::State& state, SMCG::Meridian_choice choice)
{
  Fixture& fx = fixture(int(state.range(0)));
  SMCG::Handle_cutter_options options;
  options.meridian = choice;
  std::size_t cuts = 0, boundaries = 0, edges = 0;
  double length = 0.;
  for(auto _ : state)
  {
    SMCG::Handle_cutter<Surface_mesh, Height_map> cutter(*fx.reeb, options);
    cuts = cutter.number_of_cuts();
    boundaries = cutter.result_topology().boundaries;
    length = 0.;
    edges = 0;
    for(const auto& cut : cutter.cuts()) { length += cut.length; edges += cut.number_of_edges; }
    benchmark::DoNotOptimize(cuts);
  }
  state.counters["vertices"] = double(num_vertices(fx.mesh));
  state.counters["reeb_nodes"] = double(fx.reeb->number_of_nodes());
  state.counters["cuts"] = double(cuts);
  state.counters["boundaries"] = double(boundaries);
  state.counters["cut_edges"] = double(edges);
  state.counters["cut_length"] = length;
}

void BM_reeb_graph(benchmark::State& state)
{
  Fixture& fx = fixture(int(state.range(0)));
  for(auto _ : state)
  {
    SMCG::Reeb_graph_2_manifold<Surface_mesh, Height_map> reeb(fx.mesh, fx.f);
    benchmark::DoNotOptimize(reeb.number_of_loops());
  }
  state.counters["vertices"] = double(num_vertices(fx.mesh));
}

// Just copying the mesh: the part of the handle cutter's cost that does not depend on the cuts.
void BM_copy_mesh(benchmark::State& state)
{
  Fixture& fx = fixture(int(state.range(0)));
  for(auto _ : state)
  {
    Surface_mesh copy = fx.mesh;
    benchmark::DoNotOptimize(copy.number_of_vertices());
  }
}

BENCHMARK_CAPTURE(BM_handle_cuts, shortest, SMCG::Meridian_choice::shortest)
  ->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_handle_cuts, middle, SMCG::Meridian_choice::middle)
  ->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_reeb_graph)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_copy_mesh)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
