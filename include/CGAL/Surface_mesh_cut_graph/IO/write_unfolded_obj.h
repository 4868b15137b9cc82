// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H

/// \file write_unfolded_obj.h
/// OBJ writers of the package's outputs: the unfolded surface (`v`, `vt`, `f v/vt`) and the
/// cut-graph as polylines (`l`). Files are written atomically (temporary file + rename), through a
/// buffer with std::to_chars (no allocation per element).

#include <CGAL/Surface_mesh_cut_graph/IO/internal/Atomic_file.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <charconv>
#include <cstddef>
#include <ios>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

// Text output into a fixed 64 KiB buffer handed to an std::ostream block by block; numbers are
// formatted with std::to_chars in the stream's floatfield and precision (the same characters as
// `out << value`). No allocation per element. The caller calls flush() at the end.
class Buffered_text_writer
{
public:
  explicit Buffered_text_writer(std::ostream& out)
    : out_(out), precision_(static_cast<int>(out.precision())), buffer_(new char[capacity])
  {
    const std::ios_base::fmtflags field = out.flags() & std::ios_base::floatfield;
    format_ = field == std::ios_base::fixed ? std::chars_format::fixed
            : field == std::ios_base::scientific ? std::chars_format::scientific
            : field == (std::ios_base::fixed | std::ios_base::scientific) ? std::chars_format::hex
            : std::chars_format::general;
  }
  Buffered_text_writer(const Buffered_text_writer&) = delete;
  Buffered_text_writer& operator=(const Buffered_text_writer&) = delete;

  Buffered_text_writer& operator<<(char c)
  {
    make_room(1);
    buffer_[size_++] = c;
    return *this;
  }
  Buffered_text_writer& operator<<(const char* text)
  {
    for(; *text != '\0'; ++text) *this << *text;
    return *this;
  }
  Buffered_text_writer& operator<<(double value)
  {
    make_room(max_number_length);
    const auto result = format_ == std::chars_format::hex
      ? std::to_chars(buffer_.get() + size_, buffer_.get() + capacity, value, format_)
      : std::to_chars(buffer_.get() + size_, buffer_.get() + capacity, value, format_, precision_);
    size_ = static_cast<std::size_t>(result.ptr - buffer_.get());
    return *this;
  }
  Buffered_text_writer& operator<<(std::size_t value)
  {
    make_room(max_number_length);
    size_ = static_cast<std::size_t>(std::to_chars(buffer_.get() + size_, buffer_.get() + capacity, value).ptr - buffer_.get());
    return *this;
  }
  void flush()
  {
    out_.write(buffer_.get(), static_cast<std::streamsize>(size_));
    size_ = 0;
  }

private:
  static constexpr std::size_t capacity = 1 << 16;
  // Longest double in any format with a precision up to 17 digits, or a 64-bit integer.
  static constexpr std::size_t max_number_length = 400;

  void make_room(std::size_t n)
  {
    if(size_ + n > capacity) flush();
  }

  std::ostream& out_;
  int precision_;
  std::chars_format format_;
  std::size_t size_ = 0;
  std::unique_ptr<char[]> buffer_;
};

template <class Point>
void write_obj_vertex(Buffered_text_writer& out, const Point& p)
{
  out << "v " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
}

} // namespace internal

namespace IO {

/// Writes the unfolded surface as OBJ to `out`: the mesh's vertices as `v x y z`, the distinct
/// UVs as `vt u v` (one per vertex and distinct UV value, so a vertex on the seam has one `vt`
/// per side of the seam), and each face as `f v/vt v/vt v/vt` (1-based, in the face's order).
/// The faces read over `v` give back the surface; read over `vt` they give the disk.
/// Numbers are written as `out << value` writes them (its precision and floatfield).
/// Cost: O(n k) for k distinct UVs per vertex (1, or 2 to 3 on the seam), through a buffer;
/// memory O(n).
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

  internal::Buffered_text_writer writer(out);
  auto vertex_number = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t count = 0;
  writer << "# unfolded surface: v = refined surface, vt = unfolding; the seam is where a vertex has several vt\n";
  for(auto v : vertices(tm))
  {
    internal::write_obj_vertex(writer, get(vpm, v));
    put(vertex_number, v, ++count);
  }
  // One vt per (vertex, UV value), numbered in the order of first use: the vts of a vertex form
  // a chain (first_texture[vertex], then next_texture), searched for an equal UV.
  const std::size_t none = 0;
  std::vector<std::size_t> first_texture(count + 1, none), next_texture(1, none);
  std::vector<std::pair<double, double> > texture(1);
  next_texture.reserve(count + count / 4);
  texture.reserve(count + count / 4);
  auto corner_number = get(CGAL::dynamic_halfedge_property_t<std::size_t>(), tm);
  for(auto f : faces(tm))
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto p = get(uv, h);
      const std::pair<double, double> value(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      const std::size_t vertex = get(vertex_number, target(h, tm));
      std::size_t t = first_texture[vertex];
      while(t != none && texture[t] != value) t = next_texture[t];
      if(t == none)
      {
        t = texture.size();
        texture.push_back(value);
        next_texture.push_back(first_texture[vertex]);
        first_texture[vertex] = t;
        writer << "vt " << value.first << ' ' << value.second << '\n';
      }
      put(corner_number, h, t);
    }
  for(auto f : faces(tm))
  {
    writer << 'f';
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      writer << ' ' << get(vertex_number, target(h, tm)) << '/' << get(corner_number, h);
    writer << '\n';
  }
  writer.flush();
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

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_UNFOLDED_OBJ_H
