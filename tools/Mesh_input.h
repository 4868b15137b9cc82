// Reading of the input mesh for every sub-command of cut_graph: the file is read as a flat polygon
// soup first (Polygon_soup_reader.h), so that what a halfedge mesh cannot hold (non-manifold edges,
// bad indices, non-finite coordinates) gets a message that names the file, the element and the
// problem (Polygon_soup_checks.h); then the halfedge mesh is built directly from flat arrays.

#ifndef SMCG_TOOLS_MESH_INPUT_H
#define SMCG_TOOLS_MESH_INPUT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include "Command_registry.h"
#include "Polygon_soup_checks.h"
#include "Polygon_soup_reader.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace cut_graph_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;

/// What the reading may change on request.
struct Input_options
{
  /// Merge the points at the same position (`weld_tolerance` 0) or closer than `weld_tolerance`
  /// times the bounding-box diagonal, before the topology is read (weld_points).
  bool weld = false;
  double weld_tolerance = 0.;
  /// Split the non-manifold edges (build_soup_edges) and remove the degenerate and needle faces
  /// (pipeline_problems) instead of refusing them.
  bool repair = false;
};

/// What was noticed while reading, beside the mesh itself.
struct Input_notes
{
  std::size_t unreferenced_vertices = 0;   // dropped: used by no face
  std::size_t split_non_manifold_vertices = 0; // pinched vertices given one copy per fan of faces
  bool reoriented = false;
  std::size_t welded_points = 0;           // with Input_options::weld: point records merged into another
  std::size_t collapsed_faces = 0;         // with Input_options::weld: faces removed as two vertices merged
  std::size_t triangulated_faces = 0;      // read_pipeline_mesh: faces of more than three sides triangulated
  std::size_t split_non_manifold_edges = 0; // with Input_options::repair: edges of more than two faces split
  std::size_t removed_faces = 0;           // with Input_options::repair: degenerate and needle faces removed
  /// Boundary vertices of different components at the same point (coincident_boundary_points), or empty.
  std::string coincident_boundaries;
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

/// Builds `mesh` from `soup`, whose faces are consistently oriented around manifold edges and
/// vertices (what check_faces_and_points, build_soup_edges, split_non_manifold_points and
/// orient_faces give), with `edges` built on it: the halfedges, their next, opposite, target and
/// face are set directly, edge `e` of `edges` being edge `e` of the mesh. Cost: O(n), no search.
inline void build_surface_mesh(const Flat_polygon_soup& soup, const Soup_edges& edges, Surface_mesh& mesh)
{
  typedef Surface_mesh::Vertex_index Vertex_index;
  typedef Surface_mesh::Halfedge_index Halfedge_index;
  typedef Surface_mesh::Face_index Face_index;
  mesh.clear();
  mesh.reserve(soup.number_of_points(), edges.number_of_edges(), soup.number_of_faces());
  for(std::size_t p = 0; p < soup.number_of_points(); ++p)
    mesh.add_vertex(Point_3(soup.coordinates[3 * p], soup.coordinates[3 * p + 1], soup.coordinates[3 * p + 2]));
  for(std::size_t e = 0; e < edges.number_of_edges(); ++e)
    mesh.add_edge();
  for(std::size_t f = 0; f < soup.number_of_faces(); ++f)
    mesh.add_face();
  // Corner c is halfedge 2e + (c is the edge's second corner).
  auto halfedge_of_corner = [&](std::uint32_t c) {
    const std::uint32_t e = edges.edge_of_corner[c];
    return Halfedge_index(2 * e + (edges.edge_corner[2 * e] == c ? 0 : 1));
  };
  const std::vector<std::uint32_t>& v = soup.indices;
  for(std::size_t f = 0; f < soup.number_of_faces(); ++f)
  {
    const Face_index face(static_cast<Surface_mesh::size_type>(f));
    for(std::size_t c = soup.face_start[f]; c < soup.face_start[f + 1]; ++c)
    {
      const std::uint32_t next = edges.next_corner[c];
      const Halfedge_index h = halfedge_of_corner(static_cast<std::uint32_t>(c));
      mesh.set_target(h, Vertex_index(v[next]));
      mesh.set_face(h, face);
      mesh.set_next(h, halfedge_of_corner(next));
      mesh.set_halfedge(Vertex_index(v[next]), h);
    }
    mesh.set_halfedge(face, halfedge_of_corner(static_cast<std::uint32_t>(soup.face_start[f])));
  }
  // Border halfedges: opposite a boundary corner c, from the next corner's vertex to v[c]; each
  // boundary vertex has one outgoing border halfedge, the next of the border halfedge entering it.
  std::vector<Halfedge_index> border_out;
  for(std::size_t e = 0; e < edges.number_of_edges(); ++e)
  {
    if(edges.edge_corner[2 * e + 1] != Soup_edges::no_corner) continue;
    if(border_out.empty()) border_out.resize(soup.number_of_points());
    const std::uint32_t c = edges.edge_corner[2 * e];
    const Halfedge_index border(static_cast<Surface_mesh::size_type>(2 * e + 1));
    mesh.set_target(border, Vertex_index(v[c]));
    mesh.set_face(border, Face_index());
    mesh.set_halfedge(Vertex_index(v[c]), border);
    border_out[v[edges.next_corner[c]]] = border;
  }
  for(std::size_t e = 0; e < edges.number_of_edges() && !border_out.empty(); ++e)
    if(edges.edge_corner[2 * e + 1] == Soup_edges::no_corner)
    {
      const Halfedge_index border(static_cast<Surface_mesh::size_type>(2 * e + 1));
      mesh.set_next(border, border_out[v[edges.edge_corner[2 * e]]]);
    }
}

/// Reads, checks and repairs `path` into a flat soup ready for build_surface_mesh, with its edges.
/// On failure returns false and sets `error` to "<path>: <problem>". Cost: O(n).
inline bool read_checked_soup(const std::string& path, Flat_polygon_soup& soup, Soup_edges& edges,
                              std::string& error, Input_notes& notes, const Input_options& options = Input_options())
{
  const std::string extension = file_extension(path);
  if(extension != "off" && extension != "obj" && extension != "ply" && extension != "stl")
  {
    error = path + ": unsupported file format '" + extension + "' (expected .off, .obj, .ply or .stl)";
    return false;
  }
  std::string data;
  if(!read_whole_file(path, data))
  {
    error = path + ": cannot open the file";
    return false;
  }
  std::string problem;
  std::vector<std::uint32_t> original_index;
  if(!read_flat_polygon_soup(data, extension, soup, problem) || !check_faces_and_points(soup, problem))
  {
    error = path + ": " + problem;
    return false;
  }
  std::string().swap(data);
  std::vector<std::uint32_t> file_index;
  if(options.weld)
  {
    const Weld_notes weld = weld_points(soup, options.weld_tolerance, file_index);
    notes.welded_points = weld.merged_points;
    notes.collapsed_faces = weld.collapsed_faces;
    if(soup.number_of_faces() == 0)
    {
      error = path + ": the mesh is empty after the weld (every face had two vertices merged)";
      return false;
    }
  }
  notes.unreferenced_vertices = remove_unreferenced_points(soup, original_index);
  if(options.weld) // the messages name the points of the file
  {
    for(std::uint32_t& i : original_index) i = file_index[i];
  }
  std::size_t* split_edges = options.repair ? &notes.split_non_manifold_edges : nullptr;
  if(!build_soup_edges(soup, original_index, edges, problem, split_edges))
  {
    error = path + ": " + problem;
    return false;
  }
  notes.split_non_manifold_vertices = split_non_manifold_points(soup, edges, original_index);
  if(!orient_faces(soup, edges, notes.reoriented, problem))
  {
    error = path + ": " + problem;
    return false;
  }
  if(notes.reoriented)
  {
    std::size_t again = 0; // cannot fail: the same edges, split the same way
    build_soup_edges(soup, original_index, edges, problem, options.repair ? &again : nullptr);
  }
  notes.coincident_boundaries = coincident_boundary_points(soup, edges, original_index);
  return true;
}

/// Reads `path` (OFF, OBJ, PLY, STL) into `mesh`. On failure returns false and sets `error` to
/// "<path>: <problem>", the problem naming the face, vertex or edge. Accepts any polygon mesh that
/// is an oriented 2-manifold (with or without boundary). Repairs, reported in `notes`: vertices
/// used by no face are dropped, pinched vertices are split (one copy per fan of faces), faces are
/// reoriented consistently when needed. Cost: O(n) time, flat arrays (no node-based containers).
inline bool read_input_mesh(const std::string& path, Surface_mesh& mesh, std::string& error,
                            Input_notes* notes = nullptr, const Input_options& options = Input_options())
{
  Flat_polygon_soup soup;
  Soup_edges edges;
  Input_notes found;
  if(!read_checked_soup(path, soup, edges, error, found, options))
    return false;
  build_surface_mesh(soup, edges, mesh);
  if(notes)
    *notes = found;
  return true;
}

/// Removes the faces of zero area (PMP::remove_degenerate_faces) and the needles and caps (the
/// experimental PMP::remove_almost_degenerate_faces: edges 1000 times shorter than the longest of
/// their face, or an angle above 179.9 degrees), then compacts the mesh. Returns how many faces
/// went. Cost: about O(n log n).
inline std::size_t remove_degenerate_and_needle_faces(Surface_mesh& mesh)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const std::size_t before = mesh.number_of_faces();
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  PMP::experimental::remove_almost_degenerate_faces(mesh, std::cos(179.9 * CGAL_PI / 180.), 1000., 0.);
  mesh.collect_garbage();
  return before - std::min(before, std::size_t(mesh.number_of_faces()));
}

