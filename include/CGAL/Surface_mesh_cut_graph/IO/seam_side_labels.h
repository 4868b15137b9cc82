// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_SEAM_SIDE_LABELS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_SEAM_SIDE_LABELS_H

/// \file seam_side_labels.h
/// Which side of the polygonal schema each seam corner of the refined surface lies on: the labels of
/// the disk's border carried over to `Cut_graph::refined_mesh`, where the UVs and the pictures live.

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <stdexcept>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Writes into `side_labels` (a writable halfedge property map of `cut_graph.refined_mesh`, value
/// `Boundary_label`), for every halfedge h of a face of the refined mesh, the label of the disk's
/// border halfedge that bounds the same face along the same edge (so h is on the seam or on an input
/// boundary: meridian side γ_i^±, link path side Γ_k^±, input boundary α_j), and an unset label
/// (`is_set() == false`) on every other halfedge. Border halfedges of the refined mesh get unset labels.
/// Cost: O(V + F) time and memory.
///
/// \tparam CutGraph `Cut_graph<TriangleMesh, Point>` (its `disk`, `labels`, `refined_mesh` and the
///         vertex and face correspondences are read).
/// \throws std::invalid_argument if a disk face or vertex has no refined counterpart.
template <class CutGraph, class SideLabelMap>
void seam_side_labels(const CutGraph& cut_graph, SideLabelMap side_labels)
{
  const auto& disk = cut_graph.disk;
  const auto& refined = cut_graph.refined_mesh;
  typedef typename std::remove_cv<typename std::remove_reference<decltype(refined)>::type>::type Refined;
  typedef boost::graph_traits<Refined> RT;
  for(auto h : halfedges(refined)) put(side_labels, h, Boundary_label());
  auto vertex_of = get(CGAL::dynamic_vertex_property_t<typename RT::vertex_descriptor>(), disk);
  auto face_of = get(CGAL::dynamic_face_property_t<typename RT::face_descriptor>(), disk);
  auto has_vertex = get(CGAL::dynamic_vertex_property_t<bool>(), disk);
  auto has_face = get(CGAL::dynamic_face_property_t<bool>(), disk);
  for(auto v : vertices(disk)) put(has_vertex, v, false);
  for(auto f : faces(disk)) put(has_face, f, false);
  for(const auto& pair : cut_graph.disk_to_refined_vertices)
  {
    put(vertex_of, pair.first, pair.second);
    put(has_vertex, pair.first, true);
  }
  for(const auto& pair : cut_graph.disk_to_refined_faces)
  {
    put(face_of, pair.first, pair.second);
    put(has_face, pair.first, true);
  }
  for(auto b : halfedges(disk))
  {
    if(!is_border(b, disk)) continue;
    const auto inner = opposite(b, disk); // in the disk face along the border
    const auto fd = face(inner, disk);
    if(!get(has_face, fd) || !get(has_vertex, target(inner, disk)) || !get(has_vertex, source(inner, disk)))
      throw std::invalid_argument("seam_side_labels: a disk element has no refined counterpart");
    const auto to = get(vertex_of, target(inner, disk)), from = get(vertex_of, source(inner, disk));
    for(auto h : halfedges_around_face(halfedge(get(face_of, fd), refined), refined))
      if(target(h, refined) == to && source(h, refined) == from)
      {
        put(side_labels, h, get(cut_graph.labels, b));
        break;
      }
  }
}

/// @}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_SEAM_SIDE_LABELS_H
