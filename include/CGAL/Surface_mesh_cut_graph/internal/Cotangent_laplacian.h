// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cotangent stiffness matrix (Pinkall and Polthier 1993), lumped mass matrix, and a Dirichlet-
// constrained solve, generic over FaceGraph models. CGAL 5.5 has no public version of these (the heat
// method's are private).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_COTANGENT_LAPLACIAN_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_COTANGENT_LAPLACIAN_H

#include <CGAL/Surface_mesh_cut_graph/internal/Sparse_linear_solvers.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// What the Laplacian assembly met on the way; nothing is changed silently.
struct Cotangent_laplacian_statistics
{
  /// Faces whose area is zero to round-off (see `is_degenerate_triangle`): they contribute
  /// neither stiffness nor mass.
  std::size_t number_of_degenerate_faces = 0;
  /// Edges whose cotangent weight w_ij is negative (obtuse opposite angles, non-Delaunay edge): kept
  /// as is, since L stays positive semi-definite, but then the discrete maximum principle can fail.
  std::size_t number_of_negative_weights = 0;
};

typedef std::array<double, 3> Vector3d;

inline Vector3d sub3(const Vector3d& a, const Vector3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot3(const Vector3d& a, const Vector3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vector3d cross3(const Vector3d& a, const Vector3d& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm3(const Vector3d& a) { return std::sqrt(dot3(a, a)); }

/// tan(theta / 2) of the angle theta between a and b, |a x b| / (|a| |b| + a . b), without
/// trigonometry (Floater's mean-value weights); 0 if a or b is 0, and 1e6 for theta within about
/// 1e-6 of pi, where the quotient would blow up.
inline double tan_half_angle(const Vector3d& a, const Vector3d& b)
{
  const double scale = norm3(a) * norm3(b);
  const double denominator = scale + dot3(a, b);
  if(!(scale > 0.)) return 0.;
  if(denominator <= 1e-12 * scale) return 1e6;
  return norm3(cross3(a, b)) / denominator;
}

template <class Point>
Vector3d to_vector3d(const Point& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

/// A triangle is degenerate when twice its area is below 1e-12 times the sum of its squared edge
/// lengths: its cotangents would then be dominated by round-off (or infinite). The test is scale
/// invariant, so it does not depend on the mesh's units.
inline bool is_degenerate_triangle(const Vector3d& p0, const Vector3d& p1, const Vector3d& p2)
{
  const Vector3d e0 = sub3(p2, p1), e1 = sub3(p0, p2), e2 = sub3(p1, p0);
  const double double_area = norm3(cross3(e2, sub3(p2, p0)));
  const double scale = dot3(e0, e0) + dot3(e1, e1) + dot3(e2, e2);
  return !(double_area > 1e-12 * scale); // also catches NaN
}

/// The three halfedges and vertex indices of a triangle face; throws if the face is not a triangle.
template <class FaceGraph, class VertexIndexMap>
std::array<std::size_t, 3>
triangle_vertex_indices(const FaceGraph& tm,
                        typename boost::graph_traits<FaceGraph>::face_descriptor f,
                        const VertexIndexMap& vim,
                        std::array<typename boost::graph_traits<FaceGraph>::halfedge_descriptor, 3>& halfedges)
{
  typename boost::graph_traits<FaceGraph>::halfedge_descriptor h = halfedge(f, tm);
  halfedges = {h, next(h, tm), next(next(h, tm), tm)};
  if(next(halfedges[2], tm) != h)
    throw std::invalid_argument("cotangent Laplacian: the mesh has a face that is not a triangle "
                                "(triangulate it first, e.g. with CGAL::Polygon_mesh_processing::triangulate_faces)");
  // halfedges[k] points to the k-th vertex
  const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
  for(const auto& hk : halfedges)
    if(static_cast<std::size_t>(get(vim, target(hk, tm))) >= n)
      throw std::invalid_argument("cotangent Laplacian: a vertex index is not in 0.." + std::to_string(n - 1) +
                                  " (a Surface_mesh with removed elements needs collect_garbage())");
  return {static_cast<std::size_t>(get(vim, target(halfedges[0], tm))),
          static_cast<std::size_t>(get(vim, target(halfedges[1], tm))),
          static_cast<std::size_t>(get(vim, target(halfedges[2], tm)))};
}

/// The pattern of a vertex Laplacian of `tm` (rows and columns in the order of `vim`), all values
/// 0: column j holds, in ascending row order, the neighbours of vertex j and j itself. Built from
/// two passes over the halfedges (one to count, one to fill), which visit memory in storage order,
/// rather than circulating around each vertex. Throws std::invalid_argument if `vim` is not in
/// 0..n-1. Cost O(n).
template <class FaceGraph, class VertexIndexMap>
Sparse_matrix vertex_laplacian_pattern(const FaceGraph& tm, const VertexIndexMap& vim)
{
  const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
  auto index = [&](typename boost::graph_traits<FaceGraph>::vertex_descriptor v) {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if(i >= n)
      throw std::invalid_argument("cotangent Laplacian: vertex index " + std::to_string(i) + " is not in 0.." +
                                  std::to_string(n - 1) + " (a Surface_mesh with removed elements needs collect_garbage())");
    return i;
  };
  // column j: the diagonal, then the source of every halfedge into j (an edge's two halfedges give
  // its two entries, a border edge's included)
  std::vector<int> start(n + 1, 0);
  for(std::size_t j = 0; j < n; ++j) start[j + 1] = 1;
  for(auto h : halfedges(tm)) ++start[index(target(h, tm)) + 1];
  for(std::size_t j = 0; j < n; ++j) start[j + 1] += start[j];
  std::vector<int> rows(static_cast<std::size_t>(start[n]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for(std::size_t j = 0; j < n; ++j) rows[std::size_t(fill[j]++)] = int(j);
  for(auto h : halfedges(tm)) rows[std::size_t(fill[index(target(h, tm))]++)] = int(index(source(h, tm)));
  // sort each column; a repeated neighbour (two edges between the same vertices) is one entry
  Sparse_matrix L{Eigen::Index(n), Eigen::Index(n)};
  L.resizeNonZeros(Eigen::Index(rows.size()));
  int* outer = L.outerIndexPtr();
  int* inner = L.innerIndexPtr();
  int size = 0;
  for(std::size_t j = 0; j < n; ++j)
  {
    outer[j] = size;
    int* first = rows.data() + start[j];
    int* last = rows.data() + start[j + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    for(int* r = first; r != last; ++r) inner[size++] = *r;
  }
  outer[n] = size;
  L.resizeNonZeros(size);
  std::fill_n(L.valuePtr(), size, 0.);
  return L;
}

/// Cotangent stiffness matrix L (n x n, n = number of vertices, rows in the order of `vim`):
/// L_ij = -w_ij for each edge ij, L_ii = sum_j w_ij, with w_ij = (cot a_ij + cot b_ij) / 2, a and b
/// the angles opposite ij; a boundary edge has only one opposite angle and gets cot a / 2.
/// L is symmetric positive semi-definite with the constants in its kernel; it is the discrete
/// Dirichlet energy, so the Laplace-Beltrami operator is -M^{-1} L.
/// Degenerate triangles (see `is_degenerate_triangle`) contribute nothing and are counted in
/// `statistics`; a vertex all of whose faces are degenerate gets a zero column (its pattern stays).
/// Cost: O(n): the pattern (`vertex_laplacian_pattern`), then one pass over the faces, each adding
/// its three half cotangents (one cross product and norm per face) into the entries of its edges.
/// Precondition: a triangle mesh (checked: throws std::invalid_argument); `vim` a bijection onto
/// 0..n-1.
template <class FaceGraph, class VertexPointMap, class VertexIndexMap>
Sparse_matrix cotangent_stiffness_matrix(const FaceGraph& tm, const VertexPointMap& vpm,
                                         const VertexIndexMap& vim,
                                         Cotangent_laplacian_statistics* statistics = nullptr)
{
  Sparse_matrix L = vertex_laplacian_pattern(tm, vim);
  fill_cotangent_stiffness_values(tm, vpm, vim, L, statistics);
  return L;
}

/// Overwrites the values of `L`, which must have the pattern `vertex_laplacian_pattern(tm, vim)`
/// (unchecked), with those of `cotangent_stiffness_matrix(tm, vpm, vim)`: for a caller that has the
/// pattern already. Same preconditions and statistics.
template <class FaceGraph, class VertexPointMap, class VertexIndexMap>
void fill_cotangent_stiffness_values(const FaceGraph& tm, const VertexPointMap& vpm, const VertexIndexMap& vim,
                                     Sparse_matrix& L, Cotangent_laplacian_statistics* statistics = nullptr)
{
  std::fill_n(L.valuePtr(), L.nonZeros(), 0.);
  const int* outer = L.outerIndexPtr();
  const int* inner = L.innerIndexPtr();
  double* value = L.valuePtr();
  auto entry = [&](std::size_t row, std::size_t column) -> double& { // in the pattern by construction
    return value[std::lower_bound(inner + outer[column], inner + outer[column + 1], int(row)) - inner];
  };
  Cotangent_laplacian_statistics stats;
  std::array<typename boost::graph_traits<FaceGraph>::halfedge_descriptor, 3> hs;
  for(auto f : faces(tm))
  {
    const std::array<std::size_t, 3> id = triangle_vertex_indices(tm, f, vim, hs);
    const Vector3d p[3] = {to_vector3d(get(vpm, target(hs[0], tm))), to_vector3d(get(vpm, target(hs[1], tm))),
                           to_vector3d(get(vpm, target(hs[2], tm)))};
    if(is_degenerate_triangle(p[0], p[1], p[2])) { ++stats.number_of_degenerate_faces; continue; }
    const double inverse_double_area = 1. / norm3(cross3(sub3(p[1], p[0]), sub3(p[2], p[0])));
    for(int k = 0; k < 3; ++k)
    {
      // corner k faces the edge between a and b
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const double w = 0.5 * dot3(sub3(p[a], p[k]), sub3(p[b], p[k])) * inverse_double_area;
      entry(id[std::size_t(a)], id[std::size_t(b)]) -= w;
      entry(id[std::size_t(b)], id[std::size_t(a)]) -= w;
    }
  }
  for(Eigen::Index c = 0; c < L.outerSize(); ++c)
  {
    double diagonal = 0, *diagonal_entry = nullptr;
    for(Sparse_matrix::InnerIterator it(L, c); it; ++it)
      if(it.row() == c) diagonal_entry = &it.valueRef();
      else
      {
        diagonal -= it.value();
        if(it.row() > c && it.value() > 0) ++stats.number_of_negative_weights;
      }
    *diagonal_entry = diagonal; // every column holds its diagonal
  }
  if(statistics != nullptr) *statistics = stats;
}

/// Lumped (barycentric) vertex areas: a third of the area of each incident face; degenerate faces
/// count for nothing (consistent with `cotangent_stiffness_matrix`). Cost O(n).
/// Precondition: a triangle mesh (checked).
template <class FaceGraph, class VertexPointMap, class VertexIndexMap>
Eigen::VectorXd lumped_vertex_areas(const FaceGraph& tm, const VertexPointMap& vpm, const VertexIndexMap& vim)
{
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(Eigen::Index(num_vertices(tm)));
  std::array<typename boost::graph_traits<FaceGraph>::halfedge_descriptor, 3> hs;
  for(auto f : faces(tm))
  {
    const std::array<std::size_t, 3> id = triangle_vertex_indices(tm, f, vim, hs);
    const Vector3d p0 = to_vector3d(get(vpm, target(hs[0], tm)));
    const Vector3d p1 = to_vector3d(get(vpm, target(hs[1], tm)));
    const Vector3d p2 = to_vector3d(get(vpm, target(hs[2], tm)));
    if(is_degenerate_triangle(p0, p1, p2)) continue;
    const double third = norm3(cross3(sub3(p1, p0), sub3(p2, p0))) / 6.;
    for(std::size_t i : id) areas[Eigen::Index(i)] += third;
  }
  return areas;
}

/// The lumped mass matrix M = diag(lumped_vertex_areas) as a sparse matrix.
inline Sparse_matrix diagonal_matrix(const Eigen::VectorXd& diagonal)
{
  Sparse_matrix M(diagonal.size(), diagonal.size());
  M.reserve(Eigen::VectorXi::Constant(diagonal.size(), 1));
  for(Eigen::Index i = 0; i < diagonal.size(); ++i) M.insert(i, i) = diagonal[i];
  M.makeCompressed();
  return M;
}

template <class FaceGraph, class VertexPointMap, class VertexIndexMap>
Sparse_matrix lumped_mass_matrix(const FaceGraph& tm, const VertexPointMap& vpm, const VertexIndexMap& vim)
{
  return diagonal_matrix(lumped_vertex_areas(tm, vpm, vim));
}

/// Dirichlet problem for a symmetric positive semi-definite matrix L: given values x_C at the
/// constrained rows C, find the free values x_F with (L x)_F = b_F, i.e. L_FF x_F = b_F - L_FC x_C.
/// L_FF is factored once (sparse Cholesky) in the constructor; `solve` then costs one back-solve and
/// can be called with other values (or several columns of values at once).
/// Throws std::invalid_argument when a connected component of the matrix graph (for a Laplacian: of
/// the mesh, where vertices only in degenerate faces are isolated) holds no constrained row, and
/// Linear_solver_error if the factorization fails otherwise. L must be column-major and symmetric.
class Dirichlet_problem
{
public:
  /// `constrained[i]` is true for a row of C. Throws std::invalid_argument if nothing is constrained
  /// or nothing is free.
  Dirichlet_problem(const Sparse_matrix& L, const std::vector<bool>& constrained)
    : m_n(L.rows()), m_free_index(std::size_t(L.rows()), -1), m_constrained_index(std::size_t(L.rows()), -1)
  {
    if(L.rows() != L.cols() || std::size_t(L.rows()) != constrained.size())
      throw std::invalid_argument("Dirichlet problem: matrix and constraint mask sizes differ");
    for(Eigen::Index i = 0; i < m_n; ++i)
    {
      if(constrained[std::size_t(i)]) m_constrained_index[std::size_t(i)] = m_number_of_constrained++;
      else m_free_index[std::size_t(i)] = m_number_of_free++;
    }
    if(m_number_of_constrained == 0)
      throw std::invalid_argument("Dirichlet problem: no constrained vertex (the solution would not be unique)");
    if(m_number_of_free == 0)
      throw std::invalid_argument("Dirichlet problem: every vertex is constrained, nothing to solve");

    check_every_component_is_constrained(L, constrained);

    std::vector<Eigen::Triplet<double> > ff, fc;
    for(int c = 0; c < L.outerSize(); ++c)
      for(Sparse_matrix::InnerIterator it(L, c); it; ++it)
      {
        const Eigen::Index r = it.row();
        if(m_free_index[std::size_t(r)] < 0) continue;
        if(m_free_index[std::size_t(c)] >= 0)
          ff.emplace_back(int(m_free_index[std::size_t(r)]), int(m_free_index[std::size_t(c)]), it.value());
        else
          fc.emplace_back(int(m_free_index[std::size_t(r)]), int(m_constrained_index[std::size_t(c)]), it.value());
      }
    Sparse_matrix Lff(m_number_of_free, m_number_of_free);
    Lff.setFromTriplets(ff.begin(), ff.end());
    m_Lfc.resize(m_number_of_free, m_number_of_constrained);
    m_Lfc.setFromTriplets(fc.begin(), fc.end());
    try {
      m_solver.compute(Lff);
    } catch(const Linear_solver_error& e) {
      throw Linear_solver_error(std::string("Dirichlet problem: the free block of the Laplacian cannot be "
                                            "factored (is there a connected component without any "
                                            "constrained vertex?): ") + e.what());
    }
  }

  Eigen::Index number_of_free() const { return m_number_of_free; }
  Eigen::Index number_of_constrained() const { return m_number_of_constrained; }

  /// Full solution (n rows, one column per set of values). `values` has one row per row of L; only the
  /// rows of C are read. `rhs`, if given, is b (n rows, same columns), read at the free rows.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& values, const Eigen::MatrixXd* rhs = nullptr) const
  {
    if(values.rows() != m_n || (rhs != nullptr && (rhs->rows() != m_n || rhs->cols() != values.cols())))
      throw std::invalid_argument("Dirichlet problem: values or right-hand side of the wrong size");
    Eigen::MatrixXd xc(m_number_of_constrained, values.cols());
    Eigen::MatrixXd bf = Eigen::MatrixXd::Zero(m_number_of_free, values.cols());
    for(Eigen::Index i = 0; i < m_n; ++i)
    {
      if(m_constrained_index[std::size_t(i)] >= 0) xc.row(m_constrained_index[std::size_t(i)]) = values.row(i);
      else if(rhs != nullptr) bf.row(m_free_index[std::size_t(i)]) = rhs->row(i);
    }
    bf -= m_Lfc * xc;
    const Eigen::MatrixXd xf = m_solver.solve(bf);
    Eigen::MatrixXd x(m_n, values.cols());
    for(Eigen::Index i = 0; i < m_n; ++i)
    {
      if(m_constrained_index[std::size_t(i)] >= 0) x.row(i) = xc.row(m_constrained_index[std::size_t(i)]);
      else x.row(i) = xf.row(m_free_index[std::size_t(i)]);
    }
    return x;
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& values) const
  {
    return solve(Eigen::MatrixXd(values)).col(0);
  }

private:
  // A component of the matrix graph without a constraint makes L_FF singular; the Cholesky
  // factorization need not notice (round-off leaves a tiny positive pivot), so check it directly.
  static void check_every_component_is_constrained(const Sparse_matrix& L, const std::vector<bool>& constrained)
  {
    const std::size_t n = constrained.size();
    std::vector<bool> reached(n, false);
    std::vector<Eigen::Index> stack;
    for(std::size_t i = 0; i < n; ++i)
      if(constrained[i] && !reached[i]) { reached[i] = true; stack.push_back(Eigen::Index(i)); }
    while(!stack.empty())
    {
      const Eigen::Index c = stack.back();
      stack.pop_back();
      for(Sparse_matrix::InnerIterator it(L, c); it; ++it)
        if(it.value() != 0 && !reached[std::size_t(it.row())]) { reached[std::size_t(it.row())] = true; stack.push_back(it.row()); }
    }
    for(std::size_t i = 0; i < n; ++i)
      if(!reached[i])
        throw std::invalid_argument("Dirichlet problem: vertex " + std::to_string(i) + " lies in a connected component "
                                    "without any constrained vertex (the solution there is not unique)");
  }

  Eigen::Index m_n;
  Eigen::Index m_number_of_free = 0, m_number_of_constrained = 0;
  std::vector<Eigen::Index> m_free_index, m_constrained_index;
  Sparse_matrix m_Lfc;
  Symmetric_sparse_solver m_solver;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_COTANGENT_LAPLACIAN_H