/// Two edges between the same two points, as a message, or empty. The split of non-manifold edges
/// makes them (a face beyond two keeps its copy of the edge when the faces around each end are still
/// one fan: two triangles each twice on one edge, or a copy inside a surface), and so does the
/// triangulation of a polygon whose diagonal is already an edge. Neither CGAL's repairs
/// (PMP::remove_degenerate_faces) nor the pipeline takes such a mesh. Cost: O(n) plus a sort of each
/// vertex's neighbours.
inline std::string edge_between_the_same_points(const Surface_mesh& mesh, const Input_notes& notes)
{
  const auto twice = CGAL::Surface_mesh_cut_graph::internal::vertices_joined_twice(mesh);
  if(twice.first == twice.second)
    return std::string();
  std::ostringstream message;
  message.precision(17);
  message << (notes.split_non_manifold_edges > 0 ? "splitting the non-manifold edges" : "triangulating the polygons")
          << " left two edges between the points (" << mesh.point(Surface_mesh::Vertex_index(twice.first))
          << ") and (" << mesh.point(Surface_mesh::Vertex_index(twice.second)) << ")"
          << (notes.split_non_manifold_edges > 0 ? ": faces on the same three points (the same triangle twice?) meet there"
                                                 : ": a polygon's diagonal is an edge of other faces");
  return message.str();
}

