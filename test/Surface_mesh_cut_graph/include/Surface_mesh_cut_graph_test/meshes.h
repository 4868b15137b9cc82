// Test and benchmark utilities: generated meshes of chosen genus and boundary count, and access to
// CGAL's data set (extracted into the build tree by CMake from libcgal-demo's data.tar.gz).

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_MESHES_H
#define SURFACE_MESH_CUT_GRAPH_TEST_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <dirent.h>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace Surface_mesh_cut_graph_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;

/// Number of cells of the generated plate: 3 x (2g + 1) unit cells with g of them removed
/// (genus g > 0), or a solid 3 x 3 block (genus 0).
inline int plate_columns(int genus) { return genus > 0 ? 2 * genus + 1 : 3; }
inline bool is_hole_cell(int genus, int row, int column) { return genus > 0 && row == 1 && column % 2 == 1; }

/// A closed surface of genus `genus`: the boundary of a plate of thickness 1 made of 3 x (2g+1)
/// unit cells with g cells removed, each unit square subdivided `resolution` x `resolution` and
/// split into triangles, then Taubin-smoothed so that it is not piecewise flat. `boundaries` holes
/// are punched in the top and bottom faces of cells, spread along the plate (each hole removes
/// the central half of a cell face, so `resolution >= 4` is needed when `boundaries > 0`).
/// Vertices: about (18 g + 14) resolution^2 (g >= 1); 30 resolution^2 for g = 0.
inline Surface_mesh generate_surface(int genus, int boundaries, int resolution)
{
  if(genus < 0 || boundaries < 0 || resolution < 1)
    throw std::invalid_argument("generate_surface: genus, boundaries >= 0 and resolution >= 1 needed");
  if(boundaries > 0 && resolution < 4)
    throw std::invalid_argument("generate_surface: holes need resolution >= 4");
  const int rows = 3, columns = plate_columns(genus), n = resolution;
  auto is_solid = [&](int r, int c) {
    return r >= 0 && r < rows && c >= 0 && c < columns && !is_hole_cell(genus, r, c);
  };

  // Hole sites: (cell, top or bottom), spread over the cells.
  std::vector<std::array<int, 3>> sites; // row, column, top (1) / bottom (0)
  for(int side = 1; side >= 0; --side)
    for(int c = 0; c < columns; ++c)
      for(int r = 0; r < rows; r += 2)
        sites.push_back({r, c, side});
  for(int c = 0; c < columns; ++c)
    if(is_solid(1, c))
      for(int side = 1; side >= 0; --side)
        sites.push_back({1, c, side});
  if(static_cast<std::size_t>(boundaries) > sites.size())
    throw std::invalid_argument("generate_surface: too many boundaries for this genus");
  std::vector<std::array<int, 3>> holes;
  for(int k = 0; k < boundaries; ++k)
    holes.push_back(sites[(static_cast<std::size_t>(k) * sites.size()) / boundaries]);
  auto is_punched = [&](int r, int c, int side, int i, int j) {
    const int low = n / 4, high = n - n / 4;
    if(i < low || i >= high || j < low || j >= high)
      return false;
    return std::find(holes.begin(), holes.end(), std::array<int, 3>{r, c, side}) != holes.end();
  };

  Surface_mesh mesh;
  std::unordered_map<std::uint64_t, Surface_mesh::Vertex_index> lattice;
  auto vertex = [&](int X, int Y, int Z) {
    const std::uint64_t key = (std::uint64_t(X) << 42) | (std::uint64_t(Y) << 21) | std::uint64_t(Z);
    auto it = lattice.find(key);
    if(it != lattice.end())
      return it->second;
    auto v = mesh.add_vertex(Point_3(double(X) / n, double(Y) / n, double(Z) / n));
    lattice.emplace(key, v);
    return v;
  };
  // A quad given counter-clockwise as seen from outside, split along its first diagonal.
  auto quad = [&](std::array<int, 3> a, std::array<int, 3> b, std::array<int, 3> c, std::array<int, 3> d) {
    auto va = vertex(a[0], a[1], a[2]), vb = vertex(b[0], b[1], b[2]);
    auto vc = vertex(c[0], c[1], c[2]), vd = vertex(d[0], d[1], d[2]);
    mesh.add_face(va, vb, vc);
    mesh.add_face(va, vc, vd);
  };

  for(int r = 0; r < rows; ++r)
    for(int c = 0; c < columns; ++c)
    {
      if(!is_solid(r, c))
        continue;
      const int X0 = c * n, Y0 = r * n;
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j)
        {
          const int x = X0 + i, y = Y0 + j;
          if(!is_punched(r, c, 1, i, j))
            quad({x, y, n}, {x + 1, y, n}, {x + 1, y + 1, n}, {x, y + 1, n});
          if(!is_punched(r, c, 0, i, j))
            quad({x, y, 0}, {x, y + 1, 0}, {x + 1, y + 1, 0}, {x + 1, y, 0});
        }
      for(int i = 0; i < n; ++i)
        for(int k = 0; k < n; ++k)
        {
          if(!is_solid(r, c + 1)) // wall facing +x
          {
            const int x = X0 + n, y = Y0 + i;
            quad({x, y, k}, {x, y + 1, k}, {x, y + 1, k + 1}, {x, y, k + 1});
          }
          if(!is_solid(r, c - 1)) // wall facing -x
          {
            const int x = X0, y = Y0 + i;
            quad({x, y, k}, {x, y, k + 1}, {x, y + 1, k + 1}, {x, y + 1, k});
          }
          if(!is_solid(r + 1, c)) // wall facing +y
          {
            const int x = X0 + i, y = Y0 + n;
            quad({x, y, k}, {x, y, k + 1}, {x + 1, y, k + 1}, {x + 1, y, k});
          }
          if(!is_solid(r - 1, c)) // wall facing -y
          {
            const int x = X0 + i, y = Y0;
            quad({x, y, k}, {x + 1, y, k}, {x + 1, y, k + 1}, {x, y, k + 1});
          }
        }
    }

  // Taubin smoothing (lambda / mu steps): rounds the box edges without shrinking the plate.
  const int iterations = std::min(2 * n, 40);
  std::vector<Point_3> next(mesh.number_of_vertices());
  for(int it = 0; it < 2 * iterations; ++it)
  {
    const double factor = (it % 2 == 0) ? 0.5 : -0.53;
    for(auto v : mesh.vertices())
    {
      double x = 0, y = 0, z = 0;
      int count = 0;
      for(auto w : mesh.vertices_around_target(mesh.halfedge(v)))
      {
        const Point_3& q = mesh.point(w);
        x += q.x(); y += q.y(); z += q.z();
        ++count;
      }
      const Point_3& p = mesh.point(v);
      next[v.idx()] = Point_3(p.x() + factor * (x / count - p.x()), p.y() + factor * (y / count - p.y()),
                              p.z() + factor * (z / count - p.z()));
    }
    for(auto v : mesh.vertices())
      mesh.point(v) = next[v.idx()];
  }
  return mesh;
}

