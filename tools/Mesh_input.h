// Reading of the input mesh for every sub-command of cut_graph: the file is read as a polygon soup
// first, so that what a halfedge mesh cannot hold (non-manifold edges, bad indices, non-finite
// coordinates) gets a message that names the file, the element and the problem.

#ifndef SMCG_TOOLS_MESH_INPUT_H
#define SMCG_TOOLS_MESH_INPUT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace cut_graph_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;

/// What was noticed while reading, beside the mesh itself.
struct Input_notes
{
  std::size_t unreferenced_vertices = 0;   // dropped: used by no face
  std::size_t split_non_manifold_vertices = 0; // pinched vertices given one copy per fan of faces
  bool reoriented = false;
};

inline std::string file_extension(const std::string& path)
{
  const std::size_t dot = path.rfind('.');
  if(dot == std::string::npos)
    return "";
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// Drops the points that no polygon uses and renumbers the polygons; returns how many were dropped.
inline std::size_t remove_unreferenced_points(std::vector<Point_3>& points,
                                              std::vector<std::vector<std::size_t> >& polygons)
{
  std::vector<std::size_t> new_index(points.size(), std::size_t(-1));
  std::vector<Point_3> kept;
  for(auto& polygon : polygons)
    for(std::size_t& v : polygon)
    {
      if(new_index[v] == std::size_t(-1))
      {
        new_index[v] = kept.size();
        kept.push_back(points[v]);
      }
      v = new_index[v];
    }
  const std::size_t dropped = points.size() - kept.size();
  points.swap(kept);
  return dropped;
}

/// Gives each pinched (non-manifold) vertex one copy per fan of faces around it, as
/// CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices does on a mesh. A fan is a set of
/// polygon corners at the vertex connected through shared edges. Returns the number of copies made.
inline std::size_t split_non_manifold_points(std::vector<Point_3>& points,
                                             std::vector<std::vector<std::size_t> >& polygons)
{
  // Corners (polygon, position); corners at the same vertex that share an edge are in one fan.
  std::vector<std::pair<std::size_t, std::size_t> > corners;
  std::vector<std::size_t> first_corner(polygons.size() + 1, 0);
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    first_corner[f + 1] = first_corner[f] + polygons[f].size();
    for(std::size_t i = 0; i < polygons[f].size(); ++i)
      corners.emplace_back(f, i);
  }
  CGAL::Surface_mesh_cut_graph::internal::Disjoint_sets fans(corners.size());
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> corner_of_edge_end; // (vertex, other end)
  for(std::size_t c = 0; c < corners.size(); ++c)
  {
    const auto& polygon = polygons[corners[c].first];
    const std::size_t n = polygon.size(), i = corners[c].second;
    const std::size_t v = polygon[i];
    for(std::size_t other : {polygon[(i + 1) % n], polygon[(i + n - 1) % n]})
    {
      auto inserted = corner_of_edge_end.emplace(std::make_pair(v, other), c);
      if(!inserted.second)
        fans.unite(inserted.first->second, c);
    }
  }
  std::vector<std::size_t> fan_vertex(corners.size(), std::size_t(-1)); // by fan root
  std::vector<bool> vertex_used(points.size(), false);
  std::size_t copies = 0;
  for(std::size_t c = 0; c < corners.size(); ++c)
  {
    const std::size_t root = fans.find(c);
    std::size_t& v = polygons[corners[c].first][corners[c].second];
    if(fan_vertex[root] == std::size_t(-1))
    {
      if(vertex_used[v])
      {
        points.push_back(points[v]); // a second fan at v: a new vertex for it
        fan_vertex[root] = points.size() - 1;
        ++copies;
      }
      else
      {
        vertex_used[v] = true;
        fan_vertex[root] = v;
      }
    }
    v = fan_vertex[root];
  }
  return copies;
}

