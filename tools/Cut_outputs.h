// The files of the main job beside the report: the unfolded mesh in the format its name asks for
// (OBJ with a material and a checkerboard texture, PLY, glTF), the cut, the pictures and the 3D view.
// Every file goes through one Output_files set.

#ifndef SMCG_TOOLS_CUT_OUTPUTS_H
#define SMCG_TOOLS_CUT_OUTPUTS_H

#include "Command_registry.h"
#include "Gltf_output.h"
#include "Output_files.h"
#include "Raster_output.h"

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/IO/internal/Uv_split_mesh.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_cut_views.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_obj.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_ply.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolding_svg.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_surface_view_svg.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace cut_graph_tool {

/// The formats of `-o`, chosen by the file's extension.
enum class Mesh_format { obj, ply, gltf, glb };

/// \throws Usage_error for an extension that is none of .obj, .ply, .gltf, .glb (any case).
inline Mesh_format mesh_format_of(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if(extension == ".obj") return Mesh_format::obj;
  if(extension == ".ply") return Mesh_format::ply;
  if(extension == ".gltf") return Mesh_format::gltf;
  if(extension == ".glb") return Mesh_format::glb;
  throw Usage_error("-o " + path + ": the format is chosen by the extension, one of .obj, .ply, .gltf, .glb");
}

/// `path` without its extension, followed by `suffix` ("out/a.obj", ".mtl" -> "out/a.mtl").
inline std::string sibling_path(const std::string& path, const std::string& suffix)
{
  std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

inline std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

/// What the pictures and 3D views know of the cut beyond the mesh and its UVs.
struct Cut_views
{
  /// The schema side of each halfedge of the refined mesh, by halfedge index (`seam_side_labels()`);
  /// empty when unknown (an atlas): the seam is then found from the UVs.
  std::vector<CGAL::Surface_mesh_cut_graph::Boundary_label> side_labels;
  std::vector<std::string> legend;
  std::vector<double> face_stretch; ///< per face index, empty for no stretch colouring
  std::vector<double> vertex_field; ///< f per vertex index of the refined mesh (the 3D view)
  std::string reeb_svg;             ///< the picture of the Reeb graph, when asked for
};

/// The unfolded mesh `refined` with corner UVs `uv` (in [0, 1]^2) in the format of `path`, and the
/// checkerboard texture its material names (`NAME_checker.png`; for OBJ also `NAME.mtl`).
template <class Mesh, class UVMap>
void write_unfolded_mesh(Output_files& files, const std::string& path, const Mesh& refined, UVMap uv)
{
  namespace IO = CGAL::Surface_mesh_cut_graph::IO;
  const Mesh_format format = mesh_format_of(path);
  const std::string texture = sibling_path(path, "_checker.png");
  if(format == Mesh_format::obj)
  {
    const std::string material = sibling_path(path, ".mtl");
    files.write(path, [&](std::ostream& out) { IO::write_textured_obj(out, refined, uv, {file_name(material)}); });
    files.write(material, [&](std::ostream& out) { IO::write_texture_material(out, "unfolding", file_name(texture)); });
  }
  else if(format == Mesh_format::ply)
    files.write(path, [&](std::ostream& out) { IO::write_unfolded_ply(out, refined, uv, file_name(texture)); });
  else
  {
    const auto split = CGAL::Surface_mesh_cut_graph::internal::make_uv_split_mesh(refined, uv);
    Gltf_mesh mesh;
    std::vector<typename Mesh::Point> points(refined.points().begin(), refined.points().end());
    for(std::size_t i = 0; i < split.uv.size(); ++i)
    {
      const auto& p = points[split.source_vertex[i]];
      mesh.positions.insert(mesh.positions.end(), {float(p.x()), float(p.y()), float(p.z())});
      // glTF's texture origin is the image's top left: v is flipped.
      mesh.texcoords.insert(mesh.texcoords.end(), {float(split.uv[i][0]), float(1. - split.uv[i][1])});
    }
    for(const auto& t : split.triangles)
      mesh.indices.insert(mesh.indices.end(), {std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])});
    mesh.texture_uri = file_name(texture);
    files.write(path, [&](std::ostream& out) { write_gltf(out, mesh, format == Mesh_format::glb); });
  }
  files.write(texture, [](std::ostream& out) { write_checkerboard_png(out); });
}