/// The resolution that gives about `target_vertices` vertices for `generate_surface(genus, ...)`.
inline int resolution_for_vertices(int genus, double target_vertices)
{
  const double per_square = genus > 0 ? 18. * genus + 14. : 30.; // unit squares of the surface
  return std::max(4, static_cast<int>(std::lround(std::sqrt(target_vertices / per_square))));
}

/// A flat strip [0, length] x [0, width] of unit squares in the plane z = 0, each split along its
/// diagonal from (i, j) to (i + 1, j + 1): corner angles of 45 and 90 degrees. Vertex (i, j) has
/// index i (width + 1) + j.
inline Surface_mesh generate_strip(int length, int width)
{
  Surface_mesh mesh;
  std::vector<Surface_mesh::Vertex_index> v;
  for(int i = 0; i <= length; ++i)
    for(int j = 0; j <= width; ++j) v.push_back(mesh.add_vertex(Point_3(i, j, 0)));
  auto at = [&](int i, int j) { return v[std::size_t(i * (width + 1) + j)]; };
  for(int i = 0; i < length; ++i)
    for(int j = 0; j < width; ++j)
    {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

/// Two triangles that share only their vertex 0 (a bow tie): a pinched, non-manifold vertex.
inline Surface_mesh bow_tie()
{
  Surface_mesh mesh;
  const auto a = mesh.add_vertex(Point_3(0, 0, 0));
  const auto b = mesh.add_vertex(Point_3(1, 0, 0)), c = mesh.add_vertex(Point_3(1, 1, 0));
  const auto d = mesh.add_vertex(Point_3(-1, 0, 0)), e = mesh.add_vertex(Point_3(-1, -1, 0));
  mesh.add_face(a, b, c);
  mesh.add_face(a, d, e);
  return mesh;
}

/// Copies a mesh into another FaceGraph model (e.g. Polyhedron_3) for typed tests.
template <class TriangleMesh>
TriangleMesh convert(const Surface_mesh& mesh)
{
  TriangleMesh result;
  CGAL::copy_face_graph(mesh, result);
  return result;
}
template <>
inline Surface_mesh convert<Surface_mesh>(const Surface_mesh& mesh) { return mesh; }

/// The directory of CGAL's data set meshes in the build tree.
inline std::string cgal_data_directory() { return SMCG_CGAL_DATA_DIR; }

/// Path of a mesh of CGAL's data set; throws if the file is missing (missing data is a failure).
inline std::string cgal_data_path(const std::string& name)
{
  const std::string path = cgal_data_directory() + "/" + name;
  if(FILE* file = std::fopen(path.c_str(), "r"))
  {
    std::fclose(file);
    return path;
  }
  throw std::runtime_error("CGAL data set file missing: " + path + " (install libcgal-demo)");
}

/// Every mesh file (.off, .obj, .ply, .stl) of CGAL's data set, sorted; throws if there are none.
inline std::vector<std::string> cgal_mesh_names()
{
  std::vector<std::string> names;
  if(DIR* directory = opendir(cgal_data_directory().c_str()))
  {
    while(dirent* entry = readdir(directory))
    {
      const std::string name = entry->d_name;
      const std::size_t dot = name.rfind('.');
      if(dot == std::string::npos)
        continue;
      const std::string extension = name.substr(dot + 1);
      if(extension == "off" || extension == "obj" || extension == "ply" || extension == "stl")
        names.push_back(name);
    }
    closedir(directory);
  }
  if(names.empty())
    throw std::runtime_error("CGAL data set not found in " + cgal_data_directory());
  std::sort(names.begin(), names.end());
  return names;
}

/// Reads a mesh file with CGAL's readers; false when it cannot be read as a polygon mesh.
template <class TriangleMesh>
bool read_mesh(const std::string& path, TriangleMesh& mesh)
{
  return CGAL::IO::read_polygon_mesh(path, mesh) && !faces(mesh).empty();
}

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_MESHES_H
