// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_CUT_VIEWS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_CUT_VIEWS_H

/// \file write_cut_views.h
/// 3D views of a cut: the cut-graph as OBJ polylines grouped by curve (`g meridian_1`, `g link_3`)
/// with a colour per curve in a `.mtl`, and the surface as PLY with the cut and a scalar field as colours.

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/IO/internal/Buffered_text_writer.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolding_svg.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// The OBJ group and material name of a cut curve: `meridian_i` or `link_k` (indices from 1);
/// `boundary_j` for an input boundary.
inline std::string cut_curve_name(const Boundary_label& label)
{
  const std::string number = std::to_string(label.index + 1);
  switch(label.kind)
  {
  case Boundary_label::meridian: return "meridian_" + number;
  case Boundary_label::link_path: return "link_" + number;
  default: return "boundary_" + number;
  }
}

/// @}

} // namespace IO

namespace internal {

// The cut's curves: for each (kind, index) of a meridian or link path, its edges as pairs of vertex
// ranks in vertices(tm), each edge once (from its side that runs along the curve).
template <class TriangleMesh, class SideLabelMap>
std::map<std::pair<int, std::size_t>, std::vector<std::array<std::size_t, 2> > >
cut_curve_edges(const TriangleMesh& tm, SideLabelMap side_labels, std::vector<std::size_t>& rank)
{
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t n = 0;
  for(auto v : vertices(tm)) put(index, v, n++);
  rank.assign(n, 0);
  std::map<std::pair<int, std::size_t>, std::vector<std::array<std::size_t, 2> > > curves;
  for(auto f : faces(tm))
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const Boundary_label label = get(side_labels, h);
      if(!label.is_set() || label.kind == Boundary_label::input_boundary || label.is_reversed) continue;
      curves[std::make_pair(int(label.kind), label.index)].push_back(
        {{get(index, source(h, tm)), get(index, target(h, tm))}});
    }
  return curves;
}

// Chains of edges (each edge once) into polylines: open chains from the vertices of odd or
// branching degree, then the closed loops left (their first vertex repeated at the end).
inline std::vector<std::vector<std::size_t> > chain_edges(const std::vector<std::array<std::size_t, 2> >& edges)
{
  std::map<std::size_t, std::vector<std::size_t> > incident; // vertex -> edge numbers
  for(std::size_t e = 0; e < edges.size(); ++e)
    for(std::size_t end : edges[e]) incident[end].push_back(e);
  std::vector<bool> used(edges.size(), false);
  std::vector<std::vector<std::size_t> > chains;
  auto walk = [&](std::size_t start) {
    for(std::size_t first : incident[start])
    {
      if(used[first]) continue;
      std::vector<std::size_t> chain{start};
      std::size_t at = start, e = first;
      while(true)
      {
        used[e] = true;
        at = edges[e][0] == at ? edges[e][1] : edges[e][0];
        chain.push_back(at);
        if(incident[at].size() != 2) break;
        const std::size_t other = incident[at][0] == e ? incident[at][1] : incident[at][0];
        if(used[other]) break;
        e = other;
      }
      chains.push_back(chain);
    }
  };
  for(const auto& [vertex, list] : incident)
    if(list.size() != 2) walk(vertex);
  for(const auto& [vertex, list] : incident) walk(vertex); // closed loops
  return chains;
}

} // namespace internal

namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Writes the cut of `tm` (the seam sides of `side_labels`, see `seam_side_labels()`) as OBJ: the
/// vertices of the cut as `v`, then per meridian and link path a group `g meridian_i` / `g link_k` with
/// `usemtl` of the same name and its edges chained into `l` polylines (each edge once). With a
/// non-empty `material_library`, a `mtllib` line names it (see `write_cut_materials()`).
/// Cost: O(F + E log E) for E cut edges.
template <class TriangleMesh, class SideLabelMap>
void write_labelled_cut_obj(std::ostream& out, const TriangleMesh& tm, SideLabelMap side_labels,
                            const std::string& material_library = "")
{
  std::vector<std::size_t> number;
  const auto curves = internal::cut_curve_edges(tm, side_labels, number);
  internal::Buffered_text_writer writer(out);
  writer << "# cut-graph: one group per meridian and link path, its edges as l polylines\n";
  if(!material_library.empty()) writer << "mtllib " << material_library << '\n';
  std::vector<bool> on_cut(number.size(), false);
  for(const auto& curve : curves)
    for(const auto& e : curve.second) on_cut[e[0]] = on_cut[e[1]] = true;
  std::size_t count = 0, rank = 0;
  for(auto v : vertices(tm))
  {
    if(on_cut[rank])
    {
      const auto& p = get(CGAL::vertex_point, tm, v);
      writer << "v " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
      number[rank] = ++count;
    }
    ++rank;
  }
  for(const auto& curve : curves)
  {
    Boundary_label label;
    label.kind = Boundary_label::Kind(curve.first.first);
    label.index = curve.first.second;
    const std::string name = cut_curve_name(label);
    writer << "g " << name << "\nusemtl " << name << '\n';
    for(const auto& chain : internal::chain_edges(curve.second))
    {
      writer << 'l';
      for(std::size_t v : chain) writer << ' ' << number[v];
      writer << '\n';
    }
  }
  writer.flush();
}

