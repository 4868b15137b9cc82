// Benchmark of Cut_graph_builder (section 2.2): the paper's schedule (one embedding solve per link)
// against the single-embedding schedule, on genus-0 surfaces with many boundaries at 10 k .. 1 M
// vertices. Each iteration builds a new builder, so the embedding of M* is never cached.
//
//   bench_Cut_graph_builder --benchmark_counters_tabular=true
//
// Counters: vertices, boundaries (b̄), link paths, solves, and the time split (ms) between the
// embeddings, the closest pairs + tracing, the mesh surgery and the outputs.

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Cut_graph_builder.h>
#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using namespace Surface_mesh_cut_graph_test;

namespace {

// Generated surfaces are cached across benchmarks (generating 1 M vertices takes seconds).
const Surface_mesh& surface(int boundaries, int target_vertices)
{
  static std::map<std::pair<int, int>, std::unique_ptr<Surface_mesh> > cache;
  std::unique_ptr<Surface_mesh>& entry = cache[std::make_pair(boundaries, target_vertices)];
  if(!entry)
  {
    // A genus-0 plate (3 x 3 cells, thickness 1) has about 30 resolution^2 vertices.
    const int resolution = std::max(4, static_cast<int>(std::lround(std::sqrt(target_vertices / 30.))));
    entry.reset(new Surface_mesh(generate_surface(0, boundaries, resolution)));
  }
  return *entry;
}

void run(benchmark::State& state, SMCG::Link_variant variant, SMCG::Embedding_schedule schedule,
         SMCG::Embedding_weights weights = SMCG::Embedding_weights::mean_value)
{
  const int boundaries = static_cast<int>(state.range(0));
  const int target = static_cast<int>(state.range(1));
  const Surface_mesh& m_star = surface(boundaries, target);
  SMCG::Cut_graph_statistics last;
  for(auto _ : state)
  {
    SMCG::Cut_graph_builder<Surface_mesh> builder(m_star);
    SMCG::Cut_graph_builder_options<Surface_mesh> options;
    options.variant = variant;
    options.schedule = schedule;
    options.weights = weights;
    SMCG::Cut_graph<Surface_mesh> out;
    builder.build(options, out);
    benchmark::DoNotOptimize(out.statistics.cut_length);
    last = out.statistics;
  }
  state.counters["vertices"] = double(num_vertices(m_star));
  state.counters["boundaries"] = double(last.input_boundaries);
  state.counters["links"] = double(last.link_paths);
  state.counters["solves"] = double(last.number_of_embeddings);
  state.counters["bifurcations"] = double(last.bifurcations);
  state.counters["embed_ms"] = last.embedding_ms;
  state.counters["link_ms"] = last.linking_ms;
  state.counters["surgery_ms"] = last.surgery_ms;
  state.counters["output_ms"] = last.output_ms;
  state.counters["cut_length"] = last.link_path_length;
}

void sizes(benchmark::internal::Benchmark* b)
{
  b->Args({18, 10000})->Args({18, 100000})->Args({18, 1000000})->Unit(benchmark::kMillisecond)->Iterations(1)
      ->MeasureProcessCPUTime()->UseRealTime();
}

void BM_bifurcations_paper(benchmark::State& state)
{
  run(state, SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::paper);
}
void BM_bifurcations_single(benchmark::State& state)
{
  run(state, SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::single);
}
void BM_no_bifurcations_paper(benchmark::State& state)
{
  run(state, SMCG::Link_variant::no_bifurcations, SMCG::Embedding_schedule::paper);
}
void BM_bifurcations_single_uniform(benchmark::State& state)
{
  run(state, SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::single, SMCG::Embedding_weights::uniform);
}
void BM_bifurcations_single_symmetric_mean_value(benchmark::State& state)
{
  run(state, SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::single,
      SMCG::Embedding_weights::symmetric_mean_value);
}

// M* of a generated genus-10 surface (height function, default Reeb graph and meridians): 20
// boundaries. The handle cuts are made once, outside the timing.
struct Genus_ten
{
  typedef typename boost::property_map<Surface_mesh, CGAL::dynamic_vertex_property_t<double> >::type Function;
  Surface_mesh input;
  Function f;
  std::unique_ptr<SMCG::Reeb_graph_2_manifold<Surface_mesh, Function> > reeb_graph;
  std::unique_ptr<SMCG::Handle_cutter<Surface_mesh, Function> > cutter;
  typename boost::property_map<Surface_mesh, CGAL::dynamic_halfedge_property_t<SMCG::Boundary_label> >::const_type labels;

