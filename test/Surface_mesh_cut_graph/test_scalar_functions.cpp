// Tests of scalar_functions.h: analytic values on spheres and cylinders, invariants of the harmonic
// field and the Laplacian spectrum, determinism on real meshes, and error cases.

#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Cotangent_laplacian.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <type_traits>
#include <sstream>
#include <vector>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using Surface_mesh_cut_graph_test::Kernel;
using Surface_mesh_cut_graph_test::Point_3;
typedef Surface_mesh_cut_graph_test::Surface_mesh Surface_mesh;
typedef Surface_mesh_cut_graph_test::Polyhedron Polyhedron;

namespace {

/// Unit sphere: icosahedron, Loop-subdivided `levels` times, vertices projected on the sphere.
/// 10 * 4^levels + 2 vertices.
Surface_mesh make_unit_sphere(int levels)
{
  Surface_mesh mesh;
  CGAL::make_icosahedron(mesh, Point_3(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(levels));
  for(auto v : mesh.vertices())
  {
    const Point_3 p = mesh.point(v);
    const double r = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
    mesh.point(v) = Point_3(p.x() / r, p.y() / r, p.z() / r);
  }
  return mesh;
}

/// Open cylinder of radius 1 along z from 0 to `length`: `sectors` vertices per ring, `rings` rings.
Surface_mesh make_open_cylinder(double length, int sectors, int rings)
{
  Surface_mesh mesh;
  std::vector<Surface_mesh::Vertex_index> v(std::size_t(sectors * rings));
  for(int r = 0; r < rings; ++r)
    for(int s = 0; s < sectors; ++s)
    {
      // stagger alternate rings by half a sector: near-equilateral triangles, positive cotangents
      const double angle = 2 * CGAL_PI * (s + 0.5 * (r % 2)) / sectors;
      v[std::size_t(r * sectors + s)] =
        mesh.add_vertex(Point_3(std::cos(angle), std::sin(angle), length * r / (rings - 1)));
    }
  for(int r = 0; r + 1 < rings; ++r)
    for(int s = 0; s < sectors; ++s)
    {
      const int s1 = (s + 1) % sectors;
      const auto a = v[std::size_t(r * sectors + s)], b = v[std::size_t(r * sectors + s1)];
      const auto c = v[std::size_t((r + 1) * sectors + s)], d = v[std::size_t((r + 1) * sectors + s1)];
      if(r % 2 == 0) { mesh.add_face(a, b, c); mesh.add_face(b, d, c); }
      else { mesh.add_face(a, b, d); mesh.add_face(a, d, c); }
    }
  return mesh;
}

template <class TriangleMesh>
struct Vertex_field
{
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<double> >::type Map;
  Vertex_field(TriangleMesh& tm) : tm(tm), map(get(CGAL::dynamic_vertex_property_t<double>(), tm)) {}
  /// values in vertex-index order
  std::vector<double> values() const
  {
    const auto vim = CGAL::get_initialized_vertex_index_map(tm);
    std::vector<double> result(num_vertices(tm));
    for(auto v : vertices(tm)) result[std::size_t(get(vim, v))] = get(map, v);
    return result;
  }
  TriangleMesh& tm;
  Map map;
};

template <class TriangleMesh>
std::vector<std::array<double, 3> > positions(const TriangleMesh& tm)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<std::array<double, 3> > result(num_vertices(tm));
  for(auto v : vertices(tm))
  {
    const auto& p = get(CGAL::vertex_point, tm, v);
    result[std::size_t(get(vim, v))] = {p.x(), p.y(), p.z()};
  }
  return result;
}

template <class TriangleMesh>
std::size_t nearest_vertex(const TriangleMesh& tm, double x, double y, double z)
{
  const auto p = positions(tm);
  std::size_t best = 0;
  double best_distance = 1e300;
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    const double d = std::pow(p[i][0] - x, 2) + std::pow(p[i][1] - y, 2) + std::pow(p[i][2] - z, 2);
    if(d < best_distance) { best_distance = d; best = i; }
  }
  return best;
}

template <class TriangleMesh>
std::vector<std::pair<std::size_t, std::size_t> > edge_list(const TriangleMesh& tm)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<std::pair<std::size_t, std::size_t> > result;
  for(auto e : edges(tm))
    result.emplace_back(std::size_t(get(vim, source(halfedge(e, tm), tm))), std::size_t(get(vim, target(halfedge(e, tm), tm))));
  return result;
}

std::vector<SMCG::Geodesic_distance_method> all_geodesic_methods()
{
  return {SMCG::Geodesic_distance_method::automatic, SMCG::Geodesic_distance_method::heat_method,
          SMCG::Geodesic_distance_method::cgal_intrinsic_delaunay, SMCG::Geodesic_distance_method::cgal_direct};
}

template <class TriangleMesh>
class scalar_functions_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(scalar_functions_typed, Mesh_types);

// One sphere per mesh type, built once (Loop subdivision is not free).
template <class TriangleMesh>
TriangleMesh& sphere(int levels)
{
  static std::map<int, TriangleMesh> cache;
  auto it = cache.find(levels);
  if(it == cache.end())
    it = cache.emplace(levels, Surface_mesh_cut_graph_test::convert<TriangleMesh>(make_unit_sphere(levels))).first;
  return it->second;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Cotangent Laplacian and mass matrix

namespace {

/// A flat rectangle [0, 2] x [0, 1] triangulated from a perturbed grid (boundary edges have one angle).
Surface_mesh make_perturbed_rectangle(int nx, int ny)
{
  Surface_mesh mesh;
  std::vector<Surface_mesh::Vertex_index> v;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i)
    {
      double x = 2.0 * i / nx, y = 1.0 * j / ny;
      if(i > 0 && i < nx && j > 0 && j < ny) // deterministic interior jitter, a fifth of a cell
      {
        x += 0.2 * (2.0 / nx) * std::sin(12.9898 * i + 78.233 * j);
        y += 0.2 * (1.0 / ny) * std::cos(39.3468 * i + 11.135 * j);
      }
      v.push_back(mesh.add_vertex(Point_3(x, y, 0)));
    }
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
    {
      const auto a = v[std::size_t(j * (nx + 1) + i)], b = v[std::size_t(j * (nx + 1) + i + 1)];
      const auto c = v[std::size_t((j + 1) * (nx + 1) + i)], d = v[std::size_t((j + 1) * (nx + 1) + i + 1)];
      if((i + j) % 2 == 0) { mesh.add_face(a, b, d); mesh.add_face(a, d, c); }
      else { mesh.add_face(a, b, c); mesh.add_face(b, d, c); }
    }
  return mesh;
}

} // namespace

TYPED_TEST(scalar_functions_typed, CotangentLaplacianIsSymmetricWithLinearPrecision)
{
  TypeParam tm = Surface_mesh_cut_graph_test::convert<TypeParam>(make_perturbed_rectangle(12, 7));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(tm, get(CGAL::vertex_point, tm), vim);
  const Eigen::VectorXd area = SMCG::internal::lumped_vertex_areas(tm, get(CGAL::vertex_point, tm), vim);
  EXPECT_NEAR(area.sum(), 2.0, 1e-12);
  EXPECT_LT((SMCG::internal::Sparse_matrix(L.transpose()) - L).norm(), 1e-12);
  EXPECT_LT((L * Eigen::VectorXd::Ones(L.rows())).cwiseAbs().maxCoeff(), 1e-12);
  const auto p = positions(tm);
  Eigen::VectorXd x(L.rows()), y(L.rows());
  for(std::size_t i = 0; i < p.size(); ++i) { x[Eigen::Index(i)] = p[i][0]; y[Eigen::Index(i)] = p[i][1]; }
  // Dirichlet energy of a linear function = area * |gradient|^2, with one-angle boundary edges
  EXPECT_NEAR(x.dot(L * x), 2.0, 1e-10);
  EXPECT_NEAR(y.dot(L * y), 2.0, 1e-10);
  EXPECT_NEAR(x.dot(L * y), 0.0, 1e-10);
  // linear precision: L x = 0 at interior vertices of a flat mesh
  const Eigen::VectorXd Lx = L * x;
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    const bool boundary = p[i][0] < 1e-12 || p[i][0] > 2 - 1e-12 || p[i][1] < 1e-12 || p[i][1] > 1 - 1e-12;
    if(!boundary) ASSERT_NEAR(Lx[Eigen::Index(i)], 0, 1e-12) << "vertex " << i;
  }
}

