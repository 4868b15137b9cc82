// Tests of unfold.h: Sander stretch on analytic maps, unfoldings of generated surfaces (flat patch,
// cylinder, torus) and of real disk-like meshes, input validation; and of the internal units that
// solve the unfolding's systems: the solver traits given to SMP's parameterizers and the sparse LU
// (internal::Multifrontal_lu).

// The mesh types come first: CGAL::Seam_mesh calls CGAL::num_edges(tm) etc. with qualified
// names, which only see the overloads declared before it.
#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/grid_meshes.h>

#include <CGAL/Surface_mesh_cut_graph/unfold.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Random.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using SMCG::Parameterization_method;
using SMCG::Unfolding_options;
using SMCG::Unfolding_result;
using SMCG::Unfolding_status;
using namespace Surface_mesh_cut_graph_test;
typedef Kernel::Point_2 Point_2;

namespace {

const double pi = std::acos(-1.);

const Parameterization_method all_methods[] = {
  Parameterization_method::mean_value, Parameterization_method::symmetric_mean_value,
  Parameterization_method::tutte_barycentric,
  Parameterization_method::discrete_conformal, Parameterization_method::discrete_authalic,
  Parameterization_method::lscm, Parameterization_method::arap};

Unfolding_options with_method(Parameterization_method method)
{
  Unfolding_options options;
  options.method = method;
  return options;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Sander stretch on analytic maps.

TEST(compute_distortion, AnalyticMapsOfAFlatPatch)
{
  const Grid<Surface_mesh> grid = make_flat_patch<Surface_mesh>(8);
  const Surface_mesh& mesh = grid.mesh;
  auto uv = corner_uv_map(mesh);
  auto set_uv = [&](double a, double b) {
    for(auto h : halfedges(mesh))
      if(!is_border(h, mesh))
      {
        const Point_3& p = mesh.point(target(h, mesh));
        put(uv, h, Point_2(a * p.x(), b * p.y()));
      }
  };
  set_uv(1., 1.); // the identity
  SMCG::Distortion d = SMCG::compute_distortion(mesh, uv);
  EXPECT_NEAR(d.l2_stretch, 1., 1e-12);
  EXPECT_NEAR(d.linf_stretch, 1., 1e-12);
  EXPECT_EQ(d.flipped_triangles, 0u);
  EXPECT_NEAR(d.surface_area, 1., 1e-12);

  set_uv(3., 3.); // a similarity: the area normalisation removes the scale
  d = SMCG::compute_distortion(mesh, uv);
  EXPECT_NEAR(d.l2_stretch, 1., 1e-12);
  EXPECT_NEAR(d.linf_stretch, 1., 1e-12);
  EXPECT_NEAR(d.uv_area, 9., 1e-12);

  // u = 2x, v = y: singular values of UV -> 3D are 1/2 and 1, the areas ratio 2, so after
  // scaling L2 = sqrt((1/4 + 1) / 2) * sqrt(2) = sqrt(5/4) and Linf = sqrt(2).
  set_uv(2., 1.);
  d = SMCG::compute_distortion(mesh, uv);
  EXPECT_NEAR(d.l2_stretch, std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(d.linf_stretch, std::sqrt(2.), 1e-12);

  set_uv(-1., 1.); // a mirror: every triangle is flipped
  d = SMCG::compute_distortion(mesh, uv);
  EXPECT_EQ(d.flipped_triangles, num_faces(mesh));
}

TEST(compute_distortion, CylinderUnrolledIsometrically)
{
  // Unrolling a polygonal cylinder by its chord length maps every (right) triangle isometrically.
  const int n = 20, m = 6;
  const Grid<Surface_mesh> grid = make_cylinder<Surface_mesh>(n, m);
  const Surface_mesh& mesh = grid.mesh;
  const double chord = 2. * std::sin(pi / n);
  auto uv = corner_uv_map(mesh);
  // Corner UVs: the face (i, j) knows which column it is in, so the seam copy at i = n gets u = n.
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i)
      for(auto corner : {std::make_pair(i, j), std::make_pair(i + 1, j), std::make_pair(i + 1, j + 1),
                         std::make_pair(i, j + 1)})
      {
        // Halfedges pointing to the corner inside the two triangles of cell (i, j).
        auto v = grid.vertex(corner.first, corner.second);
        for(auto h : CGAL::halfedges_around_target(v, mesh))
        {
          if(is_border(h, mesh)) continue;
          const auto a = grid.vertex(i, j), b = grid.vertex(i + 1, j), c = grid.vertex(i + 1, j + 1),
                     d = grid.vertex(i, j + 1);
          std::set<typename boost::graph_traits<Surface_mesh>::vertex_descriptor> cell{a, b, c, d};
          bool in_cell = true;
          for(auto w : CGAL::vertices_around_face(h, mesh)) in_cell = in_cell && cell.count(w) > 0;
          if(in_cell)
            put(uv, h, Point_2(chord * corner.first, 2. * corner.second / m));
        }
      }
  const SMCG::Distortion d = SMCG::compute_distortion(mesh, uv);
  EXPECT_NEAR(d.l2_stretch, 1., 1e-9);
  EXPECT_NEAR(d.linf_stretch, 1., 1e-9);
  EXPECT_EQ(d.flipped_triangles, 0u);
}

// ---------------------------------------------------------------------------------------------
// Unfoldings of generated surfaces, on both mesh models.

template <class TriangleMesh>
class unfold_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(unfold_typed, Mesh_types);

TYPED_TEST(unfold_typed, FlatPatchFreeBorderMethodsReproduceThePlane)
{
  const Grid<TypeParam> grid = make_flat_patch<TypeParam>(12);
  auto uv = corner_uv_map(grid.mesh);
  // The identity has zero conformal and rigidity energy: LSCM and ARAP find it up to a similarity.
  for(Parameterization_method method : {Parameterization_method::lscm, Parameterization_method::arap})
  {
    // ARAP's local/global steps converge linearly from the mean-value start: give it the iterations.
    Unfolding_options options = with_method(method);
    options.arap_iterations = 2000;
    options.on_fold = SMCG::Fold_policy::fail;
    const Unfolding_result r = SMCG::unfold(grid.mesh, no_seam(grid.mesh), uv, options);
    ASSERT_TRUE(r.ok()) << SMCG::parameterization_method_name(method) << ": " << r.message;
    EXPECT_EQ(r.method, method);
    EXPECT_NEAR(r.distortion.l2_stretch, 1., 1e-6) << SMCG::parameterization_method_name(method);
    EXPECT_NEAR(r.distortion.linf_stretch, 1., 1e-5) << SMCG::parameterization_method_name(method);
    EXPECT_EQ(r.distortion.flipped_triangles, 0u);
  }
}

TYPED_TEST(unfold_typed, PlanarDiskOnTheUnitCircle)
{
  const Grid<TypeParam> grid = make_flat_patch<TypeParam>(12);
  auto uv = corner_uv_map(grid.mesh);
  const Unfolding_result r = SMCG::unfold(grid.mesh, no_seam(grid.mesh), uv);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.method, Parameterization_method::mean_value);
  EXPECT_TRUE(r.topology.is_disk());
  EXPECT_EQ(r.distortion.flipped_triangles, 0u);
  // The square's corners are squeezed onto the circle: stretch above 1 but bounded.
  EXPECT_GT(r.distortion.l2_stretch, 1.);
  EXPECT_LT(r.distortion.l2_stretch, 2.);
  // Border corners on the unit circle centred at the origin (CGAL's circle rescaled) ...
  std::size_t border_corners = 0;
  for(auto h : halfedges(grid.mesh))
    if(!is_border(h, grid.mesh) && is_border(target(h, grid.mesh), grid.mesh))
    {
      const Point_2 p = get(uv, h);
      EXPECT_NEAR(std::sqrt(p.x() * p.x() + p.y() * p.y()), 1., 1e-9);
      ++border_corners;
    }
  EXPECT_GT(border_corners, 0u);
  // ... or on CGAL's own circle of centre (0.5, 0.5) and radius 0.5.
  Unfolding_options cgal_circle;
  cgal_circle.rescale_to_unit_circle = false;
  ASSERT_TRUE(SMCG::unfold(grid.mesh, no_seam(grid.mesh), uv, cgal_circle).ok());
  for(auto h : halfedges(grid.mesh))
    if(!is_border(h, grid.mesh) && is_border(target(h, grid.mesh), grid.mesh))
    {
      const Point_2 p = get(uv, h);
      EXPECT_NEAR(std::hypot(p.x() - 0.5, p.y() - 0.5), 0.5, 1e-9);
    }
}

// Symmetric mean-value weights: SMP's system is symmetric (so the solver traits take the Cholesky
// path, where mean-value's goes to LU), and the map onto the circle is one-to-one.
// SMP's generic fixed-border scheme with the symmetric mean-value weights (the parameterizer's
// compute_w_ij): the reference for the package's own parameterize().
template <class Mesh, class Border, class Solver>
struct Generic_symmetric_mean_value : SMCG::internal::Symmetric_mean_value_parameterizer_3<Mesh, Border, Solver>
{
  typedef SMCG::internal::Symmetric_mean_value_parameterizer_3<Mesh, Border, Solver> Symmetric;
  typedef CGAL::Surface_mesh_parameterization::Fixed_border_parameterizer_3<Mesh, Border, Solver> Fixed_border;
  using Symmetric::Symmetric;
  template <class... Arguments>
  CGAL::Surface_mesh_parameterization::Error_code parameterize(Arguments&&... arguments)
  {
    return this->Fixed_border::parameterize(std::forward<Arguments>(arguments)...);
  }
};

TYPED_TEST(unfold_typed, MeanValueSchemesMatchSmpAndTheSymmetricOneIsOneToOne)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  typedef SMP::Circular_border_arc_length_parameterizer_3<TypeParam> Border;
  typedef SMCG::internal::Factor_once_solver_traits Solver;
  Grid<TypeParam> grid = make_flat_patch<TypeParam>(12); // SMP's parameterize() takes the mesh by non-const reference
  const auto border_halfedge = CGAL::Polygon_mesh_processing::longest_border(grid.mesh).first;
  typedef SMCG::internal::Symmetric_mean_value_parameterizer_3<TypeParam, Border, Solver> Symmetric;
  typedef Generic_symmetric_mean_value<TypeParam, Border, Solver> Generic;
  typedef SMCG::internal::Mean_value_parameterizer_3<TypeParam, Border, Solver> Mean_value;
  std::vector<std::vector<CGAL::Epick::Point_2> > results;
  // the package's symmetric one, SMP's generic scheme with the same weights, SMP's mean-value, the
  // package's mean-value
  for(int kind = 0; kind < 4; ++kind)
  {
    auto uv = get(CGAL::dynamic_vertex_property_t<CGAL::Epick::Point_2>(), grid.mesh);
    Solver solver; // copies share its factorization, so this one sees what SMP's copy did
    const int code = kind == 0 ? SMP::parameterize(grid.mesh, Symmetric(Border(), solver), border_halfedge, uv)
                   : kind == 1 ? SMP::parameterize(grid.mesh, Generic(Border(), solver), border_halfedge, uv)
                   : kind == 2 ? SMP::parameterize(grid.mesh, SMP::Mean_value_coordinates_parameterizer_3<TypeParam, Border, Solver>(Border(), solver),
                                                   border_halfedge, uv)
                   : SMP::parameterize(grid.mesh, Mean_value(Border(), solver), border_halfedge, uv);
    ASSERT_EQ(code, SMP::OK) << kind;
    if(kind == 1 || kind == 2) EXPECT_EQ(solver.used_cholesky(), kind == 1) << kind; // symmetric weights: Cholesky; mean-value: LU
    results.emplace_back();
    for(auto v : vertices(grid.mesh)) results.back().push_back(get(uv, v));
  }
  auto largest_difference = [&](std::size_t a, std::size_t b) {
    double largest = 0;
    for(std::size_t i = 0; i < results[a].size(); ++i)
      largest = std::max(largest, std::sqrt(CGAL::squared_distance(results[a][i], results[b][i])));
    return largest;
  };
  EXPECT_LT(largest_difference(0, 1), 1e-10);
  EXPECT_LT(largest_difference(2, 3), 1e-10); // the package's mean-value scheme is SMP's
  EXPECT_GT(largest_difference(0, 2), 1e-6);  // a different map: the test sees which weights ran
  const Unfolding_result r = SMCG::unfold(grid.mesh, no_seam(grid.mesh), corner_uv_map(grid.mesh),
                                          with_method(Parameterization_method::symmetric_mean_value));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.method, Parameterization_method::symmetric_mean_value);
  EXPECT_EQ(r.distortion.flipped_triangles, 0u);
  EXPECT_LT(r.distortion.l2_stretch, 2.);
}