/// The L2 stretch of each face of `refined` (Sander et al. 2001: sqrt((|J_u|^2 + |J_v|^2) / 2) for the
/// Jacobian J of the map from UV to 3D), scaled as `compute_distortion()` scales the whole map (UV
/// area = 3D area), by face index; infinite for a face of zero UV area. Cost: O(F).
template <class Mesh, class UVMap>
std::vector<double> face_stretches(const Mesh& refined, UVMap uv)
{
  std::vector<double> stretch(refined.number_of_faces(), 0.);
  double area_3d = 0, area_uv = 0;
  for(auto f : faces(refined))
  {
    const auto h = halfedge(f, refined);
    const auto q1 = refined.point(target(h, refined)), q2 = refined.point(target(next(h, refined), refined)),
               q3 = refined.point(target(prev(h, refined), refined));
    const auto p1 = get(uv, h), p2 = get(uv, next(h, refined)), p3 = get(uv, prev(h, refined));
    const auto e1 = q2 - q1, e2 = q3 - q1;
    const double d1x = p2.x() - p1.x(), d1y = p2.y() - p1.y(), d2x = p3.x() - p1.x(), d2y = p3.y() - p1.y();
    const double det = d1x * d2y - d2x * d1y;
    const double cx = e1.y() * e2.z() - e1.z() * e2.y(), cy = e1.z() * e2.x() - e1.x() * e2.z(),
                 cz = e1.x() * e2.y() - e1.y() * e2.x();
    area_3d += 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    area_uv += 0.5 * std::abs(det);
    if(det == 0.) { stretch[std::size_t(f)] = std::numeric_limits<double>::infinity(); continue; }
    const auto ju = (e1 * d2y - e2 * d1y) / det, jv = (e2 * d1x - e1 * d2x) / det;
    stretch[std::size_t(f)] = std::sqrt(0.5 * (ju.squared_length() + jv.squared_length()));
  }
  const double scale = area_3d > 0 ? std::sqrt(area_uv / area_3d) : 1.;
  for(double& s : stretch) s *= scale;
  return stretch;
}

/// A colour ramp for the stretch of a face: 1 (no stretch) light yellow, 4 and more dark purple, on a
/// logarithmic scale.
inline std::string stretch_colour(double stretch)
{
  static const double stops[3][3] = {{255, 247, 188}, {236, 112, 20}, {84, 39, 143}};
  double t = std::isfinite(stretch) && stretch > 1. ? std::min(1., std::log(stretch) / std::log(4.)) : 0.;
  if(!std::isfinite(stretch)) t = 1.;
  const int k = t < 0.5 ? 0 : 1;
  const double s = t < 0.5 ? 2 * t : 2 * t - 1;
  char colour[8];
  std::snprintf(colour, sizeof colour, "#%02x%02x%02x", int(stops[k][0] + s * (stops[k + 1][0] - stops[k][0])),
                int(stops[k][1] + s * (stops[k + 1][1] - stops[k][1])), int(stops[k][2] + s * (stops[k + 1][2] - stops[k][2])));
  return colour;
}

/// The picture of the unfolding as SVG text: the schema's sides in their colours and names when the
/// labels are known (else the seam in red, input boundaries in blue), the legend, the stretch colours.
template <class Mesh, class UVMap>
std::string unfolding_svg(const Mesh& refined, UVMap uv, const Cut_views& views)
{
  namespace IO = CGAL::Surface_mesh_cut_graph::IO;
  typedef typename Mesh::Halfedge_index Halfedge_index;
  typedef typename Mesh::Face_index Face_index;
  IO::Svg_options options;
  options.legend = views.legend;
  std::ostringstream out;
  out.precision(6);
  auto face_colour = [&](Face_index f) {
    return views.face_stretch.empty() ? std::string() : stretch_colour(views.face_stretch[std::size_t(f)]);
  };
  if(views.side_labels.empty())
  {
    const auto seam = IO::make_seam_edge_colours(refined, uv);
    auto style = [&](Halfedge_index h) {
      IO::Svg_side_style s;
      s.colour = seam(h);
      s.is_input_boundary = is_border(opposite(h, refined), refined);
      return s;
    };
    IO::write_unfolding_svg(out, refined, uv, style, face_colour, options);
  }
  else
    IO::write_unfolding_svg(out, refined, uv,
                            [&](Halfedge_index h) { return IO::schema_side_style(views.side_labels[std::size_t(h)]); },
                            face_colour, options);
  return out.str();
}