// The face-by-face assembly puts each half cotangent into the entries of its edge: against weights
// computed edge by edge from the two opposite angles (by atan2, another formula), on a mesh with
// boundary; one entry per edge direction and per vertex, and nothing else.
TYPED_TEST(scalar_functions_typed, CotangentLaplacianMatchesEdgeByEdgeCotangents)
{
  TypeParam tm = Surface_mesh_cut_graph_test::convert<TypeParam>(make_perturbed_rectangle(9, 6));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  const SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(tm, vpm, vim);
  EXPECT_EQ(L.nonZeros(), Eigen::Index(num_vertices(tm) + 2 * num_edges(tm)));
  auto point = [&](auto v) { return SMCG::internal::to_vector3d(get(vpm, v)); };
  auto cotangent_opposite = [&](auto h) { // of the angle at the third vertex of h's face
    if(is_border(h, tm)) return 0.;
    const auto k = target(next(h, tm), tm);
    const auto u = SMCG::internal::sub3(point(source(h, tm)), point(k));
    const auto w = SMCG::internal::sub3(point(target(h, tm)), point(k));
    return 1. / std::tan(std::atan2(SMCG::internal::norm3(SMCG::internal::cross3(u, w)), SMCG::internal::dot3(u, w)));
  };
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(L.rows());
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    const Eigen::Index i = Eigen::Index(get(vim, source(h, tm))), j = Eigen::Index(get(vim, target(h, tm)));
    const double weight = 0.5 * (cotangent_opposite(h) + cotangent_opposite(opposite(h, tm)));
    ASSERT_NEAR(L.coeff(i, j), -weight, 1e-12) << "edge " << i << " " << j;
    ASSERT_NEAR(L.coeff(j, i), -weight, 1e-12) << "edge " << j << " " << i;
    diagonal[i] += weight;
    diagonal[j] += weight;
  }
  for(Eigen::Index i = 0; i < L.rows(); ++i) ASSERT_NEAR(L.coeff(i, i), diagonal[i], 1e-12) << "vertex " << i;
}

