// Checks and repairs of a Flat_polygon_soup before it becomes a halfedge mesh, all in O(n) over flat
// arrays: bad faces, bad indices, non-finite points, non-manifold edges, unreferenced points,
// pinched vertices, orientation. Every message names the element and the problem.

#ifndef SMCG_TOOLS_POLYGON_SOUP_CHECKS_H
#define SMCG_TOOLS_POLYGON_SOUP_CHECKS_H

#include "Polygon_soup_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace cut_graph_tool {

/// The undirected edges of a soup whose edges have at most two faces: corner `c` (the halfedge
/// from `indices[c]` to the next corner of its face) lies on edge `edge_of_corner[c]`; edge `e`
/// has the corners `edge_corner[2e]` and `edge_corner[2e + 1]` (`no_corner` on a boundary edge).
struct Soup_edges
{
  static constexpr std::uint32_t no_corner = Flat_polygon_soup::out_of_range_index;
  std::vector<std::uint32_t> edge_of_corner;
  std::vector<std::uint32_t> edge_corner;
  std::vector<std::uint32_t> face_of_corner;
  std::vector<std::uint32_t> next_corner;

  std::size_t number_of_edges() const { return edge_corner.size() / 2; }
};

namespace internal {

inline std::string face_error(std::size_t f, const std::string& problem)
{
  return "face " + std::to_string(f) + " " + problem;
}

// A face with a repeated vertex; `scratch` is reused across calls (no allocation per face).
inline bool has_repeated_vertex(const std::uint32_t* first, const std::uint32_t* last,
                                std::vector<std::uint32_t>& scratch, std::uint32_t& repeated)
{
  const std::size_t n = static_cast<std::size_t>(last - first);
  if(n <= 8)
  {
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = i + 1; j < n; ++j)
        if(first[i] == first[j]) { repeated = first[i]; return true; }
    return false;
  }
  scratch.assign(first, last);
  std::sort(scratch.begin(), scratch.end());
  const auto it = std::adjacent_find(scratch.begin(), scratch.end());
  if(it == scratch.end())
    return false;
  repeated = *it;
  return true;
}

// Disjoint sets over corners, with path halving; find is amortized almost O(1).
inline std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x)
{
  while(parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

inline void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b)
{
  a = find_root(parent, a);
  b = find_root(parent, b);
  if(a != b) parent[std::max(a, b)] = std::min(a, b);
}

} // namespace internal

/// Checks the faces and points: at least 3 vertices per face, indices below the number of points,
/// no repeated vertex in a face, finite coordinates. On failure returns false and sets `error`
/// (without the file name). Cost: O(n).
inline bool check_faces_and_points(const Flat_polygon_soup& soup, std::string& error)
{
  if(soup.number_of_faces() == 0)
  {
    error = "the mesh is empty (no faces)";
    return false;
  }
  const std::size_t points = soup.number_of_points();
  std::vector<std::uint32_t> scratch;
  for(std::size_t f = 0; f < soup.number_of_faces(); ++f)
  {
    const std::size_t degree = soup.degree(f);
    if(degree < 3)
    {
      error = internal::face_error(f, "has " + std::to_string(degree) + " vertices (at least 3 needed)");
      return false;
    }
    const std::uint32_t* first = soup.indices.data() + soup.face_start[f];
    for(std::size_t i = 0; i < degree; ++i)
      if(first[i] >= points)
      {
        const long long value = first[i] == Flat_polygon_soup::out_of_range_index ? soup.first_out_of_range_value
                                                                                 : static_cast<long long>(first[i]);
        error = internal::face_error(f, "refers to vertex " + std::to_string(value) + " but the file has " +
                                          std::to_string(points) + " vertices");
        return false;
      }
    std::uint32_t repeated;
    if(internal::has_repeated_vertex(first, first + degree, scratch, repeated))
    {
      error = internal::face_error(f, "is degenerate (vertex " + std::to_string(repeated) + " appears twice)");
      return false;
    }
  }
  for(std::size_t v = 0; v < points; ++v)
    for(int k = 0; k < 3; ++k)
      if(!std::isfinite(soup.coordinates[3 * v + k]))
      {
        error = "vertex " + std::to_string(v) + " has a non-finite coordinate";
        return false;
      }
  return true;
}

