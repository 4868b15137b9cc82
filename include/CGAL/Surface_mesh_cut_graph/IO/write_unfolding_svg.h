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
#include <array>
#include <cstdio>
#include <cmath>
#include <cstddef>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Drawing options of `write_unfolding_svg()`.
struct Svg_options
{
  double size = 1024.;                 ///< width and height of the picture, in pixels
  double margin = 16.;                 ///< blank border around the unfolding, in pixels
  /// Fill colour of the triangles (SVG colour).
  std::string face_fill = "#f2f2f2";
  /// Fill colour of the flipped triangles.
  std::string flipped_face_fill = "#ff4040";
  /// Colour of the triangle edges.
  std::string edge_stroke = "#a0a0a0";
  /// Width of the triangle edges, in pixels.
  double edge_width = 0.4;
  double highlight_width = 2.5;        ///< width of the coloured border edges
  bool draw_edges = true;              ///< draw every triangle edge (off for very large meshes)
  /// Past this many faces, faces are merged into `merged_cells` x `merged_cells` square cells.
  std::size_t max_drawn_faces = 60000;
  /// Cells per side of the grid that merges faces (see `max_drawn_faces`).
  std::size_t merged_cells = 256;
  double label_size = 16.;             ///< font size of the side names, in pixels
  double legend_size = 15.;            ///< font size of the legend, in pixels
  std::vector<std::string> legend;     ///< lines written below the unfolding (plain text)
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
  /// The unfolded mesh.
  const TriangleMesh& mesh;
  /// The UV of each corner.
  CornerUVMap uv;
  /// The colour of the edge of `h`: blue on an input boundary, red on the seam, empty (not highlighted)
  /// otherwise.
  std::string operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) const
  {
    const auto o = opposite(h, mesh);
    if(is_border(o, mesh)) return "#1f4fbf";
    // The two corners of the edge seen from the other face.
    const bool same = get(uv, h) == get(uv, prev(o, mesh)) && get(uv, prev(h, mesh)) == get(uv, o);
    return same ? std::string() : std::string("#d62728");
  }
};

/// How one border side of the unfolded disk is drawn by `write_unfolding_svg()`: its colour (empty:
/// not drawn), the name written beside it (empty: none, see `boundary_label_symbol()`), and whether it
/// is a piece of an input boundary (drawn dashed, apart from the cut).
struct Svg_side_style
{
  /// SVG colour of the side; empty: not drawn.
  std::string colour;
  /// The name written beside the side; empty: none.
  std::string name;
  /// Whether the side is a piece of an input boundary (drawn dashed).
  bool is_input_boundary = false;
};

/// The paper's symbol of a side, in Unicode: α₁ for an input boundary, γ₁ / γ₁⁻¹ for the two sides of a
/// meridian, Γ₁ / Γ₁⁻¹ for the two sides of a link path (indices from 1). Empty for an unset label.
inline std::string boundary_label_symbol(const Boundary_label& label)
{
  if(!label.is_set()) return std::string();
  static const char* const digits[] = {"\u2080", "\u2081", "\u2082", "\u2083", "\u2084",
                                       "\u2085", "\u2086", "\u2087", "\u2088", "\u2089"};
  std::string text = label.kind == Boundary_label::input_boundary ? "\u03b1"
                     : label.kind == Boundary_label::meridian     ? "\u03b3" : "\u0393";
  for(char c : std::to_string(label.index + 1)) text += digits[c - '0'];
  if(label.is_reversed) text += "\u207b\u00b9";
  return text;
}

/// The style of a side from its label (`seam_side_labels()`): the colour of `boundary_label_colour()`
/// (a side and its glued partner share it), the name of `boundary_label_symbol()`.
inline Svg_side_style schema_side_style(const Boundary_label& label)
{
  Svg_side_style style;
  if(!label.is_set()) return style;
  style.colour = boundary_label_colour(label);
  style.name = boundary_label_symbol(label);
  style.is_input_boundary = label.kind == Boundary_label::input_boundary;
  return style;
}