TEST(scalar_functions, DegenerateTrianglesAreCountedNotHidden)
{
  Surface_mesh tm = make_perturbed_rectangle(4, 4);
  // move an interior vertex onto the midpoint of the opposite edge of one of its faces
  bool moved = false;
  for(auto f : tm.faces())
  {
    const auto h = tm.halfedge(f);
    const auto z = tm.target(tm.next(h));
    if(tm.is_border(z)) continue;
    tm.point(z) = CGAL::midpoint(tm.point(tm.source(h)), tm.point(tm.target(h)));
    moved = true;
    break;
  }
  ASSERT_TRUE(moved);
  SMCG::internal::Cotangent_laplacian_statistics statistics;
  const auto L = SMCG::internal::cotangent_stiffness_matrix(tm, tm.points(), CGAL::get_initialized_vertex_index_map(tm), &statistics);
  EXPECT_GE(statistics.number_of_degenerate_faces, 1u);
  for(int c = 0; c < L.outerSize(); ++c)
    for(SMCG::internal::Sparse_matrix::InnerIterator it(L, c); it; ++it) ASSERT_TRUE(std::isfinite(it.value()));
  EXPECT_LT((L * Eigen::VectorXd::Ones(L.rows())).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(scalar_functions, VertexPointMapNamedParameter)
{
  Surface_mesh tm = make_unit_sphere(2);
  auto scaled = tm.add_property_map<Surface_mesh::Vertex_index, Point_3>("v:scaled").first;
  for(auto v : tm.vertices()) scaled[v] = Point_3(2 * tm.point(v).x(), 2 * tm.point(v).y(), 2 * tm.point(v).z());
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  SMCG::Height_function_options options;
  options.direction = std::array<double, 3>{0, 0, 1};
  SMCG::height_function(tm, f, options, CGAL::parameters::vertex_point_map(scaled));
  for(auto v : tm.vertices()) ASSERT_EQ(get(f, v), 2 * tm.point(v).z());
  // eigenvalues scale as 1 / length^2
  const double lambda = SMCG::laplacian_eigenfunction(tm, f, SMCG::Laplacian_eigenfunction_options(), CGAL::parameters::vertex_point_map(scaled));
  EXPECT_NEAR(lambda, SMCG::laplacian_eigenfunction(tm, f) / 4, 1e-8);
  const std::vector<Surface_mesh::Vertex_index> source(1, *tm.vertices().begin());
  SMCG::geodesic_distance_function(tm, source, f, SMCG::Geodesic_distance_options(), CGAL::parameters::vertex_point_map(scaled));
  double largest = 0;
  for(auto v : tm.vertices()) largest = std::max(largest, get(f, v));
  EXPECT_NEAR(largest, 2 * CGAL_PI, 0.1 * CGAL_PI);
}

// ---------------------------------------------------------------------------------------------
// Height

TYPED_TEST(scalar_functions_typed, HeightIsExactAlongGivenDirection)
{
  TypeParam& tm = sphere<TypeParam>(3);
  Vertex_field<TypeParam> f(tm);
  SMCG::Height_function_options options;
  options.direction = std::array<double, 3>{0, 0, 2}; // normalised by the function
  const std::array<double, 3> d = SMCG::height_function(tm, f.map, options);
  EXPECT_DOUBLE_EQ(d[2], 1.0);
  const auto p = positions(tm);
  const auto values = f.values();
  for(std::size_t i = 0; i < p.size(); ++i) ASSERT_EQ(values[i], p[i][2]) << "vertex " << i;

  options.direction = std::array<double, 3>{1, -2, 2};
  SMCG::height_function(tm, f.map, options);
  const auto values2 = f.values();
  for(std::size_t i = 0; i < p.size(); ++i)
    ASSERT_NEAR(values2[i], (p[i][0] - 2 * p[i][1] + 2 * p[i][2]) / 3, 1e-15) << "vertex " << i;
}

TYPED_TEST(scalar_functions_typed, HeightDefaultsToPrincipalAxis)
{
  TypeParam tm = Surface_mesh_cut_graph_test::convert<TypeParam>(make_open_cylinder(10, 16, 40));
  Vertex_field<TypeParam> f(tm);
  const std::array<double, 3> d = SMCG::height_function(tm, f.map);
  EXPECT_NEAR(d[0], 0, 1e-9);
  EXPECT_NEAR(d[1], 0, 1e-9);
  EXPECT_NEAR(d[2], 1, 1e-12); // sign convention: largest component positive
  const auto p = positions(tm);
  const auto values = f.values();
  for(std::size_t i = 0; i < p.size(); ++i)
    ASSERT_NEAR(values[i], p[i][0] * d[0] + p[i][1] * d[1] + p[i][2] * d[2], 1e-14);
}

// ---------------------------------------------------------------------------------------------
// Geodesic distance

TYPED_TEST(scalar_functions_typed, GeodesicDistanceOnUnitSphereMatchesGreatCircle)
{
  TypeParam& tm = sphere<TypeParam>(5); // 10242 vertices
  const std::size_t north = nearest_vertex(tm, 0, 0, 1);
  const auto p = positions(tm);
  ASSERT_NEAR(p[north][2], 1, 1e-12);
  Vertex_field<TypeParam> f(tm);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<typename boost::graph_traits<TypeParam>::vertex_descriptor> sources;
  for(auto v : vertices(tm)) if(std::size_t(get(vim, v)) == north) sources.push_back(v);
  for(SMCG::Geodesic_distance_method method : all_geodesic_methods())
  {
    SMCG::Geodesic_distance_options options;
    options.method = method;
    SMCG::geodesic_distance_function(tm, sources, f.map, options);
    const auto d = f.values();
    double max_relative = 0, max_absolute = 0;
    for(std::size_t i = 0; i < p.size(); ++i)
    {
      const double exact = std::acos(std::max(-1.0, std::min(1.0, p[i][2])));
      max_absolute = std::max(max_absolute, std::abs(d[i] - exact));
      if(exact > 0.2) max_relative = std::max(max_relative, std::abs(d[i] - exact) / exact);
    }
    EXPECT_LT(max_relative, 0.03) << SMCG::to_string(method);
    EXPECT_LT(max_absolute, 0.03 * CGAL_PI) << SMCG::to_string(method);
  }
}

TYPED_TEST(scalar_functions_typed, PackageHeatMethodAgreesWithCgalDirectMode)
{
  // the same discretisation (cotangent Laplacian, t = h^2 on these sizes), so a few percent at most;
  // elephant.off has 0.2% negative cotangent weights, the generated plate 15-18%
  Surface_mesh elephant;
  ASSERT_TRUE(Surface_mesh_cut_graph_test::read_mesh(Surface_mesh_cut_graph_test::cgal_data_path("elephant.off"), elephant));
  for(const Surface_mesh& mesh : {elephant, Surface_mesh_cut_graph_test::generate_surface(1, 2, 8)})
  {
    TypeParam tm = Surface_mesh_cut_graph_test::convert<TypeParam>(mesh);
    const auto by_index = SMCG::internal::vertices_by_index(tm, CGAL::get_initialized_vertex_index_map(tm));
    // one source: for several, CGAL takes min_s |phi - phi(s)| where the package shifts phi once
    const std::vector<typename boost::graph_traits<TypeParam>::vertex_descriptor> sources = {by_index[by_index.size() / 2]};
    std::vector<std::vector<double> > results;
    for(SMCG::Geodesic_distance_method method : {SMCG::Geodesic_distance_method::automatic, SMCG::Geodesic_distance_method::cgal_direct})
    {
      SMCG::Geodesic_distance_options options;
      options.method = method;
      SMCG::Geodesic_distance_field<TypeParam> field(tm, options);
      Vertex_field<TypeParam> f(tm);
      field.compute(sources, f.map);
      if(method == SMCG::Geodesic_distance_method::automatic)
        EXPECT_EQ(field.method(), SMCG::Geodesic_distance_method::heat_method) << "the heat stays positive here";
      results.push_back(f.values());
    }
    const double largest = *std::max_element(results[1].begin(), results[1].end());
    for(std::size_t i = 0; i < results[0].size(); ++i)
    {
      ASSERT_TRUE(std::isfinite(results[0][i]));
      ASSERT_GE(results[0][i], 0.0);
      ASSERT_NEAR(results[0][i], results[1][i], 0.01 * largest + 0.03 * results[1][i]) << "vertex " << i;
    }
    EXPECT_EQ(results[0][by_index.size() / 2], 0.0);
  }
}

TYPED_TEST(scalar_functions_typed, HeatMethodDoesNotUnderflowAlongALongStrip)
{
  // 3000 edge rings from end to end: with t = h^2 the heat would be about exp(-3000) at the far end,
  // far below the double range; the distance from the whole left end is exactly x
  const int length = 3000;
  TypeParam tm = Surface_mesh_cut_graph_test::convert<TypeParam>(Surface_mesh_cut_graph_test::generate_strip(length, 4));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto p = positions(tm);
  const auto by_index = SMCG::internal::vertices_by_index(tm, vim);
  std::vector<typename boost::graph_traits<TypeParam>::vertex_descriptor> left_end;
  for(std::size_t i = 0; i < p.size(); ++i) if(p[i][0] == 0) left_end.push_back(by_index[i]);
  ASSERT_EQ(left_end.size(), 5u);

  const SMCG::internal::Heat_method heat(tm, get(CGAL::vertex_point, tm), vim);
  const double h = heat.mean_edge_length();
  EXPECT_GT(heat.diameter_estimate(), 3000.);
  EXPECT_GT(heat.time_step(), 10 * h * h) << "the underflow guard should lengthen the time step";

  SMCG::Geodesic_distance_field<TypeParam> field(tm);
  Vertex_field<TypeParam> f(tm);
  field.compute(left_end, f.map);
  EXPECT_EQ(field.method(), SMCG::Geodesic_distance_method::heat_method);
  const auto d = f.values();
  std::vector<double> column_mean(std::size_t(length + 1), 0.);
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    ASSERT_TRUE(std::isfinite(d[i])) << "vertex " << i;
    if(p[i][0] >= 10) ASSERT_NEAR(d[i], p[i][0], 0.03 * p[i][0]) << "vertex " << i << " at x = " << p[i][0];
    column_mean[std::size_t(p[i][0])] += d[i] / 5;
  }
  for(int x = 0; x + 10 <= length; x += 10)
    ASSERT_LT(column_mean[std::size_t(x)], column_mean[std::size_t(x + 10)]) << "not increasing at x = " << x;

  // CGAL 5.5 (t = h^2) underflows here and reports it
  SMCG::Geodesic_distance_options cgal;
  cgal.method = SMCG::Geodesic_distance_method::cgal_direct;
  SMCG::Geodesic_distance_field<TypeParam> cgal_field(tm, cgal);
  EXPECT_THROW(cgal_field.compute(left_end, f.map), std::runtime_error);
}

TEST(scalar_functions, HeatMethodGivesNoNanWhereTheGradientVanishes)
{
  // a sphere, a separate triangle (no source: its heat is exactly 0), an isolated vertex, and a
  // degenerate face; then every vertex a source (zero gradient everywhere)
  Surface_mesh tm = make_unit_sphere(2);
  const auto a = tm.add_vertex(Point_3(3, 0, 0)), b = tm.add_vertex(Point_3(4, 0, 0)), c = tm.add_vertex(Point_3(3, 1, 0));
  tm.add_face(a, b, c);
  const auto d = tm.add_vertex(Point_3(5, 0, 0)), e = tm.add_vertex(Point_3(6, 0, 0)), m = tm.add_vertex(Point_3(5.5, 0, 0));
  tm.add_face(d, e, m); // collinear: degenerate
  tm.add_vertex(Point_3(9, 9, 9)); // no face
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  for(SMCG::Geodesic_distance_method method : {SMCG::Geodesic_distance_method::automatic, SMCG::Geodesic_distance_method::heat_method})
  {
    SMCG::Geodesic_distance_options options;
    options.method = method;
    SMCG::Geodesic_distance_field<Surface_mesh> field(tm, options);
    field.compute(*tm.vertices().begin(), f);
    for(auto v : tm.vertices()) ASSERT_TRUE(std::isfinite(get(f, v))) << "vertex " << v;
    EXPECT_EQ(get(f, *tm.vertices().begin()), 0.0);
    double largest = 0;
    for(auto v : tm.vertices()) if(v.idx() < 162) largest = std::max(largest, get(f, v));
    EXPECT_NEAR(largest, CGAL_PI, 0.05 * CGAL_PI);
    const std::vector<Surface_mesh::Vertex_index> everything(tm.vertices().begin(), tm.vertices().end());
    field.compute(everything, f);
    for(auto v : tm.vertices()) ASSERT_EQ(get(f, v), 0.0) << "vertex " << v;
  }
}

TEST(scalar_functions, AutomaticMethodFallsBackWhereTheHeatIsNotPositive)
{
  // mech-holes-shark.off has obtuse triangles along its boundaries: from boundary vertex 0 the heat
  // of the package's method goes negative, and CGAL's intrinsic Delaunay mode takes over
  Surface_mesh tm;
  ASSERT_TRUE(Surface_mesh_cut_graph_test::read_mesh(Surface_mesh_cut_graph_test::cgal_data_path("mech-holes-shark.off"), tm));
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto g = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  SMCG::Geodesic_distance_field<Surface_mesh> automatic(tm);
  automatic.compute(*tm.vertices().begin(), f);
  EXPECT_EQ(automatic.method(), SMCG::Geodesic_distance_method::cgal_intrinsic_delaunay);
  SMCG::Geodesic_distance_options idt;
  idt.method = SMCG::Geodesic_distance_method::cgal_intrinsic_delaunay;
  SMCG::geodesic_distance_function(tm, std::vector<Surface_mesh::Vertex_index>(1, *tm.vertices().begin()), g, idt);
  for(auto v : tm.vertices()) ASSERT_EQ(get(f, v), get(g, v)) << "vertex " << v;
  SMCG::Geodesic_distance_options own;
  own.method = SMCG::Geodesic_distance_method::heat_method;
  SMCG::Geodesic_distance_field<Surface_mesh> forced(tm, own);
  forced.compute(*tm.vertices().begin(), f);
  EXPECT_EQ(forced.method(), SMCG::Geodesic_distance_method::heat_method);
}

TYPED_TEST(scalar_functions_typed, GeodesicFieldSharesFactorizationAcrossSources)
{
  TypeParam& tm = sphere<TypeParam>(4);
  const auto p = positions(tm);
  SMCG::Geodesic_distance_field<TypeParam> field(tm);
  Vertex_field<TypeParam> f(tm);
  const auto by_index = SMCG::internal::vertices_by_index(tm, CGAL::get_initialized_vertex_index_map(tm));
  const std::size_t north = nearest_vertex(tm, 0, 0, 1), south = nearest_vertex(tm, 0, 0, -1);
  field.compute(by_index[north], f.map);
  const auto from_north = f.values();
  field.compute(std::vector<typename boost::graph_traits<TypeParam>::vertex_descriptor>{by_index[north], by_index[south]}, f.map);
  const auto from_both = f.values();
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    const double exact = std::min(std::acos(std::max(-1.0, std::min(1.0, p[i][2]))),
                                  std::acos(std::max(-1.0, std::min(1.0, -p[i][2]))));
    ASSERT_NEAR(from_both[i], exact, 0.05) << "vertex " << i;
  }
  EXPECT_NEAR(from_north[south], CGAL_PI, 0.05 * CGAL_PI);
}

