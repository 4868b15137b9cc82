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

/// A static bounding-volume hierarchy over 2D segments, for exact nearest-segment queries, from
/// which segments can be erased (their nodes then count them out, so that empty subtrees are
/// skipped). Build O(m log m), query O(log m) on well-spread input, erase O(log m).
class Segment_tree
{
public:
  struct Segment { std::array<double, 2> a, b; std::size_t id; };
  struct Nearest { std::size_t id = std::numeric_limits<std::size_t>::max(); double t = 0.; double squared_distance = std::numeric_limits<double>::infinity(); };

  void build(std::vector<Segment> segments)
  {
    m_segments = std::move(segments);
    m_nodes.clear();
    m_nodes.reserve(m_segments.size() / 2 + 1);
    if(!m_segments.empty()) build_node(0, m_segments.size(), npos);
    m_erased.assign(m_segments.size(), 0);
    m_position.clear();
    m_leaf.assign(m_segments.size(), npos);
    for(std::size_t node = 0; node < m_nodes.size(); ++node)
      if(m_nodes[node].left == npos)
        for(std::size_t k = m_nodes[node].begin; k < m_nodes[node].end; ++k) m_leaf[k] = node;
    std::size_t largest = 0;
    for(const Segment& seg : m_segments) largest = (std::max)(largest, seg.id + 1);
    m_position.assign(largest, npos);
    for(std::size_t k = 0; k < m_segments.size(); ++k) m_position[m_segments[k].id] = k;
    m_size = m_segments.size();
  }
  bool empty() const { return m_segments.empty(); }

  /// Nearest segment to p closer than sqrt(bound) (its `id`, parameter from a to b, squared
  /// distance), of those not erased; `id` is `max()` if no segment is that close. A bound prunes the
  /// search, so that closest-pair loops pass their best distance so far.
  Nearest nearest(const std::array<double, 2>& p,
                  double bound = std::numeric_limits<double>::infinity()) const
  {
    Nearest best;
    best.squared_distance = bound;
    if(m_nodes.empty()) return best;
    // Depth-first with the nearer child first; the depth is at most log2(m) + 1 (median splits).
    std::array<std::size_t, 2 * 64> stack;
    std::size_t top = 0;
    stack[top++] = 0;
    while(top != 0)
    {
      const Node& node = m_nodes[stack[--top]];
      if(node.alive == 0 || box_distance(node, p) >= best.squared_distance) continue;
      if(node.left == npos)
      {
        for(std::size_t k = node.begin; k < node.end; ++k)
        {
          if(m_erased[k]) continue;
          const Segment& s = m_segments[k];
          double t;
          const double d = point_segment(p, s.a, s.b, t);
          if(d < best.squared_distance) { best.squared_distance = d; best.t = t; best.id = s.id; }
        }
        continue;
      }
      const double dl = box_distance(m_nodes[node.left], p), dr = box_distance(m_nodes[node.right], p);
      if(dl < dr) { stack[top++] = node.right; stack[top++] = node.left; }
      else { stack[top++] = node.left; stack[top++] = node.right; }
    }
    return best;
  }

  /// Takes the segment of id `id` out of the queries (the boxes stay). O(log m).
  /// \pre `id` is the id of a segment of the tree.
  void erase(std::size_t id)
  {
    const std::size_t k = m_position[id];
    if(m_erased[k]) return;
    m_erased[k] = 1;
    --m_size;
    for(std::size_t node = m_leaf[k]; node != npos; node = m_nodes[node].parent) --m_nodes[node].alive;
  }

  /// The number of segments not erased.
  std::size_t size() const { return m_size; }
  /// The number of segments the tree was built with.
  std::size_t built_size() const { return m_segments.size(); }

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
  struct Node { double lo[2], hi[2]; std::size_t begin, end, left = npos, right = npos, parent = npos, alive = 0; };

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

  std::size_t build_node(std::size_t begin, std::size_t end, std::size_t parent)
  {
    const std::size_t index = m_nodes.size();
    m_nodes.push_back(Node());
    Node node;
    node.begin = begin;
    node.end = end;
    node.parent = parent;
    node.alive = end - begin;
    node.lo[0] = node.lo[1] = std::numeric_limits<double>::infinity();
    node.hi[0] = node.hi[1] = -std::numeric_limits<double>::infinity();
    for(std::size_t k = begin; k < end; ++k)
    {
      const Segment& s = m_segments[k];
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
      std::nth_element(m_segments.begin() + static_cast<std::ptrdiff_t>(begin),
                       m_segments.begin() + static_cast<std::ptrdiff_t>(middle),
                       m_segments.begin() + static_cast<std::ptrdiff_t>(end),
                       [axis](const Segment& x, const Segment& y) {
                         return x.a[axis] + x.b[axis] < y.a[axis] + y.b[axis];
                       });
      node.left = build_node(begin, middle, index);
      node.right = build_node(middle, end, index);
    }
    m_nodes[index] = node;
    return index;
  }

  std::vector<Segment> m_segments;   // in tree order
  std::vector<Node> m_nodes;
  std::vector<char> m_erased;        // by position in m_segments
  std::vector<std::size_t> m_leaf;   // the leaf of each position
  std::vector<std::size_t> m_position; // the position of each id
  std::size_t m_size = 0;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SEGMENT_TREE_H