/// Drops the points that no face uses; the others keep their order (point i of the file is
/// point i of the mesh when none is dropped). `original_index` receives, for each kept point, its
/// index in the file. Returns how many were dropped. Cost: O(n).
inline std::size_t remove_unreferenced_points(Flat_polygon_soup& soup, std::vector<std::uint32_t>& original_index)
{
  const std::uint32_t unset = Flat_polygon_soup::out_of_range_index;
  std::vector<std::uint32_t> new_index(soup.number_of_points(), unset);
  for(std::uint32_t v : soup.indices)
    new_index[v] = 0;
  original_index.clear();
  for(std::size_t v = 0; v < new_index.size(); ++v)
    if(new_index[v] != unset)
    {
      new_index[v] = static_cast<std::uint32_t>(original_index.size());
      original_index.push_back(static_cast<std::uint32_t>(v));
    }
  const std::size_t dropped = soup.number_of_points() - original_index.size();
  if(dropped > 0)
  {
    for(std::uint32_t& v : soup.indices)
      v = new_index[v];
    for(std::size_t i = 0; i < original_index.size(); ++i)
      std::copy_n(soup.coordinates.begin() + 3 * std::size_t(original_index[i]), 3, soup.coordinates.begin() + 3 * i);
    soup.coordinates.resize(3 * original_index.size());
  }
  return dropped;
}

/// Groups the corners of `soup` (whose faces passed check_faces_and_points) by undirected edge:
/// a counting sort by the smaller end, then a small sort by the larger end within each bucket.
/// An edge of more than two faces (non-manifold) is refused: returns false and sets `error`, its
/// ends given as `original_index` of the points, unless `split_edges` is given: then the edge keeps
/// its first two corners (in corner order, so the same on a second call) and each other corner
/// gets a boundary edge of its own, and `*split_edges` counts such edges; the pinched vertices this
/// leaves are split by split_non_manifold_points. Cost: O(n) plus O(d log d) per vertex of d edges.
inline bool build_soup_edges(const Flat_polygon_soup& soup, const std::vector<std::uint32_t>& original_index,
                             Soup_edges& edges, std::string& error, std::size_t* split_edges = nullptr)
{
  const std::size_t corners = soup.indices.size(), points = soup.number_of_points();
  const std::vector<std::uint32_t>& v = soup.indices;
  edges.face_of_corner.resize(corners);
  edges.next_corner.resize(corners);
  for(std::size_t f = 0; f < soup.number_of_faces(); ++f)
    for(std::size_t c = soup.face_start[f]; c < soup.face_start[f + 1]; ++c)
    {
      edges.face_of_corner[c] = static_cast<std::uint32_t>(f);
      edges.next_corner[c] = static_cast<std::uint32_t>(c + 1 < soup.face_start[f + 1] ? c + 1 : soup.face_start[f]);
    }
  // Corners bucketed by the smaller end of their edge, each as (larger end << 32 | corner), so
  // that sorting a bucket groups its corners by edge.
  auto ends = [&](std::size_t c) { return std::minmax(v[c], v[edges.next_corner[c]]); };
  std::vector<std::uint32_t> bucket_start(points + 1, 0);
  std::vector<std::uint64_t> bucket(corners);
  for(std::size_t c = 0; c < corners; ++c)
    ++bucket_start[ends(c).first + 1];
  for(std::size_t p = 0; p < points; ++p)
    bucket_start[p + 1] += bucket_start[p];
  {
    std::vector<std::uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for(std::size_t c = 0; c < corners; ++c)
    {
      const auto end_points = ends(c);
      bucket[fill[end_points.first]++] = (std::uint64_t(end_points.second) << 32) | c;
    }
  }
  edges.edge_of_corner.resize(corners);
  edges.edge_corner.clear();
  edges.edge_corner.reserve(corners + corners / 8);
  for(std::size_t p = 0; p < points; ++p)
  {
    const auto first = bucket.begin() + bucket_start[p], last = bucket.begin() + bucket_start[p + 1];
    std::sort(first, last);
    for(auto it = first; it != last;)
    {
      auto group_end = it + 1;
      while(group_end != last && (*group_end >> 32) == (*it >> 32)) ++group_end;
      if(group_end - it > 2 && split_edges == nullptr)
      {
        error = "edge (" + std::to_string(original_index[p]) + ", " + std::to_string(original_index[*it >> 32]) +
                ") is shared by " + std::to_string(group_end - it) +
                " faces (non-manifold edge); --repair splits non-manifold edges";
        return false;
      }
      if(group_end - it > 2) ++*split_edges;
      const auto paired_end = group_end - it > 2 ? it + 2 : group_end;
      const std::uint32_t e = static_cast<std::uint32_t>(edges.number_of_edges());
      edges.edge_corner.push_back(static_cast<std::uint32_t>(*it));
      edges.edge_corner.push_back(paired_end - it == 2 ? static_cast<std::uint32_t>(*(it + 1)) : Soup_edges::no_corner);
      for(auto c = it; c != paired_end; ++c)
        edges.edge_of_corner[static_cast<std::uint32_t>(*c)] = e;
      for(auto c = paired_end; c != group_end; ++c)
      {
        edges.edge_of_corner[static_cast<std::uint32_t>(*c)] = static_cast<std::uint32_t>(edges.number_of_edges());
        edges.edge_corner.push_back(static_cast<std::uint32_t>(*c));
        edges.edge_corner.push_back(Soup_edges::no_corner);
      }
      it = group_end;
    }
  }
  return true;
}

