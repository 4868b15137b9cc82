// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A multifrontal LU factorization without pivoting on CHOLMOD's supernodal analysis, for the
// package's unsymmetric systems: mean-value, Floater and uniform embeddings and unfoldings, whose
// matrices are diagonally dominant M-matrices (positive weights, a diagonal that is their sum, and
// identity rows for fixed vertices).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MULTIFRONTAL_LU_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MULTIFRONTAL_LU_H

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD

#include <CGAL/Surface_mesh_cut_graph/internal/Cholmod_settings.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Serial_openmp_scope.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/Sparse>

// The BLAS that CHOLMOD and UMFPACK link, through its C interface.
#include <cblas.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// LU = P A P^T of a square matrix A with a structurally symmetric pattern (or one made so by
/// explicit zeros: the pattern of A + A^T is used), P the fill-reducing permutation of CHOLMOD's
/// analysis of that pattern. The numerical factorization is multifrontal (Duff and Reid 1983): for
/// each of CHOLMOD's supernodes, in order (children before parents), a dense front gathers the
/// supernode's rows and columns of A and its children's Schur complements, its pivot block is
/// factored by blocked LU, and its own Schur complement goes to the parent. Apart from the
/// column operations inside each panel of 48 pivots, the dense work is BLAS-3 (dgemm, dtrsm).
/// The pivots are the diagonal ones, as chosen by the ordering: that is stable for matrices that
/// are diagonally dominant by rows or columns, whose Schur complements stay so (growth factor at
/// most 2); `factorize` fails on a pivot that is not clearly nonzero and the caller can fall back
/// to a pivoting LU.
/// Cost: CHOLMOD's analysis, then about twice the flops of a Cholesky factorization of the same
/// pattern: less than UMFPACK, whose analysis is dearer and whose fronts search for pivots.
/// Calls the BLAS, so it must not run beside another BLAS user (CHOLMOD's supernodal
/// factorization, UMFPACK) when the BLAS is Debian's serial OpenBLAS (see
/// `Shared_pattern_cholesky::may_factorize_concurrently` in Heat_method.h).
class Multifrontal_lu
{
public:
  /// Symbolic analysis of the pattern of `A` + `A`^T. Returns false if CHOLMOD's analysis fails
  /// (out of memory).
  bool analyze_pattern(const Eigen::SparseMatrix<double>& A)
  {
    m_size = int(A.rows());
    m_analysed = m_factored = false;
    m_failure.clear();
    Eigen::SparseMatrix<double> S = A.cwiseAbs();
    S = Eigen::SparseMatrix<double>(S + Eigen::SparseMatrix<double>(S.transpose()));
    Eigen::SparseMatrix<double> lower = S.triangularView<Eigen::Lower>();
    lower.makeCompressed();

    cholmod_common common;
    cholmod_start(&common);
    common.print = 0;
    configure_cholmod(common, A.rows());
    common.supernodal = CHOLMOD_SUPERNODAL; // the fronts are the supernodes, whatever the size
    cholmod_sparse view = Eigen::viewAsCholmod(lower);
    view.stype = -1;
    cholmod_factor* factor = nullptr;
    {
      Serial_openmp_scope serial;
      factor = cholmod_analyze(&view, &common);
    }
    const bool ok = factor != nullptr && factor->is_super;
    if(ok)
    {
      const int* perm = static_cast<const int*>(factor->Perm);
      m_permutation.assign(perm, perm + m_size);
      const int* super = static_cast<const int*>(factor->super);
      const int* pi = static_cast<const int*>(factor->pi);
      const int* s = static_cast<const int*>(factor->s);
      const int number_of_supernodes = int(factor->nsuper);
      m_first_column.assign(super, super + number_of_supernodes + 1);
      m_row_start.assign(pi, pi + number_of_supernodes + 1);
      m_rows.assign(s, s + pi[number_of_supernodes]);
    }
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
    if(!ok) { m_failure = "the symbolic analysis failed (out of memory?)"; return false; }

    m_inverse_permutation.assign(m_size, 0);
    for(int i = 0; i < m_size; ++i) m_inverse_permutation[m_permutation[i]] = i;
    const int number_of_supernodes = int(m_first_column.size()) - 1;
    std::vector<int> supernode_of_column(m_size);
    for(int k = 0; k < number_of_supernodes; ++k)
      for(int c = m_first_column[k]; c < m_first_column[k + 1]; ++c) supernode_of_column[c] = k;
    m_children_start.assign(number_of_supernodes + 2, 0);
    std::vector<int> parent(number_of_supernodes, -1);
    for(int k = 0; k < number_of_supernodes; ++k)
    {
      const int columns = m_first_column[k + 1] - m_first_column[k];
      if(m_row_start[k] + columns < m_row_start[k + 1])
      {
        parent[k] = supernode_of_column[m_rows[m_row_start[k] + columns]];
        ++m_children_start[parent[k] + 2];
      }
    }
    for(int k = 0; k < number_of_supernodes; ++k) m_children_start[k + 2] += m_children_start[k + 1];
    m_children.resize(m_children_start[number_of_supernodes + 1]);
    for(int k = 0; k < number_of_supernodes; ++k)
      if(parent[k] >= 0) m_children[m_children_start[parent[k] + 1]++] = k;
    m_children_start.pop_back();
    m_analysed = true;
    return true;
  }

