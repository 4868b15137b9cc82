// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Small wrappers around the sparse direct solvers the package uses, so that algorithm code does not
// depend on which back-end (CHOLMOD / UMFPACK or Eigen's own) is available.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SPARSE_LINEAR_SOLVERS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SPARSE_LINEAR_SOLVERS_H

#include <CGAL/Surface_mesh_cut_graph/internal/Cholmod_settings.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Multifrontal_lu.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Serial_openmp_scope.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#else
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#endif

#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

typedef Eigen::SparseMatrix<double> Sparse_matrix;

/// Thrown when a factorization or a solve fails (singular or indefinite matrix, out of memory).
class Linear_solver_error : public std::runtime_error
{
public:
  explicit Linear_solver_error(const std::string& what) : std::runtime_error(what) {}
};

inline const char* eigen_info_message(Eigen::ComputationInfo info)
{
  switch(info) {
    case Eigen::Success: return "success";
    case Eigen::NumericalIssue: return "numerical issue (matrix singular or not positive definite)";
    case Eigen::NoConvergence: return "no convergence";
    case Eigen::InvalidInput: return "invalid input";
  }
  return "unknown error";
}

/// Base of both solvers: factor once, then solve as many right-hand sides as needed.
/// `Solver` is an Eigen sparse direct solver type. Not copyable (CHOLMOD's are not).
template <class Solver>
class Sparse_direct_solver
{
public:
  explicit Sparse_direct_solver(const char* name) : m_name(name), m_solver(new Solver())
  {
    silence(*m_solver);
  }

  /// Analyses and factors `A` (square, compressed or not). Cost: one sparse factorization.
  /// Throws `Linear_solver_error` if the factorization fails (for the symmetric solver: `A` not
  /// positive definite within round-off). Returns true on success.
  bool compute(const Sparse_matrix& A)
  {
    if(A.rows() != A.cols())
      throw std::invalid_argument(std::string(m_name) + ": the matrix is not square (" +
                                  std::to_string(A.rows()) + " x " + std::to_string(A.cols()) + ")");
    m_size = A.rows();
    m_factored = false;
    choose_factor_kind(*m_solver, A.rows());
    Serial_openmp_scope serial;
    m_solver->compute(A);
    if(m_solver->info() != Eigen::Success)
      throw Linear_solver_error(std::string(m_name) + ": factorization of a " + std::to_string(A.rows()) +
                                " x " + std::to_string(A.cols()) + " matrix failed: " +
                                eigen_info_message(m_solver->info()));
    m_factored = true;
    return true;
  }

  bool is_factored() const { return m_factored; }
  Eigen::Index size() const { return m_size; }

  /// Solves A x = b with the factorization of the last `compute()`; `b` may hold several columns.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return solve_impl<Eigen::VectorXd>(b); }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const { return solve_impl<Eigen::MatrixXd>(B); }

  /// The underlying Eigen solver (for callers that need more, e.g. an in-place solve).
  Solver& eigen_solver() { return *m_solver; }

private:
  // CHOLMOD prints warnings (e.g. "not positive definite") by default; the library must not print,
  // the failure is reported through info() and the exception instead.
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
  template <class M, int UpLo>
  static void silence(Eigen::CholmodSupernodalLLT<M, UpLo>& solver) { solver.cholmod().print = 0; }
  template <class M>
  static void silence(Eigen::UmfPackLU<M>& solver) { solver.umfpackControl()(UMFPACK_PRL) = 0; }
#endif
  template <class Other>
  static void silence(Other&) {}

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
  template <class M, int UpLo>
  static void choose_factor_kind(Eigen::CholmodSupernodalLLT<M, UpLo>& solver, Eigen::Index rows)
  {
    configure_cholmod(solver.cholmod(), rows);
  }
#endif
  template <class Other>
  static void choose_factor_kind(Other&, Eigen::Index) {}

protected:
  // For a derived class that factored `A` by other means: solves are then its own.
  void set_factored_elsewhere(Eigen::Index size)
  {
    m_size = size;
    m_factored = true;
  }

  void check_solve(Eigen::Index rows) const
  {
    if(!m_factored)
      throw Linear_solver_error(std::string(m_name) + ": solve() called before a successful compute()");
    if(rows != m_size)
      throw std::invalid_argument(std::string(m_name) + ": right-hand side has " + std::to_string(rows) +
                                  " rows, the matrix has " + std::to_string(m_size));
  }

  template <class Dense>
  Dense solve_impl(const Dense& b) const
  {
    check_solve(b.rows());
    Serial_openmp_scope serial;
    Dense x = m_solver->solve(b);
    if(m_solver->info() != Eigen::Success)
      throw Linear_solver_error(std::string(m_name) + ": solve failed: " + eigen_info_message(m_solver->info()));
    return x;
  }

private:
  const char* m_name;
  std::unique_ptr<Solver> m_solver; // CHOLMOD solvers are neither copyable nor movable
  Eigen::Index m_size = 0;
  bool m_factored = false;
};

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
typedef Eigen::CholmodSupernodalLLT<Sparse_matrix> Symmetric_eigen_solver;
typedef Eigen::UmfPackLU<Sparse_matrix> General_eigen_solver;
#else
// LDLT also accepts semi-definite matrices that are regular after the constraints are applied.
typedef Eigen::SimplicialLDLT<Sparse_matrix> Symmetric_eigen_solver;
typedef Eigen::SparseLU<Sparse_matrix, Eigen::COLAMDOrdering<int> > General_eigen_solver;
#endif