/// Gives each pinched (non-manifold) vertex one copy per fan of faces around it, as
/// CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices does on a mesh. A fan is a set of
/// corners at the vertex connected through shared edges; the first fan met in corner order keeps
/// the vertex. `original_index` is extended for the copies. Returns the number of copies.
/// The edges stay valid (both corners of an edge at one vertex are in one fan). Cost: O(n).
inline std::size_t split_non_manifold_points(Flat_polygon_soup& soup, const Soup_edges& edges,
                                             std::vector<std::uint32_t>& original_index)
{
  const std::size_t corners = soup.indices.size();
  std::vector<std::uint32_t> fan(corners);
  for(std::size_t c = 0; c < corners; ++c) fan[c] = static_cast<std::uint32_t>(c);
  const std::vector<std::uint32_t>& v = soup.indices;
  for(std::size_t e = 0; e < edges.number_of_edges(); ++e)
  {
    const std::uint32_t a = edges.edge_corner[2 * e], b = edges.edge_corner[2 * e + 1];
    if(b == Soup_edges::no_corner) continue;
    const std::uint32_t a_next = edges.next_corner[a], b_next = edges.next_corner[b];
    if(v[a] == v[b]) // same direction
    {
      internal::unite(fan, a, b);
      internal::unite(fan, a_next, b_next);
    }
    else
    {
      internal::unite(fan, a, b_next);
      internal::unite(fan, a_next, b);
    }
  }
  const std::uint32_t unset = Flat_polygon_soup::out_of_range_index;
  std::vector<std::uint32_t> fan_vertex(corners, unset);
  std::vector<bool> vertex_used(soup.number_of_points(), false);
  std::size_t copies = 0;
  for(std::size_t c = 0; c < corners; ++c)
  {
    const std::uint32_t root = internal::find_root(fan, static_cast<std::uint32_t>(c));
    std::uint32_t& vertex = soup.indices[c];
    if(fan_vertex[root] == unset)
    {
      if(vertex_used[vertex])
      {
        fan_vertex[root] = static_cast<std::uint32_t>(soup.number_of_points());
        soup.add_point(soup.coordinates[3 * std::size_t(vertex)], soup.coordinates[3 * std::size_t(vertex) + 1],
                       soup.coordinates[3 * std::size_t(vertex) + 2]);
        original_index.push_back(original_index[vertex]);
        ++copies;
      }
      else
      {
        vertex_used[vertex] = true;
        fan_vertex[root] = vertex;
      }
    }
    vertex = fan_vertex[root];
  }
  return copies;
}

