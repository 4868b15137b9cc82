// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The heat method for geodesic distances (Crane, Weischedel and Wardetzky, "Geodesics in heat: a new
// approach to computing distance based on heat flow", ACM TOG 32(5), 2013), on the mesh as is, built
// on the package's cotangent Laplacian and lumped mass matrix, the three steps of the paper's
// Algorithm 1 discretised as in its section 3.2:
//   I.   (M + t L) u = delta_sources                      (one backward Euler step of the heat flow)
//   II.  X = -grad u / |grad u|, face by face
//   III. (L + eps M) phi = b, b_i = sum_f A_f X_f . grad psi_i   (the Poisson problem
//        Delta phi = div X in weak form, i.e. least squares for grad phi = X; eps M: see below)
// The two matrices have the pattern of L, so CHOLMOD analyses it once and factors it twice; both
// factors are kept, and each later set of sources costs two back-solves and O(n) flat-array work
// (`factorize` + `distances`), or, for one field, the second factorization overwrites the first
// (`single_field`: one factor's memory).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_HEAT_METHOD_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_HEAT_METHOD_H

#include <CGAL/Surface_mesh_cut_graph/internal/Cotangent_laplacian.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_graph.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Sparse_linear_solvers.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_TBB
#include <tbb/parallel_invoke.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Runs `first` and `second`, at once on two threads if `in_parallel` (and TBB), else one after the
/// other; an exception of either is rethrown. The two must not write the same data.
template <class First, class Second>
void run_together(bool in_parallel, const First& first, const Second& second)
{
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_TBB
  if(in_parallel)
  {
    tbb::parallel_invoke(first, second);
    return;
  }
#endif
  (void)in_parallel;
  first();
  second();
}

/// Sparse Cholesky factorizations of several matrices with one sparsity pattern: the symbolic
/// analysis (fill-reducing ordering, supernodes) is done once by `analyze_pattern` and copied into
/// the others by `share_analysis`; each then keeps its own numerical factor.
/// With CHOLMOD: the analysis is copied with cholmod_copy_factor; the package's settings
/// (`configure_cholmod`: the AMD ordering; simplicial factors below
/// `cholmod_supernodal_threshold` rows, supernodal ones above).
/// Without CHOLMOD: Eigen's SimplicialLDLT, which cannot copy an analysis, so each `factorize`
/// analyses again.
class Shared_pattern_cholesky
{
public:
  Shared_pattern_cholesky() : m_solver(new Solver()) {}

  /// Symbolic analysis of the pattern of `A` (square, symmetric; only the lower triangle is read).
  void analyze_pattern(const Sparse_matrix& A)
  {
    m_size = A.rows();
    m_factored = false;
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    configure_cholmod(m_solver->cholmod(), A.rows());
    Serial_openmp_scope serial;
    m_solver->analyzePattern(A);
    if(!m_solver->has_analysis() || m_solver->info() != Eigen::Success)
      throw Linear_solver_error("heat method: the symbolic analysis of the Laplacian pattern failed: " +
                                std::string(eigen_info_message(m_solver->info())));
#endif
    m_analysed = true;
  }

  /// Takes a copy of the analysis of `other` (which `analyze_pattern` must have been called on).
  void share_analysis(const Shared_pattern_cholesky& other)
  {
    if(!other.m_analysed) throw Linear_solver_error("heat method: share_analysis() before analyze_pattern()");
    m_size = other.m_size;
    m_factored = false;
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    m_solver->cholmod().supernodal = other.m_solver->cholmod().supernodal;
    m_solver->copy_analysis(*other.m_solver);
#endif
    m_analysed = true;
  }

  /// Numerical factorization of `A`, of the analysed pattern. Throws Linear_solver_error if `A` is
  /// not positive definite within round-off.
  void factorize(const Sparse_matrix& A)
  {
    if(!m_analysed || A.rows() != m_size || A.cols() != m_size)
      throw Linear_solver_error("heat method: factorize() without a matching analysis");
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    Serial_openmp_scope serial;
    m_solver->factorize(A);
#else
    m_solver->compute(A);
#endif
    if(m_solver->info() != Eigen::Success)
      throw Linear_solver_error("heat method: factorization of a " + std::to_string(A.rows()) + " x " +
                                std::to_string(A.cols()) + " matrix failed: " + eigen_info_message(m_solver->info()));
    m_factored = true;
  }

