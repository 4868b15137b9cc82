// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Planar embedding of a genus-0 triangle mesh with k >= 1 boundaries (section 2.2 of the paper:
// "we parameterize M with respect to gamma_1 ... mapped on the unit circle"). One boundary is fixed
// on the unit circle by arc length; every other boundary is closed by a virtual fan (one virtual
// vertex per hole, joined to all the hole's vertices) so that the fixed boundary bounds a disk and
// Tutte's theorem, in Floater's form (every free vertex a convex combination of its neighbours with
// positive weights), makes the embedding bijective; each hole becomes a star-shaped polygon.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_PLANAR_EMBEDDING_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_PLANAR_EMBEDDING_H

#include <CGAL/Surface_mesh_cut_graph/internal/Cotangent_laplacian.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Sparse_linear_solvers.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// The weights of the barycentric (Tutte-Floater) embedding.
enum class Embedding_weights
{
  /// Floater 2003: w_ij = (tan(a_ij / 2) + tan(b_ij / 2)) / |x_i - x_j|, positive. Default.
  mean_value,
  /// Floater 1997: per vertex, flatten its 1-ring by the geodesic polar map, then average the
  /// barycentric coordinates of the centre in the triangles of the flattened ring. Positive.
  floater_shape_preserving,
  /// Tutte 1963: w_ij = 1.
  uniform,
  /// Pinkall-Polthier (harmonic): (cot a_ij + cot b_ij) / 2. Can be negative, so the embedding can
  /// fold: flipped triangles are counted and the embedding is redone with mean-value weights.
  cotangent,
  /// (w_ij + w_ji) / 2 of the mean-value weights: positive and symmetric, so the embedding stays
  /// bijective and the system is solved by a Cholesky factorization (CHOLMOD), about twice as fast
  /// as the LU of the mean-value system on large meshes.
  symmetric_mean_value
};

inline const char* embedding_weights_name(Embedding_weights w)
{
  switch(w) {
    case Embedding_weights::mean_value: return "mean-value";
    case Embedding_weights::floater_shape_preserving: return "floater";
    case Embedding_weights::uniform: return "uniform";
    case Embedding_weights::cotangent: return "cotangent";
    case Embedding_weights::symmetric_mean_value: return "symmetric-mean-value";
  }
  return "unknown";
}

/// Options of the planar embedding.
struct Planar_embedding_options
{
  Embedding_weights weights = Embedding_weights::mean_value;
  /// With cotangent weights: when the embedding has flipped triangles, redo it with mean-value
  /// weights (reported in `Planar_embedding_report::fell_back_to_mean_value`).
  bool fall_back_on_fold = true;
};

/// What the embedding did.
struct Planar_embedding_report
{
  /// The weights of the returned embedding (mean-value after a cotangent fallback).
  Embedding_weights weights_used = Embedding_weights::mean_value;
  bool fell_back_to_mean_value = false;
  /// Flipped (negative-area) triangles of the cotangent embedding that caused the fallback.
  std::size_t flipped_triangles_before_fallback = 0;
  /// Real triangles of the returned embedding with negative / zero signed area (exact orientation
  /// of the computed coordinates).
  std::size_t flipped_triangles = 0;
  std::size_t degenerate_triangles = 0;
  /// Virtual fan triangles that are flipped or degenerate: a hole that is not a star-shaped polygon.
  std::size_t flipped_fan_triangles = 0;
  /// Boundaries: total, and the one on the unit circle (index into the boundary cycles, in the
  /// order `Indexed_triangle_mesh::border_loops`).
  std::size_t number_of_boundaries = 0;
  std::size_t outer_boundary = 0;
  std::size_t number_of_unknowns = 0;
  /// Rows whose Floater weights could not be built (a flattened angle >= pi) and use uniform ones.
  std::size_t floater_rows_with_uniform_weights = 0;
};

