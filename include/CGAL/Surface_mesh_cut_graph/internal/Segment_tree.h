// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nearest-segment queries over a fixed set of 2D segments (the boundaries of a planar embedding).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_TREE_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_TREE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// A static bounding-volume hierarchy over 2D segments, for exact nearest-segment queries.
/// Build O(m log m), query O(log m) on well-spread input.
class Segment_tree
{
public:
  struct Segment { std::array<double, 2> a, b; std::size_t id; };
  struct Nearest { std::size_t id = std::numeric_limits<std::size_t>::max(); double t = 0.; double squared_distance = std::numeric_limits<double>::infinity(); };

  void build(std::vector<Segment> segments)
  {
    m_segments = std::move(segments);
    m_nodes.clear();
    m_order.resize(m_segments.size());
    for(std::size_t i = 0; i < m_order.size(); ++i) m_order[i] = i;
    if(!m_segments.empty()) build_node(0, m_segments.size());
  }
  bool empty() const { return m_segments.empty(); }
  const Segment& segment(std::size_t i) const { return m_segments[i]; }

  /// Nearest segment to p (index into the segment list, parameter from a to b, squared distance).
  Nearest nearest(const std::array<double, 2>& p) const
  {
    Nearest best;
    if(m_nodes.empty()) return best;
    std::vector<std::size_t> stack(1, 0);
    while(!stack.empty())
    {
      const Node& node = m_nodes[stack.back()];
      stack.pop_back();
      if(box_distance(node, p) >= best.squared_distance) continue;
      if(node.left == npos)
      {
        for(std::size_t k = node.begin; k < node.end; ++k)
        {
          const Segment& s = m_segments[m_order[k]];
          double t;
          const double d = point_segment(p, s.a, s.b, t);
          if(d < best.squared_distance) { best.squared_distance = d; best.t = t; best.id = m_order[k]; }
        }
        continue;
      }
      const double dl = box_distance(m_nodes[node.left], p), dr = box_distance(m_nodes[node.right], p);
      if(dl < dr) { stack.push_back(node.right); stack.push_back(node.left); }
      else { stack.push_back(node.left); stack.push_back(node.right); }
    }
    return best;
  }

  static double point_segment(const std::array<double, 2>& p, const std::array<double, 2>& a, const std::array<double, 2>& b, double& t)
  {
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len2 = dx * dx + dy * dy;
    t = len2 > 0. ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0.;
    t = std::min(1., std::max(0., t));
    const double x = a[0] + t * dx - p[0], y = a[1] + t * dy - p[1];
    return x * x + y * y;
  }

private:
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  struct Node { double lo[2], hi[2]; std::size_t begin, end, left = npos, right = npos; };

  static double box_distance(const Node& n, const std::array<double, 2>& p)
  {
    double d = 0.;
    for(int c = 0; c < 2; ++c)
    {
      const double e = std::max(0., std::max(n.lo[c] - p[c], p[c] - n.hi[c]));
      d += e * e;
    }
    return d;
  }

  std::size_t build_node(std::size_t begin, std::size_t end)
  {
    const std::size_t index = m_nodes.size();
    m_nodes.push_back(Node());
    Node node;
    node.begin = begin;
    node.end = end;
    node.lo[0] = node.lo[1] = std::numeric_limits<double>::infinity();
    node.hi[0] = node.hi[1] = -std::numeric_limits<double>::infinity();
    for(std::size_t k = begin; k < end; ++k)
    {
      const Segment& s = m_segments[m_order[k]];
      for(int c = 0; c < 2; ++c)
      {
        node.lo[c] = std::min(node.lo[c], std::min(s.a[c], s.b[c]));
        node.hi[c] = std::max(node.hi[c], std::max(s.a[c], s.b[c]));
      }
    }
    if(end - begin > 4)
    {
      const int axis = (node.hi[0] - node.lo[0] >= node.hi[1] - node.lo[1]) ? 0 : 1;
      const std::size_t middle = begin + (end - begin) / 2;
      std::nth_element(m_order.begin() + static_cast<std::ptrdiff_t>(begin),
                       m_order.begin() + static_cast<std::ptrdiff_t>(middle),
                       m_order.begin() + static_cast<std::ptrdiff_t>(end),
                       [&](std::size_t x, std::size_t y) {
                         return m_segments[x].a[axis] + m_segments[x].b[axis] <
                                m_segments[y].a[axis] + m_segments[y].b[axis];
                       });
      node.left = build_node(begin, middle);
      node.right = build_node(middle, end);
    }
    m_nodes[index] = node;
    return index;
  }

  std::vector<Segment> m_segments;
  std::vector<std::size_t> m_order;
  std::vector<Node> m_nodes;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_TREE_H