  /// Numerical factorization of `A`, whose pattern must be within the analysed one. Returns false
  /// (see `failure`) if a pivot is zero or tiny against the largest entry of its row and column in
  /// the front (relative 1e-13), or not finite.
  bool factorize(const Eigen::SparseMatrix<double>& A)
  {
    m_factored = false;
    m_failure.clear();
    if(!m_analysed || A.rows() != m_size || A.cols() != m_size)
    {
      m_failure = "factorize() without a matching analysis";
      return false;
    }
    const Eigen::SparseMatrix<double> transposed = A.transpose(); // its columns are A's rows

    const int number_of_supernodes = int(m_first_column.size()) - 1;
    m_lower.assign(number_of_supernodes, Eigen::MatrixXd());
    m_upper.assign(number_of_supernodes, Eigen::MatrixXd());
    std::vector<Eigen::MatrixXd> schur_complement(number_of_supernodes);
    std::vector<int> position(m_size, -1);
    Eigen::MatrixXd front;
    for(int k = 0; k < number_of_supernodes; ++k)
    {
      const int c0 = m_first_column[k], c1 = m_first_column[k + 1], columns = c1 - c0;
      const int* rows = m_rows.data() + m_row_start[k];
      const int size = m_row_start[k + 1] - m_row_start[k], below = size - columns;
      for(int a = 0; a < size; ++a) position[rows[a]] = a;
      front.setZero(size, size);
      // A's entries whose smaller index is a column of this supernode
      // (indices in the permuted order: column j of P A P^T is column m_permutation[j] of A)
      for(int j = c0; j < c1; ++j)
      {
        for(Eigen::SparseMatrix<double>::InnerIterator it(A, m_permutation[j]); it; ++it)
        {
          const int i = m_inverse_permutation[it.row()];
          if(i >= c0) front(position[i], j - c0) += it.value();
        }
        for(Eigen::SparseMatrix<double>::InnerIterator it(transposed, m_permutation[j]); it; ++it)
        {
          const int i = m_inverse_permutation[it.row()];
          if(i >= c1) front(j - c0, position[i]) += it.value();
        }
      }
      for(int child = m_children_start[k]; child < m_children_start[k + 1]; ++child)
      {
        const int c = m_children[child];
        const int* child_rows = m_rows.data() + m_row_start[c] + (m_first_column[c + 1] - m_first_column[c]);
        Eigen::MatrixXd& update = schur_complement[c];
        for(Eigen::Index b = 0; b < update.cols(); ++b)
        {
          const int column = position[child_rows[b]];
          for(Eigen::Index a = 0; a < update.rows(); ++a) front(position[child_rows[a]], column) += update(a, b);
        }
        update = Eigen::MatrixXd();
      }
      if(!factor_front(front, columns, below, c0)) return false;
      m_lower[k] = front.leftCols(columns);
      m_upper[k] = front.topRightCorner(columns, below);
      if(below > 0) schur_complement[k] = front.bottomRightCorner(below, below);
    }
    m_factored = true;
    return true;
  }

  bool is_factored() const { return m_factored; }
  /// What went wrong in the last `analyze_pattern` or `factorize` that returned false.
  const std::string& failure() const { return m_failure; }

