// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H

/// \file write_unfolded_obj.h
/// OBJ writers of the package's outputs: the unfolded surface (`v`, `vt`, `f v/vt`) and the
/// cut-graph as polylines (`l`). Files are written atomically (temporary file + rename), through a
/// buffer with std::to_chars (no allocation per element).

#include <CGAL/Surface_mesh_cut_graph/IO/internal/Atomic_file.h>
#include <CGAL/Surface_mesh_cut_graph/IO/internal/Buffered_text_writer.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <cstring>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

// Equal UVs, or the same bits (so that a NaN UV is found again).
inline bool is_same_uv(const std::pair<double, double>& a, const std::pair<double, double>& b)
{
  return a == b || std::memcmp(&a, &b, sizeof(a)) == 0;
}

template <class Point>
void write_obj_vertex(Buffered_text_writer& out, const Point& p)
{
  out << "v " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
}

// The body of write_unfolded_obj(): `material_lines` go before the vertices.
template <class TriangleMesh, class CornerUVMap, class NamedParameters>
void write_unfolded_obj(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv, const NamedParameters& np,
                        const std::string& material_lines)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  Vpm vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                             get_const_property_map(vertex_point, tm));
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  Buffered_text_writer writer(out);
  auto vertex_number = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t count = 0;
  writer << "# unfolded surface: v = refined surface, vt = unfolding; the seam is where a vertex has several vt\n"
         << material_lines;
  for(auto v : vertices(tm))
  {
    write_obj_vertex(writer, get(vpm, v));
    put(vertex_number, v, ++count);
  }
  // One vt per (vertex, UV value), numbered in the order of first use: the vts of a vertex form
  // a chain (first_texture[vertex], then next_texture), searched for an equal UV. The face pass
  // searches the chains again instead of keeping a number per corner.
  const std::size_t none = 0;
  std::vector<std::size_t> first_texture(count + 1, none), next_texture(1, none);
  std::vector<std::pair<double, double> > texture(1);
  next_texture.reserve(count + count / 4);
  texture.reserve(count + count / 4);
  auto texture_of = [&](halfedge_descriptor h, std::size_t vertex) {
    const auto p = get(uv, h);
    const std::pair<double, double> value(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    std::size_t t = first_texture[vertex];
    while(t != none && !is_same_uv(texture[t], value)) t = next_texture[t];
    if(t == none)
    {
      t = texture.size();
      texture.push_back(value);
      next_texture.push_back(first_texture[vertex]);
      first_texture[vertex] = t;
      writer << "vt " << value.first << ' ' << value.second << '\n';
    }
    return t;
  };
  for(auto f : faces(tm))
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      texture_of(h, get(vertex_number, target(h, tm)));
  for(auto f : faces(tm))
  {
    writer << 'f';
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const std::size_t vertex = get(vertex_number, target(h, tm));
      writer << ' ' << vertex << '/' << texture_of(h, vertex);
    }
    writer << '\n';
  }
  writer.flush();
}

} // namespace internal

namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Writes the unfolded surface as OBJ to `out`: the mesh's vertices as `v x y z`, the distinct
/// UVs as `vt u v` (one per vertex and distinct UV value, so a vertex on the seam has one `vt`
/// per side of the seam), and each face as `f v/vt v/vt v/vt` (1-based, in the face's order).
/// The faces read over `v` give back the surface; read over `vt` they give the disk.
/// Numbers are written as `out << value` writes them (its precision and floatfield), but for a
/// precision of 17 or more at the default floatfield: then in the shortest form that reads back to
/// the same double (`std::to_chars` without a precision).
/// Cost: O(n k) for k distinct UVs per vertex (1, or 2 to 3 on the seam), through a buffer;
/// memory: a number per vertex and per distinct UV (no number per corner).
///
/// \tparam CornerUVMap readable property map, key `halfedge_descriptor`, value a 2D point: the UV
///         of corner `target(h)` of `face(h)` (what `unfold()` fills).
/// \param out the stream, opened in text mode.
/// \param tm the unfolded mesh.
/// \param uv the UV of each corner.
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class CornerUVMap, class NamedParameters = parameters::Default_named_parameters>
void write_unfolded_obj(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv,
                        const NamedParameters& np = parameters::default_values())
{
  Surface_mesh_cut_graph::internal::write_unfolded_obj(out, tm, uv, np, std::string());
}