  /// Whether `factorize` may run on two objects of this class at once: true for simplicial factors
  /// (CHOLMOD's own loops, one cholmod_common per object), false for supernodal ones, whose dense
  /// kernels call the system BLAS, and Debian's serial OpenBLAS is not built to be called from two
  /// threads at once (no USE_LOCKING).
  bool may_factorize_concurrently() const
  {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    return m_analysed && m_solver->cholmod().supernodal == CHOLMOD_SIMPLICIAL;
#else
    return m_analysed;
#endif
  }

  /// Whether the numerical factor is supernodal: its solves then call the BLAS, like its
  /// factorization (see `may_factorize_concurrently`).
  bool is_supernodal() const
  {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    return m_factored && m_solver->is_supernodal();
#else
    return false;
#endif
  }

  /// Solves for every column of `B` through the supernodal factor with the package's own loops
  /// over its supernodes and Eigen's dense kernels instead of the BLAS, so that it may run beside a
  /// supernodal factorization on another thread (see `may_factorize_concurrently`). Gives CHOLMOD's
  /// solution up to round-off (another order of operations); like any triangular solve of an
  /// M-matrix's factor with a non-negative right-hand side it adds non-negative terms only, so it
  /// keeps the relative accuracy of tiny entries (the far field of the heat method's step I). Cost:
  /// one pass over the factor backward, and forward over the supernodes that the right-hand
  /// side's nonzeros reach (their paths to the root: all of them for a dense column); no copy of
  /// the factor, which a simplicial solve beside the factorization would need. Only for a supernodal factor
  /// (`is_supernodal`).
  Eigen::MatrixXd solve_without_blas(const Eigen::MatrixXd& B) const
  {
    if(!is_supernodal()) throw Linear_solver_error("heat method: solve_without_blas() of a factor that is not supernodal");
    if(B.rows() != m_size) throw Linear_solver_error("heat method: solve_without_blas() with a right-hand side of the wrong size");
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
    return m_solver->solve_supernodal_without_blas(B);
#else
    return B; // unreachable: is_supernodal() is false without CHOLMOD
#endif
  }

  /// Solves for every column of `B` at once (with CHOLMOD one traversal of the factor for all of
  /// them, dense kernels on blocks of columns).
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const
  {
    if(!m_factored) throw Linear_solver_error("heat method: solve() before factorize()");
    Serial_openmp_scope serial;
    Eigen::MatrixXd x = m_solver->solve(B);
    if(m_solver->info() != Eigen::Success)
      throw Linear_solver_error(std::string("heat method: solve failed: ") + eigen_info_message(m_solver->info()));
    return x;
  }

private:
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
  // Eigen's wrapper keeps the CHOLMOD factor protected and analyses in analyzePattern() only; the
  // derived class copies a finished analysis into its own (still unfactored) factor.
  class Solver : public Eigen::CholmodSupernodalLLT<Sparse_matrix>
  {
  public:
    Solver() { this->cholmod().print = 0; } // the library does not print; failures are thrown

    bool has_analysis() const { return this->m_cholmodFactor != nullptr; } // cholmod_analyze may fail (memory)
    bool is_supernodal() const { return this->m_cholmodFactor != nullptr && this->m_cholmodFactor->is_super; }