/// Adds one embedding to the linkers' figures (`Cut_graph_statistics`): a solve if `solved`, its
/// cotangent fallback, its flipped triangles, `milliseconds`.
template <class Statistics>
void count_embedding(Statistics& stats, const Planar_embedding_report& report, bool solved, double milliseconds)
{
  if(solved) ++stats.number_of_embeddings;
  if(report.fell_back_to_mean_value) ++stats.cotangent_fallbacks;
  stats.flipped_triangles = (std::max)(stats.flipped_triangles, report.flipped_triangles);
  stats.flipped_fan_triangles = (std::max)(stats.flipped_fan_triangles, report.flipped_fan_triangles);
  stats.embedding_ms += milliseconds;
}

/// A triangle mesh as flat arrays: vertex i has point `points[i]`; triangle f has corners
/// `triangles[f]` in the mesh's (counter-clockwise) order; `border_loops[k]` lists the vertices of
/// the k-th border cycle in the order of the border halfedges (`next` on the border), starting at
/// the source of `border_loop_halfedges[k]`.
template <class TriangleMesh>
struct Indexed_triangle_mesh
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;

  std::vector<vertex_descriptor> vertices;
  std::vector<std::array<double, 3> > points;
  std::vector<face_descriptor> faces;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<std::vector<std::size_t> > border_loops;
  std::vector<halfedge_descriptor> border_loop_halfedges;
  /// Index of the border loop holding each vertex (`npos` for interior vertices).
  std::vector<std::size_t> loop_of_vertex;

  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
};

/// Fills `out` from `tm`. Cost: O(n). Throws `std::invalid_argument` if a face is not a triangle.
template <class TriangleMesh, class VertexPointMap>
void build_indexed_triangle_mesh(const TriangleMesh& tm, VertexPointMap vpm, Indexed_triangle_mesh<TriangleMesh>& out)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;

  out = Indexed_triangle_mesh<TriangleMesh>();
  auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
  out.vertices.resize(n);
  out.points.resize(n);
  for(vertex_descriptor v : vertices(tm))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if(i >= n)
      throw std::invalid_argument("planar embedding: vertex index out of range (mesh with removed elements?)");
    out.vertices[i] = v;
    const auto& p = get(vpm, v);
    out.points[i] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  out.faces.reserve(num_faces(tm));
  out.triangles.reserve(num_faces(tm));
  for(face_descriptor f : faces(tm))
  {
    halfedge_descriptor h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h)
      throw std::invalid_argument("planar embedding: face " + std::to_string(out.faces.size()) +
                                  " is not a triangle");
    out.faces.push_back(f);
    out.triangles.push_back({static_cast<std::size_t>(get(vim, source(h, tm))),
                             static_cast<std::size_t>(get(vim, target(h, tm))),
                             static_cast<std::size_t>(get(vim, target(next(h, tm), tm)))});
  }
  out.loop_of_vertex.assign(n, Indexed_triangle_mesh<TriangleMesh>::npos);
  // A border halfedge is identified by its source vertex (manifold mesh: one border halfedge
  // leaves each border vertex), so the loop index of the source marks it as visited.
  for(halfedge_descriptor h : halfedges(tm))
  {
    if(!is_border(h, tm))
      continue;
    const std::size_t s = static_cast<std::size_t>(get(vim, source(h, tm)));
    if(out.loop_of_vertex[s] != Indexed_triangle_mesh<TriangleMesh>::npos)
      continue;
    const std::size_t k = out.border_loops.size();
    out.border_loops.emplace_back();
    out.border_loop_halfedges.push_back(h);
    halfedge_descriptor g = h;
    do
    {
      const std::size_t i = static_cast<std::size_t>(get(vim, source(g, tm)));
      if(out.loop_of_vertex[i] != Indexed_triangle_mesh<TriangleMesh>::npos)
        throw std::invalid_argument("planar embedding: vertex " + std::to_string(i) +
                                    " lies twice on the border (non-manifold vertex)");
      out.loop_of_vertex[i] = k;
      out.border_loops[k].push_back(i);
      g = next(g, tm);
    } while(g != h);
  }
}

namespace planar_embedding_detail {

typedef std::array<double, 3> Vec3;

inline Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double cross_length(const Vec3& a, const Vec3& b)
{
  const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
  return std::sqrt(x * x + y * y + z * z);
}
// Angle between two vectors, robust near 0 and pi (atan2 of |cross| and dot).
inline double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(cross_length(a, b), dot(a, b)); }

using internal::tan_half_angle;