namespace internal {

// The points of `soup` sorted by their coordinates (lexicographically), or by the cell of a grid
// of step `cell` holding them when `cell` > 0.
inline std::vector<std::uint32_t> points_sorted_by_position(const Flat_polygon_soup& soup, double cell,
                                                            std::vector<std::array<double, 3> >& keys)
{
  const std::size_t n = soup.number_of_points();
  keys.resize(n);
  for(std::size_t p = 0; p < n; ++p)
    for(int k = 0; k < 3; ++k)
      keys[p][k] = cell > 0. ? std::floor(soup.coordinates[3 * p + k] / cell) : soup.coordinates[3 * p + k];
  std::vector<std::uint32_t> order(n);
  for(std::size_t p = 0; p < n; ++p) order[p] = static_cast<std::uint32_t>(p);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] < keys[b] || (keys[a] == keys[b] && a < b);
  });
  return order;
}

// Unites the points closer than `distance` (> 0), through the grid of that step: each point meets
// the points of the 27 cells around its own. Cost: O(n log n) for evenly spread points.
inline void unite_close_points(const Flat_polygon_soup& soup, double distance, std::vector<std::uint32_t>& parent)
{
  std::vector<std::array<double, 3> > cells;
  const std::vector<std::uint32_t> order = points_sorted_by_position(soup, distance, cells);
  const double squared = distance * distance;
  auto squared_distance = [&](std::uint32_t a, std::uint32_t b) {
    double d = 0.;
    for(int k = 0; k < 3; ++k)
    {
      const double x = soup.coordinates[3 * std::size_t(a) + k] - soup.coordinates[3 * std::size_t(b) + k];
      d += x * x;
    }
    return d;
  };
  auto cell_less = [&](std::uint32_t a, const std::array<double, 3>& c) { return cells[a] < c; };
  for(std::uint32_t p : order)
    for(int dx = -1; dx <= 1; ++dx)
      for(int dy = -1; dy <= 1; ++dy)
        for(int dz = -1; dz <= 1; ++dz)
        {
          const std::array<double, 3> c{{cells[p][0] + dx, cells[p][1] + dy, cells[p][2] + dz}};
          for(auto it = std::lower_bound(order.begin(), order.end(), c, cell_less);
              it != order.end() && cells[*it] == c; ++it)
            if(*it < p && squared_distance(*it, p) <= squared)
              unite(parent, *it, p);
        }
}

} // namespace internal

/// What `weld_points` changed.
struct Weld_notes
{
  std::size_t merged_points = 0;   // point records merged into another
  std::size_t collapsed_faces = 0; // faces removed because two of their vertices were merged
};