// compute_each solves blocks of single-source fields at once (several right-hand sides per
// back-solve); each field must be the one compute() gives for its source alone, to round-off.
TYPED_TEST(scalar_functions_typed, ComputeEachMatchesOneSourceAtATime)
{
  TypeParam& tm = sphere<TypeParam>(3);
  typedef typename boost::graph_traits<TypeParam>::vertex_descriptor vertex_descriptor;
  const auto by_index = SMCG::internal::vertices_by_index(tm, CGAL::get_initialized_vertex_index_map(tm));
  std::vector<vertex_descriptor> sources;
  for(std::size_t i = 0; i < 19; ++i) sources.push_back(by_index[(i * 37) % by_index.size()]); // more than one block
  ASSERT_LT(SMCG::Geodesic_distance_field<TypeParam>::fields_per_block(by_index.size()), sources.size());
  SMCG::Geodesic_distance_field<TypeParam> field(tm);
  std::vector<std::size_t> visited;
  field.compute_each(sources, [&](std::size_t k, const auto& dmap) {
    visited.push_back(k);
    Vertex_field<TypeParam> alone(tm);
    field.compute(sources[k], alone.map);
    const auto expected = alone.values();
    EXPECT_EQ(get(dmap, sources[k]), 0.0);
    for(std::size_t i = 0; i < by_index.size(); ++i)
      ASSERT_NEAR(get(dmap, by_index[i]), expected[i], 1e-10 * (1 + expected[i])) << "source " << k << ", vertex " << i;
  });
  std::vector<std::size_t> order(sources.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  EXPECT_EQ(visited, order);
}

// Where the package's heat is not positive, compute_each falls back to CGAL's intrinsic Delaunay
// mode for that source, as compute() does.
TEST(scalar_functions, ComputeEachFallsBackAsComputeDoes)
{
  Surface_mesh tm;
  ASSERT_TRUE(Surface_mesh_cut_graph_test::read_mesh(Surface_mesh_cut_graph_test::cgal_data_path("mech-holes-shark.off"), tm));
  const std::vector<Surface_mesh::Vertex_index> sources = {*tm.vertices().begin(), Surface_mesh::Vertex_index(100)};
  SMCG::Geodesic_distance_field<Surface_mesh> field(tm);
  std::vector<SMCG::Geodesic_distance_method> methods;
  field.compute_each(sources, [&](std::size_t k, const auto& dmap) {
    methods.push_back(field.method());
    auto alone = get(CGAL::dynamic_vertex_property_t<double>(), tm);
    field.compute(sources[k], alone);
    for(auto v : tm.vertices()) ASSERT_NEAR(get(dmap, v), get(alone, v), 1e-10 * (1 + get(alone, v))) << "source " << k;
  });
  ASSERT_EQ(methods.size(), 2u);
  EXPECT_EQ(methods[0], SMCG::Geodesic_distance_method::cgal_intrinsic_delaunay); // see the test above
}

// Farthest-point sampling: distinct samples, each the farthest vertex (edge-graph distance) from
// the ones before it, checked against full Dijkstra runs.
TYPED_TEST(scalar_functions_typed, FarthestPointSamplingPicksTheFarthestVertexEachTime)
{
  TypeParam& tm = sphere<TypeParam>(3);
  const auto vpm = get(CGAL::vertex_point, tm);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const std::vector<std::size_t> samples = SMCG::internal::farthest_point_sampling(tm, vpm, vim, 10);
  ASSERT_EQ(samples.size(), 10u);
  EXPECT_EQ(std::set<std::size_t>(samples.begin(), samples.end()).size(), 10u);
  EXPECT_EQ(samples[0], SMCG::internal::index_of_maximum(SMCG::internal::edge_graph_distances(tm, vpm, vim, {0})));
  for(std::size_t k = 1; k < samples.size(); ++k)
  {
    const std::vector<double> d =
      SMCG::internal::edge_graph_distances(tm, vpm, vim, std::vector<std::size_t>(samples.begin(), samples.begin() + long(k)));
    EXPECT_EQ(d[samples[k]], *std::max_element(d.begin(), d.end())) << "sample " << k;
  }
  // fewer vertices than asked: every vertex once
  const std::vector<std::size_t> all = SMCG::internal::farthest_point_sampling(tm, vpm, vim, 100000);
  EXPECT_EQ(std::set<std::size_t>(all.begin(), all.end()).size(), std::size_t(num_vertices(tm)));
}

// The two threads of the package's method (analysis beside the operators, the two simplicial
// factorizations at once) change when things run, not what is computed: the same bits either way.
TYPED_TEST(scalar_functions_typed, HeatMethodOnTwoThreadsGivesTheSameBits)
{
  TypeParam& tm = sphere<TypeParam>(4);
  const auto by_index = SMCG::internal::vertices_by_index(tm, CGAL::get_initialized_vertex_index_map(tm));
  std::vector<std::vector<double> > results;
  for(bool parallel : {false, true})
  {
    SMCG::Geodesic_distance_options options;
    options.method = SMCG::Geodesic_distance_method::heat_method;
    options.parallel = parallel;
    SMCG::Geodesic_distance_field<TypeParam> field(tm, options);
    Vertex_field<TypeParam> f(tm);
    field.compute(by_index[nearest_vertex(tm, 0, 0, 1)], f.map);
    results.push_back(f.values());
  }
  ASSERT_EQ(results[0].size(), results[1].size());
  for(std::size_t i = 0; i < results[0].size(); ++i) ASSERT_EQ(results[0][i], results[1][i]) << "vertex " << i;
}

// Above the supernodal threshold the second factorization waits for the first field and runs beside
// its steps I and II, which solve through the heat factor without the BLAS (Heat_method::
// factorize): the fields agree with the one-thread order to round-off, for the first source, for a
// later one and for a block of sources (which keeps the supernodal solves of the Poisson factor).
TEST(scalar_functions, HeatMethodFactorsTheSecondMatrixBesideTheFirstFieldAboveTheSupernodalThreshold)
{
  const Surface_mesh tm = Surface_mesh_cut_graph_test::generate_surface(
      1, 0, Surface_mesh_cut_graph_test::resolution_for_vertices(1, 60000.));
  ASSERT_GE(Eigen::Index(num_vertices(tm)), SMCG::internal::cholmod_supernodal_threshold);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const std::vector<std::size_t> first{0}, later{std::size_t(num_vertices(tm) / 2)};
  std::vector<Eigen::MatrixXd> results;
  for(bool parallel : {false, true})
  {
    SMCG::internal::Heat_method heat(tm, get(CGAL::vertex_point, tm), vim, parallel);
    heat.factorize();
    Eigen::MatrixXd columns(Eigen::Index(num_vertices(tm)), 4);
    columns.col(0) = heat.distances(first);
    columns.col(1) = heat.distances(later);
    std::vector<std::size_t> negative;
    columns.rightCols(2) = heat.distances({first, later}, negative);
    EXPECT_EQ(negative, std::vector<std::size_t>(2, 0));
    results.push_back(columns);
  }
  const double largest = results[0].cwiseAbs().maxCoeff();
  ASSERT_GT(largest, 1.);
  EXPECT_LT((results[0] - results[1]).cwiseAbs().maxCoeff(), 1e-9 * largest);
  EXPECT_LT((results[1].col(0) - results[1].col(2)).cwiseAbs().maxCoeff(), 1e-9 * largest);
  EXPECT_LT((results[1].col(1) - results[1].col(3)).cwiseAbs().maxCoeff(), 1e-9 * largest);
  // the field is a distance: 0 at the source, growing away from it
  EXPECT_EQ(results[1](0, 0), 0.);
  EXPECT_GT(results[1].col(0).maxCoeff(), 0.5 * largest);
}

// A single field factors the two matrices one after the other into one factor's storage: the same
// distances as the precomputation kept for several fields (to round-off: other solves), the same
// bits on one thread and two, and the object is spent afterwards. Below and above the supernodal
// threshold.
TEST(scalar_functions, HeatMethodSingleFieldAgreesWithTheKeptFactors)
{
  for(double target : {600., 30000.})
  {
    const Surface_mesh tm = Surface_mesh_cut_graph_test::generate_surface(
        1, 0, Surface_mesh_cut_graph_test::resolution_for_vertices(1, target));
    const auto vim = CGAL::get_initialized_vertex_index_map(tm);
    const std::vector<std::size_t> sources{3, std::size_t(num_vertices(tm) / 3)};
    SMCG::internal::Heat_method kept(tm, get(CGAL::vertex_point, tm), vim);
    kept.factorize();
    const Eigen::VectorXd reference = kept.distances(sources);
    std::vector<Eigen::VectorXd> single;
    for(bool parallel : {false, true})
    {
      SMCG::internal::Heat_method heat(tm, get(CGAL::vertex_point, tm), vim, parallel);
      std::size_t negative = 1;
      single.push_back(heat.single_field(sources, &negative));
      EXPECT_EQ(negative, 0u);
      EXPECT_THROW(heat.single_field(sources), SMCG::internal::Linear_solver_error);
      EXPECT_THROW(heat.factorize(), SMCG::internal::Linear_solver_error);
      EXPECT_THROW(heat.distances(sources), SMCG::internal::Linear_solver_error);
    }
    ASSERT_EQ(single[0].size(), reference.size());
    for(Eigen::Index i = 0; i < reference.size(); ++i) ASSERT_EQ(single[0][i], single[1][i]) << "vertex " << i;
    const double largest = reference.maxCoeff();
    ASSERT_GT(largest, 0.5);
    EXPECT_LT((single[0] - reference).cwiseAbs().maxCoeff(), 1e-9 * largest) << target << " vertices";
    EXPECT_EQ(single[0][3], 0.);
  }
  // the public function takes that route; a field made for one computes once
  Surface_mesh tm = Surface_mesh_cut_graph_test::generate_surface(1, 0, 6);
  SMCG::Geodesic_distance_options options;
  options.method = SMCG::Geodesic_distance_method::heat_method;
  SMCG::Geodesic_distance_field<Surface_mesh> field(tm, get(CGAL::vertex_point, tm), options,
                                                    SMCG::internal::Single_field_tag());
  Vertex_field<Surface_mesh> f(tm);
  field.compute(*vertices(tm).begin(), f.map);
  EXPECT_THROW(field.compute(*vertices(tm).begin(), f.map), std::logic_error);
  Vertex_field<Surface_mesh> g(tm);
  SMCG::geodesic_distance_function(tm, std::vector<Surface_mesh::Vertex_index>(1, *vertices(tm).begin()), g.map, options);
  EXPECT_EQ(f.values(), g.values());
}

// The package's solve through a supernodal factor without the BLAS (what the first field's step I
// runs beside the second factorization) agrees with CHOLMOD's own solve: to round-off on arbitrary
// right-hand sides, and entry by entry to a relative 1e-12 on the heat of one source, whose far
// field is tens of orders of magnitude below its peak. A factor that is not supernodal is refused.
TEST(scalar_functions, HeatMethodSolveWithoutBlasAgreesWithCholmodEntryByEntry)
{
  const Surface_mesh tm = Surface_mesh_cut_graph_test::generate_surface(
      1, 0, Surface_mesh_cut_graph_test::resolution_for_vertices(1, 20000.));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  const SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(tm, vpm, vim);
  const Eigen::VectorXd mass = SMCG::internal::lumped_vertex_areas(tm, vpm, vim);
  const double h2 = mass.mean(); // about the squared edge length, the heat method's time step
  const SMCG::internal::Sparse_matrix A = h2 * L + SMCG::internal::diagonal_matrix(mass);
  ASSERT_GE(A.rows(), SMCG::internal::cholmod_supernodal_threshold);
  SMCG::internal::Shared_pattern_cholesky solver;
  solver.analyze_pattern(A);
  solver.factorize(A);
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
  ASSERT_TRUE(solver.is_supernodal());
  std::srand(7);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 3);
  const Eigen::MatrixXd reference = solver.solve(B), ours = solver.solve_without_blas(B);
  EXPECT_LT((reference - ours).norm(), 1e-12 * reference.norm());
  EXPECT_LT((A * ours - B).norm(), 1e-12 * B.norm());

  Eigen::MatrixXd delta = Eigen::MatrixXd::Zero(A.rows(), 1);
  delta(0, 0) = mass[0];
  const Eigen::VectorXd heat = solver.solve(delta).col(0), our_heat = solver.solve_without_blas(delta).col(0);
  ASSERT_GT(heat.maxCoeff(), 1e25 * heat.minCoeff()); // a far field to check
  ASSERT_GT(heat.minCoeff(), 0.);
  for(Eigen::Index i = 0; i < heat.size(); ++i)
    ASSERT_LE(std::abs(our_heat[i] - heat[i]), 1e-12 * heat[i]) << "vertex " << i;
#else
  EXPECT_FALSE(solver.is_supernodal());
#endif

  // below the supernodal threshold the factor is simplicial: refused
  const Surface_mesh small = Surface_mesh_cut_graph_test::generate_surface(1, 0, 4);
  const auto small_vim = CGAL::get_initialized_vertex_index_map(small);
  const SMCG::internal::Sparse_matrix small_L =
      SMCG::internal::cotangent_stiffness_matrix(small, get(CGAL::vertex_point, small), small_vim);
  ASSERT_LT(small_L.rows(), SMCG::internal::cholmod_supernodal_threshold);
  const SMCG::internal::Sparse_matrix small_A =
      small_L + SMCG::internal::diagonal_matrix(Eigen::VectorXd::Ones(small_L.rows()));
  SMCG::internal::Shared_pattern_cholesky small_solver;
  small_solver.analyze_pattern(small_A);
  small_solver.factorize(small_A);
  EXPECT_THROW(small_solver.solve_without_blas(Eigen::MatrixXd::Ones(small_A.rows(), 1)),
               SMCG::internal::Linear_solver_error);
}