/// @}

} // namespace IO

namespace internal {

// The picture's frame: UV to pixels, the aspect kept, v upwards.
struct Svg_frame
{
  double min_u = 0, min_v = 0, scale = 1, margin = 0, size = 0;
  double x(double u) const { return margin + (u - min_u) * scale; }
  double y(double v) const { return size - margin - (v - min_v) * scale; }
};

template <class TriangleMesh, class CornerUVMap>
Svg_frame make_svg_frame(const TriangleMesh& tm, CornerUVMap uv, const IO::Svg_options& options)
{
  double min_u = std::numeric_limits<double>::infinity(), min_v = min_u;
  double max_u = -min_u, max_v = -min_u;
  for(auto f : faces(tm))
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto p = get(uv, h);
      min_u = (std::min)(min_u, CGAL::to_double(p.x())); max_u = (std::max)(max_u, CGAL::to_double(p.x()));
      min_v = (std::min)(min_v, CGAL::to_double(p.y())); max_v = (std::max)(max_v, CGAL::to_double(p.y()));
    }
  Svg_frame frame;
  if(!(min_u <= max_u)) { min_u = max_u = min_v = max_v = 0.; }
  const double extent = (std::max)((std::max)(max_u - min_u, max_v - min_v), 1e-300);
  frame.min_u = min_u;
  frame.min_v = min_v;
  frame.scale = (options.size - 2 * options.margin) / extent;
  frame.margin = options.margin;
  frame.size = options.size;
  return frame;
}

// The three corners of face f in pixels; false if f has fewer than three.
template <class TriangleMesh, class CornerUVMap>
bool face_corners(const TriangleMesh& tm, CornerUVMap uv, typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                  const Svg_frame& frame, double corners[3][2])
{
  int k = 0;
  for(auto h : halfedges_around_face(halfedge(f, tm), tm))
  {
    if(k == 3) break;
    const auto p = get(uv, h);
    corners[k][0] = frame.x(CGAL::to_double(p.x()));
    corners[k][1] = frame.y(CGAL::to_double(p.y()));
    ++k;
  }
  return k == 3;
}

// Pixel y grows downwards: a counter-clockwise UV triangle has a negative pixel area.
inline bool is_flipped_in_pixels(const double c[3][2])
{
  return (c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[2][0] - c[0][0]) * (c[1][1] - c[0][1]) >= 0;
}

inline void parse_hex_colour(const std::string& colour, double rgb[3])
{
  for(int i = 0; i < 3; ++i)
    rgb[i] = colour.size() == 7 ? double(std::stoi(colour.substr(1 + 2 * i, 2), nullptr, 16)) : 242.;
}

// Every face as a polygon (fill: face_colour(f), or the default; flipped ones red).
template <class TriangleMesh, class CornerUVMap, class FaceColour>
void write_svg_faces(Buffered_text_writer& writer, const TriangleMesh& tm, CornerUVMap uv, FaceColour face_colour,
                     const Svg_frame& frame, const IO::Svg_options& options)
{
  writer << "<g id=\"faces\" stroke=\"" << (options.draw_edges ? options.edge_stroke : std::string("none"))
         << "\" stroke-width=\"" << options.edge_width << "\" stroke-linejoin=\"round\">\n";
  for(auto f : faces(tm))
  {
    double c[3][2];
    if(!face_corners(tm, uv, f, frame, c)) continue;
    std::string fill = face_colour(f);
    if(fill.empty()) fill = options.face_fill;
    writer << "<polygon fill=\"" << (is_flipped_in_pixels(c) ? options.flipped_face_fill : fill) << "\" points=\"";
    for(int i = 0; i < 3; ++i) writer << (i ? " " : "") << c[i][0] << ',' << c[i][1];
    writer << "\"/>\n";
  }
  writer << "</g>\n";
}