    // L L' = P A P' with L in CHOLMOD's supernodal storage: supernode j holds columns
    // super[j] .. super[j + 1] - 1 as a dense column-major block of the rows s[pi[j] .. pi[j + 1]),
    // the diagonal block first, at x[px[j]]; (P b)_k = b_Perm[k]. Forward L y = P b and backward
    // L' z = y, supernode by supernode: a dense triangular solve of the diagonal block, and a
    // matrix product with the rows below it (scattered into y forward, gathered from z backward).
    Eigen::MatrixXd solve_supernodal_without_blas(const Eigen::MatrixXd& B) const
    {
      const cholmod_factor& L = *this->m_cholmodFactor;
      if(!L.is_super || !L.is_ll || L.xtype != CHOLMOD_REAL || L.dtype != CHOLMOD_DOUBLE || L.itype != CHOLMOD_INT)
        throw Linear_solver_error("heat method: the factor is not a real supernodal LL' factor with int indices");
      typedef Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<> > Block;
      const int* permutation = static_cast<const int*>(L.Perm);
      const int* super = static_cast<const int*>(L.super);
      const int* row_start = static_cast<const int*>(L.pi);
      const int* value_start = static_cast<const int*>(L.px);
      const int* rows = static_cast<const int*>(L.s);
      const double* values = static_cast<const double*>(L.x);
      const Eigen::Index n = Eigen::Index(L.n), supernodes = Eigen::Index(L.nsuper);
      Eigen::MatrixXd y(n, B.cols());
      for(Eigen::Index k = 0; k < n; ++k) y.row(k) = B.row(permutation[k]);
      Eigen::Index most_rows_below = 0;
      for(Eigen::Index j = 0; j < supernodes; ++j)
        most_rows_below = (std::max)(most_rows_below, Eigen::Index(row_start[j + 1] - row_start[j] - (super[j + 1] - super[j])));
      std::vector<double> buffer(std::size_t(most_rows_below * B.cols()));
      auto for_each_supernode = [&](Eigen::Index j, const auto& body) {
        const Eigen::Index first = super[j], columns = super[j + 1] - first;
        const Eigen::Index height = row_start[j + 1] - row_start[j];
        const Block block(values + value_start[j], height, columns, Eigen::OuterStride<>(height));
        body(first, columns, block.topRows(columns), block.bottomRows(height - columns), rows + row_start[j] + columns);
      };
      for(Eigen::Index j = 0; j < supernodes; ++j)
        for_each_supernode(j, [&](Eigen::Index first, Eigen::Index columns, const auto& diagonal, const auto& lower,
                                  const int* lower_rows) {
          auto part = y.middleRows(first, columns);
          // a zero block stays zero and adds nothing below: a right-hand side with few nonzeros (the
          // sources of step I) only visits the supernodes on their paths to the root
          if((part.array() == 0.).all()) return;
          diagonal.template triangularView<Eigen::Lower>().solveInPlace(part);
          if(lower.rows() == 0) return;
          Eigen::Map<Eigen::MatrixXd> below(buffer.data(), lower.rows(), y.cols());
          below.noalias() = lower * part;
          for(Eigen::Index r = 0; r < lower.rows(); ++r) y.row(lower_rows[r]) -= below.row(r);
        });
      for(Eigen::Index j = supernodes - 1; j >= 0; --j)
        for_each_supernode(j, [&](Eigen::Index first, Eigen::Index columns, const auto& diagonal, const auto& lower,
                                  const int* lower_rows) {
          auto part = y.middleRows(first, columns);
          if(lower.rows() > 0)
          {
            Eigen::Map<Eigen::MatrixXd> below(buffer.data(), lower.rows(), y.cols());
            for(Eigen::Index r = 0; r < lower.rows(); ++r) below.row(r) = y.row(lower_rows[r]);
            part.noalias() -= lower.transpose() * below;
          }
          diagonal.template triangularView<Eigen::Lower>().transpose().solveInPlace(part);
        });
      Eigen::MatrixXd x(n, B.cols());
      for(Eigen::Index k = 0; k < n; ++k) x.row(permutation[k]) = y.row(k);
      return x;
    }

    void copy_analysis(const Solver& other)
    {
      if(this->m_cholmodFactor != nullptr)
      {
        cholmod_free_factor(&this->m_cholmodFactor, &this->cholmod());
        this->m_cholmodFactor = nullptr;
      }
      this->m_cholmodFactor = cholmod_copy_factor(other.m_cholmodFactor, &this->cholmod());
      if(this->m_cholmodFactor == nullptr)
        throw Linear_solver_error("heat method: cannot copy the symbolic factorization (out of memory?)");
      this->m_isInitialized = true;
      this->m_info = Eigen::Success;
      this->m_analysisIsOk = true;
      this->m_factorizationIsOk = false;
    }
  };
#else
  typedef Eigen::SimplicialLDLT<Sparse_matrix> Solver;
#endif

  std::unique_ptr<Solver> m_solver; // neither copyable nor movable
  Eigen::Index m_size = 0;
  bool m_analysed = false, m_factored = false;
};

