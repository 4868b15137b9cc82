// Tests of unfold.h and of the writers in IO/: Sander stretch on analytic maps, unfoldings of
// generated surfaces (flat patch, cylinder, torus) and of real disk-like meshes, input
// validation, the OBJ / SVG outputs re-read and checked, and the sparse LU of the unfolding's
// systems (internal::Multifrontal_lu).

// The mesh types come first: CGAL::Seam_mesh calls CGAL::num_edges(tm) etc. with qualified
// names, which only see the overloads declared before it.
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/unfold.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_obj.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolding_svg.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Random.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <typeinfo>
#include <sstream>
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

// A grid mesh of (n x m) quads split into triangles; vertex (i, j) is at position(i, j), and
// vertex ids wrap around when wrap_i / wrap_j (cylinder, torus).
template <class TriangleMesh>
struct Grid
{
  TriangleMesh mesh;
  int n = 0, m = 0;
  bool wrap_i = false, wrap_j = false;
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex_of;

  int columns() const { return wrap_i ? n : n + 1; }
  std::size_t id(int i, int j) const
  {
    if(wrap_i) i %= n;
    if(wrap_j) j %= m;
    return static_cast<std::size_t>(j * columns() + i);
  }
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex(int i, int j) const { return vertex_of[id(i, j)]; }
  typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_between(int i0, int j0, int i1, int j1) const
  {
    auto e = CGAL::edge(vertex(i0, j0), vertex(i1, j1), mesh);
    if(!e.second) throw std::logic_error("grid: no such edge");
    return e.first;
  }
};

template <class TriangleMesh, class Position>
Grid<TriangleMesh> make_grid(int n, int m, bool wrap_i, bool wrap_j, Position position)
{
  Grid<TriangleMesh> grid;
  grid.n = n; grid.m = m; grid.wrap_i = wrap_i; grid.wrap_j = wrap_j;
  std::vector<Point_3> points;
  const int rows = wrap_j ? m : m + 1;
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < grid.columns(); ++i)
      points.push_back(position(i, j));
  std::vector<std::vector<std::size_t> > triangles;
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i)
    {
      triangles.push_back({grid.id(i, j), grid.id(i + 1, j), grid.id(i + 1, j + 1)});
      triangles.push_back({grid.id(i, j), grid.id(i + 1, j + 1), grid.id(i, j + 1)});
    }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, grid.mesh);
  for(auto v : vertices(grid.mesh)) grid.vertex_of.push_back(v);
  if(grid.vertex_of.size() != points.size())
    throw std::logic_error("grid: vertex count changed");
  for(std::size_t k = 0; k < points.size(); ++k)
    if(get(CGAL::vertex_point, grid.mesh, grid.vertex_of[k]) != points[k])
      throw std::logic_error("grid: vertices were reordered");
  return grid;
}

// A flat square [0, 1]^2 with its interior vertices moved, so that the map is not trivially regular.
template <class TriangleMesh>
Grid<TriangleMesh> make_flat_patch(int n)
{
  return make_grid<TriangleMesh>(n, n, false, false, [n](int i, int j) {
    double x = double(i) / n, y = double(j) / n;
    if(i > 0 && i < n && j > 0 && j < n)
    {
      x += 0.25 / n * std::sin(12.9898 * i + 78.233 * j);
      y += 0.25 / n * std::cos(4.1414 * i + 1.618 * j);
    }
    return Point_3(x, y, 0.);
  });
}

// An open cylinder of radius 1 and height 2 (two boundaries).
template <class TriangleMesh>
Grid<TriangleMesh> make_cylinder(int n, int m)
{
  return make_grid<TriangleMesh>(n, m, true, false, [n, m](int i, int j) {
    const double u = 2 * pi * i / n;
    return Point_3(std::cos(u), std::sin(u), 2. * j / m);
  });
}

template <class TriangleMesh>
Grid<TriangleMesh> make_torus(int n, int m, double R = 3., double r = 1.)
{
  return make_grid<TriangleMesh>(n, m, true, true, [=](int i, int j) {
    const double u = 2 * pi * i / n, v = 2 * pi * j / m;
    return Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  });
}

