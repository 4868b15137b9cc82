// Benchmark of the scalar fields of scalar_functions.h (issue 3) on generated closed meshes from 10k
// to 1M vertices, beside the floor: one sparse Cholesky factorization + one solve of the same mesh's
// cotangent Laplacian (regularised by a tiny multiple of the mass matrix, as in the eigen solver).
// The geodesic distance is timed with each method (the package's heat method, the default, and
// CGAL's Heat_method_3 in its intrinsic Delaunay and direct modes); the aim is the package's
// within 2x of the floor. BM_Cholesky_factorize_only is the floor without its symbolic analysis,
// which the package's method does once for its two factorizations.
//
// The argument of every benchmark is the target number of vertices; pick sizes with
// --benchmark_filter, e.g. `bench_scalar_functions --benchmark_filter='/100000/'`
// (the names end in /real_time; '/10000' alone would also match the 100000 and 1000000 runs).
// The mesh is `generate_surface(1, 0, resolution)` (a genus-1 plate) of about that many vertices.

#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Cotangent_laplacian.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Sparse_linear_solvers.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <benchmark/benchmark.h>

#include "Process_tuning.h"

#include <cstdlib>
#include <map>
#include <memory>

namespace SMCG = CGAL::Surface_mesh_cut_graph;

// A function that throws on a mesh (e.g. the heat method's underflow at 1M vertices) is reported
// as an error of that benchmark, not a crash of the whole run.
#define SMCG_BENCH_TRY(statement)                                   \
  try { statement; }                                                \
  catch(const std::exception& e) { state.SkipWithError(e.what()); break; }
typedef Surface_mesh_cut_graph_test::Surface_mesh Surface_mesh;

