// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Link paths routed on the working disk by shortest paths, where a straight segment of the planar
// embedding cannot be traced: along interior edges, or, for the source variant, through vertices
// and edge midpoints with a cost per face crossed.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_PATH_ROUTER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_PATH_ROUTER_H

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Shortest_paths.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// A link path from an allowed start on the base loop of the working disk to the nearest vertex
/// of another loop, found by a multi-source Dijkstra with 3D lengths. Each search fills a curve of
/// the disk, its two end vertices and the loop reached, or returns false if no other loop can be
/// reached. Cost: O(n log n) per search.
template <class TriangleMesh, class LabelMap>
class Edge_path_router
{
public:
  typedef Working_disk<TriangleMesh, LabelMap> Disk;
  typedef typename Disk::GT GT;
  typedef typename Disk::vertex_descriptor vertex_descriptor;
  typedef typename Disk::halfedge_descriptor halfedge_descriptor;
  typedef typename Disk::edge_descriptor edge_descriptor;
  typedef typename Disk::face_descriptor face_descriptor;
  static constexpr std::size_t npos = Disk::npos;

  /// The ends of a routed link path.
  struct Route
  {
    vertex_descriptor start = GT::null_vertex(), end = GT::null_vertex();
    std::size_t reached_loop = npos;
  };

  explicit Edge_path_router(const Disk& disk) : m_disk(disk), m_tm(disk.mesh()) {}

  /// Through interior vertices and interior edges only, so that the path is a simple chord of the
  /// surface like a traced segment. With `leave_through_faces`, a start may also leave through the
  /// middle of the edge opposite to it in one of its faces, to the far corner of the face beyond:
  /// a start whose only face is an ear (both neighbours on the boundary; e.g. the copies of s after
  /// several links through a source point) has no interior edge, but that step still is a chord.
  /// It splits two faces.
  bool interior_edge_path(const std::vector<vertex_descriptor>& starts, bool leave_through_faces,
                          Surface_curve<TriangleMesh>& curve, Route& route) const
  {
    const std::size_t base = m_disk.base();
    const auto loop_of = m_disk.loop_marks();
    auto dist = get(CGAL::dynamic_vertex_property_t<double>(), m_tm);
    auto pred = get(CGAL::dynamic_vertex_property_t<halfedge_descriptor>(), m_tm);
    // For a vertex reached from a start through a face: the edge crossed (from the start's face,
    // so its source and target are the two other corners of that face); null otherwise.
    auto crossed = get(CGAL::dynamic_vertex_property_t<halfedge_descriptor>(), m_tm);
    for(vertex_descriptor v : vertices(m_tm))
    {
      put(dist, v, std::numeric_limits<double>::infinity());
      put(pred, v, GT::null_halfedge());
      put(crossed, v, GT::null_halfedge());
    }
    for(vertex_descriptor v : starts) put(dist, v, 0.);
    auto is_start = [&](vertex_descriptor v) { return get(pred, v) == GT::null_halfedge(); };
    auto is_goal = [&](vertex_descriptor v) { return !is_start(v) && get(loop_of, v) != npos && get(loop_of, v) != base; };
    auto expand = [&](vertex_descriptor v, double d, const auto& relax) {
      if(!is_start(v) && get(loop_of, v) != npos) return; // back on the base loop
      for(halfedge_descriptor h : halfedges_around_source(v, m_tm))
        if(m_disk.is_interior_edge(h) && relax(target(h, m_tm), d + m_disk.distance(v, target(h, m_tm))))
        {
          put(pred, target(h, m_tm), h);
          put(crossed, target(h, m_tm), GT::null_halfedge());
        }
      if(leave_through_faces && is_start(v)) leave_start_through_faces(v, d, loop_of, relax, pred, crossed);
    };
    const vertex_descriptor reached = search_shortest_paths(starts, dist, GT::null_vertex(), expand, is_goal);
    if(reached == GT::null_vertex()) return false;
    // The vertices from the goal back to the start; a step reached through a face is the only one
    // whose halfedge does not point at its vertex (see `crossed`); only its source is read back.
    std::vector<vertex_descriptor> chain;
    for(vertex_descriptor v = reached; get(pred, v) != GT::null_halfedge(); v = source(get(pred, v), m_tm))
      chain.push_back(v);
    std::reverse(chain.begin(), chain.end());
    curve.points.clear();
    curve.is_closed = false;
    Edge_point<TriangleMesh> ep;
    ep.t = 1.;
    ep.halfedge = opposite(get(pred, chain.front()), m_tm); // target: the start vertex
    curve.points.push_back(ep);
    for(vertex_descriptor v : chain)
    {
      if(get(crossed, v) != GT::null_halfedge())
      {
        ep.halfedge = get(crossed, v);
        ep.t = 0.5;
        curve.points.push_back(ep);
        ep.halfedge = next(opposite(get(crossed, v), m_tm), m_tm); // target: v, in the face beyond
        ep.t = 1.;
        curve.points.push_back(ep);
        continue;
      }
      ep.halfedge = get(pred, v);
      curve.points.push_back(ep);
    }
    route.start = source(get(pred, chain.front()), m_tm);
    route.end = reached;
    route.reached_loop = get(loop_of, reached);
    return true;
  }

