// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_FIT_UV_TO_UNIT_SQUARE_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_FIT_UV_TO_UNIT_SQUARE_H

/// \file fit_uv_to_unit_square.h
/// Texture coordinates as tools expect them: the unfolding moved into [0, 1]^2 by one scale and a
/// translation, so that a texture is not repeated and squares stay square.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel_traits.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <limits>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Writes into `fitted` (may be `uv` itself) the corner UVs of the faces of `tm` mapped into
/// [0, 1]^2 by u' = (u - u0) s + du, v' = (v - v0) s + dv with one scale s: the bounding box of the
/// corners gets its longer side onto [0, 1] and its shorter side centred in [0, 1] (the aspect ratio
/// and the orientation are kept, no triangle flips). Corners of border halfedges are not read or
/// written. A map with all corners at one point goes to (0.5, 0.5). Returns s. Cost: O(F).
///
/// \tparam CornerUVMap readable property map, key `halfedge_descriptor`, value a 2D point (the UV of
///         corner `target(h)` of `face(h)`, as `unfold()` fills it).
/// \tparam FittedUVMap writable property map with the same key and value.
template <class TriangleMesh, class CornerUVMap, class FittedUVMap>
double fit_uv_to_unit_square(const TriangleMesh& tm, CornerUVMap uv, FittedUVMap fitted)
{
  typedef typename boost::property_traits<CornerUVMap>::value_type Point_2;
  double min_u = (std::numeric_limits<double>::max)(), min_v = min_u;
  double max_u = -min_u, max_v = -min_u;
  for(auto f : faces(tm))
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const Point_2 p = get(uv, h);
      min_u = (std::min)(min_u, CGAL::to_double(p.x())); max_u = (std::max)(max_u, CGAL::to_double(p.x()));
      min_v = (std::min)(min_v, CGAL::to_double(p.y())); max_v = (std::max)(max_v, CGAL::to_double(p.y()));
    }
  if(min_u > max_u) return 1.; // no face
  const double extent = (std::max)(max_u - min_u, max_v - min_v);
  const double scale = extent > 0 ? 1. / extent : 1.;
  const double du = 0.5 * (1. - (max_u - min_u) * scale), dv = 0.5 * (1. - (max_v - min_v) * scale);
  for(auto f : faces(tm))
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const Point_2 p = get(uv, h);
      // Clamped: rounding must not leave the square by an ulp.
      const double u = (std::min)(1., (std::max)(0., (CGAL::to_double(p.x()) - min_u) * scale + du));
      const double v = (std::min)(1., (std::max)(0., (CGAL::to_double(p.y()) - min_v) * scale + dv));
      put(fitted, h, Point_2(u, v));
    }
  return scale;
}

/// @}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_FIT_UV_TO_UNIT_SQUARE_H
