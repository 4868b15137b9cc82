// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Dijkstra loop of the package, shared by every shortest-path search: geodesic seeds and far
// points of the scalar functions, the heat method's time step, the builder's central boundary and
// closed-surface slit, the link routers and the Dijkstra linker.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SHORTEST_PATHS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SHORTEST_PATHS_H

#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <cstdint>
#include <queue>
#include <tuple>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Dijkstra's algorithm from `starts`, at the distances they have in `distance`, lowering the
/// distances where it can: on a map of infinities with the starts at 0, the distances from the
/// nearest start; on the distances of an earlier search, the distances from the nearest of all
/// starts so far, visiting only the nodes that get closer (and their rim).
///
/// `expand(u, d, relax)` calls `relax(w, dw)` for each arc u -> w, `dw` being the length of the path
/// to w through u (d + the arc's length); `relax` lowers `distance[w]` to `dw` if that is smaller
/// and returns whether it did, so that the caller can record how w was reached. `settle(u)` is
/// called once per node whose distance is final, in increasing order of distance (ties by index for
/// integer nodes, otherwise in the order the nodes were reached); when it returns true the search
/// stops and returns u. Without a stop it
/// returns `none`. Nodes are any copyable keys of the read/write property map `distance` (indices,
/// vertex or face descriptors). Cost: O(visited log visited) plus the expansions.
template <class Node, class DistanceMap, class Expand, class Settle>
Node search_shortest_paths(const std::vector<Node>& starts, DistanceMap distance, const Node& none,
                           const Expand& expand, const Settle& settle)
{
  typedef std::tuple<double, std::uint64_t, Node> Entry; // (distance, tie key, node)
  struct Later
  {
    bool operator()(const Entry& x, const Entry& y) const
    {
      return std::get<0>(x) > std::get<0>(y) || (std::get<0>(x) == std::get<0>(y) && std::get<1>(x) > std::get<1>(y));
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, Later> queue;
  std::uint64_t order = 0;
  auto tie_key = [&](const Node& n) -> std::uint64_t {
    if constexpr(std::is_integral<Node>::value) return static_cast<std::uint64_t>(n);
    else { (void)n; return order++; }
  };
  for(const Node& s : starts) queue.emplace(get(distance, s), tie_key(s), s);
  auto relax = [&](const Node& w, double dw) {
    if(!(dw < get(distance, w))) return false;
    put(distance, w, dw);
    queue.emplace(dw, tie_key(w), w);
    return true;
  };
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    const Node& u = std::get<2>(top);
    if(std::get<0>(top) > get(distance, u)) continue;
    if(settle(u)) return u;
    expand(u, std::get<0>(top), relax);
  }
  return none;
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SHORTEST_PATHS_H