// Past options.max_drawn_faces: the faces merged into square cells of a grid (each cell the mean colour
// of the faces that hold its centre, or whose centroid falls in it), no triangle edge, and the
// flipped faces drawn one by one.
template <class TriangleMesh, class CornerUVMap, class FaceColour>
void write_svg_merged_faces(Buffered_text_writer& writer, const TriangleMesh& tm, CornerUVMap uv,
                            FaceColour face_colour, const Svg_frame& frame, const IO::Svg_options& options)
{
  const std::size_t cells = options.merged_cells;
  const double cell = (options.size - 2 * options.margin) / double(cells);
  std::vector<double> sums(cells * cells * 4, 0.);
  std::vector<std::array<double, 6> > flipped;
  double base[3];
  parse_hex_colour(options.face_fill, base);
  auto cell_of = [&](double pixel) {
    return (std::min)(cells - 1, std::size_t((std::max)(0., (pixel - options.margin) / cell)));
  };
  for(auto f : faces(tm))
  {
    double c[3][2];
    if(!face_corners(tm, uv, f, frame, c)) continue;
    if(is_flipped_in_pixels(c)) { flipped.push_back({{c[0][0], c[0][1], c[1][0], c[1][1], c[2][0], c[2][1]}}); continue; }
    const std::string fill = face_colour(f);
    double rgb[3] = {base[0], base[1], base[2]};
    if(!fill.empty()) parse_hex_colour(fill, rgb);
    auto add = [&](std::size_t i, std::size_t j) {
      double* sum = &sums[4 * (j * cells + i)];
      for(int k = 0; k < 3; ++k) sum[k] += rgb[k];
      sum[3] += 1.;
    };
    add(cell_of((c[0][0] + c[1][0] + c[2][0]) / 3), cell_of((c[0][1] + c[1][1] + c[2][1]) / 3));
    // The other cells whose centre the face holds (the face is clockwise in pixels).
    const std::size_t i0 = cell_of((std::min)({c[0][0], c[1][0], c[2][0]})), i1 = cell_of((std::max)({c[0][0], c[1][0], c[2][0]}));
    const std::size_t j0 = cell_of((std::min)({c[0][1], c[1][1], c[2][1]})), j1 = cell_of((std::max)({c[0][1], c[1][1], c[2][1]}));
    for(std::size_t i = i0; i <= i1 && i1 > i0; ++i)
      for(std::size_t j = j0; j <= j1 && j1 > j0; ++j)
      {
        const double x = options.margin + (double(i) + 0.5) * cell, y = options.margin + (double(j) + 0.5) * cell;
        bool inside = true;
        for(int k = 0; k < 3 && inside; ++k)
        {
          const double* a = c[k];
          const double* b = c[(k + 1) % 3];
          inside = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) <= 0;
        }
        if(inside && !(i == cell_of((c[0][0] + c[1][0] + c[2][0]) / 3) && j == cell_of((c[0][1] + c[1][1] + c[2][1]) / 3)))
          add(i, j);
      }
  }
  writer << "<g id=\"merged_faces\" stroke=\"none\">\n";
  char colour[8];
  for(std::size_t k = 0; k < cells * cells; ++k)
  {
    const double* sum = &sums[4 * k];
    if(sum[3] == 0.) continue;
    std::snprintf(colour, sizeof colour, "#%02x%02x%02x", int(sum[0] / sum[3] + 0.5), int(sum[1] / sum[3] + 0.5),
                  int(sum[2] / sum[3] + 0.5));
    writer << "<rect fill=\"" << colour << "\" x=\"" << options.margin + double(k % cells) * cell << "\" y=\""
           << options.margin + double(k / cells) * cell << "\" width=\"" << cell << "\" height=\"" << cell << "\"/>\n";
  }
  for(const auto& t : flipped)
    writer << "<polygon fill=\"" << options.flipped_face_fill << "\" points=\"" << t[0] << ',' << t[1] << ' ' << t[2]
           << ',' << t[3] << ' ' << t[4] << ',' << t[5] << "\"/>\n";
  writer << "</g>\n";
}