// CHOLMOD's OpenMP regions are kept on the calling thread inside the scope, and the setting of the
// thread is restored after it (nested scopes included).
TEST(scalar_functions, SerialOpenmpScopeRestoresTheThreadSetting)
{
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_OPENMP_RUNTIME
  if(std::getenv("SMCG_CHOLMOD_OPENMP")) GTEST_SKIP() << "SMCG_CHOLMOD_OPENMP is set";
  const int before = omp_get_max_active_levels();
  {
    SMCG::internal::Serial_openmp_scope outer;
    EXPECT_EQ(omp_get_max_active_levels(), 0);
    {
      SMCG::internal::Serial_openmp_scope inner;
      EXPECT_EQ(omp_get_max_active_levels(), 0);
    }
    EXPECT_EQ(omp_get_max_active_levels(), 0);
  }
  EXPECT_EQ(omp_get_max_active_levels(), before);
#else
  GTEST_SKIP() << "built without an OpenMP runtime";
#endif
}

TYPED_TEST(scalar_functions_typed, IntegralGeodesicIsNormalisedAndSymmetricOnSphere)
{
  TypeParam& tm = sphere<TypeParam>(4);
  Vertex_field<TypeParam> f(tm);
  SMCG::Integral_geodesic_distance_options options;
  options.number_of_base_vertices = 6;
  const std::vector<std::size_t> bases = SMCG::integral_geodesic_distance_function(tm, f.map, options);
  ASSERT_EQ(bases.size(), 6u);
  std::set<std::size_t> distinct(bases.begin(), bases.end());
  EXPECT_EQ(distinct.size(), 6u);
  const auto values = f.values();
  EXPECT_EQ(*std::min_element(values.begin(), values.end()), 0.0);
  EXPECT_EQ(*std::max_element(values.begin(), values.end()), 1.0);
  // farthest-point sampling on a sphere: the second base is antipodal to the first
  const auto p = positions(tm);
  EXPECT_LT(p[bases[0]][0] * p[bases[1]][0] + p[bases[0]][1] * p[bases[1]][1] + p[bases[0]][2] * p[bases[1]][2], -0.99);
}

// ---------------------------------------------------------------------------------------------
// Curvature

TYPED_TEST(scalar_functions_typed, DiscreteCurvaturesOfUnitSphere)
{
  TypeParam& tm = sphere<TypeParam>(4);
  const SMCG::Discrete_curvatures c = SMCG::discrete_curvatures(tm);
  double total_gaussian_area = 0;
  const auto areas = SMCG::internal::lumped_vertex_areas(tm, get(CGAL::vertex_point, tm), CGAL::get_initialized_vertex_index_map(tm));
  // Barycentric lumping is off by up to ~15% at the 12 valence-5 vertices; the area-weighted means
  // are accurate.
  double total_mean_area = 0;
  for(std::size_t i = 0; i < c.gaussian.size(); ++i)
  {
    EXPECT_NEAR(c.gaussian[i], 1, 0.2) << "vertex " << i;
    EXPECT_NEAR(c.mean[i], 1, 0.2) << "vertex " << i;
    EXPECT_FALSE(c.is_border[i]);
    total_gaussian_area += c.gaussian[i] * areas[Eigen::Index(i)];
    total_mean_area += c.mean[i] * areas[Eigen::Index(i)];
  }
  EXPECT_NEAR(total_gaussian_area, 4 * CGAL_PI, 1e-9); // Gauss-Bonnet, chi = 2
  EXPECT_NEAR(total_mean_area / areas.sum(), 1, 0.01);
}