/// The cut as OBJ: grouped by curve with its `.mtl` (`NAME.mtl`) when the labels are known, else as
/// the plain polylines of the cut-graph.
template <class Mesh, class Polylines>
void write_cut_obj(Output_files& files, const std::string& path, const Mesh& refined, const Cut_views& views,
                   const Polylines& polylines)
{
  namespace IO = CGAL::Surface_mesh_cut_graph::IO;
  if(views.side_labels.empty())
  {
    files.write(path, [&](std::ostream& out) { IO::write_polylines_obj(out, polylines); });
    return;
  }
  auto labels = boost::make_function_property_map<typename Mesh::Halfedge_index>(
    [&](typename Mesh::Halfedge_index h) { return views.side_labels[std::size_t(h)]; });
  const std::string material = sibling_path(path, ".mtl");
  files.write(path, [&](std::ostream& out) { IO::write_labelled_cut_obj(out, refined, labels, file_name(material)); });
  files.write(material, [&](std::ostream& out) { IO::write_cut_materials(out, refined, labels); });
}

/// The side labels of `views` as a readable halfedge property map (unset labels when unknown).
template <class Mesh>
auto side_label_map(const Cut_views& views)
{
  return boost::make_function_property_map<typename Mesh::Halfedge_index>([&views](typename Mesh::Halfedge_index h) {
    return views.side_labels.empty() ? CGAL::Surface_mesh_cut_graph::Boundary_label() : views.side_labels[std::size_t(h)];
  });
}

/// The 3D view: the refined surface with f as vertex colour (blue low, red high) and the cut's edges
/// in the colours of their sides.
template <class Mesh>
void write_seam_view(Output_files& files, const std::string& path, const Mesh& refined, const Cut_views& views)
{
  namespace IO = CGAL::Surface_mesh_cut_graph::IO;
  double low = 0, high = 1;
  if(!views.vertex_field.empty())
  {
    low = *std::min_element(views.vertex_field.begin(), views.vertex_field.end());
    high = *std::max_element(views.vertex_field.begin(), views.vertex_field.end());
  }
  auto colour = [&](typename Mesh::Vertex_index v) {
    const double t = views.vertex_field.empty() || high <= low ? 0.5 : (views.vertex_field[std::size_t(v)] - low) / (high - low);
    // blue (low) to white to red (high), lighter than the cut's colours
    const double r = t < 0.5 ? 120 + 270 * t : 255, b = t < 0.5 ? 255 : 255 - 270 * (t - 0.5), g = 255 - 270 * std::abs(t - 0.5);
    return std::array<unsigned char, 3>{{(unsigned char)(r), (unsigned char)(g), (unsigned char)(b)}};
  };
  files.write(path, [&](std::ostream& out) { IO::write_seam_ply(out, refined, colour, side_label_map<Mesh>(views)); });
}

/// The surface in 3D from three sides with the cut drawn on it (`IO::write_surface_view_svg()`), as SVG text.
template <class Mesh>
std::string surface_view_svg(const Mesh& refined, const Cut_views& views)
{
  std::ostringstream out;
  out.precision(6);
  CGAL::Surface_mesh_cut_graph::IO::write_surface_view_svg(out, refined, side_label_map<Mesh>(views));
  return out.str();
}

/// f at each vertex of `refined`: the value of the input vertex at the same point, and at a vertex the
/// cut added (on a contour or a link path), the mean of its neighbours that have one, repeated until
/// every vertex has a value. Cost: O(V log V) plus O(V) per repetition (one or two).
template <class Mesh, class FieldMap>
std::vector<double> field_on_refined_mesh(const Mesh& input, FieldMap f, const Mesh& refined)
{
  std::map<typename Mesh::Point, double> at_point;
  for(auto v : vertices(input)) at_point.emplace(input.point(v), get(f, v));
  std::vector<double> field(refined.number_of_vertices(), 0.);
  std::vector<bool> known(field.size(), false);
  for(auto v : vertices(refined))
  {
    auto it = at_point.find(refined.point(v));
    if(it != at_point.end()) { field[std::size_t(v)] = it->second; known[std::size_t(v)] = true; }
  }
  for(bool changed = true; changed;)
  {
    changed = false;
    std::vector<bool> next = known;
    for(auto v : vertices(refined))
    {
      if(known[std::size_t(v)] || halfedge(v, refined) == Mesh::null_halfedge()) continue;
      double sum = 0;
      int count = 0;
      for(auto w : vertices_around_target(halfedge(v, refined), refined))
        if(known[std::size_t(w)]) { sum += field[std::size_t(w)]; ++count; }
      if(count > 0) { field[std::size_t(v)] = sum / count; next[std::size_t(v)] = true; changed = true; }
    }
    known.swap(next);
  }
  return field;
}

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_CUT_OUTPUTS_H