// The styled sides: input boundaries (dashed) in one group, the cut in another, then the names, each
// once, beside the side's edge nearest to the centroid of the side's edges, pushed into the disk along
// the edge's normal.
template <class TriangleMesh, class CornerUVMap, class SideStyle>
void write_svg_sides(Buffered_text_writer& writer, const TriangleMesh& tm, CornerUVMap uv, SideStyle side_style,
                     const Svg_frame& frame, const IO::Svg_options& options)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  struct Named { double sum_x = 0, sum_y = 0, count = 0; std::vector<std::array<double, 4> > edges; std::string colour; };
  std::vector<std::pair<std::string, Named> > names;
  for(int pass = 0; pass < 2; ++pass)
  {
    writer << (pass == 0 ? "<g id=\"input_boundaries\" fill=\"none\" stroke-dasharray=\"6 3\""
                         : "<g id=\"seam\" fill=\"none\"")
           << " stroke-width=\"" << options.highlight_width << "\" stroke-linecap=\"round\">\n";
    for(auto f : faces(tm))
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      {
        const IO::Svg_side_style style = side_style(h);
        if(style.colour.empty() || style.is_input_boundary != (pass == 0)) continue;
        const auto a = get(uv, prev(h, tm)), b = get(uv, h), c = get(uv, next(h, tm));
        const double x1 = frame.x(CGAL::to_double(a.x())), y1 = frame.y(CGAL::to_double(a.y()));
        const double x2 = frame.x(CGAL::to_double(b.x())), y2 = frame.y(CGAL::to_double(b.y()));
        writer << "<line stroke=\"" << style.colour << "\" x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2
               << "\" y2=\"" << y2 << "\"/>\n";
        if(style.name.empty()) continue;
        auto it = std::find_if(names.begin(), names.end(), [&](const auto& n) { return n.first == style.name; });
        if(it == names.end()) { names.emplace_back(style.name, Named()); it = names.end() - 1; }
        Named& named = it->second;
        named.colour = style.colour;
        named.sum_x += 0.5 * (x1 + x2); named.sum_y += 0.5 * (y1 + y2); named.count += 1;
        // The midpoint, and the unit normal of the edge on the side of the face (of its third corner).
        const double mx = 0.5 * (x1 + x2), my = 0.5 * (y1 + y2);
        double nx = y1 - y2, ny = x2 - x1;
        if(nx * (frame.x(CGAL::to_double(c.x())) - mx) + ny * (frame.y(CGAL::to_double(c.y())) - my) < 0)
        { nx = -nx; ny = -ny; }
        const double length = (std::max)(std::sqrt(nx * nx + ny * ny), 1e-12);
        named.edges.push_back({{mx, my, nx / length, ny / length}});
      }
    writer << "</g>\n";
  }
  writer << "<g id=\"side_names\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"" << options.label_size
         << "\" text-anchor=\"middle\" dominant-baseline=\"central\" stroke=\"white\" stroke-width=\"3\" "
            "paint-order=\"stroke\">\n";
  for(const auto& [name, named] : names)
  {
    const double cx = named.sum_x / named.count, cy = named.sum_y / named.count;
    const std::array<double, 4>* best = &named.edges.front();
    double best_distance = std::numeric_limits<double>::infinity();
    for(const auto& e : named.edges)
    {
      const double d = (e[0] - cx) * (e[0] - cx) + (e[1] - cy) * (e[1] - cy);
      if(d < best_distance) { best_distance = d; best = &e; }
    }
    const double push = 1.1 * options.label_size;
    writer << "<text fill=\"" << named.colour << "\" x=\"" << (*best)[0] + push * (*best)[2] << "\" y=\""
           << (*best)[1] + push * (*best)[3] << "\">" << name << "</text>\n";
  }
  writer << "</g>\n";
}

} // namespace internal

namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Writes an SVG picture of the unfolding to `out`: every face of `tm` drawn at its corners' UVs
/// (`get(uv, h)` is the UV of corner `target(h)` of `face(h)`), scaled to fit a square of
/// `options.size` pixels with its aspect ratio kept (v grows upwards), filled with
/// `face_colour(f)` (an SVG colour, empty for `options.face_fill`), flipped triangles (signed UV
/// area <= 0) filled in red. Then each halfedge `h` of a face with a non-empty
/// `side_style(h).colour` is drawn on top in that colour: the input boundaries dashed in group
/// `input_boundaries`, the others in group `seam`, and each distinct `side_style(h).name` written
/// once beside its side, inside the disk. `options.legend` lines go below the square. With more than
/// `options.max_drawn_faces` faces, the faces are merged into `options.merged_cells`^2 square cells
/// coloured by the mean of their faces (flipped faces still drawn one by one), so that the file stays
/// small (about 1 MB) and any renderer draws it. Numbers are written as `out << value` writes them
/// (see write_unfolded_obj.h), through a buffer. Cost: O(F + C^2) for C cells.
///
/// \tparam SideStyle a functor `Svg_side_style(halfedge_descriptor)`.
/// \tparam FaceColour a functor `std::string(face_descriptor)`.
template <class TriangleMesh, class CornerUVMap, class SideStyle, class FaceColour>
void write_unfolding_svg(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv, SideStyle side_style,
                         FaceColour face_colour, const Svg_options& options)
{
  const internal::Svg_frame frame = internal::make_svg_frame(tm, uv, options);
  const double line_height = 1.4 * options.legend_size;
  const double height = options.size + (options.legend.empty() ? 0. : line_height * double(options.legend.size()) +
                                                                        options.margin);
  internal::Buffered_text_writer writer(out);
  writer << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.size << "\" height=\"" << height
         << "\" viewBox=\"0 0 " << options.size << ' ' << height << "\">\n"
         << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if(num_faces(tm) > options.max_drawn_faces)
    internal::write_svg_merged_faces(writer, tm, uv, face_colour, frame, options);
  else
    internal::write_svg_faces(writer, tm, uv, face_colour, frame, options);
  internal::write_svg_sides(writer, tm, uv, side_style, frame, options);
  if(!options.legend.empty())
  {
    writer << "<g id=\"legend\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"" << options.legend_size
           << "\" fill=\"#202020\">\n";
    for(std::size_t i = 0; i < options.legend.size(); ++i)
    {
      writer << "<text x=\"" << options.margin << "\" y=\"" << options.size + line_height * double(i) << "\">";
      for(char c : options.legend[i]) // the text is the user's: escape what XML reserves
        writer << (c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c));
      writer << "</text>\n";
    }
    writer << "</g>\n";
  }
  writer << "</svg>\n";
  writer.flush();
}

/// The picture with edge colours only (`edge_colour(h)`: an SVG colour, empty for no highlight): a
/// halfedge whose opposite is a border of `tm` counts as an input boundary; no names, default fill.
///
/// \tparam EdgeColour a functor `std::string(halfedge_descriptor)`.
template <class TriangleMesh, class CornerUVMap, class EdgeColour>
void write_unfolding_svg(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv, EdgeColour edge_colour,
                         const Svg_options& options = Svg_options())
{
  typedef boost::graph_traits<TriangleMesh> GT;
  auto style = [&](typename GT::halfedge_descriptor h) {
    Svg_side_style s;
    s.colour = edge_colour(h);
    s.is_input_boundary = is_border(opposite(h, tm), tm);
    return s;
  };
  write_unfolding_svg(out, tm, uv, style, [](typename GT::face_descriptor) { return std::string(); }, options);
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

/// @}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDING_SVG_H