/// The package's heat method on the mesh as is (see the file comment). Holds flat arrays only; the
/// mesh is read in the constructor and not needed afterwards.
///
/// Time step (underflow guard): t = max(h^2, (D / K)^2), h the mean edge length (the paper's
/// recommended t = m h^2 with m = 1), D the edge-graph eccentricity of each connected component's
/// first vertex (one Dijkstra sweep; the largest over the components) and K = `diameter_steps`.
/// The solution of step I decays like exp(-d / sqrt(t)) at distance d from the sources, so with
/// t = h^2 it falls below the double range (exp(-708)) about 700 edge rings away, and the gradient
/// there is 0 / 0. Every
/// distance is at most the diameter, and the diameter at most 2 D (D is an eccentricity), so with
/// K = 300 the heat stays above exp(-600) ~ 1e-261, clear of the smallest normal double (2.2e-308)
/// with room for the kernel's polynomial prefactor; a larger K would sharpen the field but leave no
/// margin for that factor of 2. Below K = D / h (meshes up to about 300 edge rings across, e.g.
/// 100k-vertex plates) t = h^2 as in the paper.
///
/// Boundary conditions: Neumann in step I (what M + t L is, as in CGAL) rather than the paper's
/// suggested average of the Neumann and Dirichlet solutions, which would need a third matrix (the
/// interior block, another pattern) and its factorization, about 1.5x the cost; the Neumann heat's
/// isolines meet a boundary at right angles, which distorts distances next to it a little. Step III
/// has natural Neumann conditions (least squares).
///
/// Kernel of L: step III solves (L + eps M) phi = b with eps = 1e-5 / D^2, far below the first
/// nonzero eigenvalue (about 10 / D^2), so the bias is about 1e-6 relative; it keeps the matrix
/// definite on every connected component, whose constant offsets are removed by shifting each
/// component so that its smallest value at a source is 0.
///
/// Several components: distances are meaningful in the components that hold a source; any other
/// component is shifted to have minimum 0 and its values mean nothing. Degenerate faces (see
/// `is_degenerate_triangle`) take no part; a vertex all of whose faces are degenerate (or with no
/// face) gets a placeholder mass and a meaningless distance.
class Heat_method
{
public:
  /// See the class comment for K.
  static constexpr double diameter_steps = 300.;

  /// Assembles L (counting its negative weights), the masses, the per-face gradient operator and the
  /// time step, and analyses L's pattern for both factorizations; `factorize()` does the rest.
  /// Cost: one symbolic analysis + O(n log n) (one Dijkstra sweep) with a small constant. With
  /// `in_parallel` (and TBB) the work runs as two halves on two threads: the pattern's analysis and
  /// the face operators beside L and the sweep; `factorize()` may factor on two threads. Precondition: a
  /// triangle mesh (checked: throws std::invalid_argument), `vim` a bijection onto 0..n-1.
  template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
  Heat_method(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim,
              bool in_parallel = true)
    : m_in_parallel(in_parallel)
  {
    const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
    m_positions.resize(3 * n);
    for(auto v : vertices(tm))
    {
      const Vector3d p = to_vector3d(get(vpm, v));
      std::copy(p.begin(), p.end(), m_positions.begin() + 3 * std::ptrdiff_t(get(vim, v)));
    }
    // Two steps of two independent halves each (each half reads the mesh and writes its own
    // members): L's pattern (the connectivity alone) | the masses and face operators; then the
    // pattern's analysis (no BLAS) | L's values and the time step from L's edge graph. The
    // pattern and the analysis are what a single Cholesky factorization needs too, so the other
    // halves should end before them.
    Sparse_matrix pattern;
    run_together(in_parallel, [&] { pattern = vertex_laplacian_pattern(tm, vim); },
                 [&] { prepare_face_operators(tm, vpm, vim); });
    m_L = pattern;
    run_together(in_parallel, [&] { m_heat_solver.analyze_pattern(pattern); },
                 [&] {
                   fill_cotangent_stiffness_values(tm, vpm, vim, m_L, &m_statistics);
                   choose_time_step();
                 });
    m_poisson_solver.share_analysis(m_heat_solver);
  }

  /// What the Laplacian assembly met (negative weights, degenerate faces).
  const Cotangent_laplacian_statistics& laplacian_statistics() const { return m_statistics; }
  std::size_t number_of_edges() const { return m_number_of_edges; }
  double time_step() const { return m_time_step; }
  double mean_edge_length() const { return m_mean_edge_length; }
  /// Edge-graph eccentricity of each component's first vertex, the largest over the components (see
  /// the class comment).
  double diameter_estimate() const { return m_diameter; }
  std::size_t number_of_vertices() const { return std::size_t(m_mass.size()); }