struct Triplet_list
{
  std::vector<Eigen::Triplet<double> > entries;
  void add(std::size_t i, std::size_t j, double w)
  {
    entries.emplace_back(static_cast<int>(i), static_cast<int>(j), w);
  }
};

// Floater 1997 shape-preserving weights of a vertex with ring neighbours `ring` (counter-clockwise,
// a closed fan). Returns false if the flattened ring has an angle >= pi (centre not strictly inside).
inline bool floater_weights(const Vec3& centre, const std::vector<Vec3>& ring, std::vector<double>& weights)
{
  const std::size_t d = ring.size();
  weights.assign(d, 0.);
  if(d < 3)
    return false;
  std::vector<double> radius(d), angle(d);
  double total = 0.;
  for(std::size_t l = 0; l < d; ++l)
  {
    const Vec3 a = minus(ring[l], centre), b = minus(ring[(l + 1) % d], centre);
    radius[l] = length(a);
    angle[l] = angle_between(a, b);
    total += angle[l];
  }
  if(!(total > 0.))
    return false;
  // Geodesic polar map: lengths kept, angles scaled to sum to 2 pi.
  const double two_pi = 2. * CGAL_PI;
  std::vector<std::array<double, 2> > q(d);
  std::vector<double> polar(d);
  double phi = 0.;
  for(std::size_t l = 0; l < d; ++l)
  {
    const double scaled = angle[l] * two_pi / total;
    if(!(scaled < CGAL_PI * (1. - 1e-9)) || !(scaled > 0.))
      return false;
    polar[l] = phi;
    q[l] = {radius[l] * std::cos(phi), radius[l] * std::sin(phi)};
    phi += scaled;
  }
  // For each l, the ray from q_l through the centre leaves the polygon through an edge
  // (q_r, q_r+1); the centre's barycentric coordinates in (q_l, q_r, q_r+1) are accumulated.
  for(std::size_t l = 0; l < d; ++l)
  {
    double opposite = polar[l] + CGAL_PI;
    if(opposite >= two_pi) opposite -= two_pi;
    std::size_t r = d - 1;
    for(std::size_t k = 0; k + 1 < d; ++k)
      if(polar[k] <= opposite && opposite < polar[k + 1]) { r = k; break; }
    const std::size_t s = (r + 1) % d;
    if(r == l || s == l)
      return false;
    const std::array<double, 2>& a = q[l];
    const std::array<double, 2>& b = q[r];
    const std::array<double, 2>& c = q[s];
    // Barycentric coordinates of the origin in (a, b, c).
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if(!(std::abs(area) > 0.))
      return false;
    const double wa = (b[0] * c[1] - b[1] * c[0]) / area;
    const double wb = (c[0] * a[1] - c[1] * a[0]) / area;
    const double wc = (a[0] * b[1] - a[1] * b[0]) / area;
    weights[l] += std::max(wa, 0.);
    weights[r] += std::max(wb, 0.);
    weights[s] += std::max(wc, 0.);
  }
  double sum = 0.;
  for(double w : weights) sum += w;
  if(!(sum > 0.))
    return false;
  for(double& w : weights) w /= sum;
  for(double w : weights)
    if(!(w > 0.))
      return false; // the centre on an edge of the flattened ring: keep the weights positive
  return true;
}

inline CGAL::Orientation uv_orientation(const std::array<double, 2>& a, const std::array<double, 2>& b,
                                        const std::array<double, 2>& c)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_2 P;
  return CGAL::orientation(P(a[0], a[1]), P(b[0], b[1]), P(c[0], c[1]));
}

} // namespace planar_embedding_detail

/// Result of `compute_flat_planar_embedding`: a uv position per vertex index.
struct Flat_planar_embedding
{
  std::vector<std::array<double, 2> > uv;
  Planar_embedding_report report;
};