TYPED_TEST(unfold_typed, CylinderCutAlongAGenerator)
{
  const int n = 32, m = 10;
  const Grid<TypeParam> grid = make_cylinder<TypeParam>(n, m);
  auto seam = seam_along_grid_lines(grid, false); // a generator
  auto uv = corner_uv_map(grid.mesh);
  for(Parameterization_method method : all_methods)
  {
    const std::string name = SMCG::parameterization_method_name(method);
    const Unfolding_result r = SMCG::unfold(grid.mesh, seam, uv, with_method(method));
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    EXPECT_TRUE(r.topology.is_disk()) << name;
    // The generator's m + 1 vertices are doubled.
    EXPECT_EQ(r.topology.vertices, static_cast<std::size_t>(n * (m + 1) + m + 1)) << name;
    EXPECT_EQ(r.distortion.flipped_triangles, 0u) << name;
    EXPECT_GE(r.distortion.l2_stretch, 1.) << name;
    EXPECT_GE(r.distortion.linf_stretch, r.distortion.l2_stretch) << name;
    // LSCM and ARAP are free-border: an unrolled cylinder is nearly a rectangle, little stretch.
    if(method == Parameterization_method::lscm || method == Parameterization_method::arap)
      EXPECT_LT(r.distortion.l2_stretch, 1.05) << name;
  }
}

