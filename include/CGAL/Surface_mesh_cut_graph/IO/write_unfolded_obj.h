// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H

/// \file write_unfolded_obj.h
/// OBJ writers of the package's outputs: the unfolded surface (`v`, `vt`, `f v/vt`) and the
/// cut-graph as polylines (`l`). Files are written atomically (temporary file + rename).

#include <CGAL/Surface_mesh_cut_graph/IO/internal/Atomic_file.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// Writes the unfolded surface as OBJ to `out`: the mesh's vertices as `v x y z`, the distinct
/// UVs as `vt u v` (one per vertex and distinct UV value, so a vertex on the seam has one `vt`
/// per side of the seam), and each face as `f v/vt v/vt v/vt` (1-based, in the face's order).
/// The faces read over `v` give back the surface; read over `vt` they give the disk.
/// Cost: O(n log d) for vertex degree d.
///
/// \tparam CornerUVMap readable property map, key `halfedge_descriptor`, value a 2D point: the UV
///         of corner `target(h)` of `face(h)` (what `unfold()` fills).
/// \param np optional `vertex_point_map`.
template <class TriangleMesh, class CornerUVMap, class NamedParameters = parameters::Default_named_parameters>
void write_unfolded_obj(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv,
                        const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  Vpm vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                             get_const_property_map(vertex_point, tm));
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  auto vertex_number = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t count = 0;
  out << "# unfolded surface: v = refined surface, vt = unfolding; the seam is where a vertex has several vt\n";
  for(auto v : vertices(tm))
  {
    const auto& p = get(vpm, v);
    out << "v " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
    put(vertex_number, v, ++count);
  }
  // One vt per (vertex, UV value): corners of a vertex with equal UVs share it.
  std::map<std::pair<std::size_t, std::pair<double, double> >, std::size_t> texture_number;
  auto corner_number = get(CGAL::dynamic_halfedge_property_t<std::size_t>(), tm);
  std::size_t texture_count = 0;
  for(auto f : faces(tm))
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto p = get(uv, h);
      const double u = CGAL::to_double(p.x()), w = CGAL::to_double(p.y());
      auto inserted = texture_number.emplace(
        std::make_pair(get(vertex_number, target(h, tm)), std::make_pair(u, w)), texture_count + 1);
      if(inserted.second)
      {
        ++texture_count;
        out << "vt " << u << ' ' << w << '\n';
      }
      put(corner_number, h, inserted.first->second);
    }
  for(auto f : faces(tm))
  {
    out << 'f';
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      out << ' ' << get(vertex_number, target(h, tm)) << '/' << get(corner_number, h);
    out << '\n';
  }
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
  out << "# cut-graph: one l line per polyline\n";
  std::vector<std::pair<std::size_t, std::size_t> > ranges;
  std::size_t count = 0;
  for(const auto& polyline : polylines)
  {
    const std::size_t first = count + 1;
    for(const auto& p : polyline)
    {
      out << "v " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
      ++count;
    }
    ranges.emplace_back(first, count);
  }
  for(const auto& r : ranges)
  {
    if(r.second < r.first + 1) continue; // fewer than two points: not a line
    out << 'l';
    for(std::size_t i = r.first; i <= r.second; ++i) out << ' ' << i;
    out << '\n';
  }
}

/// Writes polylines as OBJ to the file `filename`, atomically.
/// \throws std::runtime_error if the file cannot be written.
template <class PolylineRange>
void write_polylines_obj(const std::string& filename, const PolylineRange& polylines)
{
  internal::write_file_atomically(filename, [&](std::ostream& out) { write_polylines_obj(out, polylines); });
}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H