  explicit Genus_ten(int target_vertices)
    : input(generate_surface(10, 0, resolution_for_vertices(10, target_vertices)))
  {
    f = get(CGAL::dynamic_vertex_property_t<double>(), input);
    SMCG::height_function(input, f);
    reeb_graph.reset(new SMCG::Reeb_graph_2_manifold<Surface_mesh, Function>(input, f));
    cutter.reset(new SMCG::Handle_cutter<Surface_mesh, Function>(*reeb_graph));
    const Surface_mesh& m_star = cutter->mesh();
    labels = get(CGAL::dynamic_halfedge_property_t<SMCG::Boundary_label>(), m_star);
    for(auto h : halfedges(m_star))
      put(labels, h, is_border(h, m_star) ? cutter->label(h) : SMCG::Boundary_label());
  }
};

void BM_genus_ten_m_star(benchmark::State& state, SMCG::Embedding_schedule schedule)
{
  static std::map<int, std::unique_ptr<Genus_ten> > cache;
  const int target = static_cast<int>(state.range(0));
  std::unique_ptr<Genus_ten>& entry = cache[target];
  if(!entry) entry.reset(new Genus_ten(target));
  const Surface_mesh& m_star = entry->cutter->mesh();
  SMCG::Cut_graph_statistics last;
  for(auto _ : state)
  {
    SMCG::Cut_graph_builder<Surface_mesh> builder(m_star, entry->labels);
    SMCG::Cut_graph_builder_options<Surface_mesh> options;
    options.schedule = schedule;
    SMCG::Cut_graph<Surface_mesh> out;
    builder.build(options, out);
    last = out.statistics;
  }
  state.counters["vertices"] = double(num_vertices(m_star));
  state.counters["boundaries"] = double(last.input_boundaries);
  state.counters["links"] = double(last.link_paths);
  state.counters["solves"] = double(last.number_of_embeddings);
  state.counters["embed_ms"] = last.embedding_ms;
  state.counters["link_ms"] = last.linking_ms;
  state.counters["surgery_ms"] = last.surgery_ms;
  state.counters["output_ms"] = last.output_ms;
  state.counters["cut_length"] = last.link_path_length;
}
void BM_genus_ten_single(benchmark::State& state) { BM_genus_ten_m_star(state, SMCG::Embedding_schedule::single); }
void BM_genus_ten_paper(benchmark::State& state) { BM_genus_ten_m_star(state, SMCG::Embedding_schedule::paper); }

} // namespace

BENCHMARK(BM_genus_ten_single)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_genus_ten_paper)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_bifurcations_single)->Apply(sizes);
BENCHMARK(BM_bifurcations_single_uniform)->Apply(sizes);
BENCHMARK(BM_bifurcations_single_symmetric_mean_value)->Apply(sizes);
// The paper's schedule solves b̄ - 1 = 17 embeddings: at 1 M vertices that is many minutes, so it
// runs up to 100 k here (the single schedule's one solve shows the per-solve cost at 1 M).
BENCHMARK(BM_bifurcations_paper)->Args({18, 10000})->Args({18, 100000})->Unit(benchmark::kMillisecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_no_bifurcations_paper)->Args({18, 10000})->Args({18, 100000})->Unit(benchmark::kMillisecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();

BENCHMARK_MAIN();