TYPED_TEST(unfold_typed, TorusCutAlongMeridianAndLongitude)
{
  const int n = 40, m = 16;
  const Grid<TypeParam> grid = make_torus<TypeParam>(n, m);
  auto seam = seam_along_grid_lines(grid, true); // a meridian and a longitude
  auto uv = corner_uv_map(grid.mesh);
  for(Parameterization_method method : {Parameterization_method::mean_value, Parameterization_method::symmetric_mean_value,
                                        Parameterization_method::tutte_barycentric, Parameterization_method::lscm})
  {
    const std::string name = SMCG::parameterization_method_name(method);
    const Unfolding_result r = SMCG::unfold(grid.mesh, seam, uv, with_method(method));
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    EXPECT_EQ(r.topology.euler_characteristic, 1) << name;
    EXPECT_EQ(r.topology.boundaries, 1u) << name;
    EXPECT_EQ(r.topology.components, 1u) << name;
    // The grid opened into an (n + 1) x (m + 1) square of vertices.
    EXPECT_EQ(r.topology.vertices, static_cast<std::size_t>((n + 1) * (m + 1))) << name;
    EXPECT_EQ(r.distortion.flipped_triangles, 0u) << name;
    EXPECT_TRUE(std::isfinite(r.distortion.l2_stretch)) << name;
  }
}