/// Merges the points of `soup` (which passed check_faces_and_points) that are at the same position,
/// or closer than `tolerance` times the diagonal of the bounding box when `tolerance` > 0 (and the
/// chains of such points): each group keeps its first point. Faces whose vertices merge are
/// removed. `file_index` receives, for each point kept, its index before the weld. Returns what
/// was changed. Cost: O(n log n) (a sort of the points by position or by grid cell).
inline Weld_notes weld_points(Flat_polygon_soup& soup, double tolerance, std::vector<std::uint32_t>& file_index)
{
  const std::size_t n = soup.number_of_points();
  std::vector<std::uint32_t> parent(n);
  for(std::size_t p = 0; p < n; ++p) parent[p] = static_cast<std::uint32_t>(p);
  if(tolerance > 0.)
  {
    double low[3] = {1e300, 1e300, 1e300}, high[3] = {-1e300, -1e300, -1e300};
    for(std::size_t p = 0; p < n; ++p)
      for(int k = 0; k < 3; ++k)
      {
        low[k] = std::min(low[k], soup.coordinates[3 * p + k]);
        high[k] = std::max(high[k], soup.coordinates[3 * p + k]);
      }
    const double diagonal = std::sqrt((high[0] - low[0]) * (high[0] - low[0]) + (high[1] - low[1]) * (high[1] - low[1]) +
                                      (high[2] - low[2]) * (high[2] - low[2]));
    if(diagonal > 0.)
      internal::unite_close_points(soup, tolerance * diagonal, parent);
  }
  else
  {
    std::vector<std::array<double, 3> > positions;
    const std::vector<std::uint32_t> order = internal::points_sorted_by_position(soup, 0., positions);
    for(std::size_t i = 1; i < order.size(); ++i)
      if(positions[order[i]] == positions[order[i - 1]])
        internal::unite(parent, order[i - 1], order[i]);
  }
  // The root of a group is its smallest point (unite keeps the smaller root).
  Weld_notes notes;
  const std::uint32_t unset = Flat_polygon_soup::out_of_range_index;
  std::vector<std::uint32_t> new_index(n, unset);
  file_index.clear();
  for(std::size_t p = 0; p < n; ++p)
  {
    const std::uint32_t root = internal::find_root(parent, static_cast<std::uint32_t>(p));
    if(root == p)
    {
      new_index[p] = static_cast<std::uint32_t>(file_index.size());
      std::copy_n(soup.coordinates.begin() + 3 * p, 3, soup.coordinates.begin() + 3 * file_index.size());
      file_index.push_back(static_cast<std::uint32_t>(p));
    }
    else
      ++notes.merged_points;
  }
  soup.coordinates.resize(3 * file_index.size());
  // Faces renumbered in place; a face with a repeated vertex after the weld is dropped.
  std::vector<std::uint32_t> scratch;
  std::size_t write = 0, kept_faces = 0;
  for(std::size_t f = 0; f < soup.number_of_faces(); ++f)
  {
    const std::size_t start = write;
    for(std::size_t c = soup.face_start[f]; c < soup.face_start[f + 1]; ++c)
      soup.indices[write++] = new_index[internal::find_root(parent, soup.indices[c])];
    std::uint32_t repeated;
    if(internal::has_repeated_vertex(soup.indices.data() + start, soup.indices.data() + write, scratch, repeated))
    {
      write = start;
      ++notes.collapsed_faces;
      continue;
    }
    soup.face_start[++kept_faces] = write;
  }
  soup.indices.resize(write);
  soup.face_start.resize(kept_faces + 1);
  return notes;
}

/// Finds the boundary points of different connected components (through shared edges) that are at
/// the same position while being different points of the file (`original_index`; the copies made
/// by split_non_manifold_points are one point of the file). Returns an empty string if there are
/// none, else a message naming two such points, how many there are, and proposing --weld.
/// Cost: O(n) plus a sort of the boundary points.
inline std::string coincident_boundary_points(const Flat_polygon_soup& soup, const Soup_edges& edges,
                                              const std::vector<std::uint32_t>& original_index)
{
  const std::vector<std::uint32_t>& v = soup.indices;
  std::vector<std::uint32_t> boundary;
  for(std::size_t e = 0; e < edges.number_of_edges(); ++e)
    if(edges.edge_corner[2 * e + 1] == Soup_edges::no_corner)
    {
      const std::uint32_t c = edges.edge_corner[2 * e];
      boundary.push_back(v[c]);
      boundary.push_back(v[edges.next_corner[c]]);
    }
  if(boundary.empty())
    return std::string();
  // Components of points, through the corners of each face.
  std::vector<std::uint32_t> component(soup.number_of_points());
  for(std::size_t p = 0; p < component.size(); ++p) component[p] = static_cast<std::uint32_t>(p);
  for(std::size_t f = 0; f < soup.number_of_faces(); ++f)
    for(std::size_t c = soup.face_start[f] + 1; c < soup.face_start[f + 1]; ++c)
      internal::unite(component, v[soup.face_start[f]], v[c]);
  const double* x = soup.coordinates.data();
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    return std::lexicographical_compare(x + 3 * std::size_t(a), x + 3 * std::size_t(a) + 3, x + 3 * std::size_t(b),
                                        x + 3 * std::size_t(b) + 3);
  };
  std::sort(boundary.begin(), boundary.end(), [&](std::uint32_t a, std::uint32_t b) {
    return less(a, b) || (!less(b, a) && a < b);
  });
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  std::size_t coincidences = 0;
  std::uint32_t first = 0, second = 0;
  for(std::size_t i = 1; i < boundary.size(); ++i)
  {
    const std::uint32_t a = boundary[i - 1], b = boundary[i];
    if(less(a, b) || original_index[a] == original_index[b] ||
       internal::find_root(component, a) == internal::find_root(component, b))
      continue;
    if(coincidences++ == 0) { first = a; second = b; }
  }
  if(coincidences == 0)
    return std::string();
  return "boundary vertices " + std::to_string(original_index[first]) + " and " + std::to_string(original_index[second]) +
         " of two connected components are at the same point (" + std::to_string(coincidences) +
         " such pairs): the components are probably patches of one surface; --weld merges coincident points";
}

