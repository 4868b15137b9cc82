// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_SURFACE_VIEW_SVG_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_SURFACE_VIEW_SVG_H

/// \file write_surface_view_svg.h
/// A picture of the surface in 3D with the cut drawn on it, from several viewpoints side by side:
/// flat-shaded faces and the cut's edges painted back to front (the painter's algorithm).

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/IO/internal/Buffered_text_writer.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolding_svg.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Writes `tm` seen from `views` viewpoints (turned by 360 / views degrees about the vertical axis,
/// looked at from 25 degrees above), each in a square of `size` pixels, side by side: faces flat-shaded
/// by a light at the viewer (back faces darker), the edges of `side_labels` (`seam_side_labels()`)
/// over them in the colours of their sides (`boundary_label_colour()`), all sorted back to front, so
/// that the front of the surface hides the cut behind it. The vertical axis is the longest side of the
/// bounding box. Cost: O(F log F) per view.
template <class TriangleMesh, class SideLabelMap>
void write_surface_view_svg(std::ostream& out, const TriangleMesh& tm, SideLabelMap side_labels, int views = 3,
                            double size = 400.)
{
  std::vector<std::array<double, 3> > p;
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(auto v : vertices(tm))
  {
    put(index, v, p.size());
    const auto& q = get(CGAL::vertex_point, tm, v);
    p.push_back({{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}});
  }
  double low[3] = {1e300, 1e300, 1e300}, high[3] = {-1e300, -1e300, -1e300};
  for(const auto& q : p)
    for(int k = 0; k < 3; ++k) { low[k] = (std::min)(low[k], q[k]); high[k] = (std::max)(high[k], q[k]); }
  int up = 0;
  for(int k = 1; k < 3; ++k) if(high[k] - low[k] > high[up] - low[up]) up = k;
  const int a = (up + 1) % 3, b = (up + 2) % 3;
  double radius = 0;
  for(const auto& q : p)
  {
    double d = 0;
    for(int k = 0; k < 3; ++k) d += (q[k] - 0.5 * (low[k] + high[k])) * (q[k] - 0.5 * (low[k] + high[k]));
    radius = (std::max)(radius, std::sqrt(d));
  }
  radius = (std::max)(radius, 1e-300);
  struct Item { double depth; std::array<double, 6> xy; std::string colour; bool is_edge; };
  std::vector<std::array<std::size_t, 3> > triangles;
  for(auto f : faces(tm))
  {
    std::array<std::size_t, 3> t{};
    int k = 0;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm)) if(k < 3) t[k++] = get(index, target(h, tm));
    if(k == 3) triangles.push_back(t);
  }
  std::vector<std::pair<std::array<std::size_t, 2>, std::string> > cut;
  for(auto f : faces(tm))
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const Boundary_label label = get(side_labels, h);
      if(label.is_set() && !label.is_reversed)
        cut.push_back({{{get(index, source(h, tm)), get(index, target(h, tm))}}, boundary_label_colour(label)});
    }
  internal::Buffered_text_writer writer(out);
  writer << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
         << size * views << "\" height=\"" << size << "\" viewBox=\"0 0 " << size * views << ' ' << size << "\">\n"
         << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double pi = 3.14159265358979323846, tilt = 25. * pi / 180.;
  for(int view = 0; view < views; ++view)
  {
    const double turn = 2. * pi * view / views;
    // Camera frame: right, up and towards the viewer, in the coordinates (a, b, up) centred on the box.
    auto project = [&](const std::array<double, 3>& q, double& x, double& y, double& depth) {
      const double qa = q[a] - 0.5 * (low[a] + high[a]), qb = q[b] - 0.5 * (low[b] + high[b]);
      const double qu = q[up] - 0.5 * (low[up] + high[up]);
      const double r = std::cos(turn) * qa + std::sin(turn) * qb, s = -std::sin(turn) * qa + std::cos(turn) * qb;
      const double u = std::cos(tilt) * qu - std::sin(tilt) * s;
      depth = std::sin(tilt) * qu + std::cos(tilt) * s; // larger: nearer
      x = size * view + size * (0.5 + 0.46 * r / radius);
      y = size * (0.5 - 0.46 * u / radius);
    };
    std::vector<Item> items;
    items.reserve(triangles.size() + cut.size());
    for(const auto& t : triangles)
    {
      Item item{0., {}, std::string(), false};
      double d[3];
      for(int k = 0; k < 3; ++k) project(p[t[k]], item.xy[2 * k], item.xy[2 * k + 1], d[k]);
      item.depth = (d[0] + d[1] + d[2]) / 3;
      // The normal's part towards the viewer, from the picture's winding (y down) and its 3D area.
      const double e1[3] = {p[t[1]][0] - p[t[0]][0], p[t[1]][1] - p[t[0]][1], p[t[1]][2] - p[t[0]][2]};
      const double e2[3] = {p[t[2]][0] - p[t[0]][0], p[t[2]][1] - p[t[0]][1], p[t[2]][2] - p[t[0]][2]};
      const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      const double area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double screen = (item.xy[2] - item.xy[0]) * (item.xy[5] - item.xy[1]) - (item.xy[4] - item.xy[0]) * (item.xy[3] - item.xy[1]);
      const double facing = area > 0 ? -screen / (area * (0.46 * size / radius) * (0.46 * size / radius)) : 0.;
      const int grey = int(70 + 170 * (std::min)(1., std::abs(facing))) - (facing < 0 ? 40 : 0);
      char colour[8];
      std::snprintf(colour, sizeof colour, "#%02x%02x%02x", grey, grey, (std::min)(255, grey + 12));
      item.colour = colour;
      items.push_back(item);
    }
    for(const auto& e : cut)
    {
      Item item{0., {}, e.second, true};
      double d0, d1;
      project(p[e.first[0]], item.xy[0], item.xy[1], d0);
      project(p[e.first[1]], item.xy[2], item.xy[3], d1);
      item.depth = 0.5 * (d0 + d1) + 1e-3 * radius; // in front of its own faces
      items.push_back(item);
    }
    std::stable_sort(items.begin(), items.end(), [](const Item& x, const Item& y) { return x.depth < y.depth; });
    writer << "<g id=\"view_" << std::size_t(view) << "\" stroke-linejoin=\"round\">\n";
    for(const Item& item : items)
    {
      if(item.is_edge)
        writer << "<line stroke=\"" << item.colour << "\" stroke-width=\"2.5\" stroke-linecap=\"round\" x1=\""
               << item.xy[0] << "\" y1=\"" << item.xy[1] << "\" x2=\"" << item.xy[2] << "\" y2=\"" << item.xy[3]
               << "\"/>\n";
      else
        writer << "<polygon fill=\"" << item.colour << "\" stroke=\"" << item.colour << "\" stroke-width=\"0.5\" points=\""
               << item.xy[0] << ',' << item.xy[1] << ' ' << item.xy[2] << ',' << item.xy[3] << ' ' << item.xy[4] << ','
               << item.xy[5] << "\"/>\n";
    }
    writer << "</g>\n";
  }
  writer << "</svg>\n";
  writer.flush();
}

/// @}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_SURFACE_VIEW_SVG_H