/// Counts the real triangles of `mesh` whose image by `uv` is flipped (negative signed area) and
/// degenerate (zero area), with exact orientation predicates on the computed coordinates. O(F).
template <class TriangleMesh>
std::pair<std::size_t, std::size_t>
count_flipped_triangles(const Indexed_triangle_mesh<TriangleMesh>& mesh, const std::vector<std::array<double, 2> >& uv)
{
  std::size_t flipped = 0, degenerate = 0;
  for(const auto& t : mesh.triangles)
  {
    const CGAL::Orientation o = planar_embedding_detail::uv_orientation(uv[t[0]], uv[t[1]], uv[t[2]]);
    if(o == CGAL::NEGATIVE) ++flipped;
    else if(o == CGAL::ZERO) ++degenerate;
  }
  return std::make_pair(flipped, degenerate);
}

namespace planar_embedding_detail {

// Whether `weights` give a symmetric matrix (solved by Cholesky).
inline bool is_symmetric(Embedding_weights weights)
{
  return weights == Embedding_weights::uniform || weights == Embedding_weights::cotangent ||
         weights == Embedding_weights::symmetric_mean_value;
}

// The weights w_ij of the real triangles of `mesh`, as triplets (duplicates are summed by Eigen):
// mean-value per corner (Floater rows of interior vertices replace them later), cotangent, or one
// per triangle side (uniform, normalised to 1 later). O(F).
template <class TriangleMesh>
void add_weight_triplets(const Indexed_triangle_mesh<TriangleMesh>& mesh, Embedding_weights weights, Triplet_list& w)
{
  if(weights == Embedding_weights::mean_value || weights == Embedding_weights::floater_shape_preserving ||
     weights == Embedding_weights::symmetric_mean_value)
  {
    for(const auto& t : mesh.triangles)
      for(int c = 0; c < 3; ++c)
      {
        const std::size_t i = t[c], j = t[(c + 1) % 3], k = t[(c + 2) % 3];
        const Vec3 a = minus(mesh.points[j], mesh.points[i]), b = minus(mesh.points[k], mesh.points[i]);
        const double th = tan_half_angle(a, b);
        const double la = length(a), lb = length(b);
        if(la > 0.) w.add(i, j, th / la);
        if(lb > 0.) w.add(i, k, th / lb);
      }
  }
  else if(weights == Embedding_weights::cotangent)
  {
    for(const auto& t : mesh.triangles)
      for(int c = 0; c < 3; ++c)
      {
        const std::size_t k = t[c], i = t[(c + 1) % 3], j = t[(c + 2) % 3];
        const Vec3 a = minus(mesh.points[i], mesh.points[k]), b = minus(mesh.points[j], mesh.points[k]);
        const double s = cross_length(a, b);
        const double cot = (s > 0.) ? dot(a, b) / s : 0.;
        w.add(i, j, 0.5 * cot);
        w.add(j, i, 0.5 * cot);
      }
  }
  else
  {
    for(const auto& t : mesh.triangles)
      for(int c = 0; c < 3; ++c)
      {
        w.add(t[c], t[(c + 1) % 3], 1.);
        w.add(t[(c + 1) % 3], t[c], 1.);
      }
  }
}

// W^T for the `total` vertices (real and virtual): W is column-major, so column i of W^T is row i
// of W, and transposing once gives row access. O(F log F).
template <class TriangleMesh>
Sparse_matrix transposed_weight_matrix(const Indexed_triangle_mesh<TriangleMesh>& mesh, std::size_t total,
                                       Embedding_weights weights)
{
  const std::size_t n = mesh.points.size();
  Sparse_matrix W(static_cast<Eigen::Index>(total), static_cast<Eigen::Index>(total));
  {
    Triplet_list w;
    w.entries.reserve(mesh.triangles.size() * 6 + 4 * n);
    add_weight_triplets(mesh, weights, w);
    W.setFromTriplets(w.entries.begin(), w.entries.end());
  }
  W.makeCompressed();
  if(weights == Embedding_weights::uniform)
    for(Eigen::Index k = 0; k < W.nonZeros(); ++k) W.valuePtr()[k] = 1.;
  if(weights == Embedding_weights::symmetric_mean_value)
  {
    Sparse_matrix Wt0 = W.transpose();
    W = 0.5 * (W + Wt0);
    W.makeCompressed();
  }
  return Sparse_matrix(W.transpose());
}

// Fixed vertices on the unit circle by arc length, clockwise along the border halfedges so that
// the faces (counter-clockwise in the mesh) come out counter-clockwise in the plane.
template <class TriangleMesh>
void place_outer_loop(const Indexed_triangle_mesh<TriangleMesh>& mesh, std::size_t outer,
                      std::vector<std::array<double, 2> >& uv)
{
  const std::vector<std::size_t>& loop = mesh.border_loops[outer];
  std::vector<double> arc(loop.size() + 1, 0.);
  for(std::size_t k = 0; k < loop.size(); ++k)
    arc[k + 1] = arc[k] + length(minus(mesh.points[loop[(k + 1) % loop.size()]], mesh.points[loop[k]]));
  const double perimeter = arc.back();
  for(std::size_t k = 0; k < loop.size(); ++k)
  {
    const double s = (perimeter > 0.) ? arc[k] / perimeter : double(k) / double(loop.size());
    const double angle = -2. * CGAL_PI * s;
    uv[loop[k]] = {std::cos(angle), std::sin(angle)};
  }
}

// Floater rows of interior vertices: ring order from the triangles (corner at i: j -> k ccw). A
// row is empty where the ring is not consistent (the mean-value row is used instead); rows whose
// Floater weights fail are uniform and counted in `report`. O(sum of degree^2).
template <class TriangleMesh>
std::vector<std::vector<std::pair<std::size_t, double> > >
floater_rows(const Indexed_triangle_mesh<TriangleMesh>& mesh, Planar_embedding_report& report)
{
  const std::size_t n = mesh.points.size();
  const std::size_t npos = Indexed_triangle_mesh<TriangleMesh>::npos;
  std::vector<std::vector<std::pair<std::size_t, double> > > rows(n);
  std::vector<std::size_t> first(n + 1, 0);
  for(const auto& t : mesh.triangles)
    for(int c = 0; c < 3; ++c) ++first[t[c] + 1];
  for(std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
  std::vector<std::pair<std::size_t, std::size_t> > corners(first[n]);
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  for(const auto& t : mesh.triangles)
    for(int c = 0; c < 3; ++c)
      corners[fill[t[c]]++] = std::make_pair(t[(c + 1) % 3], t[(c + 2) % 3]);
  std::vector<std::size_t> ring;
  std::vector<Vec3> ring_points;
  std::vector<double> fw;
  report.floater_rows_with_uniform_weights = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(mesh.loop_of_vertex[i] != npos)
      continue;
    const std::size_t begin = first[i], end = first[i + 1];
    const std::size_t d = end - begin;
    ring.clear();
    ring.push_back(corners[begin].first);
    bool ok = d >= 3;
    for(std::size_t step = 0; step + 1 < d && ok; ++step)
    {
      const std::size_t last = ring.back();
      ok = false;
      for(std::size_t c = begin; c < end; ++c)
        if(corners[c].first == last) { ring.push_back(corners[c].second); ok = true; break; }
    }
    ring_points.clear();
    for(std::size_t j : ring) ring_points.push_back(mesh.points[j]);
    if(ok && ring.size() == d && floater_weights(mesh.points[i], ring_points, fw))
      for(std::size_t l = 0; l < d; ++l) rows[i].emplace_back(ring[l], fw[l]);
    else
    {
      ++report.floater_rows_with_uniform_weights;
      for(std::size_t l = 0; l < ring.size(); ++l) rows[i].emplace_back(ring[l], 1.);
      if(!ok || ring.size() != d) // no consistent ring: fall back to the mean-value row
        rows[i].clear();
    }
  }
  return rows;
}

// Virtual fan weights: the edge (i, c) from a hole vertex i to its virtual vertex c gets the mean
// of i's real weights (absolute values for cotangent), so it is positive and of the row's scale.
// Zero for the other vertices. O(nonzeros of Wt).
template <class TriangleMesh>
std::vector<double> fan_weights(const Indexed_triangle_mesh<TriangleMesh>& mesh, std::size_t outer,
                                const Sparse_matrix& Wt)
{
  const std::size_t n = mesh.points.size();
  std::vector<double> fan_weight(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t k = mesh.loop_of_vertex[i];
    if(k == Indexed_triangle_mesh<TriangleMesh>::npos || k == outer)
      continue;
    double sum = 0.;
    std::size_t count = 0;
    for(Sparse_matrix::InnerIterator it(Wt, static_cast<Eigen::Index>(i)); it; ++it)
    {
      sum += std::abs(it.value());
      ++count;
    }
    fan_weight[i] = (count > 0 && sum > 0.) ? sum / double(count) : 1.;
  }
  return fan_weight;
}

// The unknowns of the embedding and their layout: vertices 0..n-1 are the mesh's, n + h is the
// virtual vertex of the h-th inner hole.
struct Embedding_layout
{
  std::size_t outer;
  std::vector<std::size_t> virtual_of_loop; // npos for the outer loop
  std::vector<std::size_t> unknown;         // npos for a fixed vertex
  std::size_t number_of_unknowns = 0;
};

// The system A x = rhs of the free vertices: a row per real unknown (its Floater row, or its row of
// W, plus its fan edge), then a row per virtual vertex, uniform (or, for the symmetric weights,
// mirroring the fan weights). Fixed vertices move to the right-hand side. O(nonzeros of Wt).
template <class TriangleMesh>
Sparse_matrix assemble_embedding_system(const Indexed_triangle_mesh<TriangleMesh>& mesh, const Embedding_layout& layout,
                                        const Sparse_matrix& Wt, bool symmetric,
                                        const std::vector<std::vector<std::pair<std::size_t, double> > >& floater,
                                        const std::vector<std::array<double, 2> >& uv, Eigen::MatrixXd& rhs)
{
  const std::size_t n = mesh.points.size();
  const std::size_t npos = Indexed_triangle_mesh<TriangleMesh>::npos;
  const std::vector<double> fan_weight = fan_weights(mesh, layout.outer, Wt);
  std::vector<Eigen::Triplet<double> > entries;
  entries.reserve(Wt.nonZeros() + 4 * n);
  rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(layout.number_of_unknowns), 2);
  auto add_row_entry = [&](std::size_t row, std::size_t j, double wij, double& diagonal) {
    diagonal += wij;
    if(layout.unknown[j] != npos)
      entries.emplace_back(static_cast<int>(row), static_cast<int>(layout.unknown[j]), -wij);
    else
    {
      rhs(static_cast<Eigen::Index>(row), 0) += wij * uv[j][0];
      rhs(static_cast<Eigen::Index>(row), 1) += wij * uv[j][1];
    }
  };
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t row = layout.unknown[i];
    if(row == npos)
      continue;
    double diagonal = 0.;
    if(!floater.empty() && !floater[i].empty())
      for(const auto& jw : floater[i]) add_row_entry(row, jw.first, jw.second, diagonal);
    else
      for(Sparse_matrix::InnerIterator it(Wt, static_cast<Eigen::Index>(i)); it; ++it)
        add_row_entry(row, static_cast<std::size_t>(it.row()), it.value(), diagonal);
    const std::size_t k = mesh.loop_of_vertex[i];
    if(k != npos && k != layout.outer)
      add_row_entry(row, layout.virtual_of_loop[k], fan_weight[i], diagonal);
    entries.emplace_back(static_cast<int>(row), static_cast<int>(row), diagonal);
  }
  for(std::size_t k = 0; k < mesh.border_loops.size(); ++k)
  {
    if(k == layout.outer)
      continue;
    const std::size_t row = layout.unknown[layout.virtual_of_loop[k]];
    double diagonal = 0.;
    for(std::size_t i : mesh.border_loops[k])
      add_row_entry(row, i, symmetric ? fan_weight[i] : 1., diagonal);
    entries.emplace_back(static_cast<int>(row), static_cast<int>(row), diagonal);
  }
  Sparse_matrix A(static_cast<Eigen::Index>(layout.number_of_unknowns),
                  static_cast<Eigen::Index>(layout.number_of_unknowns));
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