TYPED_TEST(unfold_typed, ArapOnACutTorusIsItsOwnUnfoldedMapAndStretchesLessThanMeanValue)
{
  // ARAP starts from the mean-value map on the circle and keeps its last iterate without folds: on a
  // cut torus it needs no fallback, and it lowers the stretch of its start.
  const Grid<TypeParam> grid = make_torus<TypeParam>(40, 16);
  auto seam = seam_along_grid_lines(grid, true); // a meridian and a longitude
  auto uv = corner_uv_map(grid.mesh);
  Unfolding_options options = with_method(Parameterization_method::arap);
  options.on_fold = SMCG::Fold_policy::fail;
  const Unfolding_result arap = SMCG::unfold(grid.mesh, seam, uv, options);
  ASSERT_TRUE(arap.ok()) << arap.message;
  EXPECT_EQ(arap.method, Parameterization_method::arap);
  EXPECT_FALSE(arap.has_fallen_back());
  EXPECT_EQ(arap.distortion.flipped_triangles, 0u);
  const Unfolding_result mean_value = SMCG::unfold(grid.mesh, seam, uv, with_method(Parameterization_method::mean_value));
  ASSERT_TRUE(mean_value.ok());
  EXPECT_LT(arap.distortion.l2_stretch, mean_value.distortion.l2_stretch);
}

TEST(is_simple_polygon, SimpleAndSelfCrossingPolygons)
{
  using Eigen::Vector2d;
  EXPECT_TRUE(SMCG::internal::is_simple_polygon({Vector2d(0, 0), Vector2d(1, 0), Vector2d(1, 1), Vector2d(0, 1)}));
  EXPECT_FALSE(SMCG::internal::is_simple_polygon({Vector2d(0, 0), Vector2d(1, 1), Vector2d(1, 0), Vector2d(0, 1)}));
  // a long thin spiral whose last side comes back across the first ones
  std::vector<Vector2d> spiral;
  for(int i = 0; i < 200; ++i) spiral.emplace_back(std::cos(0.1 * i) * (1 + 0.01 * i), std::sin(0.1 * i) * (1 + 0.01 * i));
  EXPECT_FALSE(SMCG::internal::is_simple_polygon(spiral));
  std::vector<Vector2d> circle;
  for(int i = 0; i < 500; ++i) circle.emplace_back(std::cos(0.002 * M_PI * i * 2), std::sin(0.002 * M_PI * i * 2));
  EXPECT_TRUE(SMCG::internal::is_simple_polygon(circle));
  // two sides touching at a vertex that is not their common one
  EXPECT_FALSE(SMCG::internal::is_simple_polygon({Vector2d(0, 0), Vector2d(2, 0), Vector2d(1, 0), Vector2d(1, 1)}));
}