template <class TriangleMesh>
typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<bool> >::const_type
no_seam(const TriangleMesh& mesh)
{
  auto seam = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  for(auto e : edges(mesh)) put(seam, e, false);
  return seam;
}

template <class TriangleMesh>
typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<Point_2> >::const_type
corner_uv_map(const TriangleMesh& mesh)
{
  return get(CGAL::dynamic_halfedge_property_t<Point_2>(), mesh);
}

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

// An OBJ file read back: positions, texture coordinates, faces as (v, vt) index lists (0-based).
struct Obj_file
{
  std::vector<Point_3> positions;
  std::vector<Point_3> texture; // (u, v, 0)
  std::vector<std::vector<std::size_t> > faces_v, faces_vt;
  std::vector<std::vector<std::size_t> > lines;
};

Obj_file read_obj(const std::string& path)
{
  Obj_file obj;
  std::ifstream in(path);
  if(!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if(tag == "v") { double x, y, z; s >> x >> y >> z; obj.positions.emplace_back(x, y, z); }
    else if(tag == "vt") { double u, v; s >> u >> v; obj.texture.emplace_back(u, v, 0.); }
    else if(tag == "f")
    {
      std::vector<std::size_t> fv, ft;
      std::string corner;
      while(s >> corner)
      {
        const std::size_t slash = corner.find('/');
        fv.push_back(std::stoul(corner.substr(0, slash)) - 1);
        ft.push_back(std::stoul(corner.substr(slash + 1)) - 1);
      }
      obj.faces_v.push_back(fv);
      obj.faces_vt.push_back(ft);
    }
    else if(tag == "l")
    {
      std::vector<std::size_t> l;
      std::size_t k;
      while(s >> k) l.push_back(k - 1);
      obj.lines.push_back(l);
    }
  }
  return obj;
}

SMCG::Mesh_topology topology_of_soup(const std::vector<Point_3>& points,
                                     const std::vector<std::vector<std::size_t> >& faces)
{
  Surface_mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, mesh);
  return SMCG::compute_mesh_topology(mesh);
}

