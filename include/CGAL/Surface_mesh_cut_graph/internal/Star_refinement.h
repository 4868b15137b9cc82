// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A triangle mesh by indices with every point's place on the input, its 1-to-4 midpoint
// subdivision, and the refinement of the star of one vertex into a fan from that vertex to the
// subdivided ring of its star: the vertex gets many edges, each leading to its own subdivided
// neighbourhood, and the surface keeps its shape (every new triangle lies in an input face).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_STAR_REFINEMENT_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_STAR_REFINEMENT_H

#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// A triangle mesh by indices, every triangle inside one input face.
struct Indexed_surface
{
  std::vector<std::array<double, 3> > points;
  std::vector<Input_location> locations;
  std::vector<std::array<std::size_t, 3> > triangles;
  /// The input face of each triangle, and the barycentric coordinates of its corners in that face.
  std::vector<std::size_t> triangle_face;
  std::vector<std::array<std::array<double, 3>, 3> > corner_barycentric;
};

inline std::array<double, 3> halfway(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  return {{(p[0] + q[0]) / 2., (p[1] + q[1]) / 2., (p[2] + q[2]) / 2.}};
}

/// The 1-to-4 midpoint subdivision of `s` (the surface keeps its shape). Cost O(m) for m triangles.
inline Indexed_surface subdivided(const Indexed_surface& s)
{
  Indexed_surface r;
  r.points = s.points;
  r.locations = s.locations;
  std::unordered_map<std::uint64_t, std::size_t> midpoints;
  const std::uint64_t n = s.points.size();
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    const auto& c = s.triangles[t];
    const auto& b = s.corner_barycentric[t];
    std::array<std::size_t, 3> m;
    std::array<std::array<double, 3>, 3> mb;
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t p = c[k], q = c[(k + 1) % 3];
      mb[k] = halfway(b[k], b[(k + 1) % 3]);
      const std::uint64_t key = std::uint64_t((std::min)(p, q)) * n + std::uint64_t((std::max)(p, q));
      auto it = midpoints.find(key);
      if(it == midpoints.end())
      {
        it = midpoints.emplace(key, r.points.size()).first;
        r.points.push_back(halfway(s.points[p], s.points[q]));
        r.locations.push_back({s.triangle_face[t], mb[k]});
      }
      m[k] = it->second;
    }
    // Corner k, then the middle triangle.
    for(int k = 0; k < 3; ++k)
    {
      r.triangles.push_back({{c[k], m[k], m[(k + 2) % 3]}});
      r.corner_barycentric.push_back({{b[k], mb[k], mb[(k + 2) % 3]}});
      r.triangle_face.push_back(s.triangle_face[t]);
    }
    r.triangles.push_back(m);
    r.corner_barycentric.push_back(mb);
    r.triangle_face.push_back(s.triangle_face[t]);
  }
  return r;
}

/// Replaces the triangles of `s` inside the input faces `star` (the star of vertex `center` on the
/// input, where `center` is the corner `corner_of_center[f]` of input face f) by the fan from
/// `center` to the border of their union, and drops the points no triangle uses any more.
/// Returns the new index of `center`. \pre the union is a disk around `center`.
inline std::size_t fan_around(Indexed_surface& s, std::size_t center,
                              const std::unordered_map<std::size_t, int>& corner_of_center)
{
  std::set<std::pair<std::size_t, std::size_t> > inside;
  std::vector<std::size_t> kept, removed;
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    (corner_of_center.count(s.triangle_face[t]) ? removed : kept).push_back(t);
    if(corner_of_center.count(s.triangle_face[t]))
      for(int k = 0; k < 3; ++k) inside.insert({s.triangles[t][k], s.triangles[t][(k + 1) % 3]});
  }
  Indexed_surface r;
  for(std::size_t t : kept)
  {
    r.triangles.push_back(s.triangles[t]);
    r.triangle_face.push_back(s.triangle_face[t]);
    r.corner_barycentric.push_back(s.corner_barycentric[t]);
  }
  for(std::size_t t : removed)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t p = s.triangles[t][k], q = s.triangles[t][(k + 1) % 3];
      if(inside.count({q, p}) || p == center || q == center) continue; // not on the border of the star
      std::array<double, 3> at_center = {{0., 0., 0.}};
      at_center[std::size_t(corner_of_center.at(s.triangle_face[t]))] = 1.;
      r.triangles.push_back({{center, p, q}});
      r.triangle_face.push_back(s.triangle_face[t]);
      r.corner_barycentric.push_back({{at_center, s.corner_barycentric[t][k], s.corner_barycentric[t][(k + 1) % 3]}});
    }
  // Keep the points still used, in their order.
  std::vector<std::size_t> renumbered(s.points.size(), s.points.size());
  for(const auto& t : r.triangles)
    for(std::size_t v : t) renumbered[v] = 0;
  for(std::size_t v = 0; v < s.points.size(); ++v)
    if(renumbered[v] == 0)
    {
      renumbered[v] = r.points.size();
      r.points.push_back(s.points[v]);
      r.locations.push_back(s.locations[v]);
    }
  for(auto& t : r.triangles)
    for(std::size_t& v : t) v = renumbered[v];
  const std::size_t result = renumbered[center];
  s = std::move(r);
  return result;
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_STAR_REFINEMENT_H
