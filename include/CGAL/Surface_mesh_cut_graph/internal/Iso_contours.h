// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_ISO_CONTOURS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_ISO_CONTOURS_H

// Iso-contours of a piecewise-linear scalar field on a triangle mesh, and the flat (array) copy of
// the mesh connectivity they are traced on.
//
// Tie rule (symbolic perturbation): a vertex v is *above* the level a iff f(v) >= a, i.e. the level
// is taken as a - epsilon for an infinitesimal epsilon. No contour then passes through a vertex
// combinatorially: it crosses the edges that join a vertex below to a vertex above, at the parameter
// t = (a - f(below)) / (f(above) - f(below)) in (0, 1] along the halfedge from the vertex below to
// the vertex above (t == 1 when f(above) == a: the point sits on the vertex geometrically), and in a
// triangle crossed by the level exactly two edges are crossed. No epsilon depending on the mesh scale
// is involved.

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Allocator of the large temporary arrays (one entry per vertex, face or halfedge). On Linux, blocks
/// of 4 MiB or more are mapped directly and marked for transparent huge pages: first-touch page
/// faults otherwise dominate the cost of a pass over a mesh of a million vertices.
/// Elsewhere, and for small blocks, it is std::allocator.
template <class T>
struct Large_array_allocator
{
  typedef T value_type;
  Large_array_allocator() = default;
  template <class U> Large_array_allocator(const Large_array_allocator<U>&) {}

  static constexpr std::size_t threshold = std::size_t(1) << 22;

