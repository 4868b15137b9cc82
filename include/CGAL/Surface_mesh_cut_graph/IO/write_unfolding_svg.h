// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDING_SVG_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDING_SVG_H

/// \file write_unfolding_svg.h
/// An SVG picture of an unfolding: the triangles in UV, flipped ones filled in red, and the
/// border of the disk (the cut-graph's two sides and the input boundaries) drawn in colours.

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/IO/internal/Atomic_file.h>
#include <CGAL/Surface_mesh_cut_graph/IO/internal/Buffered_text_writer.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <ostream>
#include <string>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// Drawing options of `write_unfolding_svg()`.
struct Svg_options
{
  double size = 1024.;                 ///< width and height of the picture, in pixels
  double margin = 16.;                 ///< blank border around the unfolding, in pixels
  std::string face_fill = "#f2f2f2";
  std::string flipped_face_fill = "#ff4040";
  std::string edge_stroke = "#a0a0a0";
  double edge_width = 0.4;
  double highlight_width = 2.;         ///< width of the coloured border edges
  bool draw_edges = true;              ///< draw every triangle edge (off for very large meshes)
};

/// A colour per label kind and index: input boundaries in blues, meridians in reds and oranges,
/// link paths in greens and purples (indices cycle through a small palette). The two copies of a
/// curve share a colour, so the picture shows which sides are glued together.
inline std::string boundary_label_colour(const Boundary_label& label)
{
  static const char* const input[] = {"#1f4fbf", "#3f8fdf", "#0f2f7f", "#5fafff"};
  static const char* const meridian[] = {"#d62728", "#ff7f0e", "#b8860b", "#e377c2", "#8c1c13", "#ff9896"};
  static const char* const link[] = {"#2ca02c", "#9467bd", "#17becf", "#8c564b", "#006400", "#7b68ee"};
  switch(label.kind)
  {
  case Boundary_label::input_boundary: return input[label.index % 4];
  case Boundary_label::meridian: return meridian[label.index % 6];
  case Boundary_label::link_path: return link[label.index % 6];
  }
  return "#000000";
}

/// The default edge colours of `write_unfolding_svg()` for a mesh unfolded over a seam: an edge
/// whose other side is a hole of the mesh is an input boundary (blue); an edge whose two sides have
/// different UVs is on the seam (red); other edges are not highlighted.
template <class TriangleMesh, class CornerUVMap>
struct Seam_edge_colours
{
  const TriangleMesh& mesh;
  CornerUVMap uv;
  std::string operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) const
  {
    const auto o = opposite(h, mesh);
    if(is_border(o, mesh)) return "#1f4fbf";
    // The two corners of the edge seen from the other face.
    const bool same = get(uv, h) == get(uv, prev(o, mesh)) && get(uv, prev(h, mesh)) == get(uv, o);
    return same ? std::string() : std::string("#d62728");
  }
};