/// What keeps the main job from taking `mesh` (as read_input_mesh gave it, with its `notes`), at most
/// `maximum` messages: boundary vertices of two components at the same point (a CAD export of
/// patches: the message proposes --weld, since without the weld the atlas would tear the surface
/// apart), then what check_mesh finds, each component on its own (manifold vertices, no degenerate
/// faces), once the faces of more than three sides are triangulated in place (PMP::triangulate_faces,
/// each face in its best-fitting plane; counted in `notes.triangulated_faces`). With `options.repair`
/// the degenerate and needle faces are removed first (remove_degenerate_and_needle_faces, counted in
/// `notes.removed_faces`); without it, a degenerate face gets a message proposing --repair. Two edges
/// between the same points left by the split of non-manifold edges or by the triangulation
/// (edge_between_the_same_points) is the only message then.
inline std::vector<std::string> pipeline_problems(Surface_mesh& mesh, Input_notes& notes, std::size_t maximum,
                                                  const Input_options& options = Input_options())
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<std::string> problems;
  if(!notes.coincident_boundaries.empty())
    problems.push_back(notes.coincident_boundaries);
  std::size_t polygons = 0;
  for(Surface_mesh::Face_index f : faces(mesh))
    if(mesh.degree(f) > 3) ++polygons;
  if(polygons > 0)
    PMP::triangulate_faces(mesh);
  notes.triangulated_faces = polygons;
  // A polygon that triangulate_faces could not split (its corners collinear or coincident) stays:
  // CGAL's repairs and checks require triangles.
  for(Surface_mesh::Face_index f : faces(mesh))
    if(mesh.degree(f) > 3)
    {
      std::ostringstream message;
      message.precision(17);
      message << "face " << std::size_t(f) << " has " << mesh.degree(f) << " corners and cannot be triangulated "
              << "(they are collinear or coincide, first at (" << mesh.point(mesh.target(mesh.halfedge(f))) << "))";
      problems.push_back(message.str());
      return problems;
    }
  if(notes.split_non_manifold_edges > 0 || polygons > 0)
  {
    const std::string twice = edge_between_the_same_points(mesh, notes);
    if(!twice.empty()) // not a polygon mesh: CGAL's repairs would stop on an assertion
    {
      problems.push_back(twice);
      return problems;
    }
  }
  if(options.repair)
    notes.removed_faces = remove_degenerate_and_needle_faces(mesh);
  bool degenerate = false;
  for(const auto& problem : CGAL::Surface_mesh_cut_graph::check_mesh(mesh, false, maximum))
  {
    degenerate = degenerate || problem.kind == CGAL::Surface_mesh_cut_graph::Mesh_problem::degenerate_face;
    if(problems.size() < maximum)
      problems.push_back(problem.message);
  }
  if(degenerate && !options.repair)
    problems.push_back("--repair removes degenerate faces");
  return problems;
}