/// Sparse Cholesky of a symmetric positive definite matrix (CHOLMOD supernodal LL^T when available,
/// Eigen's SimplicialLDLT otherwise). Only the lower triangle of the matrix is read, but passing the
/// full symmetric matrix is fine.
class Symmetric_sparse_solver : public Sparse_direct_solver<Symmetric_eigen_solver>
{
public:
  Symmetric_sparse_solver() : Sparse_direct_solver<Symmetric_eigen_solver>("symmetric sparse solver") {}
};

/// Whether |a_ii| >= sum over j != i of |a_ij| in every row (`by_rows`) or every column, up to a
/// relative 1e-12. Cost: O(nnz).
inline bool is_diagonally_dominant(const Sparse_matrix& A, bool by_rows)
{
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(A.rows()), off = Eigen::VectorXd::Zero(A.rows());
  for(Eigen::Index c = 0; c < A.outerSize(); ++c)
    for(Sparse_matrix::InnerIterator it(A, c); it; ++it)
    {
      const Eigen::Index line = by_rows ? it.row() : c;
      if(it.row() == c) diagonal[line] += std::abs(it.value());
      else off[line] += std::abs(it.value());
    }
  for(Eigen::Index i = 0; i < A.rows(); ++i)
    if(!(diagonal[i] >= (1. - 1e-12) * off[i]) || diagonal[i] == 0.) return false;
  return true;
}

/// Sparse LU of a general square matrix. With SuiteSparse: `Multifrontal_lu` (diagonal pivots on
/// CHOLMOD's ordering of the pattern of A + A^T) when `A` is diagonally dominant by rows or by
/// columns, as the package's mean-value, Floater and uniform systems are (there the diagonal pivots
/// are stable); UMFPACK, which pivots, for other matrices (authalic weights, a cotangent matrix
/// that is not positive definite) and where a diagonal pivot is not clearly nonzero.
/// `Multifrontal_lu` is the faster of the two where it applies. Without SuiteSparse: Eigen's SparseLU. Each solve is checked by the normwise backward error of each column,
/// w = |b - A x|_inf / (|A|_inf |x|_inf + |b|_inf), and refined by one more solve where w > 1e-14
/// (a backward-stable LU gives about 1e-16). UMFPACK's own refinement is off: it runs on every
/// solve, up to two steps with error estimates, and costs several solves. The matrix given to `compute()` must outlive
/// the solves (UMFPACK needs that anyway: Eigen's wrapper keeps a reference to it).
class General_sparse_solver : public Sparse_direct_solver<General_eigen_solver>
{
  typedef Sparse_direct_solver<General_eigen_solver> Base;

public:
  General_sparse_solver() : Base("general sparse solver")
  {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    eigen_solver().umfpackControl()(UMFPACK_IRSTEP) = 0;
#endif
  }

  /// See `Sparse_direct_solver::compute`; also keeps `A` (by reference) and its infinity norm.
  bool compute(const Sparse_matrix& A)
  {
    m_matrix = &A;
    Eigen::VectorXd row_sums = Eigen::VectorXd::Zero(A.rows());
    for(Eigen::Index c = 0; c < A.outerSize(); ++c)
      for(Sparse_matrix::InnerIterator it(A, c); it; ++it) row_sums[it.row()] += std::abs(it.value());
    m_norm = row_sums.size() > 0 ? row_sums.maxCoeff() : 0.;
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    m_multifrontal.reset();
    if(A.rows() == A.cols() && A.rows() > 0 && (is_diagonally_dominant(A, true) || is_diagonally_dominant(A, false)))
    {
      std::unique_ptr<Multifrontal_lu> lu(new Multifrontal_lu());
      if(lu->analyze_pattern(A) && lu->factorize(A))
      {
        m_multifrontal = std::move(lu);
        set_factored_elsewhere(A.rows());
        return true;
      }
    }
#endif
    return Base::compute(A);
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return refined_solve<Eigen::VectorXd>(b); }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const { return refined_solve<Eigen::MatrixXd>(B); }

  /// Whether the last successful `compute` went through `Multifrontal_lu` (else UMFPACK, or Eigen's
  /// SparseLU without SuiteSparse).
  bool uses_multifrontal_lu() const
  {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    return m_multifrontal != nullptr;
#else
    return false;
#endif
  }

private:
  template <class Dense>
  Dense solve_once(const Dense& B) const
  {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    if(m_multifrontal)
    {
      check_solve(B.rows());
      return m_multifrontal->solve(B);
    }
#endif
    return solve_impl<Dense>(B);
  }

  template <class Dense>
  Dense refined_solve(const Dense& B) const
  {
    Dense x = solve_once<Dense>(B);
    const Dense residual = B - (*m_matrix) * x;
    for(Eigen::Index c = 0; c < x.cols(); ++c)
    {
      const double scale = m_norm * x.col(c).template lpNorm<Eigen::Infinity>() + B.col(c).template lpNorm<Eigen::Infinity>();
      if(residual.col(c).template lpNorm<Eigen::Infinity>() > 1e-14 * scale)
      {
        x += solve_once<Dense>(residual);
        break;
      }
    }
    return x;
  }

  const Sparse_matrix* m_matrix = nullptr;
  double m_norm = 0;
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
  std::unique_ptr<Multifrontal_lu> m_multifrontal; // null when UMFPACK factored the matrix
#endif
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_SPARSE_LINEAR_SOLVERS_H