TYPED_TEST(unfold_typed, ASlitEndingInsideTheSurface)
{
  // A seam from the border to the centre of a flat patch (a dangling seam end): still a disk,
  // with the 6 slit vertices other than the tip doubled. A seam mark on a border edge is ignored.
  const int n = 12;
  const Grid<TypeParam> grid = make_flat_patch<TypeParam>(n);
  auto seam = no_seam(grid.mesh);
  for(int i = 0; i < 6; ++i) put(seam, grid.edge_between(i, 6, i + 1, 6), true);
  put(seam, grid.edge_between(0, 0, 1, 0), true);
  auto uv = corner_uv_map(grid.mesh);
  const Unfolding_result r = SMCG::unfold(grid.mesh, seam, uv);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.topology.is_disk());
  EXPECT_EQ(r.topology.vertices, static_cast<std::size_t>((n + 1) * (n + 1) + 6));
  EXPECT_EQ(r.distortion.flipped_triangles, 0u);
  // The two sides of the slit are apart in UV: the corners of vertex (3, 6) below and above it differ.
  std::set<std::pair<double, double> > uvs_of_slit_vertex;
  for(auto h : CGAL::halfedges_around_target(grid.vertex(3, 6), grid.mesh))
    if(!is_border(h, grid.mesh))
      uvs_of_slit_vertex.insert(std::make_pair(get(uv, h).x(), get(uv, h).y()));
  EXPECT_EQ(uvs_of_slit_vertex.size(), 2u);
}

TYPED_TEST(unfold_typed, RejectsWhatIsNotADisk)
{
  const Grid<TypeParam> cylinder = make_cylinder<TypeParam>(16, 4);
  auto uv = corner_uv_map(cylinder.mesh);
  Unfolding_result r = SMCG::unfold(cylinder.mesh, no_seam(cylinder.mesh), uv);
  EXPECT_EQ(r.status, Unfolding_status::not_a_disk);
  EXPECT_EQ(r.topology.euler_characteristic, 0);
  EXPECT_EQ(r.topology.boundaries, 2u);
  EXPECT_NE(r.message.find("not a disk"), std::string::npos) << r.message;

  const Grid<TypeParam> torus = make_torus<TypeParam>(16, 8);
  auto seam = no_seam(torus.mesh);
  for(int j = 0; j < 8; ++j) put(seam, torus.edge_between(0, j, 0, j + 1), true); // a meridian only
  auto torus_uv = corner_uv_map(torus.mesh);
  r = SMCG::unfold(torus.mesh, seam, torus_uv);
  EXPECT_EQ(r.status, Unfolding_status::not_a_disk);
  EXPECT_EQ(r.topology.euler_characteristic, 0);
  EXPECT_EQ(r.topology.boundaries, 2u);

  // A seam that cuts the cylinder into two pieces along a parallel and a generator.
  auto cut = no_seam(cylinder.mesh);
  for(int i = 0; i < 16; ++i) put(cut, cylinder.edge_between(i, 2, i + 1, 2), true);
  r = SMCG::unfold(cylinder.mesh, cut, uv);
  EXPECT_EQ(r.status, Unfolding_status::several_components);

  TypeParam empty;
  auto empty_uv = corner_uv_map(empty);
  EXPECT_EQ(SMCG::unfold(empty, no_seam(empty), empty_uv).status, Unfolding_status::empty_mesh);
}