/// Reads a mesh for the main job: read_input_mesh (with `options`), then pipeline_problems; on a
/// problem returns false and sets `error` to "<path>: <problems>".
inline bool read_pipeline_mesh(const std::string& path, Surface_mesh& mesh, std::string& error,
                               const Input_options& options = Input_options(), Input_notes* notes = nullptr)
{
  Input_notes found;
  if(!read_input_mesh(path, mesh, error, &found, options))
    return false;
  const std::vector<std::string> problems = pipeline_problems(mesh, found, 3, options);
  if(notes) *notes = found;
  if(problems.empty())
    return true;
  error = path + ": ";
  for(std::size_t i = 0; i < problems.size(); ++i)
    error += (i > 0 ? "; " : "") + problems[i];
  return false;
}

/// Declares --weld[=TOLERANCE] on `app`: a flag with an optional value (CLI11 flags never take the
/// next argument, so `--weld MESH` keeps MESH); given, it sets `options.weld` and, with a value,
/// `options.weld_tolerance`. A tolerance outside [0, 1) is a usage error, found while parsing.
inline CLI::Option* declare_weld_option(CLI::App& app, Input_options& options, const std::string& description)
{
  const std::string no_value = "true"; // CLI11's value of a flag given without one
  return app.add_flag("--weld", description)
    ->disable_flag_override(false)
    ->check(checked_by([&options, no_value](const std::string& text) {
      options.weld = true;
      if(text == no_value) return;
      std::size_t used = 0;
      double t = -1.;
      try { t = std::stod(text, &used); } catch(const std::exception&) { used = 0; }
      if(used == 0 || used != text.size() || !(t >= 0. && t < 1.))
        throw Usage_error("--weld=TOLERANCE needs a number in [0, 1), not '" + text + "'");
      options.weld_tolerance = t;
    }, ""));
}

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_MESH_INPUT_H