/// Writes the `.mtl` of `write_labelled_cut_obj()`: one material per meridian and link path of
/// `side_labels`, coloured as in the pictures (`boundary_label_colour()`).
template <class TriangleMesh, class SideLabelMap>
void write_cut_materials(std::ostream& out, const TriangleMesh& tm, SideLabelMap side_labels)
{
  std::vector<std::size_t> rank;
  out << "# colours of the cut's curves, as in the pictures of the unfolding\n";
  for(const auto& curve : internal::cut_curve_edges(tm, side_labels, rank))
  {
    Boundary_label label;
    label.kind = Boundary_label::Kind(curve.first.first);
    label.index = curve.first.second;
    double rgb[3];
    internal::parse_hex_colour(boundary_label_colour(label), rgb);
    out << "newmtl " << cut_curve_name(label) << "\nKd " << rgb[0] / 255 << ' ' << rgb[1] / 255 << ' ' << rgb[2] / 255
        << "\nKa 0 0 0\nillum 1\n";
  }
}

/// Writes `tm` as ASCII PLY for a 3D view of the cut: each vertex with the colour
/// `vertex_colour(v)` (an `std::array<unsigned char, 3>`), the faces, and an `edge` element with
/// every seam and input-boundary edge of `side_labels` in the colour of its side
/// (`boundary_label_colour()`, the two copies of a curve share it). Cost: O(V + F).
template <class TriangleMesh, class VertexColour, class SideLabelMap>
void write_seam_ply(std::ostream& out, const TriangleMesh& tm, VertexColour vertex_colour, SideLabelMap side_labels)
{
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t n = 0;
  for(auto v : vertices(tm)) put(index, v, n++);
  std::vector<std::pair<std::array<std::size_t, 2>, std::string> > edges;
  for(auto f : faces(tm))
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const Boundary_label label = get(side_labels, h);
      if(label.is_set() && !label.is_reversed)
        edges.push_back({{{get(index, source(h, tm)), get(index, target(h, tm))}}, boundary_label_colour(label)});
    }
  internal::Buffered_text_writer writer(out);
  writer << "ply\nformat ascii 1.0\ncomment the surface coloured by a scalar field, the cut as coloured edges\n"
         << "element vertex " << n
         << "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar green\n"
            "property uchar blue\nelement face " << std::size_t(num_faces(tm))
         << "\nproperty list uchar int vertex_indices\nelement edge " << edges.size()
         << "\nproperty int vertex1\nproperty int vertex2\nproperty uchar red\nproperty uchar green\n"
            "property uchar blue\nend_header\n";
  for(auto v : vertices(tm))
  {
    const auto& p = get(CGAL::vertex_point, tm, v);
    const std::array<unsigned char, 3> c = vertex_colour(v);
    writer << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << ' '
           << std::size_t(c[0]) << ' ' << std::size_t(c[1]) << ' ' << std::size_t(c[2]) << '\n';
  }
  for(auto f : faces(tm))
  {
    std::vector<std::size_t> corners;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm)) corners.push_back(get(index, target(h, tm)));
    writer << corners.size();
    for(std::size_t c : corners) writer << ' ' << c;
    writer << '\n';
  }
  for(const auto& e : edges)
  {
    double rgb[3];
    internal::parse_hex_colour(e.second, rgb);
    writer << e.first[0] << ' ' << e.first[1] << ' ' << std::size_t(rgb[0]) << ' ' << std::size_t(rgb[1]) << ' '
           << std::size_t(rgb[2]) << '\n';
  }
  writer.flush();
}

/// @}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_CUT_VIEWS_H