  // A start v: through the midpoint of the opposite edge x -> y of each of its faces (h runs
  // v -> x) to the corner z of the face beyond, if z is interior or on another loop.
  template <class LoopMap, class Relax, class PredecessorMap, class CrossedMap>
  void leave_start_through_faces(vertex_descriptor v, double d, const LoopMap& loop_of, const Relax& relax,
                                 PredecessorMap& pred, CrossedMap& crossed) const
  {
    for(halfedge_descriptor h : halfedges_around_source(v, m_tm))
    {
      if(is_border(h, m_tm)) continue;
      const halfedge_descriptor xy = next(h, m_tm);
      if(is_border(opposite(xy, m_tm), m_tm)) continue;
      const vertex_descriptor z = target(next(opposite(xy, m_tm), m_tm), m_tm);
      if(is_border(z, m_tm) && (get(loop_of, z) == npos || get(loop_of, z) == m_disk.base())) continue;
      if(z == v) continue;
      const std::array<double, 3> m = m_disk.edge_midpoint(xy);
      if(relax(z, d + Disk::length(m_disk.point(v), m) + Disk::length(m, m_disk.point(z))))
      {
        put(pred, z, h); // only its source (the start) is read back
        put(crossed, z, xy);
      }
    }
  }

  /// The source variant's link when the straight segment from s cannot be traced in the current
  /// embedding (it meets a linked hole, which still is a hole of the plane domain). A fresh
  /// embedding would put the copies of s at the ends of the earlier link paths, and the next
  /// segment would run alongside them, crossing every edge their insertion made, so the mesh would
  /// double every few links. Instead: a multi-source Dijkstra from the copies of s whose nodes are
  /// the vertices and the edge midpoints of the disk, to the nearest vertex of another loop, with
  /// 3D lengths plus `crossing_penalty` for each face crossed (each crossing adds a vertex and
  /// splits two faces). The path follows interior edges where the surface is free, and crosses
  /// faces only where earlier links leave no interior vertex, near s; no path gains by squeezing
  /// along an earlier one, so each link adds O(its crossings) vertices.
  /// Steps inside a face (u, v, w): vertex v to w along an interior edge; v to the midpoint of the
  /// opposite edge; a midpoint into the face beyond its edge, to the far corner or to the midpoint
  /// of one of the two other edges. Border vertices are entered only as goals. A route that would
  /// cross one face twice is refused.
  bool source_route(const std::vector<vertex_descriptor>& starts, double crossing_penalty,
                    Surface_curve<TriangleMesh>& curve, Route& route) const
  {
    Route_search search(*this, crossing_penalty);
    const vertex_descriptor reached = search.run(starts);
    if(reached == GT::null_vertex()) return false;
    return search.walk_back(reached, curve, route);
  }

private:
  // The search of `source_route`. A node is a vertex, or an edge (its midpoint) given by one of
  // its halfedges; each records how it was reached.
  struct Route_search
  {
    // From a vertex (`from_vertex`) or from the midpoint of the edge of `from_edge`; `face_side`
    // is the halfedge of that edge in the face the step crossed (null for a step along an edge).
    struct Step
    {
      vertex_descriptor from_vertex = GT::null_vertex();
      halfedge_descriptor from_edge = GT::null_halfedge();
      halfedge_descriptor face_side = GT::null_halfedge();
    };
    // A node of the search: a vertex, or (v null) the edge of a halfedge.
    struct Node { vertex_descriptor v; halfedge_descriptor e; };
    struct Node_distance
    {
      Route_search* search;
      friend double get(const Node_distance& m, const Node& n)
      {
        return n.v != GT::null_vertex() ? get(m.search->vertex_distance, n.v) : get(m.search->edge_distance, edge(n.e, m.search->tm));
      }
      friend void put(const Node_distance& m, const Node& n, double d)
      {
        if(n.v != GT::null_vertex()) put(m.search->vertex_distance, n.v, d);
        else put(m.search->edge_distance, edge(n.e, m.search->tm), d);
      }
    };