TYPED_TEST(scalar_functions_typed, CurvatureGeodesicStartsAtTheTipsOfAnEllipsoid)
{
  // stretch the sphere to an ellipsoid: Gaussian curvature peaks at the two ends of the long axis
  TypeParam tm = sphere<TypeParam>(4);
  for(auto v : vertices(tm))
  {
    const auto p = get(CGAL::vertex_point, tm, v);
    put(get(CGAL::vertex_point, tm), v, Point_3(p.x(), p.y(), 3 * p.z()));
  }
  Vertex_field<TypeParam> f(tm);
  SMCG::Curvature_extrema_options options;
  options.maximum_number_of_extrema = 2;
  const std::vector<std::size_t> extrema = SMCG::curvature_extrema_geodesic_function(tm, f.map, options);
  ASSERT_EQ(extrema.size(), 2u);
  const auto p = positions(tm);
  for(std::size_t e : extrema) EXPECT_NEAR(std::abs(p[e][2]), 3, 1e-9) << "extremum " << e;
  const auto values = f.values();
  for(std::size_t e : extrema) EXPECT_NEAR(values[e], 0, 0.05);
  for(double value : values) ASSERT_TRUE(std::isfinite(value));
}

// ---------------------------------------------------------------------------------------------
// Harmonic field

template <class TriangleMesh>
void expect_harmonic(TriangleMesh& tm, const std::vector<double>& f, const std::vector<std::size_t>& maxima,
                     const std::vector<std::size_t>& minima, bool check_maximum_principle)
{
  const SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(
    tm, get(CGAL::vertex_point, tm), CGAL::get_initialized_vertex_index_map(tm));
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(f.data(), Eigen::Index(f.size()));
  const Eigen::VectorXd residual = L * x;
  std::vector<bool> constrained(f.size(), false);
  for(std::size_t i : maxima) { constrained[i] = true; EXPECT_EQ(f[i], 1.0); }
  for(std::size_t i : minima) { constrained[i] = true; EXPECT_EQ(f[i], 0.0); }
  const double scale = L.diagonal().cwiseAbs().maxCoeff();
  for(std::size_t i = 0; i < f.size(); ++i)
  {
    if(constrained[i]) continue;
    ASSERT_LT(std::abs(residual[Eigen::Index(i)]), 1e-9 * scale) << "Laplacian residual at free vertex " << i;
    if(check_maximum_principle)
    {
      ASSERT_GT(f[i], 0.0) << "maximum principle at vertex " << i;
      ASSERT_LT(f[i], 1.0) << "maximum principle at vertex " << i;
    }
  }
}

TYPED_TEST(scalar_functions_typed, HarmonicFieldOnSphere)
{
  TypeParam& tm = sphere<TypeParam>(4);
  SMCG::internal::Cotangent_laplacian_statistics statistics;
  SMCG::internal::cotangent_stiffness_matrix(tm, get(CGAL::vertex_point, tm), CGAL::get_initialized_vertex_index_map(tm), &statistics);
  ASSERT_EQ(statistics.number_of_negative_weights, 0u); // so the maximum principle must hold
  ASSERT_EQ(statistics.number_of_degenerate_faces, 0u);
  Vertex_field<TypeParam> f(tm);
  SMCG::Harmonic_function_options options;
  options.maximum_vertices = {nearest_vertex(tm, 0, 0, 1)};
  options.minimum_vertices = {nearest_vertex(tm, 0, 0, -1), nearest_vertex(tm, 1, 0, 0)};
  SMCG::harmonic_function(tm, f.map, options);
  expect_harmonic(tm, f.values(), options.maximum_vertices, options.minimum_vertices, true);

  // default constraints: two far-apart vertices, here antipodal
  SMCG::harmonic_function(tm, f.map);
  const auto values = f.values();
  const std::size_t top = std::size_t(std::max_element(values.begin(), values.end()) - values.begin());
  const std::size_t bottom = std::size_t(std::min_element(values.begin(), values.end()) - values.begin());
  const auto p = positions(tm);
  EXPECT_LT(p[top][0] * p[bottom][0] + p[top][1] * p[bottom][1] + p[top][2] * p[bottom][2], -0.99);
  expect_harmonic(tm, values, {top}, {bottom}, true);
}

TYPED_TEST(scalar_functions_typed, HarmonicFieldOnCylinderIsLinearInHeight)
{
  // Dirichlet at one vertex of each end ring, Neumann elsewhere: not linear, but with whole end rings
  // constrained the exact solution is z / length.
  TypeParam tm = Surface_mesh_cut_graph_test::convert<TypeParam>(make_open_cylinder(4, 24, 21));
  const auto p = positions(tm);
  SMCG::Harmonic_function_options options;
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    if(p[i][2] > 4 - 1e-9) options.maximum_vertices.push_back(i);
    if(p[i][2] < 1e-9) options.minimum_vertices.push_back(i);
  }
  Vertex_field<TypeParam> f(tm);
  SMCG::harmonic_function(tm, f.map, options);
  const auto values = f.values();
  for(std::size_t i = 0; i < p.size(); ++i) ASSERT_NEAR(values[i], p[i][2] / 4, 1e-9) << "vertex " << i;
  expect_harmonic(tm, values, options.maximum_vertices, options.minimum_vertices, true);
}

// ---------------------------------------------------------------------------------------------
// Laplacian eigenfunctions

namespace {

const SMCG::Laplacian_eigen_method eigen_methods[] = {SMCG::Laplacian_eigen_method::block_krylov,
                                                      SMCG::Laplacian_eigen_method::lanczos};

const char* eigen_method_name(SMCG::Laplacian_eigen_method method)
{
  return method == SMCG::Laplacian_eigen_method::block_krylov ? "block Krylov" : "Lanczos";
}

SMCG::Laplacian_eigen_options eigen_options(SMCG::Laplacian_eigen_method method)
{
  SMCG::Laplacian_eigen_options options;
  options.method = method;
  return options;
}

// max over a, b of |x_a^T M x_b - delta_ab|
template <class TriangleMesh>
double m_orthonormality_error(const TriangleMesh& tm, const SMCG::Laplacian_spectrum& spectrum)
{
  const Eigen::VectorXd area = SMCG::internal::lumped_vertex_areas(tm, get(CGAL::vertex_point, tm), CGAL::get_initialized_vertex_index_map(tm));
  double error = 0;
  for(std::size_t a = 0; a < spectrum.eigenvectors.size(); ++a)
    for(std::size_t b = a; b < spectrum.eigenvectors.size(); ++b)
    {
      double product = 0;
      for(std::size_t i = 0; i < std::size_t(area.size()); ++i)
        product += spectrum.eigenvectors[a][i] * area[Eigen::Index(i)] * spectrum.eigenvectors[b][i];
      error = std::max(error, std::abs(product - (a == b ? 1.0 : 0.0)));
    }
  return error;
}

} // namespace

TYPED_TEST(scalar_functions_typed, UnitSphereSpectrumHasMultiplicitiesOneThreeAndFive)
{
  TypeParam& tm = sphere<TypeParam>(4); // 2562 vertices
  for(SMCG::Laplacian_eigen_method method : eigen_methods)
  {
    SCOPED_TRACE(eigen_method_name(method));
    const SMCG::Laplacian_spectrum spectrum = SMCG::laplacian_spectrum(tm, 9, eigen_options(method));
    ASSERT_EQ(spectrum.eigenvalues.size(), 9u);
    EXPECT_NEAR(spectrum.eigenvalues[0], 0, 1e-8);
    for(int k = 1; k < 4; ++k) EXPECT_NEAR(spectrum.eigenvalues[std::size_t(k)], 2, 0.02) << "eigenvalue " << k + 1;
    for(int k = 4; k < 9; ++k) EXPECT_NEAR(spectrum.eigenvalues[std::size_t(k)], 6, 0.06) << "eigenvalue " << k + 1;
    EXPECT_LT(m_orthonormality_error(tm, spectrum), 1e-8);
    // the first eigenvector is constant
    const auto& first = spectrum.eigenvectors[0];
    EXPECT_NEAR(*std::max_element(first.begin(), first.end()), *std::min_element(first.begin(), first.end()), 1e-8);
  }
}

TYPED_TEST(scalar_functions_typed, BlockKrylovFindsAFiveFoldEigenvalueWithBlocksOfFive)
{
  // l = 2 on the icosphere: five-fold up to round-off (an irreducible representation of the
  // icosahedral group). A block of b vectors spans b directions of an eigenspace from the first
  // step, so blocks of 5 find the five members of 6 at once, with equal Ritz values.
  TypeParam& tm = sphere<TypeParam>(4);
  SMCG::Laplacian_eigen_options options;
  options.block_size = 5;
  const SMCG::Laplacian_spectrum spectrum = SMCG::laplacian_spectrum(tm, 9, options);
  for(int k = 4; k < 9; ++k) EXPECT_NEAR(spectrum.eigenvalues[std::size_t(k)], spectrum.eigenvalues[4], 1e-9) << k + 1;
  EXPECT_NEAR(spectrum.eigenvalues[4], 6, 0.06);
  EXPECT_LT(m_orthonormality_error(tm, spectrum), 1e-8);
}