  /// Factors M + t L and L + eps M from the constructor's analysis. Cost: two numerical
  /// factorizations. With `in_parallel` (by default the constructor's choice; needs TBB):
  /// - simplicial factors (below `cholmod_supernodal_threshold` rows) are made at once on two
  ///   threads, so the wall time is about one factorization;
  /// - supernodal ones cannot run at once (their BLAS is not thread-safe, see
  ///   `Shared_pattern_cholesky::may_factorize_concurrently`), so only M + t L is factored here and
  ///   L + eps M waits for the first call of `distances`: a call for one set of sources factors it
  ///   beside steps I and II, whose solve then reads M + t L's factor without the BLAS (see
  ///   `Shared_pattern_cholesky::solve_without_blas`; on one thread the first single field is
  ///   solved that way too, for the same bits). That hides the heat solve and the gradient pass
  ///   behind the second factorization. Later single
  ///   fields solve step I the same way; blocks of fields, and every step III, through CHOLMOD.
  /// Throws Linear_solver_error if a factorization fails (here or in that first call).
  void factorize() { factorize(m_in_parallel); }
  void factorize(bool in_parallel)
  {
    if(m_L.size() == 0) throw Linear_solver_error("heat method: factorize() after single_field()");
    const Sparse_matrix heat = heat_matrix();
    m_poisson_pending = m_first_field_pending = true;
    if(in_parallel && m_heat_solver.may_factorize_concurrently())
      run_together(true, [&] { m_heat_solver.factorize(heat); }, [&] { factorize_poisson(); });
    else
    {
      m_heat_solver.factorize(heat);
      if(!in_parallel) factorize_poisson(); // else supernodal: the first field factors it (distances())
    }
    m_factored = true;
  }

  bool is_factored() const { return m_factored; }

  /// The distances from the nearest of `sources` (as `distances(sources)`) for a single field, with
  /// one factor's memory instead of two: M + t L is factored and solved for step I, then its factor
  /// is overwritten by that of L + eps M (same analysis, same storage), beside step II on a second
  /// thread with `in_parallel`. Against `factorize()` + `distances()` the heat solve no longer runs
  /// beside the second factorization, but the second factor needs no new pages, whose first touch
  /// costs more than the solve. For a mesh's one-off field (geodesic_distance_function).
  /// Afterwards the object holds neither factor: a call of this, `factorize` or `distances` throws
  /// Linear_solver_error. Precondition: `factorize` not called.
  Eigen::VectorXd single_field(const std::vector<std::size_t>& sources,
                               std::size_t* number_of_negative_heat_values = nullptr)
  {
    if(m_factored || m_L.size() == 0)
      throw Linear_solver_error("heat method: single_field() after factorize() or single_field()");
    const Eigen::MatrixXd delta = source_heat(std::vector<std::vector<std::size_t> >(1, sources));
    m_heat_solver.factorize(heat_matrix());
    const Eigen::VectorXd u = (m_heat_solver.is_supernodal() ? m_heat_solver.solve_without_blas(delta) // step I
                                                              : m_heat_solver.solve(delta)).col(0);
    if(number_of_negative_heat_values != nullptr) *number_of_negative_heat_values = std::size_t((u.array() < 0).count());
    Eigen::VectorXd b(u.size());
    run_together(m_in_parallel,
                 [&] {
                   m_heat_solver.factorize(poisson_matrix()); // the heat factor's storage
                   m_L = Sparse_matrix();
                 },
                 [&] { poisson_right_hand_side(u, b); }); // step II
    Eigen::VectorXd phi = m_heat_solver.solve(b).col(0); // step III
    shift_to_sources(sources, phi);
    return phi;
  }

  /// Geodesic distances (by vertex index) from the nearest of `sources` (indices, not empty, each
  /// < n): 0 at every source, and values below 0 (discretisation error next to a source) set to 0.
  /// `number_of_negative_heat_values`, if given, receives how many vertices the heat of step I is
  /// negative at: 0 whenever M + t L is an M-matrix (non-negative cotangent weights), and in
  /// practice also on smooth meshes with a fair share of negative weights; a positive count means
  /// the discrete maximum principle failed (slivers, obtuse triangles along a boundary) and the
  /// gradient directions there are unreliable. Cost: two back-solves + O(n + number of sources).
  Eigen::VectorXd distances(const std::vector<std::size_t>& sources,
                            std::size_t* number_of_negative_heat_values = nullptr)
  {
    std::vector<std::size_t> negative;
    const Eigen::MatrixXd d = distances(std::vector<std::vector<std::size_t> >(1, sources), negative);
    if(number_of_negative_heat_values != nullptr) *number_of_negative_heat_values = negative.front();
    return d.col(0);
  }