// Fan triangles (hole vertex, next hole vertex, virtual vertex) that are not counter-clockwise: the
// border halfedges of a hole run around it as a face would, so the fan triangle (i, i+1, c) should be. O(n).
template <class TriangleMesh>
std::size_t count_flipped_fan_triangles(const Indexed_triangle_mesh<TriangleMesh>& mesh, const Embedding_layout& layout,
                                        const std::vector<std::array<double, 2> >& uv)
{
  std::size_t flipped = 0;
  for(std::size_t k = 0; k < mesh.border_loops.size(); ++k)
  {
    if(k == layout.outer)
      continue;
    const std::vector<std::size_t>& loop = mesh.border_loops[k];
    const std::size_t c = layout.virtual_of_loop[k];
    for(std::size_t l = 0; l < loop.size(); ++l)
      if(uv_orientation(uv[loop[l]], uv[loop[(l + 1) % loop.size()]], uv[c]) != CGAL::POSITIVE)
        ++flipped;
  }
  return flipped;
}

// One solve with the given weights. Vertices 0..n-1 are the mesh's; n + h is the virtual vertex of
// the h-th inner hole. Cost: one sparse factorization (Cholesky for symmetric weights, LU otherwise).
// \throws what the sparse solvers throw when the factorization fails.
template <class TriangleMesh>
std::vector<std::array<double, 2> >
solve_embedding(const Indexed_triangle_mesh<TriangleMesh>& mesh, std::size_t outer, Embedding_weights weights,
                Planar_embedding_report& report)
{
  const std::size_t n = mesh.points.size();
  const std::size_t npos = Indexed_triangle_mesh<TriangleMesh>::npos;
  Embedding_layout layout;
  layout.outer = outer;
  layout.virtual_of_loop.assign(mesh.border_loops.size(), npos);
  std::size_t total = n;
  for(std::size_t k = 0; k < mesh.border_loops.size(); ++k)
    if(k != outer) layout.virtual_of_loop[k] = total++;
  const bool symmetric = is_symmetric(weights);
  Sparse_matrix Wt = transposed_weight_matrix(mesh, total, weights);

  layout.unknown.assign(total, npos);
  for(std::size_t i = 0; i < total; ++i)
    if(i >= n || mesh.loop_of_vertex[i] != outer) layout.unknown[i] = layout.number_of_unknowns++;
  report.number_of_unknowns = layout.number_of_unknowns;

  std::vector<std::array<double, 2> > uv(total, {0., 0.});
  place_outer_loop(mesh, outer, uv);
  std::vector<std::vector<std::pair<std::size_t, double> > > floater;
  if(weights == Embedding_weights::floater_shape_preserving)
    floater = floater_rows(mesh, report);

  Eigen::MatrixXd rhs;
  Sparse_matrix A = assemble_embedding_system(mesh, layout, Wt, symmetric, floater, uv, rhs);
  Wt.resize(0, 0);
  Eigen::MatrixXd x;
  if(symmetric)
  {
    Symmetric_sparse_solver solver;
    solver.compute(A);
    x = solver.solve(rhs);
  }
  else
  {
    General_sparse_solver solver;
    solver.compute(A);
    x = solver.solve(rhs);
  }
  for(std::size_t i = 0; i < total; ++i)
    if(layout.unknown[i] != npos)
      uv[i] = {x(static_cast<Eigen::Index>(layout.unknown[i]), 0), x(static_cast<Eigen::Index>(layout.unknown[i]), 1)};
  report.flipped_fan_triangles = count_flipped_fan_triangles(mesh, layout, uv);
  uv.resize(n);
  return uv;
}

} // namespace planar_embedding_detail

