// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The link paths of the source-point variant (the paper's Fig. 6c), all at once: a shortest-path
// tree from the source point s in the dual graph of the working disk, whose branches carry their
// paths side by side.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SOURCE_TREE_LINKER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SOURCE_TREE_LINKER_H

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Shortest_paths.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <array>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// The link paths from s to the nearest vertex of every loop of the working disk but the base,
/// along a shortest-path tree of the dual graph: faces joined across interior edges, a face reached
/// at the midpoint of its entry edge, 3D lengths. The dual graph needs no interior vertex, so s may
/// lie in a strip of faces without any. The faces around s are the roots, left by their edge
/// opposite s; a face (x, y, z) entered by x y is left by z x and y z, and its far corner z may end
/// a path; a neighbour of s on a boundary ends one along their edge.
///
/// An entry edge carries one curve per path below it, side by side: in the order from x to y, the
/// curves that leave by z x, the one that ends at z, those that leave by y z, so that no two cross
/// in any face, and curve j of n crosses the edge at t = (j + 1) / (n + 1). The curves meet only at
/// s and each ends on its own boundary: cut open, they give the word γ₁Γ₁γ₂Γ₁⁻¹Γ₂γ₃Γ₂⁻¹… of
/// 3b̄ - 2 sides (3b̄ for an interior s). Each crossing adds a vertex, so the disk grows by twice
/// the summed lengths of the paths in faces.
template <class TriangleMesh, class LabelMap>
class Source_tree_linker
{
public:
  typedef Working_disk<TriangleMesh, LabelMap> Disk;
  typedef typename Disk::GT GT;
  typedef typename Disk::vertex_descriptor vertex_descriptor;
  typedef typename Disk::halfedge_descriptor halfedge_descriptor;
  typedef typename Disk::face_descriptor face_descriptor;
  static constexpr std::size_t npos = Disk::npos;

  Source_tree_linker(const Disk& disk, vertex_descriptor s)
    : m_disk(disk), m_tm(disk.mesh()), m_s(s), m_loop_of(disk.loop_marks()),
      m_distance(get(CGAL::dynamic_face_property_t<double>(), m_tm)),
      m_entry(get(CGAL::dynamic_face_property_t<halfedge_descriptor>(), m_tm)),
      m_through(get(CGAL::dynamic_face_property_t<std::size_t>(), m_tm)),
      m_first_curve(get(CGAL::dynamic_face_property_t<std::size_t>(), m_tm)),
      m_goal_at(get(CGAL::dynamic_face_property_t<std::size_t>(), m_tm))
  {}

  /// Fills `curves` in label order and returns the number of edge crossings (each becomes a vertex
  /// of the disk); npos if a boundary cannot be reached through the dual graph. Cost: O(F log F)
  /// for the tree, plus the number of crossings.
  /// \throws std::runtime_error on an internal inconsistency of the tree's labels.
  std::size_t link_paths(std::vector<Surface_curve<TriangleMesh> >& curves)
  {
    curves.clear();
    grow_tree();
    std::size_t number_of_curves = 0, crossings = 0;
    for(std::size_t r = 0; r < m_disk.loops().size(); ++r)
    {
      if(r == m_disk.base()) continue;
      if(m_goals[r].z == GT::null_vertex()) return npos;
      ++number_of_curves;
      if(m_goals[r].f == GT::null_face()) continue;
      put(m_goal_at, m_goals[r].f, r);
      for(face_descriptor f = m_goals[r].f; get(m_entry, f) != GT::null_halfedge(); f = parent(f))
      {
        put(m_through, f, get(m_through, f) + 1);
        ++crossings;
      }
    }
    const std::vector<std::size_t> loop_of_curve = order_curves(number_of_curves);
    curves.resize(number_of_curves);
    for(std::size_t k = 0; k < number_of_curves; ++k) make_curve(k, m_goals[loop_of_curve[k]], curves[k]);
    return crossings;
  }

private:
  // The end of the path to each boundary: its vertex, and the face whose far corner it is (null:
  // the edge from s).
  struct Goal { double d; vertex_descriptor z; face_descriptor f; };

  bool is_goal(vertex_descriptor v) const { return get(m_loop_of, v) != npos && get(m_loop_of, v) != m_disk.base(); }

  void offer(vertex_descriptor z, double d, face_descriptor f)
  {
    if(is_goal(z) && d < m_goals[get(m_loop_of, z)].d) m_goals[get(m_loop_of, z)] = Goal{d, z, f};
  }