namespace {

const Surface_mesh& mesh_of_size(int64_t target_vertices)
{
  static std::map<int64_t, std::unique_ptr<Surface_mesh> > cache;
  auto& entry = cache[target_vertices];
  if(!entry)
  {
    const int genus = 1;
    const int resolution = Surface_mesh_cut_graph_test::resolution_for_vertices(genus, double(target_vertices));
    entry.reset(new Surface_mesh(Surface_mesh_cut_graph_test::generate_surface(genus, 0, resolution)));
  }
  return *entry;
}

void set_counters(benchmark::State& state, const Surface_mesh& tm)
{
  state.counters["V"] = double(num_vertices(tm));
}

typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, double> Field;

Field field_of(const Surface_mesh& tm)
{
  // the benchmark owns the mesh cache; adding a property does not change the geometry
  Surface_mesh& mutable_tm = const_cast<Surface_mesh&>(tm);
  return mutable_tm.add_property_map<Surface_mesh::Vertex_index, double>("v:bench_field", 0).first;
}

void BM_Cholesky_floor(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(tm, get(CGAL::vertex_point, tm), vim);
  const Eigen::VectorXd area = SMCG::internal::lumped_vertex_areas(tm, get(CGAL::vertex_point, tm), vim);
  const SMCG::internal::Sparse_matrix A = L + (1e-6 * L.diagonal().sum() / area.sum()) * SMCG::internal::diagonal_matrix(area);
  const Eigen::VectorXd b = area;
  for(auto _ : state)
  {
    SMCG::internal::Symmetric_sparse_solver solver;
    solver.compute(A);
    Eigen::VectorXd x = solver.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  set_counters(state, tm);
}

// The floor's numerical factorization alone (analysis outside the timed loop) + one solve.
void BM_Cholesky_factorize_only(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(tm, get(CGAL::vertex_point, tm), vim);
  const Eigen::VectorXd area = SMCG::internal::lumped_vertex_areas(tm, get(CGAL::vertex_point, tm), vim);
  const SMCG::internal::Sparse_matrix A = L + (1e-6 * L.diagonal().sum() / area.sum()) * SMCG::internal::diagonal_matrix(area);
  SMCG::internal::Symmetric_sparse_solver solver;
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
  SMCG::internal::configure_cholmod(solver.eigen_solver().cholmod(), A.rows()); // as compute() does
#endif
  SMCG::internal::Serial_openmp_scope serial; // as Symmetric_sparse_solver::compute() runs it
  solver.eigen_solver().analyzePattern(A);
  for(auto _ : state)
  {
    solver.eigen_solver().factorize(A);
    Eigen::VectorXd x = solver.eigen_solver().solve(area);
    benchmark::DoNotOptimize(x.data());
  }
  set_counters(state, tm);
}

void BM_Laplacian_assembly(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  for(auto _ : state)
  {
    SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(tm, get(CGAL::vertex_point, tm), vim);
    benchmark::DoNotOptimize(L.valuePtr());
  }
  set_counters(state, tm);
}

void BM_Height(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  Field f = field_of(tm);
  for(auto _ : state) SMCG_BENCH_TRY(SMCG::height_function(tm, f));
  set_counters(state, tm);
}

void BM_Height_given_direction(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  Field f = field_of(tm);
  SMCG::Height_function_options options;
  options.direction = std::array<double, 3>{0, 0, 1};
  for(auto _ : state) SMCG_BENCH_TRY(SMCG::height_function(tm, f, options));
  set_counters(state, tm);
}

template <SMCG::Geodesic_distance_method method, bool parallel = true>
void BM_Geodesic(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  Field f = field_of(tm);
  SMCG::Geodesic_distance_options options;
  options.method = method;
  options.parallel = parallel;
  const std::vector<Surface_mesh::Vertex_index> sources(1, *vertices(tm).begin());
  for(auto _ : state) SMCG_BENCH_TRY(SMCG::geodesic_distance_function(tm, sources, f, options));
  set_counters(state, tm);
}

// The per-source cost once the precomputation is kept (Geodesic_distance_field). The first field
// is computed before the timed loop: above the supernodal threshold it also factors the Poisson
// matrix (internal::Heat_method::factorize).
void BM_Geodesic_one_more_source(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  Field f = field_of(tm);
  std::unique_ptr<SMCG::Geodesic_distance_field<Surface_mesh> > field(new SMCG::Geodesic_distance_field<Surface_mesh>(tm));
  const std::vector<Surface_mesh::Vertex_index> all(vertices(tm).begin(), vertices(tm).end());
  field->compute(all.front(), f);
  std::size_t next = 1;
  for(auto _ : state) SMCG_BENCH_TRY(field->compute(all[(next++ * 7919) % all.size()], f));
  set_counters(state, tm);
}

void BM_Integral_geodesic_16(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  Field f = field_of(tm);
  SMCG::Integral_geodesic_distance_options options;
  options.number_of_base_vertices = 16;
  for(auto _ : state) SMCG_BENCH_TRY(SMCG::integral_geodesic_distance_function(tm, f, options));
  set_counters(state, tm);
}

void BM_Curvature_geodesic(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  Field f = field_of(tm);
  for(auto _ : state) SMCG_BENCH_TRY(SMCG::curvature_extrema_geodesic_function(tm, f));
  set_counters(state, tm);
}

void BM_Harmonic(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  Field f = field_of(tm);
  for(auto _ : state) SMCG_BENCH_TRY(SMCG::harmonic_function(tm, f)); // includes the two Dijkstra sweeps
  set_counters(state, tm);
}

// The Fiedler vector with the default block Krylov solver, or with Spectra's Lanczos.
template <SMCG::Laplacian_eigen_method method>
void BM_Eigen_2(benchmark::State& state)
{
  const Surface_mesh& tm = mesh_of_size(state.range(0));
  Field f = field_of(tm);
  SMCG::Laplacian_eigenfunction_options options;
  options.solver.method = method;
  double lambda = 0;
  for(auto _ : state) SMCG_BENCH_TRY(lambda = SMCG::laplacian_eigenfunction(tm, f, options));
  set_counters(state, tm);
  state.counters["lambda2"] = lambda;
}

void sizes(benchmark::internal::Benchmark* b)
{
  b->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

BENCHMARK(BM_Cholesky_floor)->Apply(sizes);
BENCHMARK(BM_Cholesky_factorize_only)->Apply(sizes);
BENCHMARK(BM_Laplacian_assembly)->Apply(sizes);
BENCHMARK(BM_Height)->Apply(sizes);
BENCHMARK(BM_Height_given_direction)->Apply(sizes);
BENCHMARK_TEMPLATE(BM_Geodesic, SMCG::Geodesic_distance_method::heat_method)->Name("BM_Geodesic_heat_method")->Apply(sizes);
BENCHMARK_TEMPLATE(BM_Geodesic, SMCG::Geodesic_distance_method::heat_method, false)->Name("BM_Geodesic_heat_method_one_thread")->Apply(sizes);
BENCHMARK_TEMPLATE(BM_Geodesic, SMCG::Geodesic_distance_method::cgal_intrinsic_delaunay)->Name("BM_Geodesic_cgal_intrinsic_Delaunay")->Apply(sizes);
BENCHMARK_TEMPLATE(BM_Geodesic, SMCG::Geodesic_distance_method::cgal_direct)->Name("BM_Geodesic_cgal_direct")->Apply(sizes);
BENCHMARK(BM_Geodesic_one_more_source)->Apply(sizes);
BENCHMARK(BM_Integral_geodesic_16)->Apply(sizes);
BENCHMARK(BM_Curvature_geodesic)->Apply(sizes);
BENCHMARK(BM_Harmonic)->Apply(sizes);
BENCHMARK_TEMPLATE(BM_Eigen_2, SMCG::Laplacian_eigen_method::block_krylov)->Name("BM_Eigen_2")->Apply(sizes);
BENCHMARK_TEMPLATE(BM_Eigen_2, SMCG::Laplacian_eigen_method::lanczos)->Name("BM_Eigen_2_lanczos")->Apply(sizes);

// As the cut_graph program does (with SMCG_TUNE_PROCESS): transparent huge pages, and freed memory
// stays in the process, so a repeated factorization does not pay first-touch page faults again;
// SMCG_DEFAULT_MALLOC=1 keeps glibc's defaults.
int main(int argc, char** argv)
{
  Surface_mesh_cut_graph_tools::tune_process(argv);
  benchmark::Initialize(&argc, argv);
  if(benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