std::string output_path(const std::string& name)
{
  std::filesystem::create_directories(SMCG_TEST_OUTPUT_DIR);
  return std::string(SMCG_TEST_OUTPUT_DIR) + "/" + name;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Sander stretch on analytic maps.

TEST(Distortion, analytic_maps_of_a_flat_patch)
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

TEST(Distortion, cylinder_unrolled_isometrically)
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
class Unfold : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(Unfold, Mesh_types);

TYPED_TEST(Unfold, flat_patch_free_border_methods_reproduce_the_plane)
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

TYPED_TEST(Unfold, planar_disk_on_the_unit_circle)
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

TYPED_TEST(Unfold, mean_value_schemes_match_SMP_and_symmetric_one_is_one_to_one)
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

TYPED_TEST(Unfold, cylinder_cut_along_a_generator)
{
  const int n = 32, m = 10;
  const Grid<TypeParam> grid = make_cylinder<TypeParam>(n, m);
  auto seam = no_seam(grid.mesh);
  for(int j = 0; j < m; ++j) put(seam, grid.edge_between(0, j, 0, j + 1), true);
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

TYPED_TEST(Unfold, torus_cut_along_meridian_and_longitude)
{
  const int n = 40, m = 16;
  const Grid<TypeParam> grid = make_torus<TypeParam>(n, m);
  auto seam = no_seam(grid.mesh);
  for(int j = 0; j < m; ++j) put(seam, grid.edge_between(0, j, 0, j + 1), true);   // meridian i = 0
  for(int i = 0; i < n; ++i) put(seam, grid.edge_between(i, 0, i + 1, 0), true);   // longitude j = 0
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

TYPED_TEST(Unfold, arap_on_a_cut_torus_is_its_own_unfolded_map_and_stretches_less_than_mean_value)
{
  // ARAP starts from the mean-value map on the circle and keeps its last iterate without folds: on a
  // cut torus it needs no fallback, and it lowers the stretch of its start.
  const Grid<TypeParam> grid = make_torus<TypeParam>(40, 16);
  auto seam = no_seam(grid.mesh);
  for(int j = 0; j < 16; ++j) put(seam, grid.edge_between(0, j, 0, j + 1), true);
  for(int i = 0; i < 40; ++i) put(seam, grid.edge_between(i, 0, i + 1, 0), true);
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

TEST(Unfold_fold_check, simple_and_self_crossing_polygons)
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

TYPED_TEST(Unfold, a_slit_ending_inside_the_surface)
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

TYPED_TEST(Unfold, rejects_what_is_not_a_disk)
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

TEST(Unfold_input, quads_and_several_components_are_rejected)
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

TEST(Unfold_input, method_names_round_trip)
{
  for(Parameterization_method method : all_methods)
    EXPECT_EQ(SMCG::parameterization_method_from_name(SMCG::parameterization_method_name(method)), method);
  EXPECT_THROW(SMCG::parameterization_method_from_name("floater"), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Real meshes of CGAL's data set that are disks (genus 0, one boundary).

TEST(Unfold_real_meshes, disk_like_meshes_unfold_without_flips)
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

TEST(Unfold_real_meshes, generated_genus_0_surface_with_one_hole)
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

TEST(Unfold_real_meshes, polyhedron_twin)
{
  Polyhedron mesh;
  ASSERT_TRUE(read_mesh(cgal_data_path("nefertiti.off"), mesh));
  auto uv = corner_uv_map(mesh);
  const Unfolding_result r = SMCG::unfold(mesh, no_seam(mesh), uv);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.topology.is_disk());
  EXPECT_EQ(r.distortion.flipped_triangles, 0u);
}

// ---------------------------------------------------------------------------------------------
// Writers.

TYPED_TEST(Unfold, obj_output_reads_back_as_the_surface_and_the_disk)
{
  const int n = 24, m = 12;
  const Grid<TypeParam> grid = make_torus<TypeParam>(n, m);
  auto seam = no_seam(grid.mesh);
  for(int j = 0; j < m; ++j) put(seam, grid.edge_between(0, j, 0, j + 1), true);
  for(int i = 0; i < n; ++i) put(seam, grid.edge_between(i, 0, i + 1, 0), true);
  auto uv = corner_uv_map(grid.mesh);
  const Unfolding_result r = SMCG::unfold(grid.mesh, seam, uv);
  ASSERT_TRUE(r.ok()) << r.message;

  const std::string path = output_path(std::string("unfolded_torus_") + typeid(TypeParam).name() + ".obj");
  SMCG::IO::write_unfolded_obj(path, grid.mesh, uv);
  const Obj_file obj = read_obj(path);
  EXPECT_EQ(obj.positions.size(), static_cast<std::size_t>(n * m));
  EXPECT_EQ(obj.texture.size(), r.topology.vertices);
  ASSERT_EQ(obj.faces_v.size(), num_faces(grid.mesh));
  // Over v: the torus. Over vt: one disk.
  const SMCG::Mesh_topology surface = topology_of_soup(obj.positions, obj.faces_v);
  EXPECT_EQ(surface.genus, 1);
  EXPECT_EQ(surface.boundaries, 0u);
  EXPECT_EQ(surface.components, 1u);
  const SMCG::Mesh_topology disk = topology_of_soup(obj.texture, obj.faces_vt);
  EXPECT_TRUE(disk.is_disk()) << "chi " << disk.euler_characteristic << ", " << disk.boundaries << " boundaries";
  // The vt of the file are the UVs of the unfolding, with no flipped face.
  for(const auto& f : obj.faces_vt)
  {
    const Point_3 &a = obj.texture[f[0]], &b = obj.texture[f[1]], &c = obj.texture[f[2]];
    EXPECT_GT((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()), 0.);
  }
  // Seam vertices have several vt: the crossing of the two seams has four.
  std::map<std::size_t, std::set<std::size_t> > vt_of_v;
  for(std::size_t k = 0; k < obj.faces_v.size(); ++k)
    for(std::size_t c = 0; c < 3; ++c) vt_of_v[obj.faces_v[k][c]].insert(obj.faces_vt[k][c]);
  std::size_t most = 0;
  for(const auto& v : vt_of_v) most = std::max(most, v.second.size());
  EXPECT_EQ(most, 4u);
}

TEST(Writers, polylines_obj)
{
  std::vector<std::vector<Point_3> > polylines = {
    {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0)},
    {Point_3(0, 0, 1), Point_3(0, 1, 1), Point_3(1, 1, 1), Point_3(0, 0, 1)}};
  const std::string path = output_path("cut_polylines.obj");
  SMCG::IO::write_polylines_obj(path, polylines);
  const Obj_file obj = read_obj(path);
  ASSERT_EQ(obj.positions.size(), 7u);
  ASSERT_EQ(obj.lines.size(), 2u);
  EXPECT_EQ(obj.lines[0], (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(obj.lines[1], (std::vector<std::size_t>{3, 4, 5, 6}));
  EXPECT_EQ(obj.positions[5], Point_3(1, 1, 1));
}

TEST(Writers, svg_picture_and_atomic_writes)
{
  const int n = 24, m = 8;
  const Grid<Surface_mesh> grid = make_cylinder<Surface_mesh>(n, m);
  auto seam = no_seam(grid.mesh);
  for(int j = 0; j < m; ++j) put(seam, grid.edge_between(0, j, 0, j + 1), true);
  auto uv = corner_uv_map(grid.mesh);
  ASSERT_TRUE(SMCG::unfold(grid.mesh, seam, uv).ok());

  const std::string path = output_path("unfolded_cylinder.svg");
  SMCG::IO::write_unfolding_svg(path, grid.mesh, uv);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string svg = text.str();
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  std::size_t polygons = 0, red = 0, blue = 0;
  for(std::size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1)) ++polygons;
  for(std::size_t at = svg.find("#d62728"); at != std::string::npos; at = svg.find("#d62728", at + 1)) ++red;
  for(std::size_t at = svg.find("#1f4fbf"); at != std::string::npos; at = svg.find("#1f4fbf", at + 1)) ++blue;
  EXPECT_EQ(polygons, num_faces(grid.mesh));
  EXPECT_EQ(red, static_cast<std::size_t>(2 * m));   // both sides of the generator
  EXPECT_EQ(blue, static_cast<std::size_t>(2 * n));  // the two boundary circles

  // A writer that fails half-way leaves the previous file untouched and no temporary file.
  auto failing = [](typename boost::graph_traits<Surface_mesh>::halfedge_descriptor) -> std::string {
    throw std::runtime_error("colour failure");
  };
  EXPECT_THROW(SMCG::IO::write_unfolding_svg(path, grid.mesh, uv, failing, SMCG::IO::Svg_options()),
               std::runtime_error);
  std::ifstream again(path);
  std::stringstream text2;
  text2 << again.rdbuf();
  EXPECT_EQ(text2.str(), svg);
  for(const auto& entry : std::filesystem::directory_iterator(SMCG_TEST_OUTPUT_DIR))
    EXPECT_EQ(entry.path().filename().string().find(".unfolded_cylinder.svg.tmp"), std::string::npos);
  // An unwritable destination is an error, not a silent skip.
  EXPECT_THROW(SMCG::IO::write_unfolded_obj(std::string(SMCG_TEST_OUTPUT_DIR) + "/no/such/dir/x.obj",
                                            grid.mesh, uv), std::runtime_error);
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

TEST(Factor_once_solver_traits, symmetric_systems_go_to_cholesky_others_to_lu)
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

TEST(Multifrontal_lu, agrees_with_a_dense_lu_on_dominant_unsymmetric_matrices)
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

TEST(Multifrontal_lu, large_fronts_solve_a_mean_value_like_system)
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

TEST(Multifrontal_lu, a_zero_pivot_is_reported_and_the_general_solver_falls_back_to_umfpack)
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

TEST(Multifrontal_lu, the_general_solver_keeps_it_for_diagonally_dominant_matrices)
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
