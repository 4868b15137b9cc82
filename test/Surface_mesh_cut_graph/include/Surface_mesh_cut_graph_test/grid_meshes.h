// Generated meshes for the tests of the unfolding and its writers: grid meshes whose vertices the
// tests place and find by (i, j) (a flat patch, an open cylinder, a torus), the seam and corner UV
// maps that unfold() takes on them, corner UVs made by hand on a flat mesh; and the directory where
// the tests write their files.

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_GRID_MESHES_H
#define SURFACE_MESH_CUT_GRAPH_TEST_GRID_MESHES_H

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace Surface_mesh_cut_graph_test {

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
    const double u = 2 * std::acos(-1.) * i / n;
    return Point_3(std::cos(u), std::sin(u), 2. * j / m);
  });
}

template <class TriangleMesh>
Grid<TriangleMesh> make_torus(int n, int m, double R = 3., double r = 1.)
{
  return make_grid<TriangleMesh>(n, m, true, true, [=](int i, int j) {
    const double pi = std::acos(-1.), u = 2 * pi * i / n, v = 2 * pi * j / m;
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
typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<Kernel::Point_2> >::const_type
corner_uv_map(const TriangleMesh& mesh)
{
  return get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), mesh);
}

/// A seam map of `grid` along its line i = 0 (a generator of the cylinder, a meridian of the torus)
/// and, when `with_line_j0`, along its line j = 0 too (a longitude of the torus).
template <class TriangleMesh>
typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<bool> >::const_type
seam_along_grid_lines(const Grid<TriangleMesh>& grid, bool with_line_j0)
{
  auto seam = no_seam(grid.mesh);
  for(int j = 0; j < grid.m; ++j) put(seam, grid.edge_between(0, j, 0, j + 1), true);
  if(with_line_j0)
    for(int i = 0; i < grid.n; ++i) put(seam, grid.edge_between(i, 0, i + 1, 0), true);
  return seam;
}

/// The corner UVs of a flat mesh of the plane z = 0 (such as `generate_strip()`): (x / 2 - 3, y / 2 - 1),
/// in a halfedge property map "h:uv" of `mesh`.
inline Surface_mesh::Property_map<Surface_mesh::Halfedge_index, Kernel::Point_2> planar_uv(Surface_mesh& mesh)
{
  auto uv = mesh.add_property_map<Surface_mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  for(auto h : halfedges(mesh))
  {
    const auto& p = mesh.point(target(h, mesh));
    uv[h] = Kernel::Point_2(p.x() / 2 - 3, p.y() / 2 - 1);
  }
  return uv;
}

/// The path of file `name` in the tests' output directory, which is created if missing.
inline std::string output_path(const std::string& name)
{
  std::filesystem::create_directories(SMCG_TEST_OUTPUT_DIR);
  return std::string(SMCG_TEST_OUTPUT_DIR) + "/" + name;
}

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_GRID_MESHES_H
