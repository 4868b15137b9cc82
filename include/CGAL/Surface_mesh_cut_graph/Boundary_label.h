// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_BOUNDARY_LABEL_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_BOUNDARY_LABEL_H

#include <cstddef>
#include <limits>
#include <string>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// What a border halfedge of a cut surface comes from: a piece of an input boundary alpha_j, or one
/// side of a cut (a meridian gamma_i of `Handle_cutter`, section 2.1, or a link path Gamma_k of
/// `Cut_graph_builder`, section 2.2). Each cut has two sides: `is_reversed == false` for the side
/// whose border halfedges run in the direction of the cut curve (gamma_i^+, they bound the faces
/// on the right of the curve), `is_reversed == true` for the side whose border halfedges run
/// against it (gamma_i^-, bounding the faces on its left). Input boundaries have
/// `is_reversed == false`.
struct Boundary_label
{
  /// What the border comes from: an input boundary, a side of a meridian, a side of a link path.
  enum Kind { input_boundary, meridian, link_path };

  /// The `index` of a label that is not set.
  static constexpr std::size_t no_index = (std::numeric_limits<std::size_t>::max)();

  /// What the border comes from.
  Kind kind = input_boundary;
  std::size_t index = no_index; ///< j for alpha_j, i for gamma_i, k for Gamma_k; `no_index` when unset
  /// Which side of the cut: `false` for the side along the curve (and for input boundaries), `true` for the
  /// side against it.
  bool is_reversed = false;

  /// Whether the label has an index (unlabelled border halfedges have `no_index`).
  bool is_set() const { return index != no_index; }

  /// "alpha_j", "gamma_i+", "gamma_i-", "Gamma_k+", "Gamma_k-" (indices from 1, as in the paper).
  std::string name() const
  {
    if(!is_set()) return "unlabelled";
    const std::string number = std::to_string(index + 1);
    switch(kind)
    {
    case input_boundary: return "alpha_" + number;
    case meridian: return "gamma_" + number + (is_reversed ? "-" : "+");
    default: return "Gamma_" + number + (is_reversed ? "-" : "+");
    }
  }

  friend bool operator==(const Boundary_label& a, const Boundary_label& b)
  {
    return a.kind == b.kind && a.index == b.index && a.is_reversed == b.is_reversed;
  }
  friend bool operator!=(const Boundary_label& a, const Boundary_label& b) { return !(a == b); }
};

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_BOUNDARY_LABEL_H