  /// Solves A X = B for every column of B (per column, two sweeps over the supernodes with dense
  /// matrix-vector kernels).
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const
  {
    Eigen::MatrixXd result(m_size, B.cols());
    const int number_of_supernodes = int(m_first_column.size()) - 1;
    Eigen::VectorXd x(m_size), gathered;
    for(Eigen::Index column = 0; column < B.cols(); ++column)
    {
      for(int i = 0; i < m_size; ++i) x[i] = B(m_permutation[i], column);
      for(int k = 0; k < number_of_supernodes; ++k) // L y = P b
      {
        const int c0 = m_first_column[k], columns = m_first_column[k + 1] - c0;
        const int* rows = m_rows.data() + m_row_start[k] + columns;
        const Eigen::MatrixXd& L = m_lower[k];
        auto block = x.segment(c0, columns);
        L.topRows(columns).triangularView<Eigen::UnitLower>().solveInPlace(block);
        const Eigen::Index below = L.rows() - columns;
        if(below == 0) continue;
        gathered.noalias() = L.bottomRows(below) * block;
        for(Eigen::Index a = 0; a < below; ++a) x[rows[a]] -= gathered[a];
      }
      for(int k = number_of_supernodes - 1; k >= 0; --k) // U z = y
      {
        const int c0 = m_first_column[k], columns = m_first_column[k + 1] - c0;
        const int* rows = m_rows.data() + m_row_start[k] + columns;
        const Eigen::MatrixXd& U = m_upper[k];
        auto block = x.segment(c0, columns);
        if(U.cols() > 0)
        {
          gathered.resize(U.cols());
          for(Eigen::Index a = 0; a < U.cols(); ++a) gathered[a] = x[rows[a]];
          block.noalias() -= U * gathered;
        }
        m_lower[k].topRows(columns).triangularView<Eigen::Upper>().solveInPlace(block);
      }
      for(int i = 0; i < m_size; ++i) result(m_permutation[i], column) = x[i];
    }
    return result;
  }

private:
  // Factors the leading `columns` pivots of the dense front F = [F11 F12; F21 F22] in place:
  // F11 = L11 U11, F21 <- L21 = F21 U11^-1, F12 <- U12 = L11^-1 F12, F22 <- F22 - L21 U12.
  bool factor_front(Eigen::MatrixXd& F, int columns, int below, int first_column)
  {
    const int ld = int(F.rows());
    if(!factor_pivot_block(F, columns, first_column)) return false;
    if(below == 0) return true;
    cblas_dtrsm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, below, columns, 1., F.data(), ld,
                F.data() + columns, ld);
    cblas_dtrsm(CblasColMajor, CblasLeft, CblasLower, CblasNoTrans, CblasUnit, columns, below, 1., F.data(), ld,
                F.data() + std::size_t(columns) * ld, ld);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, below, below, columns, -1., F.data() + columns, ld,
                F.data() + std::size_t(columns) * ld, ld, 1., F.data() + std::size_t(columns) * ld + columns, ld);
    return true;
  }

  // Right-looking blocked LU of the leading n x n block of F without pivoting.
  bool factor_pivot_block(Eigen::MatrixXd& F, int n, int first_column)
  {
    const int ld = int(F.rows()), block = 48;
    for(int j0 = 0; j0 < n; j0 += block)
    {
      const int width = std::min(block, n - j0), end = j0 + width, rest = n - end;
      for(int j = j0; j < end; ++j) // unblocked on the panel F(j0:n, j0:end)
      {
        const double pivot = F(j, j);
        const double scale = std::max(F.col(j).segment(j, n - j).cwiseAbs().maxCoeff(),
                                      F.row(j).segment(j, n - j).cwiseAbs().maxCoeff());
        if(!std::isfinite(pivot) || !(std::abs(pivot) > 1e-13 * scale))
        {
          m_failure = "pivot " + std::to_string(pivot) + " at row " +
                      std::to_string(m_permutation[first_column + j]) + " is not clearly nonzero";
          return false;
        }
        F.col(j).segment(j + 1, n - j - 1) /= pivot;
        for(int c = j + 1; c < end; ++c) // rank-1 update, column by column (Eigen's outer product
          F.col(c).segment(j + 1, n - j - 1) -= F(j, c) * F.col(j).segment(j + 1, n - j - 1); // packs like a GEMM)
      }
      if(rest == 0) break;
      double* diagonal = F.data() + std::size_t(j0) * ld + j0;
      cblas_dtrsm(CblasColMajor, CblasLeft, CblasLower, CblasNoTrans, CblasUnit, width, rest, 1., diagonal, ld,
                  diagonal + std::size_t(width) * ld, ld);
      cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, rest, rest, width, -1., diagonal + width, ld,
                  diagonal + std::size_t(width) * ld, ld, 1., diagonal + std::size_t(width) * ld + width, ld);
    }
    return true;
  }

  int m_size = 0;
  bool m_analysed = false, m_factored = false;
  std::string m_failure;
  std::vector<int> m_permutation, m_inverse_permutation; // position -> original index, and back
  std::vector<int> m_first_column, m_row_start, m_rows;  // CHOLMOD's super, pi, s
  std::vector<int> m_children_start, m_children;         // the supernodal elimination tree
  std::vector<Eigen::MatrixXd> m_lower;                  // per supernode: [L11\U11; L21]
  std::vector<Eigen::MatrixXd> m_upper;                  // per supernode: U12
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_MULTIFRONTAL_LU_H