/// Embeds `mesh` (connected, genus 0, at least one boundary) into the plane: border loop `outer`
/// on the unit circle by arc length, every other loop closed by a virtual vertex joined to each of
/// its vertices (section 2.2 of the paper). With positive weights the embedding is bijective
/// (Tutte-Floater) up to round-off; with cotangent weights it may fold: the flipped triangles are
/// counted and, if `options.fall_back_on_fold`, the embedding is redone with mean-value weights.
/// Cost: one sparse factorization of an (n - |outer loop| + k - 1)-square matrix (CHOLMOD for
/// uniform and cotangent weights, which give a symmetric matrix; UMFPACK otherwise).
/// Throws `std::invalid_argument` if the mesh has no boundary or `outer` is out of range.
template <class TriangleMesh>
Flat_planar_embedding compute_flat_planar_embedding(const Indexed_triangle_mesh<TriangleMesh>& mesh, std::size_t outer,
                                                    const Planar_embedding_options& options = Planar_embedding_options())
{
  if(mesh.border_loops.empty())
    throw std::invalid_argument("planar embedding: the mesh has no boundary");
  if(outer >= mesh.border_loops.size())
    throw std::invalid_argument("planar embedding: outer boundary " + std::to_string(outer) + " out of range (" +
                                std::to_string(mesh.border_loops.size()) + " boundaries)");
  Flat_planar_embedding result;
  result.report.number_of_boundaries = mesh.border_loops.size();
  result.report.outer_boundary = outer;
  result.report.weights_used = options.weights;
  result.uv = planar_embedding_detail::solve_embedding(mesh, outer, options.weights, result.report);
  std::pair<std::size_t, std::size_t> flips = count_flipped_triangles(mesh, result.uv);
  if(options.weights == Embedding_weights::cotangent && flips.first > 0 && options.fall_back_on_fold)
  {
    result.report.fell_back_to_mean_value = true;
    result.report.flipped_triangles_before_fallback = flips.first;
    result.report.weights_used = Embedding_weights::mean_value;
    result.uv = planar_embedding_detail::solve_embedding(mesh, outer, Embedding_weights::mean_value, result.report);
    flips = count_flipped_triangles(mesh, result.uv);
  }
  result.report.flipped_triangles = flips.first;
  result.report.degenerate_triangles = flips.second;
  return result;
}