TEST(unfold, QuadsAndSeveralComponentsAreRejected)
{
  Surface_mesh quads;
  const auto a = quads.add_vertex(Point_3(0, 0, 0)), b = quads.add_vertex(Point_3(1, 0, 0)),
             c = quads.add_vertex(Point_3(1, 1, 0)), d = quads.add_vertex(Point_3(0, 1, 0));
  quads.add_face(a, b, c, d);
  auto uv = corner_uv_map(quads);
  Unfolding_result r = SMCG::unfold(quads, no_seam(quads), uv);
  EXPECT_EQ(r.status, Unfolding_status::not_triangle_mesh);
  EXPECT_NE(r.message.find("face 0"), std::string::npos) << r.message;

  Surface_mesh two = make_flat_patch<Surface_mesh>(3).mesh;
  const auto e = two.add_vertex(Point_3(5, 0, 0)), f = two.add_vertex(Point_3(6, 0, 0)),
             g = two.add_vertex(Point_3(5, 1, 0));
  two.add_face(e, f, g);
  auto uv2 = corner_uv_map(two);
  r = SMCG::unfold(two, no_seam(two), uv2);
  EXPECT_EQ(r.status, Unfolding_status::several_components);
}

TEST(unfold, MethodNamesRoundTrip)
{
  for(Parameterization_method method : all_methods)
    EXPECT_EQ(SMCG::parameterization_method_from_name(SMCG::parameterization_method_name(method)), method);
  EXPECT_THROW(SMCG::parameterization_method_from_name("floater"), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Real meshes of CGAL's data set that are disks (genus 0, one boundary).

TEST(unfold, DiskLikeMeshesUnfoldWithoutFlips)
{
  for(const std::string name : {"mannequin-devil.off", "nefertiti.off", "lion-head.off", "mushroom.off", "three_peaks.off"})
  {
    Surface_mesh mesh;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), mesh)) << name;
    const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
    ASSERT_TRUE(topology.is_disk()) << name << ": expected a disk, genus " << topology.genus << ", "
                                    << topology.boundaries << " boundaries";
    auto uv = corner_uv_map(mesh);
    for(Parameterization_method method : {Parameterization_method::mean_value,
                                          Parameterization_method::tutte_barycentric})
    {
      const Unfolding_result r = SMCG::unfold(mesh, no_seam(mesh), uv, with_method(method));
      ASSERT_TRUE(r.ok()) << name << ": " << r.message;
      EXPECT_TRUE(r.topology.is_disk()) << name;
      EXPECT_EQ(r.topology.vertices, topology.vertices) << name;
      EXPECT_EQ(r.distortion.flipped_triangles, 0u) << name << " " << SMCG::parameterization_method_name(method);
      EXPECT_GE(r.distortion.l2_stretch, 1.) << name;
      EXPECT_TRUE(std::isfinite(r.distortion.linf_stretch)) << name;
      std::cout << name << " (" << topology.vertices << " vertices) "
                << SMCG::parameterization_method_name(method) << ": L2 " << r.distortion.l2_stretch
                << ", Linf " << r.distortion.linf_stretch << std::endl;
    }
  }
}

TEST(unfold, GeneratedGenusZeroSurfaceWithOneHole)
{
  // The test generator's closed genus-0 block with one hole punched: a (smoothed, curved) disk.
  const Surface_mesh mesh = generate_surface(0, 1, 6);
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
  ASSERT_TRUE(topology.is_disk()) << "genus " << topology.genus << ", " << topology.boundaries << " boundaries";
  auto uv = corner_uv_map(mesh);
  for(Parameterization_method method : {Parameterization_method::mean_value, Parameterization_method::tutte_barycentric})
  {
    const Unfolding_result r = SMCG::unfold(mesh, no_seam(mesh), uv, with_method(method));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(r.topology.is_disk());
    EXPECT_EQ(r.distortion.flipped_triangles, 0u) << SMCG::parameterization_method_name(method);
  }
}

TEST(unfold, PolyhedronTwin)
{
  Polyhedron mesh;
  ASSERT_TRUE(read_mesh(cgal_data_path("nefertiti.off"), mesh));
  auto uv = corner_uv_map(mesh);
  const Unfolding_result r = SMCG::unfold(mesh, no_seam(mesh), uv);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.topology.is_disk());
  EXPECT_EQ(r.distortion.flipped_triangles, 0u);
}