    const Disk& disk;
    TriangleMesh& tm;
    const double penalty;
    typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::type loop_of;
    typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<double> >::type vertex_distance;
    typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<double> >::type edge_distance;
    typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Step> >::type vertex_step;
    typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<bool> >::type is_start;
    typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<Step> >::type edge_step;

    Route_search(const Edge_path_router& router, double crossing_penalty)
      : disk(router.m_disk), tm(router.m_tm), penalty(crossing_penalty), loop_of(disk.loop_marks()),
        vertex_distance(get(CGAL::dynamic_vertex_property_t<double>(), tm)),
        edge_distance(get(CGAL::dynamic_edge_property_t<double>(), tm)),
        vertex_step(get(CGAL::dynamic_vertex_property_t<Step>(), tm)),
        is_start(get(CGAL::dynamic_vertex_property_t<bool>(), tm)),
        edge_step(get(CGAL::dynamic_edge_property_t<Step>(), tm))
    {
      const double infinity = std::numeric_limits<double>::infinity();
      for(vertex_descriptor v : vertices(tm)) { put(vertex_distance, v, infinity); put(is_start, v, false); }
      for(edge_descriptor e : edges(tm)) put(edge_distance, e, infinity);
    }

    bool is_goal(vertex_descriptor v) const { return get(loop_of, v) != npos && get(loop_of, v) != disk.base(); }

    template <class Relax>
    void relax_vertex(vertex_descriptor w, double d, const Step& step_in, const Relax& relax)
    {
      if(is_border(w, tm) && !is_goal(w)) return;
      if(relax(Node{w, GT::null_halfedge()}, d)) put(vertex_step, w, step_in);
    }
    template <class Relax>
    void relax_edge(halfedge_descriptor g, double d, const Step& step_in, const Relax& relax)
    {
      if(disk.is_interior_edge(g) && relax(Node{GT::null_vertex(), g}, d)) put(edge_step, edge(g, tm), step_in);
    }

    template <class Relax>
    void expand_vertex(vertex_descriptor v, double d, const Relax& relax)
    {
      const std::array<double, 3> pv = disk.point(v);
      for(halfedge_descriptor h : halfedges_around_target(v, tm))
      {
        if(is_border(h, tm)) continue;
        const halfedge_descriptor vw = next(h, tm), wu = next(vw, tm);
        Step along;
        along.from_vertex = v;
        if(disk.is_interior_edge(vw)) relax_vertex(target(vw, tm), d + Disk::length(pv, disk.point(target(vw, tm))), along, relax);
        Step across = along;
        across.face_side = wu;
        relax_edge(wu, d + Disk::length(pv, disk.edge_midpoint(wu)) + penalty, across, relax);
      }
    }