TYPED_TEST(scalar_functions_typed, FiedlerVectorOfLongCylinderIsMonotoneAlongAxis)
{
  TypeParam tm = Surface_mesh_cut_graph_test::convert<TypeParam>(make_open_cylinder(10, 24, 61));
  for(SMCG::Laplacian_eigen_method method : eigen_methods)
  {
    SCOPED_TRACE(eigen_method_name(method));
    Vertex_field<TypeParam> f(tm);
    SMCG::Laplacian_eigenfunction_options eigenfunction;
    eigenfunction.solver.method = method;
    const double lambda = SMCG::laplacian_eigenfunction(tm, f.map, eigenfunction);
    EXPECT_NEAR(lambda, std::pow(CGAL_PI / 10, 2), 0.02 * std::pow(CGAL_PI / 10, 2)); // Neumann mode cos(pi z / L)
    const auto values = f.values();
    const auto p = positions(tm);
    int sign = 0;
    for(const auto& e : edge_list(tm))
    {
      const double dz = p[e.second][2] - p[e.first][2];
      if(std::abs(dz) < 1e-9) continue;
      const double df = (values[e.second] - values[e.first]) * (dz > 0 ? 1 : -1);
      ASSERT_NE(df, 0.0);
      if(sign == 0) sign = df > 0 ? 1 : -1;
      ASSERT_GT(sign * df, 0.0) << "Fiedler vector not monotone on edge " << e.first << "-" << e.second;
    }
    EXPECT_NE(sign, 0);

    // several k at once, consistent with the one-at-a-time call
    const SMCG::Laplacian_spectrum spectrum = SMCG::laplacian_spectrum(tm, 3, eigen_options(method));
    EXPECT_NEAR(spectrum.eigenvalues[1], lambda, 1e-9 * lambda);
    EXPECT_NEAR(spectrum.eigenvalues[2], 4 * lambda, 0.05 * 4 * lambda); // cos(2 pi z / L)
  }
}

TEST(scalar_functions, EigenSolversAgreeWithRestartsAndOnSmallMeshes)
{
  // genus 2 with two boundaries: no symmetry, simple eigenvalues, so the eigenvectors agree too
  // (both are signed by their largest entry).
  Surface_mesh tm = Surface_mesh_cut_graph_test::generate_surface(2, 2, 6);
  const SMCG::Laplacian_spectrum reference =
      SMCG::laplacian_spectrum(tm, 4, eigen_options(SMCG::Laplacian_eigen_method::lanczos));
  SMCG::Laplacian_eigen_options restarted;
  restarted.krylov_dimension = 4 + 3 * 6; // the smallest basis allowed: a restart every few steps
  for(const SMCG::Laplacian_eigen_options& options : {SMCG::Laplacian_eigen_options(), restarted})
  {
    const SMCG::Laplacian_spectrum spectrum = SMCG::laplacian_spectrum(tm, 4, options);
    for(std::size_t k = 0; k < 4; ++k)
    {
      EXPECT_NEAR(spectrum.eigenvalues[k], reference.eigenvalues[k], 1e-9 * (1 + reference.eigenvalues[k])) << k + 1;
      if(k == 0) continue;
      double difference = 0;
      for(std::size_t i = 0; i < spectrum.eigenvectors[k].size(); ++i)
        difference = std::max(difference, std::abs(spectrum.eigenvectors[k][i] - reference.eigenvectors[k][i]));
      EXPECT_LT(difference, 1e-6) << "eigenvector " << k + 1;
    }
    EXPECT_LT(m_orthonormality_error(tm, spectrum), 1e-8);
  }
  EXPECT_THROW(SMCG::laplacian_spectrum(tm, 4, [] { SMCG::Laplacian_eigen_options o; o.krylov_dimension = 10; return o; }()),
               std::invalid_argument);

  // 42 vertices: the block solver takes the dense route; the same spectrum as Lanczos.
  Surface_mesh& small = sphere<Surface_mesh>(1);
  ASSERT_EQ(num_vertices(small), 42u);
  const SMCG::Laplacian_spectrum dense = SMCG::laplacian_spectrum(small, 5);
  const SMCG::Laplacian_spectrum lanczos = SMCG::laplacian_spectrum(small, 5, eigen_options(SMCG::Laplacian_eigen_method::lanczos));
  for(std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(dense.eigenvalues[k], lanczos.eigenvalues[k], 1e-9) << k + 1;
  EXPECT_LT(m_orthonormality_error(small, dense), 1e-10);
}

// ---------------------------------------------------------------------------------------------
// Dispatcher, user fields, real meshes, errors

TYPED_TEST(scalar_functions_typed, DispatcherMatchesDirectCalls)
{
  TypeParam& tm = sphere<TypeParam>(3);
  Vertex_field<TypeParam> f(tm), g(tm);
  SMCG::compute_scalar_function(tm, "height:0,0,1", f.map);
  SMCG::Height_function_options options;
  options.direction = std::array<double, 3>{0, 0, 1};
  SMCG::height_function(tm, g.map, options);
  EXPECT_EQ(f.values(), g.values());

  SMCG::compute_scalar_function(tm, "harmonic:3,7", f.map);
  SMCG::Harmonic_function_options harmonic;
  harmonic.maximum_vertices = {3};
  harmonic.minimum_vertices = {7};
  SMCG::harmonic_function(tm, g.map, harmonic);
  EXPECT_EQ(f.values(), g.values());

  SMCG::compute_scalar_function(tm, "eigen:3", f.map);
  SMCG::Laplacian_eigenfunction_options eigen;
  eigen.k = 3;
  SMCG::laplacian_eigenfunction(tm, g.map, eigen);
  EXPECT_EQ(f.values(), g.values());

  for(const std::string& name : SMCG::scalar_function_kind_names())
    EXPECT_EQ(SMCG::to_string(SMCG::parse_scalar_function_kind(name)), name);

  // geodesic kinds with a method: KIND:METHOD and KIND:ARGS:METHOD
  const auto by_index = SMCG::internal::vertices_by_index(tm, CGAL::get_initialized_vertex_index_map(tm));
  for(SMCG::Geodesic_distance_method method : all_geodesic_methods())
  {
    SMCG::Geodesic_distance_options options;
    options.method = method;
    SMCG::compute_scalar_function(tm, "geodesic:5:" + SMCG::to_string(method), f.map);
    SMCG::geodesic_distance_function(tm, std::vector<typename boost::graph_traits<TypeParam>::vertex_descriptor>(1, by_index[5]), g.map, options);
    EXPECT_EQ(f.values(), g.values()) << SMCG::to_string(method);
    EXPECT_EQ(SMCG::parse_geodesic_distance_method(SMCG::to_string(method)), method);
  }
  SMCG::compute_scalar_function(tm, "integral-geodesic:3:cgal-idt", f.map);
  SMCG::Integral_geodesic_distance_options integral;
  integral.number_of_base_vertices = 3;
  integral.geodesic.method = SMCG::Geodesic_distance_method::cgal_intrinsic_delaunay;
  SMCG::integral_geodesic_distance_function(tm, g.map, integral);
  EXPECT_EQ(f.values(), g.values());
  SMCG::compute_scalar_function(tm, "integral-geodesic:cgal-direct", f.map); // default N with a method
  SMCG::compute_scalar_function(tm, "geodesic:heat", f.map);                 // default source with a method
  SMCG::compute_scalar_function(tm, "geodesic", g.map);
  EXPECT_EQ(f.values(), g.values());
}

TYPED_TEST(scalar_functions_typed, UserFieldFromFile)
{
  TypeParam& tm = sphere<TypeParam>(1); // 42 vertices
  const std::string safe_path = std::string(SMCG_TEST_OUTPUT_DIR) + "/scalar_function_" +
                                (std::is_same<TypeParam, Surface_mesh>::value ? "surface_mesh" : "polyhedron") + ".txt";
  {
    std::ofstream out(safe_path);
    out << "# one value per vertex\n";
    for(std::size_t i = 0; i < num_vertices(tm); ++i) out << 0.5 * double(i) << (i % 5 == 4 ? "\n" : " ");
  }
  Vertex_field<TypeParam> f(tm);
  SMCG::compute_scalar_function(tm, "file:" + safe_path, f.map);
  const auto values = f.values();
  for(std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(values[i], 0.5 * double(i));
  SMCG::check_scalar_function(tm, f.map);

  std::istringstream too_few("1 2 3");
  EXPECT_THROW(SMCG::read_scalar_function(tm, too_few, f.map), std::invalid_argument);
  std::string many;
  for(std::size_t i = 0; i <= num_vertices(tm); ++i) many += "1\n";
  std::istringstream too_many(many);
  try { SMCG::read_scalar_function(tm, too_many, f.map, "too_many"); FAIL() << "expected an exception"; }
  catch(const std::invalid_argument& e) { EXPECT_NE(std::string(e.what()).find("43 values"), std::string::npos) << e.what(); }
  std::istringstream not_number("1 2\n3 x4\n");
  try { SMCG::read_scalar_function(tm, not_number, f.map, "bad"); FAIL() << "expected an exception"; }
  catch(const std::invalid_argument& e) { EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what(); }
  std::istringstream not_finite("nan");
  EXPECT_THROW(SMCG::read_scalar_function(tm, not_finite, f.map), std::invalid_argument);
  EXPECT_THROW(SMCG::compute_scalar_function(tm, "file:/nonexistent/field.txt", f.map), std::invalid_argument);
}

TEST(scalar_functions, DispatcherRejectsBadSpecifications)
{
  Surface_mesh tm = make_unit_sphere(1);
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  for(const char* spec : {"heigth", "", "height:1,2", "height:1,2,x", "height:0,0,0", "geodesic:", "geodesic:-1",
                          "geodesic:1000", "integral-geodesic:0", "integral-geodesic:a", "curvature-geodesic:max",
                          "curvature-geodesic:mean,2", "harmonic:1", "harmonic:1,1", "harmonic:1,2,3", "eigen:0",
                          "eigen:two", "eigen:1000", "file:", "file", "geodesic:1:bogus", "geodesic:1:",
                          "integral-geodesic:4:heat:heat", "curvature-geodesic:mean:idt"})
  {
    try { SMCG::compute_scalar_function(tm, spec, f); ADD_FAILURE() << "no exception for '" << spec << "'"; }
    catch(const std::invalid_argument& e) { EXPECT_GT(std::string(e.what()).size(), 10u) << spec; }
    catch(const std::exception& e) { ADD_FAILURE() << "'" << spec << "' threw a non-invalid_argument: " << e.what(); }
  }
}

TEST(scalar_functions, ErrorCases)
{
  Surface_mesh sphere_mesh = make_unit_sphere(1);
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), sphere_mesh);
  SMCG::Harmonic_function_options only_maximum;
  only_maximum.maximum_vertices = {0};
  EXPECT_THROW(SMCG::harmonic_function(sphere_mesh, f, only_maximum), std::invalid_argument);
  SMCG::Harmonic_function_options overlap;
  overlap.maximum_vertices = {0, 1};
  overlap.minimum_vertices = {1};
  EXPECT_THROW(SMCG::harmonic_function(sphere_mesh, f, overlap), std::invalid_argument);
  EXPECT_THROW(SMCG::geodesic_distance_function(sphere_mesh, std::vector<Surface_mesh::Vertex_index>(), f), std::invalid_argument);
  SMCG::Integral_geodesic_distance_options no_base;
  no_base.number_of_base_vertices = 0;
  EXPECT_THROW(SMCG::integral_geodesic_distance_function(sphere_mesh, f, no_base), std::invalid_argument);
  SMCG::Laplacian_eigenfunction_options k0;
  k0.k = 0;
  EXPECT_THROW(SMCG::laplacian_eigenfunction(sphere_mesh, f, k0), std::invalid_argument);
  SMCG::Height_function_options zero;
  zero.direction = std::array<double, 3>{0, 0, 0};
  EXPECT_THROW(SMCG::height_function(sphere_mesh, f, zero), std::invalid_argument);
  EXPECT_THROW(SMCG::laplacian_spectrum(sphere_mesh, 42), std::invalid_argument);

  // not a triangle mesh
  Surface_mesh quads;
  ASSERT_TRUE(Surface_mesh_cut_graph_test::read_mesh(Surface_mesh_cut_graph_test::cgal_data_path("cube_quad.off"), quads));
  ASSERT_FALSE(CGAL::is_triangle_mesh(quads));
  auto g = get(CGAL::dynamic_vertex_property_t<double>(), quads);
  EXPECT_THROW(SMCG::harmonic_function(quads, g), std::invalid_argument);
  EXPECT_THROW(SMCG::laplacian_eigenfunction(quads, g), std::invalid_argument);
  EXPECT_THROW(SMCG::integral_geodesic_distance_function(quads, g), std::invalid_argument);
  EXPECT_NO_THROW(SMCG::height_function(quads, g)); // height needs no triangles

  // a component without constraints: the harmonic problem is singular, reported as bad input
  Surface_mesh two = make_unit_sphere(1);
  {
    Surface_mesh shifted = make_unit_sphere(1);
    for(auto v : shifted.vertices()) shifted.point(v) = shifted.point(v) + Kernel::Vector_3(5, 0, 0);
    two.join(shifted);
  }
  auto h = get(CGAL::dynamic_vertex_property_t<double>(), two);
  SMCG::Harmonic_function_options one_component;
  one_component.maximum_vertices = {0};
  one_component.minimum_vertices = {1};
  try { SMCG::harmonic_function(two, h, one_component); ADD_FAILURE() << "expected an exception"; }
  catch(const std::invalid_argument& e) { EXPECT_NE(std::string(e.what()).find("component"), std::string::npos) << e.what(); }
  one_component.minimum_vertices = {50}; // one constraint on each sphere: fine
  EXPECT_NO_THROW(SMCG::harmonic_function(two, h, one_component));
  EXPECT_THROW(SMCG::harmonic_function(Surface_mesh(), h), std::invalid_argument);
}