// The solver traits given to SMP's fixed-border parameterizers: border rows "x_i = c" are
// eliminated, a symmetric definite rest goes to a Cholesky (also when SMP writes it with a negative
// diagonal), anything else to an LU; the result solves the full system, and a second call with the
// same matrix reuses the factorization.
namespace {

// A path of `n` unknowns with fixed ends: rows 0 and n-1 are "x = c"; the inner rows carry weights
// w(i, i+1) and w(i+1, i) (symmetric when `symmetric`), written with diagonal `sign` * sum of weights.
CGAL::Eigen_sparse_matrix<double> path_system(int n, bool symmetric, double sign)
{
  CGAL::Eigen_sparse_matrix<double> A(n, n);
  A.set_coef(0, 0, 2., true);
  A.set_coef(n - 1, n - 1, 4., true);
  for(int i = 1; i + 1 < n; ++i)
  {
    const double left = 1. + 0.1 * i, right = symmetric ? 1. + 0.1 * (i + 1) : 2. + 0.3 * i;
    A.set_coef(i, i - 1, -sign * left, true);
    A.set_coef(i, i + 1, -sign * right, true);
    A.set_coef(i, i, sign * (left + right), true);
  }
  return A;
}

void expect_solves(CGAL::Eigen_sparse_matrix<double>& A, bool expect_cholesky)
{
  const int n = static_cast<int>(A.row_dimension());
  CGAL::Eigen_vector<double> b(n), x(n);
  for(int i = 0; i < n; ++i) b[i] = (i == 0) ? 2. : (i == n - 1) ? -8. : 0.01 * i;
  SMCG::internal::Factor_once_solver_traits solver;
  double D = 0;
  ASSERT_TRUE(solver.linear_solver(A, b, x, D));
  EXPECT_EQ(D, 1.);
  EXPECT_EQ(solver.used_cholesky(), expect_cholesky);
  const Eigen::VectorXd residual = A.eigen_object() * Eigen::VectorXd(x) - Eigen::VectorXd(b);
  EXPECT_LT(residual.norm(), 1e-10 * Eigen::VectorXd(b).norm());
  EXPECT_DOUBLE_EQ(x[0], 1.);
  EXPECT_DOUBLE_EQ(x[n - 1], -2.);
  // Same matrix, another right-hand side: the stored factorization answers.
  CGAL::Eigen_vector<double> b2 = b, x2(n);
  b2[1] += 1.;
  ASSERT_TRUE(solver.linear_solver(A, b2, x2, D));
  const Eigen::VectorXd residual2 = A.eigen_object() * Eigen::VectorXd(x2) - Eigen::VectorXd(b2);
  EXPECT_LT(residual2.norm(), 1e-10 * Eigen::VectorXd(b2).norm());
}

} // namespace

TEST(Factor_once_solver_traits, SymmetricSystemsGoToCholeskyOthersToLu)
{
  for(double sign : {1., -1.})
  {
    CGAL::Eigen_sparse_matrix<double> symmetric = path_system(200, true, sign);
    expect_solves(symmetric, true);
    CGAL::Eigen_sparse_matrix<double> general = path_system(200, false, sign);
    expect_solves(general, false);
  }
}

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
namespace {

// A random row-diagonally-dominant matrix with an unsymmetric pattern: each row has up to
// `per_row` off-diagonal entries of either sign at random columns, and a diagonal of random sign
// above the sum of their magnitudes.
SMCG::internal::Sparse_matrix random_dominant_matrix(int n, int per_row, unsigned seed)
{
  CGAL::Random random(seed);
  std::vector<Eigen::Triplet<double> > triplets;
  for(int i = 0; i < n; ++i)
  {
    double sum = 0;
    for(int e = 0; e < per_row; ++e)
    {
      const int j = random.get_int(0, n);
      if(j == i) continue;
      const double v = random.get_double(-1., 1.);
      triplets.emplace_back(i, j, v);
      sum += std::abs(v);
    }
    triplets.emplace_back(i, i, (random.get_bool() ? 1. : -1.) * (sum + random.get_double(0.01, 1.)));
  }
  SMCG::internal::Sparse_matrix A(n, n);
  A.setFromTriplets(triplets.begin(), triplets.end()); // duplicates are summed: still dominant
  A.makeCompressed();
  return A;
}

} // namespace

TEST(Multifrontal_lu, AgreesWithADenseLuOnDominantUnsymmetricMatrices)
{
  for(int n : {1, 2, 7, 60, 400})
  {
    const SMCG::internal::Sparse_matrix A = random_dominant_matrix(n, 4, unsigned(n));
    const Eigen::MatrixXd dense = Eigen::MatrixXd(A);
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 3);
    SMCG::internal::Multifrontal_lu lu;
    ASSERT_TRUE(lu.analyze_pattern(A)) << lu.failure();
    ASSERT_TRUE(lu.factorize(A)) << lu.failure();
    const Eigen::MatrixXd X = lu.solve(B);
    const Eigen::MatrixXd expected = dense.partialPivLu().solve(B);
    EXPECT_LT((X - expected).norm(), 1e-10 * expected.norm()) << "n = " << n;
  }
}