  // Dijkstra over the dual graph (`search_shortest_paths`) from the faces around s, the roots (at
  // distance 0, so never entered again), left by their edge opposite s; the nearest goal of every
  // loop.
  void grow_tree()
  {
    const double infinity = std::numeric_limits<double>::infinity();
    for(face_descriptor f : faces(m_tm))
    {
      put(m_distance, f, infinity);
      put(m_entry, f, GT::null_halfedge());
      put(m_through, f, 0);
      put(m_goal_at, f, npos);
    }
    m_goals.assign(m_disk.loops().size(), Goal{infinity, GT::null_vertex(), GT::null_face()});
    const std::array<double, 3> ps = m_disk.point(m_s);
    for(halfedge_descriptor h : halfedges_around_target(m_s, m_tm))
      if(!is_border(h, m_tm)) put(m_distance, face(h, m_tm), 0.);
    std::vector<face_descriptor> starts;
    for(halfedge_descriptor h : halfedges_around_target(m_s, m_tm))
    {
      offer(source(h, m_tm), Disk::length(ps, m_disk.point(source(h, m_tm))), GT::null_face());
      if(is_border(h, m_tm)) continue;
      const halfedge_descriptor opposite_s = next(next(h, m_tm), m_tm), into = opposite(opposite_s, m_tm);
      if(is_border(into, m_tm)) continue;
      const double d = Disk::length(ps, m_disk.edge_midpoint(opposite_s));
      if(!(d < get(m_distance, face(into, m_tm)))) continue;
      if(get(m_distance, face(into, m_tm)) == infinity) starts.push_back(face(into, m_tm));
      put(m_distance, face(into, m_tm), d);
      put(m_entry, face(into, m_tm), into);
    }
    // A face (x, y, z) entered by x y: its far corner z may end a path; it is left by z x and y z.
    auto expand = [&](face_descriptor f, double d, const auto& relax) {
      const halfedge_descriptor xy = get(m_entry, f), yz = next(xy, m_tm), zx = next(yz, m_tm);
      const std::array<double, 3> m = m_disk.edge_midpoint(xy);
      offer(target(yz, m_tm), d + Disk::length(m, m_disk.point(target(yz, m_tm))), f);
      for(halfedge_descriptor side : {zx, yz})
      {
        const halfedge_descriptor into = opposite(side, m_tm);
        if(!is_border(into, m_tm) && relax(face(into, m_tm), d + Disk::length(m, m_disk.edge_midpoint(side))))
          put(m_entry, face(into, m_tm), into);
      }
    };
    search_shortest_paths(starts, m_distance, GT::null_face(), expand, [](face_descriptor) { return false; });
  }

  // The parent of a tree face: the face across its entry edge (a root, or a tree face).
  face_descriptor parent(face_descriptor f) const { return face(opposite(get(m_entry, f), m_tm), m_tm); }

  // side: a halfedge of a face, towards a child that carries curves.
  bool is_tree_child(halfedge_descriptor side) const
  {
    const halfedge_descriptor into = opposite(side, m_tm);
    return !is_border(into, m_tm) && get(m_entry, face(into, m_tm)) == into && get(m_through, face(into, m_tm)) > 0;
  }

  // Labels, top down: around s, an edge to a boundary takes the next label, and the face beyond
  // the edge opposite s the next `through` ones; the curves through a face (x, y, z) entered by
  // x y, from `first_curve` on, are those of the child across z x, the one ending at z, those of
  // the child across y z. Returns the loop of each curve, in label order.
  std::vector<std::size_t> order_curves(std::size_t number_of_curves)
  {
    std::vector<std::size_t> loop_of_curve(number_of_curves, npos);
    std::size_t next_label = 0;
    std::vector<face_descriptor> stack;
    for(halfedge_descriptor h : halfedges_around_target(m_s, m_tm))
    {
      const vertex_descriptor a = source(h, m_tm);
      if(is_goal(a) && m_goals[get(m_loop_of, a)].z == a && m_goals[get(m_loop_of, a)].f == GT::null_face())
        loop_of_curve[next_label++] = get(m_loop_of, a);
      if(is_border(h, m_tm) || !is_tree_child(next(next(h, m_tm), m_tm))) continue;
      const face_descriptor root_child = face(opposite(next(next(h, m_tm), m_tm), m_tm), m_tm);
      put(m_first_curve, root_child, next_label);
      next_label += get(m_through, root_child);
      stack.assign(1, root_child);
      while(!stack.empty())
      {
        const face_descriptor f = stack.back();
        stack.pop_back();
        const halfedge_descriptor xy = get(m_entry, f), yz = next(xy, m_tm), zx = next(yz, m_tm);
        std::size_t label = get(m_first_curve, f);
        if(is_tree_child(zx))
        {
          const face_descriptor child = face(opposite(zx, m_tm), m_tm);
          put(m_first_curve, child, label);
          label += get(m_through, child);
          stack.push_back(child);
        }
        if(get(m_goal_at, f) != npos) loop_of_curve[label++] = get(m_goal_at, f);
        if(is_tree_child(yz))
        {
          const face_descriptor child = face(opposite(yz, m_tm), m_tm);
          put(m_first_curve, child, label);
          stack.push_back(child);
        }
      }
    }
    if(next_label != number_of_curves)
      throw std::runtime_error("Cut_graph_builder: internal error, the source tree lost a link path");
    return loop_of_curve;
  }

  // Curve k: s, its crossings from the root down, its end.
  void make_curve(std::size_t k, const Goal& goal, Surface_curve<TriangleMesh>& curve) const
  {
    curve.is_closed = false;
    Edge_point<TriangleMesh> ep;
    ep.halfedge = halfedge(m_s, m_tm);
    ep.t = 1.;
    curve.points.push_back(ep);
    std::vector<face_descriptor> branch;
    if(goal.f != GT::null_face())
      for(face_descriptor f = goal.f; get(m_entry, f) != GT::null_halfedge(); f = parent(f)) branch.push_back(f);
    for(std::size_t i = branch.size(); i-- > 0;)
    {
      ep.halfedge = get(m_entry, branch[i]);
      ep.t = double(k - get(m_first_curve, branch[i]) + 1) / double(get(m_through, branch[i]) + 1);
      curve.points.push_back(ep);
    }
    ep.halfedge = halfedge(goal.z, m_tm);
    ep.t = 1.;
    curve.points.push_back(ep);
  }

  const Disk& m_disk;
  TriangleMesh& m_tm;
  const vertex_descriptor m_s;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::type m_loop_of;
  // Per face: distance to the midpoint of its entry edge (0 for the roots), the entry halfedge (in
  // the face), the curves through it, the label of the first one, and the boundary whose path ends
  // at its far corner.
  typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<double> >::type m_distance;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<halfedge_descriptor> >::type m_entry;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::size_t> >::type m_through;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::size_t> >::type m_first_curve;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::size_t> >::type m_goal_at;
  std::vector<Goal> m_goals;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SOURCE_TREE_LINKER_H