/// Reads `path` (OFF, OBJ, PLY, STL) into `mesh`. On failure returns false and sets `error` to
/// "<path>: <problem>". Accepts any polygon mesh that is an oriented 2-manifold (with or without
/// boundary). Repairs, reported in `notes`: vertices used by no face are dropped, pinched vertices
/// are split (one copy per fan of faces), faces are reoriented consistently when needed.
inline bool read_input_mesh(const std::string& path, Surface_mesh& mesh, std::string& error,
                            Input_notes* notes = nullptr)
{
  const std::string extension = file_extension(path);
  if(extension != "off" && extension != "obj" && extension != "ply" && extension != "stl")
  {
    error = path + ": unsupported file format '" + extension + "' (expected .off, .obj, .ply or .stl)";
    return false;
  }
  if(!std::ifstream(path).good())
  {
    error = path + ": cannot open the file";
    return false;
  }
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  bool read = false;
  try
  {
    read = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  }
  catch(const std::exception& e)
  {
    error = path + ": cannot parse the file (" + e.what() + ")";
    return false;
  }
  if(!read)
  {
    error = path + ": cannot parse the file as " + extension;
    return false;
  }
  if(polygons.empty())
  {
    error = path + ": the mesh is empty (no faces)";
    return false;
  }
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const auto& polygon = polygons[f];
    if(polygon.size() < 3)
    {
      error = path + ": face " + std::to_string(f) + " has " + std::to_string(polygon.size()) +
              " vertices (at least 3 needed)";
      return false;
    }
    for(std::size_t i = 0; i < polygon.size(); ++i)
    {
      if(polygon[i] >= points.size())
      {
        error = path + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(polygon[i]) +
                " but the file has " + std::to_string(points.size()) + " vertices";
        return false;
      }
      for(std::size_t j = i + 1; j < polygon.size(); ++j)
        if(polygon[i] == polygon[j])
        {
          error = path + ": face " + std::to_string(f) + " is degenerate (vertex " +
                  std::to_string(polygon[i]) + " appears twice)";
          return false;
        }
    }
  }
  for(std::size_t v = 0; v < points.size(); ++v)
  {
    const Point_3& p = points[v];
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
    {
      error = path + ": vertex " + std::to_string(v) + " has a non-finite coordinate";
      return false;
    }
  }
  // Non-manifold edges: an undirected edge in more than two faces.
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_use;
  for(const auto& polygon : polygons)
    for(std::size_t i = 0; i < polygon.size(); ++i)
    {
      std::size_t a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      if(a > b) std::swap(a, b);
      if(++edge_use[std::make_pair(a, b)] == 3)
      {
        error = path + ": edge (" + std::to_string(a) + ", " + std::to_string(b) +
                ") is shared by more than two faces (non-manifold edge)";
        return false;
      }
    }
  const std::size_t unreferenced = remove_unreferenced_points(points, polygons);
  const std::size_t split = split_non_manifold_points(points, polygons);
  bool reoriented = false;
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
  {
    const std::size_t original_points = points.size();
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons);
    if(points.size() != original_points)
    {
      error = path + ": the surface is not orientable (" +
              std::to_string(points.size() - original_points) +
              " vertices would have to be duplicated to orient its faces consistently)";
      return false;
    }
    reoriented = true;
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    {
      error = path + ": the faces do not form an oriented 2-manifold";
      return false;
    }
  }
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if(notes)
  {
    notes->unreferenced_vertices = unreferenced;
    notes->split_non_manifold_vertices = split;
    notes->reoriented = reoriented;
  }
  return true;
}

/// Checks that `mesh` can go through the cut-graph pipeline (triangles only, manifold vertices,
/// no degenerate faces, one connected component). On failure returns false and sets `error`.
inline bool check_pipeline_input(const std::string& path, const Surface_mesh& mesh, std::string& error)
{
  const auto problems = CGAL::Surface_mesh_cut_graph::check_mesh(mesh, true, 3);
  if(problems.empty())
    return true;
  error = path + ": ";
  for(std::size_t i = 0; i < problems.size(); ++i)
    error += (i > 0 ? "; " : "") + problems[i].message;
  return false;
}

/// Reads and checks a mesh for the pipeline: read_input_mesh, then faces with more than three sides
/// are triangulated (PMP::triangulate_faces, each face in its best-fitting plane; `triangulated`
/// receives how many), then check_pipeline_input (a face that could not be triangulated is reported
/// there).
inline bool read_pipeline_mesh(const std::string& path, Surface_mesh& mesh, std::string& error,
                               std::size_t* triangulated = nullptr)
{
  if(!read_input_mesh(path, mesh, error))
    return false;
  std::size_t polygons = 0;
  for(Surface_mesh::Face_index f : faces(mesh))
    if(mesh.degree(f) > 3) ++polygons;
  if(polygons > 0)
    CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
  if(triangulated) *triangulated = polygons;
  return check_pipeline_input(path, mesh, error);
}

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_MESH_INPUT_H
