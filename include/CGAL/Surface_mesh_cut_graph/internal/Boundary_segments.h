// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The border segments of a working disk in its uv map, kept from one link to the next for the
// linker's closest pairs.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_BOUNDARY_SEGMENTS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_BOUNDARY_SEGMENTS_H

#include <CGAL/Surface_mesh_cut_graph/internal/Segment_tree.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// The segments of the loops other than the base loop (T), and of the whole base loop (A), of a
/// working disk in its uv map. While the uv map stays (one embedding), a link only merges a loop of
/// T into A and adds the link path's two sides to A; so T is kept as one tree from which merged
/// loops are filtered out, and A as a tree plus a tree of the segments added since, merged when
/// the added ones are as many as half the others. Either is built again when the filtered-out
/// segments are half of T, when the uv map changed, or when the loops are not what the links
/// could have made of them.
/// Cost of `update`: O(m log m) when built again (m border halfedges), else O(m) plus the new
/// segments' O(k log k), amortized over the links.
template <class TriangleMesh, class LabelMap>
class Boundary_segments
{
public:
  typedef Working_disk<TriangleMesh, LabelMap> Disk;
  typedef typename Disk::halfedge_descriptor halfedge_descriptor;
  typedef Segment_tree::Nearest Nearest;

  explicit Boundary_segments(const Disk& disk)
    : m_disk(disk), m_tm(disk.mesh()), m_in_base(get(CGAL::dynamic_halfedge_property_t<bool>(), disk.mesh()))
  {}

  /// Up to date with the disk and its uv map of generation `generation`; `base_grows`: A is the
  /// whole base loop, which links only make longer (else A is not kept, see `base_tree()`).
  void update(std::size_t generation, bool base_grows)
  {
    if(generation != m_generation || !drop_merged_loops() || 2 * m_t_tree.size() < m_t_tree.built_size())
      build_other_loops(generation);
    if(!base_grows) { m_a_valid = false; return; }
    if(!m_a_valid) build_base();
    else add_new_base_segments();
  }

  /// The nearest segment of T to p closer than sqrt(bound); its `id` indexes `other_halfedge()`.
  Nearest nearest_other(const Uv& p, double bound) const
  {
    return m_t_tree.nearest(p, bound);
  }
  /// The halfedge of segment `id` of T, and the index in `Disk::loops()` of its loop.
  halfedge_descriptor other_halfedge(std::size_t id) const { return m_t_halfedges[id]; }
  std::size_t other_loop(std::size_t id) const
  {
    const auto& loops = m_disk.loops();
    return static_cast<std::size_t>(std::find(loops.begin(), loops.end(), m_slot_loop[m_t_slot[id]]) - loops.begin());
  }
  /// Calls `f(id, end)` for every segment of T in the order of the loops and along each loop, with
  /// the uv of its target.
  template <class F>
  void for_each_other_segment(const F& f) const
  {
    for(std::size_t id = 0; id < m_t_halfedges.size(); ++id)
      if(m_slot_alive[m_t_slot[id]]) f(id, m_t_ends[id]);
  }
  bool has_other_segments() const { return m_t_tree.size() != 0; }

  /// The nearest segment of A to p closer than sqrt(bound); its `id` indexes `base_halfedge()`.
  /// \pre the last `update` had `base_grows`.
  Nearest nearest_base(const Uv& p, double bound) const
  {
    Nearest best = m_a_tree.nearest(p, bound);
    const Nearest added = m_a_added_tree.nearest(p, best.squared_distance);
    return added.id < m_a_halfedges.size() ? added : best;
  }
  halfedge_descriptor base_halfedge(std::size_t id) const { return m_a_halfedges[id]; }

private:
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();

  Segment_tree::Segment segment(halfedge_descriptor b, std::size_t id) const
  {
    return Segment_tree::Segment{m_disk.uv(source(b, m_tm)), m_disk.uv(target(b, m_tm)), id};
  }