  T* allocate(std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t bytes = n * sizeof(T);
    if(bytes >= threshold)
    {
      void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if(p == MAP_FAILED)
        throw std::bad_alloc();
      ::madvise(p, bytes, MADV_HUGEPAGE); // a hint: failure only costs speed
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(n * sizeof(T) >= threshold)
    {
      ::munmap(p, n * sizeof(T));
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }
  template <class U> bool operator==(const Large_array_allocator<U>&) const { return true; }
  template <class U> bool operator!=(const Large_array_allocator<U>&) const { return false; }
};

template <class T>
using Large_vector = std::vector<T, Large_array_allocator<T> >;

/// Sentinel of the 32-bit indices used by the flat mesh.
constexpr std::uint32_t no_index = std::numeric_limits<std::uint32_t>::max();

/// A flat copy of a triangle mesh: vertices and faces numbered 0..n-1 in the order of
/// `vertices(tm)` / `faces(tm)`, and the halfedges of face `f` stored in the three *slots*
/// `3f, 3f+1, 3f+2` (slot `3f+c` goes from corner `c` to corner `c+1 mod 3`). All later passes run on
/// these arrays, so the same code is fast on every FaceGraph model.
///
/// Cost: O(V + E + F) (plus building the index maps for models without internal indices).
/// Throws `std::invalid_argument` on a face that is not a triangle and on a non-manifold (pinched)
/// vertex, naming its index.
template <class TriangleMesh>
struct Flat_triangle_mesh
{
  typedef boost::graph_traits<TriangleMesh> Traits;
  typedef typename Traits::vertex_descriptor vertex_descriptor;
  typedef typename Traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Traits::face_descriptor face_descriptor;

  /// Bit set in `opposite_slots[s]` when the edge of slot s is on the border; the other bits are
  /// then the number of the border edge (index into `border_slots`).
  static constexpr std::uint32_t border_flag = std::uint32_t(1) << 31;

  Large_vector<vertex_descriptor> vertex_handles;
  Large_vector<face_descriptor> face_handles;
  Large_vector<std::uint32_t> corner_vertices;  // source vertex of each slot
  Large_vector<std::uint32_t> opposite_slots;   // slot of the opposite halfedge, or border_flag | border number
  std::vector<std::uint32_t> border_slots;      // the slot of each border edge
  std::vector<std::uint32_t> next_border_edges; // border number of the next border edge along the hole,
                                                // which shares the vertex corner_vertices[border_slots[b]]
  std::vector<bool> has_face;                   // per vertex: false for isolated vertices

  std::size_t number_of_vertices() const { return vertex_handles.size(); }
  std::size_t number_of_faces() const { return face_handles.size(); }

  static std::uint32_t next_slot(std::uint32_t s) { return s % 3 == 2 ? s - 2 : s + 1; }
  static std::uint32_t previous_slot(std::uint32_t s) { return s % 3 == 0 ? s + 2 : s - 1; }
  std::uint32_t slot_source(std::uint32_t s) const { return corner_vertices[s]; }
  std::uint32_t slot_target(std::uint32_t s) const { return corner_vertices[next_slot(s)]; }
  bool is_border_slot(std::uint32_t s) const { return (opposite_slots[s] & border_flag) != 0; }
  /// The opposite slot, or no_index on the border.
  std::uint32_t opposite_slot(std::uint32_t s) const
  {
    const std::uint32_t o = opposite_slots[s];
    return (o & border_flag) ? no_index : o;
  }
  std::uint32_t border_number(std::uint32_t s) const { return opposite_slots[s] & ~border_flag; }

  /// The halfedge of slot s (walks at most two steps from the face's halfedge).
  halfedge_descriptor slot_halfedge(std::uint32_t s, const TriangleMesh& tm) const
  {
    halfedge_descriptor h = halfedge(face_handles[s / 3], tm);
    for(std::uint32_t c = s % 3; c > 0; --c)
      h = next(h, tm);
    return h;
  }

  explicit Flat_triangle_mesh(const TriangleMesh& tm)
  {
    const std::size_t nv = static_cast<std::size_t>(std::distance(vertices(tm).begin(), vertices(tm).end()));
    const std::size_t nf = static_cast<std::size_t>(std::distance(faces(tm).begin(), faces(tm).end()));
    if(3 * nf >= std::size_t(border_flag) || nv >= std::size_t(no_index))
      throw std::invalid_argument("Reeb_graph_2_manifold: the mesh is too large for 32-bit indices");

    // Numbers from the index maps (free for Surface_mesh); a remap table only when they are not
    // exactly 0..n-1 in iteration order (e.g. a Surface_mesh with removed elements).
    const auto vim = CGAL::get_initialized_vertex_index_map(tm);
    const auto fim = CGAL::get_initialized_face_index_map(tm);
    std::vector<std::uint32_t> vertex_remap, face_remap;
    vertex_handles.reserve(nv);
    {
      bool identity = true;
      std::size_t largest = 0;
      for(vertex_descriptor v : vertices(tm))
      {
        const std::size_t i = get(vim, v);
        identity = identity && i == vertex_handles.size();
        largest = std::max(largest, i);
        vertex_handles.push_back(v);
      }
      if(!identity)
      {
        vertex_remap.assign(largest + 1, no_index);
        for(std::size_t k = 0; k < vertex_handles.size(); ++k)
          vertex_remap[get(vim, vertex_handles[k])] = std::uint32_t(k);
      }
    }
    face_handles.reserve(nf);
    {
      bool identity = true;
      std::size_t largest = 0;
      for(face_descriptor f : faces(tm))
      {
        const std::size_t i = get(fim, f);
        identity = identity && i == face_handles.size();
        largest = std::max(largest, i);
        face_handles.push_back(f);
      }
      if(!identity)
      {
        face_remap.assign(largest + 1, no_index);
        for(std::size_t k = 0; k < face_handles.size(); ++k)
          face_remap[get(fim, face_handles[k])] = std::uint32_t(k);
      }
    }
    auto vertex_number = [&](vertex_descriptor v) {
      const std::size_t i = get(vim, v);
      return vertex_remap.empty() ? std::uint32_t(i) : vertex_remap[i];
    };
    auto face_number = [&](face_descriptor f) {
      const std::size_t i = get(fim, f);
      return face_remap.empty() ? std::uint32_t(i) : face_remap[i];
    };
    // The slot of an interior halfedge: its face's number and its place after halfedge(face).
    auto slot_of = [&](halfedge_descriptor h) {
      const face_descriptor g = face(h, tm);
      std::uint32_t c = 0;
      for(halfedge_descriptor k = halfedge(g, tm); k != h; k = next(k, tm))
        if(++c > 2)
          throw std::invalid_argument("Reeb_graph_2_manifold: face " + std::to_string(face_number(g)) +
                                      " is not a triangle (" +
                                      std::to_string(CGAL::halfedges_around_face(h, tm).size()) + " sides)");
      return 3 * face_number(g) + c;
    };

    corner_vertices.resize(3 * nf);
    opposite_slots.assign(3 * nf, no_index);
    for(std::size_t fi = 0; fi < nf; ++fi)
    {
      const halfedge_descriptor h0 = halfedge(face_handles[fi], tm);
      const halfedge_descriptor h1 = next(h0, tm);
      const halfedge_descriptor h2 = next(h1, tm);
      if(next(h2, tm) != h0)
        throw std::invalid_argument("Reeb_graph_2_manifold: face " + std::to_string(fi) +
                                    " is not a triangle (" +
                                    std::to_string(CGAL::halfedges_around_face(h0, tm).size()) + " sides)");
      const halfedge_descriptor hs[3] = {h0, h1, h2};
      for(std::uint32_t c = 0; c < 3; ++c)
      {
        const std::uint32_t s = std::uint32_t(3 * fi) + c;
        corner_vertices[s] = vertex_number(source(hs[c], tm));
        if(opposite_slots[s] != no_index)
          continue; // set from the other side of the edge
        const halfedge_descriptor o = opposite(hs[c], tm);
        if(!is_border(o, tm))
        {
          const std::uint32_t t = slot_of(o);
          opposite_slots[s] = t;
          opposite_slots[t] = s;
        }
        else
        {
          opposite_slots[s] = border_flag | std::uint32_t(border_slots.size());
          border_slots.push_back(s);
        }
      }
    }
    // The border halfedge of slot s runs target(s) -> source(s); the next one along the hole leaves
    // source(s), and its opposite is an interior slot.
    next_border_edges.resize(border_slots.size());
    for(std::size_t b = 0; b < border_slots.size(); ++b)
    {
      const halfedge_descriptor o = opposite(slot_halfedge(border_slots[b], tm), tm);
      next_border_edges[b] = border_number(slot_of(opposite(next(o, tm), tm)));
    }

    check_manifold_vertices();
  }

private:
  // A pinched vertex (two or more umbrellas) would make the Euler counts of the strips wrong:
  // compare the faces met by one rotation around the vertex with all the faces that use it.
  void check_manifold_vertices()
  {
    const std::size_t nv = number_of_vertices();
    Large_vector<std::uint32_t> corner_counts(nv, 0), first_slot(nv, no_index);
    for(std::uint32_t s = 0; s < corner_vertices.size(); ++s)
    {
      const std::uint32_t v = corner_vertices[s];
      ++corner_counts[v];
      if(first_slot[v] == no_index)
        first_slot[v] = s;
    }
    has_face.assign(nv, false);
    for(std::uint32_t v = 0; v < nv; ++v)
    {
      if(first_slot[v] == no_index)
        continue; // isolated vertex: it meets no face and is ignored
      has_face[v] = true;
      const std::uint32_t start = first_slot[v];
      std::uint32_t count = 1;
      bool reached_border = false;
      // Rotate one way: the slot entering v in the same face, then across its edge.
      for(std::uint32_t s = start;;)
      {
        const std::uint32_t o = opposite_slot(previous_slot(s));
        if(o == no_index) { reached_border = true; break; }
        if(o == start) break;
        s = o;
        if(++count > corner_counts[v]) break;
      }
      if(reached_border)
        // Rotate the other way from the start until the other border edge.
        for(std::uint32_t s = start;;)
        {
          const std::uint32_t o = opposite_slot(s);
          if(o == no_index) break;
          s = next_slot(o);
          if(++count > corner_counts[v]) break;
        }
      if(count != corner_counts[v])
        throw std::invalid_argument("Reeb_graph_2_manifold: vertex " + std::to_string(v) +
                                    " is non-manifold (its faces form more than one fan)");
    }
  }
};

/// One connected component of an iso-contour as the sequence of slots it crosses.
/// `exit_slots[i]` is the slot (oriented from below to above) through which the contour leaves its
/// i-th face. For an open contour, `first_entry_slot` is the border slot through which it enters its
/// first face (oriented from above to below); `exit_slots.back()` is then a border slot too.
/// The contour is oriented with the region above the level on its left (seen with the face normals
/// pointing at the viewer).
struct Contour_trace
{
  std::vector<std::uint32_t> faces;
  std::vector<std::uint32_t> exit_slots;
  std::uint32_t first_entry_slot = no_index;
  bool is_closed = false;
};

/// Traces the contour component through face `start`, which must be crossed by the level.
/// `is_above(v)` tells whether vertex v (flat index) is above the level; `mark(face)` is called once
/// per face of the component. Cost: O(number of faces of the component).
template <class TriangleMesh, class IsAbove, class Mark>
void trace_contour(const Flat_triangle_mesh<TriangleMesh>& mesh, std::uint32_t start, const IsAbove& is_above,
                   const Mark& mark, Contour_trace& trace)
{
  trace.faces.clear();
  trace.exit_slots.clear();
  trace.first_entry_slot = no_index;
  trace.is_closed = false;

  // In a face crossed by the level, one edge goes below -> above (exit) and one above -> below (entry).
  auto crossing = [&](std::uint32_t f, std::uint32_t& entry, std::uint32_t& exit) {
    entry = exit = no_index;
    for(std::uint32_t s = 3 * f; s < 3 * f + 3; ++s)
    {
      const bool a = is_above(mesh.slot_source(s)), b = is_above(mesh.slot_target(s));
      if(!a && b) exit = s;
      else if(a && !b) entry = s;
    }
  };

  std::uint32_t entry, exit;
  std::uint32_t f = start;
  bool open = false;
  for(;;)
  {
    crossing(f, entry, exit);
    mark(f);
    trace.faces.push_back(f);
    trace.exit_slots.push_back(exit);
    const std::uint32_t o = mesh.opposite_slot(exit);
    if(o == no_index) { open = true; break; }
    f = o / 3;
    if(f == start) { trace.is_closed = true; return; }
  }
  if(!open)
    return;
  // Open: walk backwards from the start to the other border edge.
  std::vector<std::uint32_t> back_faces, back_exits;
  crossing(start, entry, exit);
  for(;;)
  {
    const std::uint32_t o = mesh.opposite_slot(entry);
    if(o == no_index) break;
    f = o / 3;
    back_faces.push_back(f);
    back_exits.push_back(o);
    mark(f);
    crossing(f, entry, exit);
  }
  trace.first_entry_slot = entry;
  if(!back_faces.empty())
  {
    std::reverse(back_faces.begin(), back_faces.end());
    std::reverse(back_exits.begin(), back_exits.end());
    back_faces.insert(back_faces.end(), trace.faces.begin(), trace.faces.end());
    back_exits.insert(back_exits.end(), trace.exit_slots.begin(), trace.exit_slots.end());
    trace.faces.swap(back_faces);
    trace.exit_slots.swap(back_exits);
  }
}

/// The Surface_curve, 3D length and length-weighted centroid of a traced contour at level `level`
/// of the field `values` (per flat vertex). Points are on halfedges oriented from the vertex below to
/// the vertex above, t in (0, 1]; the first point of an open contour is on a border halfedge.
template <class TriangleMesh, class Values, class VertexPointMap>
void make_contour_curve(const TriangleMesh& tm, const Flat_triangle_mesh<TriangleMesh>& mesh,
                        const Values& values, VertexPointMap vpm, double level, const Contour_trace& trace,
                        Surface_curve<TriangleMesh>& curve, double& length, std::array<double, 3>& centroid)
{
  curve.points.clear();
  curve.is_closed = trace.is_closed;
  curve.points.reserve(trace.exit_slots.size() + 1);
  std::vector<std::array<double, 3> > xyz;
  xyz.reserve(trace.exit_slots.size() + 1);

  auto add = [&](typename Flat_triangle_mesh<TriangleMesh>::halfedge_descriptor h, std::uint32_t below,
                 std::uint32_t above) {
    const double fb = values[below], fa = values[above];
    double t = (level - fb) / (fa - fb);
    if(!(t > 0.)) t = std::numeric_limits<double>::min(); // underflow only: below < level is strict
    if(t > 1.) t = 1.;
    curve.points.push_back(Edge_point<TriangleMesh>{h, t});
    const auto& p = get(vpm, mesh.vertex_handles[below]);
    const auto& q = get(vpm, mesh.vertex_handles[above]);
    const double px = CGAL::to_double(p.x()), py = CGAL::to_double(p.y()), pz = CGAL::to_double(p.z());
    const double qx = CGAL::to_double(q.x()), qy = CGAL::to_double(q.y()), qz = CGAL::to_double(q.z());
    xyz.push_back({(1. - t) * px + t * qx, (1. - t) * py + t * qy, (1. - t) * pz + t * qz});
  };

  if(!trace.is_closed)
  {
    const std::uint32_t s = trace.first_entry_slot; // above -> below; its border opposite is below -> above
    add(opposite(mesh.slot_halfedge(s, tm), tm), mesh.slot_target(s), mesh.slot_source(s));
  }
  for(std::uint32_t s : trace.exit_slots)
    add(mesh.slot_halfedge(s, tm), mesh.slot_source(s), mesh.slot_target(s));

  length = 0.;
  std::array<double, 3> weighted = {0., 0., 0.};
  const std::size_t n = xyz.size();
  const std::size_t segments = trace.is_closed ? n : (n > 0 ? n - 1 : 0);
  for(std::size_t i = 0; i < segments; ++i)
  {
    const auto& a = xyz[i];
    const auto& b = xyz[(i + 1) % n];
    const double l = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                               (a[2] - b[2]) * (a[2] - b[2]));
    length += l;
    for(int k = 0; k < 3; ++k)
      weighted[k] += 0.5 * l * (a[k] + b[k]);
  }
  if(length > 0.)
    for(int k = 0; k < 3; ++k)
      centroid[k] = weighted[k] / length;
  else
  {
    centroid = {0., 0., 0.};
    for(const auto& a : xyz)
      for(int k = 0; k < 3; ++k)
        centroid[k] += a[k] / double(n);
  }
}

/// A connected component of an iso-contour, with its 3D length.
template <class TriangleMesh>
struct Iso_contour
{
  Surface_curve<TriangleMesh> curve;
  double length = 0.;
};

/// The connected components of the iso-contour f = `level` (tie rule above: f(v) >= level is above),
/// each a closed loop or an open arc from a border edge to a border edge.
/// Cost: O(V + F) to flatten and scan the mesh, plus the size of the output.
/// Preconditions: `tm` is a triangle mesh with manifold vertices; f is finite at every vertex.
template <class TriangleMesh, class VertexScalarMap, class VertexPointMap>
std::vector<Iso_contour<TriangleMesh> > iso_contours(const TriangleMesh& tm, VertexScalarMap f, double level,
                                                     VertexPointMap vpm)
{
  Flat_triangle_mesh<TriangleMesh> mesh(tm);
  std::vector<double> values(mesh.number_of_vertices());
  for(std::size_t v = 0; v < values.size(); ++v)
  {
    values[v] = static_cast<double>(get(f, mesh.vertex_handles[v]));
    if(!std::isfinite(values[v]))
      throw std::invalid_argument("iso_contours: the scalar function is not finite at vertex " + std::to_string(v));
  }
  std::vector<char> above(values.size());
  for(std::size_t v = 0; v < values.size(); ++v)
    above[v] = values[v] >= level;
  std::vector<char> visited(mesh.number_of_faces(), 0);
  auto is_above = [&](std::uint32_t v) { return above[v] != 0; };
  auto mark = [&](std::uint32_t face) { visited[face] = 1; };

  std::vector<Iso_contour<TriangleMesh> > result;
  Contour_trace trace;
  std::array<double, 3> centroid;
  for(std::uint32_t face = 0; face < mesh.number_of_faces(); ++face)
  {
    if(visited[face])
      continue;
    const bool a = above[mesh.corner_vertices[3 * face]], b = above[mesh.corner_vertices[3 * face + 1]],
               c = above[mesh.corner_vertices[3 * face + 2]];
    if(a == b && b == c)
      continue;
    trace_contour(mesh, face, is_above, mark, trace);
    result.emplace_back();
    make_contour_curve(tm, mesh, values, vpm, level, trace, result.back().curve, result.back().length, centroid);
  }
  return result;
}

template <class TriangleMesh, class VertexScalarMap>
std::vector<Iso_contour<TriangleMesh> > iso_contours(const TriangleMesh& tm, VertexScalarMap f, double level)
{
  return iso_contours(tm, f, level, get_const_property_map(CGAL::vertex_point, tm));
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_ISO_CONTOURS_H