  /// One field per set of sources, as the columns of the result (column k: the distances from the
  /// nearest of `source_sets[k]`, as `distances(source_sets[k])`); `number_of_negative_heat_values[k]`
  /// receives that field's count. Cost: two back-solves with as many right-hand sides as sets (one
  /// traversal of each factor: on the benchmark's 100k plate, 16 fields took 4-5 times the time of
  /// one instead of 16 times) + O(n) per set, and for the first call after a `factorize()` that left
  /// L + eps M to it, that factorization. Memory: three dense n x (number of sets) matrices.
  Eigen::MatrixXd distances(const std::vector<std::vector<std::size_t> >& source_sets,
                            std::vector<std::size_t>& number_of_negative_heat_values)
  {
    if(!m_factored) throw Linear_solver_error("heat method: distances() before factorize()");
    const std::size_t n = number_of_vertices();
    const Eigen::Index columns = Eigen::Index(source_sets.size());
    const Eigen::MatrixXd delta = source_heat(source_sets);
    number_of_negative_heat_values.resize(source_sets.size());
    Eigen::MatrixXd b(Eigen::Index(n), columns);
    auto steps_one_and_two = [&](bool without_blas) {
      const Eigen::MatrixXd u = without_blas ? m_heat_solver.solve_without_blas(delta) : m_heat_solver.solve(delta); // step I
      for(Eigen::Index k = 0; k < columns; ++k)
      {
        number_of_negative_heat_values[std::size_t(k)] = std::size_t((u.col(k).array() < 0).count());
        poisson_right_hand_side(u.col(k), b.col(k)); // step II
      }
    };
    // A single field with supernodal factors: step I by the package's solve without the BLAS (for
    // the first field after factorize(), beside the Poisson factorization if it is pending; the
    // same bits on one thread); a block of fields through CHOLMOD's (BLAS-3 on the whole block).
    if(m_first_field_pending && columns == 1 && m_heat_solver.is_supernodal())
    {
      auto without_blas = [&] { steps_one_and_two(true); };
      if(m_poisson_pending) run_together(true, [&] { factorize_poisson(); }, without_blas);
      else without_blas();
    }
    else
    {
      if(m_poisson_pending) factorize_poisson();
      steps_one_and_two(columns == 1 && m_heat_solver.is_supernodal());
    }
    m_first_field_pending = false;
    Eigen::MatrixXd phi = m_poisson_solver.solve(b); // step III
    for(Eigen::Index k = 0; k < columns; ++k) shift_to_sources(source_sets[std::size_t(k)], phi.col(k));
    return phi;
  }

private:
  // The right-hand sides of step I, one column per set of sources (validated).
  Eigen::MatrixXd source_heat(const std::vector<std::vector<std::size_t> >& source_sets) const
  {
    const std::size_t n = number_of_vertices();
    Eigen::MatrixXd delta = Eigen::MatrixXd::Zero(Eigen::Index(n), Eigen::Index(source_sets.size()));
    for(std::size_t k = 0; k < source_sets.size(); ++k)
    {
      if(source_sets[k].empty()) throw std::invalid_argument("geodesic distance: no source vertex given");
      for(std::size_t s : source_sets[k])
      {
        if(s >= n) throw std::invalid_argument("geodesic distance: source index " + std::to_string(s) + " out of range");
        delta(Eigen::Index(s), Eigen::Index(k)) = m_source_heat;
      }
    }
    return delta;
  }

  // M + t L from L's values: the same pattern, whose diagonal is stored in every column
  Sparse_matrix heat_matrix() const
  {
    Sparse_matrix heat = m_L;
    for(Eigen::Index c = 0; c < m_L.outerSize(); ++c)
    {
      Sparse_matrix::InnerIterator h(heat, c);
      for(Sparse_matrix::InnerIterator it(m_L, c); it; ++it, ++h)
        h.valueRef() = m_time_step * it.value() + (it.row() == c ? m_mass[c] : 0.);
    }
    return heat;
  }

  // L + eps M from L's values
  Sparse_matrix poisson_matrix() const
  {
    Sparse_matrix poisson = m_L;
    for(Eigen::Index c = 0; c < m_L.outerSize(); ++c)
      for(Sparse_matrix::InnerIterator it(poisson, c); it; ++it)
        if(it.row() == c) it.valueRef() += m_poisson_shift * m_mass[c];
    return poisson;
  }

  // L + eps M factored; then L is no longer needed.
  void factorize_poisson()
  {
    m_poisson_solver.factorize(poisson_matrix());
    m_poisson_pending = false;
    m_L = Sparse_matrix(); // its values live on in the two factors
  }

