// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_PLY_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_PLY_H

/// \file write_unfolded_ply.h
/// The unfolded surface as PLY with texture coordinates both per vertex (`s`, `t`, on vertices split
/// along the seam) and per corner (`texcoord`), so that every reader finds them.

#include <CGAL/Surface_mesh_cut_graph/IO/internal/Buffered_text_writer.h>
#include <CGAL/Surface_mesh_cut_graph/IO/internal/Uv_split_mesh.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Writes the unfolded surface `tm` with corner UVs `uv` as ASCII PLY: one vertex per (vertex, UV)
/// pair (`x y z s t`: a vertex on the seam is written once per side), and each face as
/// `vertex_indices` plus `texcoord`, the six UVs of its corners (MeshLab's convention). When
/// `texture_file` is not empty, a `comment TextureFile` line names it (MeshLab, Blender read it).
/// Numbers are written as `out << value` writes them (see `write_unfolded_obj()`). Precondition:
/// triangle faces. Cost: O(F), memory: three numbers per face.
///
/// \tparam CornerUVMap readable property map, key `halfedge_descriptor`, value a 2D point: the UV of
///         corner `target(h)` of `face(h)`.
/// \param out the stream, opened in text mode.
/// \param tm the unfolded mesh.
/// \param uv the UV of each corner.
/// \param texture_file the texture named in the header; empty: none.
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class CornerUVMap, class NamedParameters = parameters::Default_named_parameters>
void write_unfolded_ply(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv, const std::string& texture_file = "",
                        const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  Vpm vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));

  const internal::Uv_split_mesh split = internal::make_uv_split_mesh(tm, uv);
  std::vector<typename boost::property_traits<Vpm>::value_type> points;
  points.reserve(num_vertices(tm));
  for(auto v : vertices(tm)) points.push_back(get(vpm, v));

  internal::Buffered_text_writer writer(out);
  writer << "ply\nformat ascii 1.0\ncomment unfolded surface: s t = unfolding; the seam is where vertices are "
            "split\n";
  if(!texture_file.empty()) writer << "comment TextureFile " << texture_file << '\n';
  writer << "element vertex " << split.uv.size()
         << "\nproperty double x\nproperty double y\nproperty double z\nproperty double s\nproperty double t\n"
         << "element face " << split.triangles.size()
         << "\nproperty list uchar int vertex_indices\nproperty list uchar double texcoord\nend_header\n";
  for(std::size_t i = 0; i < split.uv.size(); ++i)
  {
    const auto& p = points[split.source_vertex[i]];
    writer << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << ' '
           << split.uv[i][0] << ' ' << split.uv[i][1] << '\n';
  }
  for(const auto& t : split.triangles)
  {
    writer << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << " 6";
    for(std::size_t k : t) writer << ' ' << split.uv[k][0] << ' ' << split.uv[k][1];
    writer << '\n';
  }
  writer.flush();
}

/// @}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_PLY_H