TEST(Multifrontal_lu, LargeFrontsSolveAMeanValueLikeSystem)
{
  // The plate's Laplacian with rows scaled at random (unsymmetric values on a symmetric pattern),
  // big enough for fronts of a few hundred rows (several blocks of the pivot-block LU).
  const Surface_mesh tm = generate_surface(1, 0, resolution_for_vertices(1, 20000.));
  const auto vim = get(CGAL::vertex_index, tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  const SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(tm, vpm, vim);
  const Eigen::VectorXd mass = SMCG::internal::lumped_vertex_areas(tm, vpm, vim);
  CGAL::Random random(7);
  Eigen::VectorXd scale(L.rows());
  for(Eigen::Index i = 0; i < scale.size(); ++i) scale[i] = random.get_double(0.5, 2.);
  SMCG::internal::Sparse_matrix A = scale.asDiagonal() * (L + SMCG::internal::diagonal_matrix(mass));
  A.makeCompressed();
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 2);
  SMCG::internal::Multifrontal_lu lu;
  ASSERT_TRUE(lu.analyze_pattern(A));
  ASSERT_TRUE(lu.factorize(A)) << lu.failure();
  const Eigen::MatrixXd X = lu.solve(B);
  EXPECT_LT((A * X - B).norm(), 1e-12 * (A.norm() * X.norm() + B.norm()));
  // the same bits again from a second factorization of the same matrix
  SMCG::internal::Multifrontal_lu again;
  ASSERT_TRUE(again.analyze_pattern(A) && again.factorize(A));
  EXPECT_TRUE(again.solve(B) == X);
}

TEST(Multifrontal_lu, AZeroPivotIsReportedAndTheGeneralSolverFallsBackToUmfpack)
{
  // A permutation matrix with a zero diagonal: no diagonal pivot exists.
  const int n = 50;
  SMCG::internal::Sparse_matrix A(n, n);
  std::vector<Eigen::Triplet<double> > triplets;
  for(int i = 0; i < n; ++i) triplets.emplace_back(i, (i + 1) % n, 1. + i);
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  SMCG::internal::Multifrontal_lu lu;
  ASSERT_TRUE(lu.analyze_pattern(A));
  EXPECT_FALSE(lu.factorize(A));
  EXPECT_NE(lu.failure().find("pivot"), std::string::npos) << lu.failure();

  SMCG::internal::General_sparse_solver solver;
  ASSERT_TRUE(solver.compute(A));
  EXPECT_FALSE(solver.uses_multifrontal_lu());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1., 2.);
  const Eigen::VectorXd x = solver.solve(b);
  EXPECT_LT((A * x - b).norm(), 1e-13 * b.norm());
}

TEST(Multifrontal_lu, TheGeneralSolverKeepsItForDiagonallyDominantMatrices)
{
  // dominant by rows: the package's LU; the same matrix with its diagonal shrunk below the
  // off-diagonal sums of some rows and columns (nonsingular, but no stability guarantee without
  // pivoting): UMFPACK; both solve it
  SMCG::internal::Sparse_matrix A = random_dominant_matrix(300, 4, 11u);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1., 1.);
  EXPECT_TRUE(SMCG::internal::is_diagonally_dominant(A, true));
  SMCG::internal::General_sparse_solver dominant;
  ASSERT_TRUE(dominant.compute(A));
  EXPECT_TRUE(dominant.uses_multifrontal_lu());
  EXPECT_LT((A * dominant.solve(b) - b).norm(), 1e-12 * b.norm());

  for(int i = 0; i < A.rows(); i += 3) A.coeffRef(i, i) *= 0.05;
  EXPECT_FALSE(SMCG::internal::is_diagonally_dominant(A, true));
  EXPECT_FALSE(SMCG::internal::is_diagonally_dominant(A, false));
  SMCG::internal::General_sparse_solver general;
  ASSERT_TRUE(general.compute(A));
  EXPECT_FALSE(general.uses_multifrontal_lu());
  const Eigen::VectorXd x = general.solve(b);
  EXPECT_LT((A * x - b).norm(), 1e-10 * (A.norm() * x.norm() + b.norm()));
}
#endif // CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