  // Step II and the right-hand side of step III, face by face: X = -grad u / |grad u| and
  // b_i = sum_f X_f . r_i (b is overwritten).
  template <class Heat, class RightHandSide>
  void poisson_right_hand_side(const Heat& u, RightHandSide&& b) const
  {
    b.setZero();
    const std::size_t number_of_faces = m_face_vertices.size() / 3;
    for(std::size_t f = 0; f < number_of_faces; ++f)
    {
      const int* id = &m_face_vertices[3 * f];
      const double* r = &m_face_operator[9 * f];
      const double u0 = u[id[0]], u1 = u[id[1]], u2 = u[id[2]];
      double g[3];
      for(int c = 0; c < 3; ++c) g[c] = u0 * r[c] + u1 * r[3 + c] + u2 * r[6 + c]; // A grad u
      // normalise without squaring tiny components into 0: divide by the largest one first
      const double largest = (std::max)({std::abs(g[0]), std::abs(g[1]), std::abs(g[2])});
      if(!(largest > 0) || !std::isfinite(largest)) continue; // flat or non-finite heat: X = 0
      for(double& c : g) c /= largest;
      const double inverse_norm = -1. / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      for(double& c : g) c *= inverse_norm; // X = -grad u / |grad u|
      for(int k = 0; k < 3; ++k) b[id[k]] += g[0] * r[3 * k] + g[1] * r[3 * k + 1] + g[2] * r[3 * k + 2];
    }
  }

  // Each component's constant is free: shifts it so that its smallest source value is 0 (or, with
  // no source in it, its smallest value); clamps below 0 and sets the sources to 0.
  template <class Distances>
  void shift_to_sources(const std::vector<std::size_t>& sources, Distances&& phi) const
  {
    const std::size_t n = number_of_vertices();
    const double infinity = std::numeric_limits<double>::infinity();
    std::vector<double> offset(m_number_of_components, infinity);
    std::vector<bool> has_source(m_number_of_components, false);
    for(std::size_t s : sources)
    {
      const std::size_t c = m_component[s];
      if(!has_source[c]) { has_source[c] = true; offset[c] = infinity; }
      offset[c] = (std::min)(offset[c], phi[Eigen::Index(s)]);
    }
    for(std::size_t i = 0; i < n; ++i)
      if(!has_source[m_component[i]]) offset[m_component[i]] = (std::min)(offset[m_component[i]], phi[Eigen::Index(i)]);
    for(std::size_t i = 0; i < n; ++i) phi[Eigen::Index(i)] = (std::max)(0., phi[Eigen::Index(i)] - offset[m_component[i]]);
    for(std::size_t s : sources) phi[Eigen::Index(s)] = 0; // the other sources of a component are off by O(h)
  }

  // The masses and the per-face operators of step II.
  template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
  void prepare_face_operators(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim)
  {
    const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
    m_mass = lumped_vertex_areas(tm, vpm, vim);
    // Per non-degenerate face: its vertex indices and r_k = A grad psi_k = (n x e_k) / (2 |n|),
    // e_k the edge opposite vertex k (counter-clockwise), n the face normal; then the gradient of a
    // linear u is sum_k u_k r_k / A and the divergence term of step III is X . r_k.
    m_face_vertices.reserve(3 * std::size_t(num_faces(tm)));
    m_face_operator.reserve(9 * std::size_t(num_faces(tm)));
    std::array<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, 3> hs;
    for(auto f : faces(tm))
    {
      const std::array<std::size_t, 3> id = triangle_vertex_indices(tm, f, vim, hs);
      const Vector3d p[3] = {position(id[0]), position(id[1]), position(id[2])};
      if(is_degenerate_triangle(p[0], p[1], p[2])) continue;
      const Vector3d normal = cross3(sub3(p[1], p[0]), sub3(p[2], p[0]));
      const double scale = 0.5 / norm3(normal);
      for(int k = 0; k < 3; ++k)
      {
        m_face_vertices.push_back(int(id[std::size_t(k)]));
        const Vector3d r = cross3(normal, sub3(p[(k + 2) % 3], p[(k + 1) % 3]));
        for(int c = 0; c < 3; ++c) m_face_operator.push_back(scale * r[std::size_t(c)]);
      }
    }
    // a vertex without area has a zero column in L: give it a placeholder mass so that both matrices
    // stay definite (its equation is decoupled from every other)
    const double mean_mass = m_mass.sum() > 0 ? m_mass.sum() / double(n) : 1.;
    for(Eigen::Index i = 0; i < m_mass.size(); ++i) if(!(m_mass[i] > 0)) m_mass[i] = mean_mass;
    m_source_heat = mean_mass; // scale-free heat: u is O(1) near a source whatever the units
  }