  void build_other_loops(std::size_t generation)
  {
    m_generation = generation;
    m_slot_loop.clear();
    m_slot_alive.clear();
    m_slot_first.clear();
    m_t_halfedges.clear();
    m_t_slot.clear();
    m_t_ends.clear();
    std::vector<Segment_tree::Segment> segments;
    for(std::size_t r = 0; r < m_disk.loops().size(); ++r)
    {
      if(r == m_disk.base()) continue;
      const std::size_t slot = m_slot_loop.size();
      m_slot_loop.push_back(m_disk.loops()[r]);
      m_slot_alive.push_back(1);
      m_slot_first.push_back(m_t_halfedges.size());
      for(halfedge_descriptor b : halfedges_around_face(m_disk.loops()[r], m_tm))
      {
        segments.push_back(segment(b, m_t_halfedges.size()));
        m_t_ends.push_back(segments.back().b);
        m_t_halfedges.push_back(b);
        m_t_slot.push_back(slot);
      }
    }
    m_slot_first.push_back(m_t_halfedges.size());
    m_t_tree.build(std::move(segments));
    m_a_valid = false; // the uv map may have changed
  }

  // The loops of T that links merged into the base leave T. Returns false when the disk's loops are
  // not T's loops less some (another base, or loops made anew): T must be built again.
  bool drop_merged_loops()
  {
    std::vector<halfedge_descriptor> current;
    for(std::size_t r = 0; r < m_disk.loops().size(); ++r)
      if(r != m_disk.base()) current.push_back(m_disk.loops()[r]);
    std::sort(current.begin(), current.end());
    std::size_t kept = 0;
    std::vector<char> alive(m_slot_loop.size(), 0);
    for(std::size_t s = 0; s < m_slot_loop.size(); ++s)
      if(m_slot_alive[s] && std::binary_search(current.begin(), current.end(), m_slot_loop[s])) { alive[s] = 1; ++kept; }
    if(kept != current.size()) return false;
    for(std::size_t s = 0; s < m_slot_loop.size(); ++s)
      if(m_slot_alive[s] && !alive[s])
        for(std::size_t id = m_slot_first[s]; id < m_slot_first[s + 1]; ++id) m_t_tree.erase(id);
    m_slot_alive.swap(alive);
    return true;
  }

  void build_base()
  {
    for(halfedge_descriptor h : m_a_halfedges) put(m_in_base, h, false);
    m_a_halfedges.clear();
    std::vector<Segment_tree::Segment> segments;
    if(m_disk.base() != npos)
      for(halfedge_descriptor b : halfedges_around_face(m_disk.loops()[m_disk.base()], m_tm))
      {
        segments.push_back(segment(b, m_a_halfedges.size()));
        m_a_halfedges.push_back(b);
        put(m_in_base, b, true);
      }
    m_a_tree.build(std::move(segments));
    m_a_added.clear();
    m_a_added_tree.build({});
    m_a_valid = true;
  }

  // The halfedges of the base loop not yet in A: the merged loop's and the link path's sides.
  void add_new_base_segments()
  {
    if(m_disk.base() == npos) return;
    const std::size_t before = m_a_added.size();
    for(halfedge_descriptor b : halfedges_around_face(m_disk.loops()[m_disk.base()], m_tm))
      if(!get(m_in_base, b))
      {
        m_a_added.push_back(segment(b, m_a_halfedges.size()));
        m_a_halfedges.push_back(b);
        put(m_in_base, b, true);
      }
    if(m_a_added.size() == before) return;
    if(2 * m_a_added.size() > m_a_tree.size()) { build_base(); return; }
    m_a_added_tree.build(m_a_added);
  }

  const Disk& m_disk;
  const TriangleMesh& m_tm;
  std::size_t m_generation = npos;
  // T: its segments by id (erased from the tree when their loop merges), their loop's slot, the
  // loops at the build (slots) and which are still in T.
  Segment_tree m_t_tree;
  std::vector<halfedge_descriptor> m_t_halfedges;
  std::vector<std::size_t> m_t_slot;
  std::vector<Uv> m_t_ends;
  std::vector<halfedge_descriptor> m_slot_loop;
  std::vector<char> m_slot_alive;
  std::vector<std::size_t> m_slot_first; // the first id of each slot, and one past the last id
  // A: every halfedge in it (ids), its tree and the tree of the segments added since.
  typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<bool> >::type m_in_base;
  std::vector<halfedge_descriptor> m_a_halfedges;
  Segment_tree m_a_tree, m_a_added_tree;
  std::vector<Segment_tree::Segment> m_a_added;
  bool m_a_valid = false;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_BOUNDARY_SEGMENTS_H