/// Writes an SVG picture of the unfolding to `out`: every face of `tm` drawn at its corners' UVs
/// (`get(uv, h)` is the UV of corner `target(h)` of `face(h)`), scaled to fit the picture with
/// its aspect ratio kept (v grows upwards), flipped triangles (signed UV area <= 0) filled in
/// red, then each halfedge `h` with a face for which `edge_colour(h)` is not empty drawn on top
/// with that colour. Numbers are written as `out << value` writes them (see write_unfolded_obj.h),
/// through a buffer. Cost: O(F).
///
/// \tparam EdgeColour a functor `std::string(halfedge_descriptor)`.
template <class TriangleMesh, class CornerUVMap, class EdgeColour>
void write_unfolding_svg(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv, EdgeColour edge_colour,
                         const Svg_options& options = Svg_options())
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  double min_u = std::numeric_limits<double>::infinity(), min_v = min_u;
  double max_u = -min_u, max_v = -min_u;
  for(auto f : faces(tm))
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto p = get(uv, h);
      min_u = (std::min)(min_u, CGAL::to_double(p.x())); max_u = (std::max)(max_u, CGAL::to_double(p.x()));
      min_v = (std::min)(min_v, CGAL::to_double(p.y())); max_v = (std::max)(max_v, CGAL::to_double(p.y()));
    }
  const double extent = (std::max)((std::max)(max_u - min_u, max_v - min_v), 1e-300);
  const double scale = (options.size - 2 * options.margin) / extent;
  auto x_of = [&](double u) { return options.margin + (u - min_u) * scale; };
  auto y_of = [&](double v) { return options.size - options.margin - (v - min_v) * scale; };

  internal::Buffered_text_writer writer(out);
  writer << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.size << "\" height=\"" << options.size
      << "\" viewBox=\"0 0 " << options.size << ' ' << options.size << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<g stroke=\"" << (options.draw_edges ? options.edge_stroke : std::string("none"))
      << "\" stroke-width=\"" << options.edge_width << "\" stroke-linejoin=\"round\">\n";
  for(auto f : faces(tm))
  {
    double corners[3][2];
    int k = 0;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      if(k == 3) break;
      const auto p = get(uv, h);
      corners[k][0] = CGAL::to_double(p.x());
      corners[k][1] = CGAL::to_double(p.y());
      ++k;
    }
    if(k < 3) continue;
    const double area = (corners[1][0] - corners[0][0]) * (corners[2][1] - corners[0][1]) -
                        (corners[2][0] - corners[0][0]) * (corners[1][1] - corners[0][1]);
    writer << "<polygon fill=\"" << (area <= 0 ? options.flipped_face_fill : options.face_fill) << "\" points=\"";
    for(int i = 0; i < 3; ++i)
      writer << (i ? " " : "") << x_of(corners[i][0]) << ',' << y_of(corners[i][1]);
    writer << "\"/>\n";
  }
  writer << "</g>\n<g fill=\"none\" stroke-width=\"" << options.highlight_width << "\" stroke-linecap=\"round\">\n";
  for(auto f : faces(tm))
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const std::string colour = edge_colour(h);
      if(colour.empty()) continue;
      const auto a = get(uv, prev(h, tm)), b = get(uv, h);
      writer << "<line stroke=\"" << colour << "\" x1=\"" << x_of(CGAL::to_double(a.x())) << "\" y1=\""
          << y_of(CGAL::to_double(a.y())) << "\" x2=\"" << x_of(CGAL::to_double(b.x())) << "\" y2=\""
          << y_of(CGAL::to_double(b.y())) << "\"/>\n";
    }
  writer << "</g>\n</svg>\n";
  writer.flush();
}

/// Makes the default edge colours (`Seam_edge_colours`) of a mesh and its corner UVs.
template <class TriangleMesh, class CornerUVMap>
Seam_edge_colours<TriangleMesh, CornerUVMap> make_seam_edge_colours(const TriangleMesh& tm, CornerUVMap uv)
{
  return Seam_edge_colours<TriangleMesh, CornerUVMap>{tm, uv};
}

/// The same picture with `Seam_edge_colours` (input boundaries in blue, the seam in red) and the
/// default options.
template <class TriangleMesh, class CornerUVMap>
void write_unfolding_svg(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv)
{
  write_unfolding_svg(out, tm, uv, make_seam_edge_colours(tm, uv), Svg_options());
}

/// Writes the picture to the file `filename`, atomically (temporary file + rename).
/// \throws std::runtime_error if the file cannot be written.
template <class TriangleMesh, class CornerUVMap, class EdgeColour>
void write_unfolding_svg(const std::string& filename, const TriangleMesh& tm, CornerUVMap uv,
                         EdgeColour edge_colour, const Svg_options& options = Svg_options())
{
  internal::write_file_atomically(filename, [&](std::ostream& out) {
    out.precision(6);
    write_unfolding_svg(out, tm, uv, edge_colour, options);
  });
}

/// Writes the picture with the default colours and options to the file `filename`, atomically.
/// \throws std::runtime_error if the file cannot be written.
template <class TriangleMesh, class CornerUVMap>
void write_unfolding_svg(const std::string& filename, const TriangleMesh& tm, CornerUVMap uv)
{
  write_unfolding_svg(filename, tm, uv, make_seam_edge_colours(tm, uv), Svg_options());
}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDING_SVG_H