  // Mean edge length, diameter estimate (which also labels the components), time step and shift,
  // from L's pattern and the positions.
  void choose_time_step()
  {
    // the length of each entry's edge, in L's storage order (0 on the diagonal), for the sweep
    std::vector<double> lengths(std::size_t(m_L.nonZeros()), 0.);
    double length_sum = 0;
    std::size_t edge_count = 0;
    const int* outer = m_L.outerIndexPtr();
    const int* inner = m_L.innerIndexPtr();
    for(Eigen::Index c = 0; c < m_L.outerSize(); ++c)
      for(int k = outer[c]; k < outer[c + 1]; ++k)
        if(inner[k] != c) lengths[std::size_t(k)] = edge_length(std::size_t(inner[k]), std::size_t(c));
    for(Eigen::Index c = 0; c < m_L.outerSize(); ++c)
      for(int k = outer[c]; k < outer[c + 1] && inner[k] < c; ++k) { length_sum += lengths[std::size_t(k)]; ++edge_count; }
    m_number_of_edges = edge_count;
    m_mean_edge_length = edge_count > 0 ? length_sum / double(edge_count) : 0.;
    m_diameter = estimate_diameter(lengths);
    const double length = m_mean_edge_length > 0 ? m_mean_edge_length : 1.;
    const double diameter = m_diameter > 0 ? m_diameter : length;
    m_time_step = (std::max)(length * length, (diameter / diameter_steps) * (diameter / diameter_steps));
    m_poisson_shift = 1e-5 / (diameter * diameter);
  }

  Vector3d position(std::size_t i) const
  {
    return {m_positions[3 * i], m_positions[3 * i + 1], m_positions[3 * i + 2]};
  }
  double edge_length(std::size_t i, std::size_t j) const { return norm3(sub3(position(i), position(j))); }

  // Dijkstra over the pattern of L (the edge graph, `lengths` by entry) from `starts`, writing into
  // `distance` (by index, infinity where not reached, which must be its value on entry); returns
  // the farthest vertex reached. Labels the component of each vertex reached if `component` >= 0.
  std::size_t dijkstra(const std::vector<std::size_t>& starts, std::vector<double>& distance, long component,
                       const std::vector<double>& lengths)
  {
    std::size_t farthest = starts.front();
    const int* outer = m_L.outerIndexPtr();
    const int* inner = m_L.innerIndexPtr();
    lower_distances(starts, distance,
                    [&](std::size_t v, const auto& relax) {
                      for(int k = outer[v]; k < outer[v + 1]; ++k)
                        if(std::size_t(inner[k]) != v) relax(std::size_t(inner[k]), lengths[std::size_t(k)]);
                    },
                    [&](std::size_t v) {
                      if(component >= 0) m_component[v] = std::size_t(component);
                      if(distance[v] > distance[farthest] || (distance[v] == distance[farthest] && v < farthest)) farthest = v;
                    });
    return farthest;
  }

  // One Dijkstra sweep in each connected component of the edge graph, from its first vertex (which
  // also labels the components); returns the largest eccentricity found. Any vertex's eccentricity
  // bounds the component's diameter within a factor 2, which is all the time step needs (see the
  // class comment); a second sweep from the far end would tighten it at the cost of another run.
  double estimate_diameter(const std::vector<double>& lengths)
  {
    const std::size_t n = std::size_t(m_L.rows());
    const double infinity = std::numeric_limits<double>::infinity();
    m_component.assign(n, 0);
    std::vector<double> distance(n, infinity);
    std::size_t components = 0;
    double result = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(distance[i] == infinity)
      {
        const std::size_t far = dijkstra({i}, distance, long(components++), lengths);
        result = (std::max)(result, distance[far]);
      }
    m_number_of_components = components;
    return result;
  }

  Sparse_matrix m_L; // kept until factorize()
  Cotangent_laplacian_statistics m_statistics;
  Eigen::VectorXd m_mass;
  std::vector<double> m_positions;
  std::vector<int> m_face_vertices;      // 3 per non-degenerate face
  std::vector<double> m_face_operator;   // 9 per non-degenerate face: r_0, r_1, r_2
  std::vector<std::size_t> m_component;  // by vertex index
  std::size_t m_number_of_components = 0;
  std::size_t m_number_of_edges = 0;
  double m_mean_edge_length = 0, m_diameter = 0, m_time_step = 0, m_poisson_shift = 0, m_source_heat = 1;
  Shared_pattern_cholesky m_heat_solver, m_poisson_solver;
  bool m_in_parallel = true;
  bool m_factored = false;
  bool m_poisson_pending = false;     // L + eps M not factored yet: see factorize()
  bool m_first_field_pending = false; // no field since factorize(): see distances()
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_HEAT_METHOD_H