namespace {

class scalar_functions_data_set : public ::testing::TestWithParam<const char*> {};

} // namespace

TEST_P(scalar_functions_data_set, AllFieldsFiniteAndDeterministic)
{
  Surface_mesh tm;
  ASSERT_TRUE(Surface_mesh_cut_graph_test::read_mesh(Surface_mesh_cut_graph_test::cgal_data_path(GetParam()), tm));
  ASSERT_TRUE(CGAL::is_triangle_mesh(tm));
  for(const char* spec : {"height", "geodesic", "integral-geodesic:8", "curvature-geodesic", "curvature-geodesic:mean,0.95",
                          "harmonic", "eigen", "eigen:4"})
  {
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
    auto g = get(CGAL::dynamic_vertex_property_t<double>(), tm);
    SMCG::compute_scalar_function(tm, spec, f);
    SMCG::compute_scalar_function(tm, spec, g);
    double lo = 1e300, hi = -1e300;
    for(auto v : vertices(tm))
    {
      ASSERT_TRUE(std::isfinite(get(f, v))) << GetParam() << " " << spec << " vertex " << v;
      ASSERT_EQ(get(f, v), get(g, v)) << GetParam() << " " << spec << " not deterministic at vertex " << v;
      lo = std::min(lo, get(f, v));
      hi = std::max(hi, get(f, v));
    }
    EXPECT_LT(lo, hi) << GetParam() << " " << spec << ": constant field";
    if(std::string(spec) == "harmonic") { EXPECT_GE(lo, -0.05) << GetParam(); EXPECT_LE(hi, 1.05) << GetParam(); }
    if(std::string(spec).rfind("integral", 0) == 0) { EXPECT_EQ(lo, 0.0); EXPECT_EQ(hi, 1.0); }
  }
}

INSTANTIATE_TEST_SUITE_P(CgalMeshes, scalar_functions_data_set,
                         ::testing::Values("elephant.off", "mech-holes-shark.off", "cheese.off"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string s = info.param;
                           for(char& c : s) if(!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

TEST(scalar_functions, GeneratedSurfaceWithBoundary)
{
  // genus 2, two boundaries: every field runs and the harmonic field keeps to [0, 1]
  Surface_mesh tm = Surface_mesh_cut_graph_test::generate_surface(2, 2, 4);
  for(const char* spec : {"height", "geodesic:0", "integral-geodesic:4", "harmonic", "eigen"})
  {
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
    SMCG::compute_scalar_function(tm, spec, f);
    for(auto v : vertices(tm)) ASSERT_TRUE(std::isfinite(get(f, v))) << spec;
    if(std::string(spec) != "harmonic") continue;
    // the maximum principle: a harmonic field lies between its two boundary values, which it takes
    double lowest = 1., highest = 0.;
    for(auto v : vertices(tm))
    {
      lowest = (std::min)(lowest, get(f, v));
      highest = (std::max)(highest, get(f, v));
    }
    EXPECT_GE(lowest, -1e-9);
    EXPECT_LE(highest, 1. + 1e-9);
    EXPECT_NEAR(lowest, 0., 1e-9);
    EXPECT_NEAR(highest, 1., 1e-9);
  }
  SMCG::Laplacian_spectrum spectrum = SMCG::laplacian_spectrum(tm, 3);
  EXPECT_NEAR(spectrum.eigenvalues[0], 0, 1e-8); // Neumann: constant first eigenfunction with boundary too
  EXPECT_GT(spectrum.eigenvalues[1], 1e-6);
}