/// The border loop of largest 3D length (the paper's default choice of gamma_1). O(border size).
template <class TriangleMesh>
std::size_t longest_border_loop(const Indexed_triangle_mesh<TriangleMesh>& mesh)
{
  std::size_t best = 0;
  double best_length = -1.;
  for(std::size_t k = 0; k < mesh.border_loops.size(); ++k)
  {
    const std::vector<std::size_t>& loop = mesh.border_loops[k];
    double len = 0.;
    for(std::size_t l = 0; l < loop.size(); ++l)
      len += planar_embedding_detail::length(
          planar_embedding_detail::minus(mesh.points[loop[(l + 1) % loop.size()]], mesh.points[loop[l]]));
    if(len > best_length) { best_length = len; best = k; }
  }
  return best;
}

/// Generic entry point: embeds `tm` into the plane and writes a uv position per vertex into
/// `uv_map` (a writable vertex property map whose value type is constructible from two doubles,
/// e.g. `Point_2`). `outer_border_halfedge` is a border halfedge of the boundary to put on the unit
/// circle; `null_halfedge()` chooses the longest boundary. See `compute_flat_planar_embedding`
/// for the method, cost and guarantees.
/// \pre `tm` is a connected triangle mesh of genus 0 with at least one boundary.
template <class TriangleMesh, class VertexPointMap, class VertexUVMap>
Planar_embedding_report compute_planar_embedding(
    const TriangleMesh& tm, VertexPointMap vpm, VertexUVMap uv_map,
    typename boost::graph_traits<TriangleMesh>::halfedge_descriptor outer_border_halfedge,
    const Planar_embedding_options& options = Planar_embedding_options())
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename boost::property_traits<VertexUVMap>::value_type UV;
  Indexed_triangle_mesh<TriangleMesh> mesh;
  build_indexed_triangle_mesh(tm, vpm, mesh);
  std::size_t outer = 0;
  if(outer_border_halfedge == GT::null_halfedge())
    outer = longest_border_loop(mesh);
  else
  {
    if(!is_border(outer_border_halfedge, tm))
      throw std::invalid_argument("planar embedding: the given outer halfedge is not a border halfedge");
    auto vim = CGAL::get_initialized_vertex_index_map(tm);
    if(mesh.border_loops.empty())
      throw std::invalid_argument("planar embedding: the mesh has no boundary");
    outer = mesh.loop_of_vertex[static_cast<std::size_t>(get(vim, source(outer_border_halfedge, tm)))];
  }
  Flat_planar_embedding embedding = compute_flat_planar_embedding(mesh, outer, options);
  for(std::size_t i = 0; i < mesh.vertices.size(); ++i)
    put(uv_map, mesh.vertices[i], UV(embedding.uv[i][0], embedding.uv[i][1]));
  return embedding.report;
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_PLANAR_EMBEDDING_H