/// Orients the faces consistently by a breadth-first search over faces through shared edges,
/// reversing a face where its neighbor's orientation requires it (the first face of each
/// component keeps its orientation). Sets `reoriented` if a face was reversed; the edges must then
/// be rebuilt. Returns false and sets `error` if the surface is not orientable. Cost: O(n).
inline bool orient_faces(Flat_polygon_soup& soup, const Soup_edges& edges, bool& reoriented, std::string& error)
{
  reoriented = false;
  bool consistent = true;
  for(std::size_t e = 0; e < edges.number_of_edges() && consistent; ++e)
  {
    const std::uint32_t b = edges.edge_corner[2 * e + 1];
    consistent = b == Soup_edges::no_corner || soup.indices[edges.edge_corner[2 * e]] != soup.indices[b];
  }
  if(consistent)
    return true;
  const std::size_t faces = soup.number_of_faces();
  const std::uint8_t unset = 2;
  std::vector<std::uint8_t> flip(faces, unset);
  std::vector<std::uint32_t> queue;
  queue.reserve(faces);
  for(std::size_t seed = 0; seed < faces; ++seed)
  {
    if(flip[seed] != unset) continue;
    flip[seed] = 0;
    queue.assign(1, static_cast<std::uint32_t>(seed));
    for(std::size_t q = 0; q < queue.size(); ++q)
    {
      const std::uint32_t f = queue[q];
      for(std::size_t c = soup.face_start[f]; c < soup.face_start[f + 1]; ++c)
      {
        const std::uint32_t e = edges.edge_of_corner[c];
        const std::uint32_t other = edges.edge_corner[2 * e] == c ? edges.edge_corner[2 * e + 1] : edges.edge_corner[2 * e];
        if(other == Soup_edges::no_corner) continue;
        const std::uint32_t g = edges.face_of_corner[other];
        const std::uint8_t wanted = flip[f] ^ static_cast<std::uint8_t>(soup.indices[other] == soup.indices[c]);
        if(flip[g] == unset)
        {
          flip[g] = wanted;
          reoriented = reoriented || wanted;
          queue.push_back(g);
        }
        else if(flip[g] != wanted)
        {
          error = "the surface is not orientable (faces " + std::to_string(f) + " and " + std::to_string(g) +
                  " cannot be oriented consistently across their shared edge)";
          return false;
        }
      }
    }
  }
  for(std::size_t f = 0; f < faces; ++f)
    if(flip[f] == 1)
      std::reverse(soup.indices.begin() + soup.face_start[f], soup.indices.begin() + soup.face_start[f + 1]);
  return true;
}

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_POLYGON_SOUP_CHECKS_H