    // Into the face beyond the edge of `e`: the side of the edge not in the face it was entered from.
    template <class Relax>
    void expand_edge(halfedge_descriptor e, double d, const Relax& relax)
    {
      const halfedge_descriptor g = opposite(get(edge_step, edge(e, tm)).face_side, tm); // x -> y beyond
      if(is_border(g, tm)) return;
      const std::array<double, 3> pm = disk.edge_midpoint(g);
      Step across;
      across.from_edge = g;
      across.face_side = g;
      const halfedge_descriptor yz = next(g, tm), zx = next(yz, tm);
      relax_vertex(target(yz, tm), d + Disk::length(pm, disk.point(target(yz, tm))), across, relax);
      Step to_yz = across, to_zx = across;
      to_yz.face_side = yz;
      to_zx.face_side = zx;
      relax_edge(yz, d + Disk::length(pm, disk.edge_midpoint(yz)) + penalty, to_yz, relax);
      relax_edge(zx, d + Disk::length(pm, disk.edge_midpoint(zx)) + penalty, to_zx, relax);
    }

    // The goal reached first, or null.
    vertex_descriptor run(const std::vector<vertex_descriptor>& starts)
    {
      std::vector<Node> start_nodes;
      for(vertex_descriptor v : starts)
      {
        put(vertex_distance, v, 0.);
        put(vertex_step, v, Step());
        put(is_start, v, true);
        start_nodes.push_back(Node{v, GT::null_halfedge()});
      }
      auto expand = [&](const Node& n, double d, const auto& relax) {
        if(n.v != GT::null_vertex()) expand_vertex(n.v, d, relax);
        else expand_edge(n.e, d, relax);
      };
      auto settle = [&](const Node& n) { return n.v != GT::null_vertex() && is_goal(n.v); };
      return search_shortest_paths(start_nodes, Node_distance{this}, Node{GT::null_vertex(), GT::null_halfedge()}, expand, settle).v;
    }

    // Walks back from the goal to a start; every crossing step names its face, and a face crossed
    // twice would make the curve touch itself there.
    bool walk_back(vertex_descriptor reached, Surface_curve<TriangleMesh>& curve, Route& route) const
    {
      std::vector<Edge_point<TriangleMesh> > points;
      std::vector<face_descriptor> crossed_faces;
      Edge_point<TriangleMesh> ep;
      ep.halfedge = halfedge(reached, tm);
      ep.t = 1.;
      points.push_back(ep);
      Step step_back = get(vertex_step, reached);
      vertex_descriptor start = GT::null_vertex();
      for(std::size_t guard = 0; guard <= num_vertices(tm) + num_edges(tm); ++guard)
      {
        if(step_back.face_side != GT::null_halfedge()) crossed_faces.push_back(face(step_back.face_side, tm));
        if(step_back.from_vertex != GT::null_vertex())
        {
          const vertex_descriptor u = step_back.from_vertex;
          ep.halfedge = halfedge(u, tm);
          ep.t = 1.;
          points.push_back(ep);
          if(get(is_start, u)) { start = u; break; }
          step_back = get(vertex_step, u);
        }
        else if(step_back.from_edge != GT::null_halfedge())
        {
          ep.halfedge = step_back.from_edge;
          ep.t = 0.5;
          points.push_back(ep);
          step_back = get(edge_step, edge(step_back.from_edge, tm));
        }
        else
          return false;
      }
      if(start == GT::null_vertex()) return false;
      std::sort(crossed_faces.begin(), crossed_faces.end());
      if(std::adjacent_find(crossed_faces.begin(), crossed_faces.end()) != crossed_faces.end()) return false;
      std::reverse(points.begin(), points.end());
      curve.points = points;
      curve.is_closed = false;
      route.start = start;
      route.end = reached;
      route.reached_loop = get(loop_of, reached);
      return true;
    }
  };

  const Disk& m_disk;
  TriangleMesh& m_tm;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_EDGE_PATH_ROUTER_H