/// The material of a textured OBJ: the `.mtl` file named on the `mtllib` line (a path relative to the
/// OBJ file) and the material of its faces (`usemtl`).
struct Obj_material
{
  /// The `.mtl` file named on the `mtllib` line, relative to the OBJ file.
  std::string library;
  /// The material of the faces (`usemtl`).
  std::string name = "unfolding";
};

/// The unfolded surface as OBJ (see `write_unfolded_obj()`) with `mtllib` and `usemtl` lines before
/// the vertices, so that viewers map the material's texture over the `vt` of the faces. Cost: as
/// `write_unfolded_obj()`.
template <class TriangleMesh, class CornerUVMap, class NamedParameters = parameters::Default_named_parameters>
void write_textured_obj(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv, const Obj_material& material,
                        const NamedParameters& np = parameters::default_values())
{
  Surface_mesh_cut_graph::internal::write_unfolded_obj(out, tm, uv, np, "mtllib " + material.library + "\nusemtl " + material.name + "\n");
}

/// Writes a `.mtl` file of one material `name` with the diffuse texture `texture` (a path relative to
/// the `.mtl` file, `map_Kd`), white diffuse colour and no specular light.
inline void write_texture_material(std::ostream& out, const std::string& name, const std::string& texture)
{
  out << "# material of the unfolded surface: the texture is mapped over the vt of the OBJ\n"
      << "newmtl " << name << "\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nillum 1\nmap_Kd " << texture << "\n";
}

/// Writes the unfolded surface as OBJ to the file `filename` (see the stream overload),
/// atomically: a failure never leaves a half-written file.
/// \throws std::runtime_error if the file cannot be written.
template <class TriangleMesh, class CornerUVMap, class NamedParameters = parameters::Default_named_parameters>
void write_unfolded_obj(const std::string& filename, const TriangleMesh& tm, CornerUVMap uv,
                        const NamedParameters& np = parameters::default_values())
{
  internal::write_file_atomically(filename, [&](std::ostream& out) { write_unfolded_obj(out, tm, uv, np); });
}

/// Writes polylines (the cut-graph γ in 3D) as OBJ: each polyline's points as `v`, then one
/// `l i j k ...` line per polyline (1-based). A closed polyline is written with its first point
/// repeated at the end when its range does so.
/// \tparam PolylineRange a range of ranges of 3D points (with `x()`, `y()`, `z()`).
template <class PolylineRange>
void write_polylines_obj(std::ostream& out, const PolylineRange& polylines)
{
  internal::Buffered_text_writer writer(out);
  writer << "# cut-graph: one l line per polyline\n";
  std::vector<std::pair<std::size_t, std::size_t> > ranges;
  std::size_t count = 0;
  for(const auto& polyline : polylines)
  {
    const std::size_t first = count + 1;
    for(const auto& p : polyline)
    {
      internal::write_obj_vertex(writer, p);
      ++count;
    }
    ranges.emplace_back(first, count);
  }
  for(const auto& r : ranges)
  {
    if(r.second < r.first + 1) continue; // fewer than two points: not a line
    writer << 'l';
    for(std::size_t i = r.first; i <= r.second; ++i) writer << ' ' << i;
    writer << '\n';
  }
  writer.flush();
}

/// Writes polylines as OBJ to the file `filename`, atomically.
/// \throws std::runtime_error if the file cannot be written.
template <class PolylineRange>
void write_polylines_obj(const std::string& filename, const PolylineRange& polylines)
{
  internal::write_file_atomically(filename, [&](std::ostream& out) { write_polylines_obj(out, polylines); });
}

/// @}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H
