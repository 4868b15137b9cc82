// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The output step of the cut-graph builder, shared by every linker: from the cut working disk to
// its boundary, the refined (glued back) surface, the seam edges and the cut as polylines.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CUT_GRAPH_OUTPUT_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CUT_GRAPH_OUTPUT_H

#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <cmath>
#include <cstddef>
#include <queue>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// The refined mesh of `out`: one vertex per uncut point of the disk, the disk's faces in
/// breadth-first order (so that each new face meets the added ones along an edge where possible;
/// `Euler::add_face` copes with the remaining pinched intermediate fans). Returns the refined
/// vertex of each uncut point.
template <class TriangleMesh, class LabelMap, class CutGraph>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
glue_disk(const Working_disk<TriangleMesh, LabelMap>& disk, CutGraph& out)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  TriangleMesh& tm = disk.mesh();
  std::vector<vertex_descriptor> refined_of_uncut(disk.number_of_uncut_points(), GT::null_vertex());
  auto rvpm = get(CGAL::vertex_point, out.refined_mesh);
  reserve(out.refined_mesh, static_cast<typename GT::vertices_size_type>(num_vertices(tm)),
          static_cast<typename GT::edges_size_type>(num_edges(tm)), static_cast<typename GT::faces_size_type>(num_faces(tm)));
  out.disk_to_refined_vertices.reserve(num_vertices(tm));
  for(vertex_descriptor v : vertices(tm))
  {
    vertex_descriptor& r = refined_of_uncut[disk.uncut_point(v)];
    if(r == GT::null_vertex())
    {
      r = add_vertex(out.refined_mesh);
      put(rvpm, r, get(disk.vertex_point_map(), v));
    }
    out.disk_to_refined_vertices.emplace_back(v, r);
  }
  auto visited = get(CGAL::dynamic_face_property_t<bool>(), tm);
  for(face_descriptor f : faces(tm)) put(visited, f, false);
  std::vector<vertex_descriptor> corners;
  std::queue<face_descriptor> queue;
  for(face_descriptor seed : faces(tm))
  {
    if(get(visited, seed)) continue;
    queue.push(seed);
    put(visited, seed, true);
    while(!queue.empty())
    {
      const face_descriptor f = queue.front();
      queue.pop();
      corners.clear();
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
        corners.push_back(refined_of_uncut[disk.uncut_point(target(h, tm))]);
      const face_descriptor rf = CGAL::Euler::add_face(corners, out.refined_mesh);
      if(rf == GT::null_face())
        throw std::runtime_error("Cut_graph_builder: gluing the disk back failed at a face (non-manifold gluing)");
      out.disk_to_refined_faces.emplace_back(f, rf);
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      {
        const halfedge_descriptor o = opposite(h, tm);
        if(!is_border(o, tm) && !get(visited, face(o, tm))) { put(visited, face(o, tm), true); queue.push(face(o, tm)); }
      }
    }
  }
  return refined_of_uncut;
}

/// `out.polylines`: chains of seam edges of `out.refined_mesh` between vertices of seam degree
/// other than 2 (closed chains repeat their first point), and `out.statistics.cut_length`.
template <class CutGraph>
void trace_seam_polylines(CutGraph& out)
{
  typedef typename CutGraph::GT GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  const auto& rm = out.refined_mesh;
  auto rvpm = get(CGAL::vertex_point, rm);
  auto seam_flag = get(CGAL::dynamic_edge_property_t<bool>(), rm);
  auto used = get(CGAL::dynamic_edge_property_t<bool>(), rm);
  for(edge_descriptor e : edges(rm)) { put(seam_flag, e, false); put(used, e, false); }
  for(edge_descriptor e : out.seam_edges) put(seam_flag, e, true);
  auto seam_degree = [&](vertex_descriptor v) {
    std::size_t d = 0;
    for(halfedge_descriptor h : halfedges_around_target(v, rm))
      if(get(seam_flag, edge(h, rm))) ++d;
    return d;
  };
  auto walk = [&](halfedge_descriptor h) { // h: first seam halfedge, walked from its source
    out.polylines.emplace_back(1, get(rvpm, source(h, rm)));
    while(true)
    {
      put(used, edge(h, rm), true);
      const vertex_descriptor v = target(h, rm);
      out.polylines.back().push_back(get(rvpm, v));
      out.statistics.cut_length += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(rvpm, source(h, rm)), get(rvpm, v))));
      if(seam_degree(v) != 2) break;
      halfedge_descriptor nh = GT::null_halfedge();
      for(halfedge_descriptor g : halfedges_around_source(v, rm))
        if(get(seam_flag, edge(g, rm)) && !get(used, edge(g, rm))) { nh = g; break; }
      if(nh == GT::null_halfedge()) break; // closed chain
      h = nh;
    }
  };
  for(edge_descriptor e : out.seam_edges)
  {
    if(get(used, e)) continue;
    for(int side = 0; side < 2; ++side)
    {
      const halfedge_descriptor h = side == 0 ? halfedge(e, rm) : opposite(halfedge(e, rm), rm);
      if(seam_degree(source(h, rm)) != 2) { walk(h); break; }
    }
  }
  // Remaining: closed chains (seam-degree-2 vertices only), and the pieces of chains with both ends
  // at degree != 2 starting from the other end.
  for(edge_descriptor e : out.seam_edges)
  {
    if(get(used, e)) continue;
    const halfedge_descriptor h = halfedge(e, rm);
    if(seam_degree(source(h, rm)) == 2 && seam_degree(target(h, rm)) != 2)
      walk(opposite(h, rm));
    else
      walk(h);
  }
}

/// Fills the outputs of `Cut_graph` from the cut working disk (which is `out.disk`): the disk's
/// boundary in order, `refined_mesh` (the disk's faces with the copies of each uncut point merged),
/// its seam edges, the correspondences, the polylines of the cut and `out.statistics.cut_length`.
/// Cost: O(n).
/// \pre the disk has one boundary.
/// \throws std::runtime_error if the gluing is not manifold (an internal error).
template <class TriangleMesh, class LabelMap, class CutGraph>
void write_cut_graph_outputs(const Working_disk<TriangleMesh, LabelMap>& disk, CutGraph& out)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  TriangleMesh& tm = disk.mesh();
  for(halfedge_descriptor h : halfedges(tm))
    if(is_border(h, tm))
    {
      for(halfedge_descriptor b : halfedges_around_face(h, tm)) out.disk_boundary.push_back(b);
      break;
    }
  const std::vector<vertex_descriptor> refined_of_uncut = glue_disk(disk, out);
  // Seam edges: border edges of the disk that are interior in the refined mesh; each appears twice
  // on the disk boundary (its two sides) and is kept once.
  for(halfedge_descriptor b : out.disk_boundary)
  {
    const std::size_t ux = disk.uncut_point(source(b, tm)), uy = disk.uncut_point(target(b, tm));
    // b runs x -> y outside the disk; the refined face next to it holds y -> x.
    const std::pair<halfedge_descriptor, bool> hr = halfedge(refined_of_uncut[uy], refined_of_uncut[ux], out.refined_mesh);
    if(!hr.second)
      throw std::runtime_error("Cut_graph_builder: internal error, a disk border edge is missing in the refined mesh");
    if(is_border(opposite(hr.first, out.refined_mesh), out.refined_mesh)) continue;
    if(ux < uy) out.seam_edges.push_back(edge(hr.first, out.refined_mesh));
  }
  trace_seam_polylines(out);
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_CUT_GRAPH_OUTPUT_H
