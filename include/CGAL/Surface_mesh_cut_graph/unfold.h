// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_UNFOLD_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_UNFOLD_H

/// \file unfold.h
/// The final unfolding of the disk M̄ (end of section 2.2 of the paper): the refined mesh is
/// opened along its cut-graph γ (a seam edge map) with `CGAL::Seam_mesh`, parameterized with
/// CGAL's Surface_mesh_parameterization, and measured (Sander et al. 2001 stretch, flipped
/// triangles, disk check).
///
/// Include the header of the mesh type (`CGAL/Surface_mesh.h`, `CGAL/Polyhedron_3.h` with
/// `CGAL/boost/graph/graph_traits_Polyhedron_3.h`) before this one: `CGAL::Seam_mesh` calls the
/// mesh's graph functions with qualified names, which see only the overloads declared earlier.

#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>

#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Cotangent_laplacian.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Sparse_linear_solvers.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Union_find.h>

#include <Eigen/SparseLU>
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
#include <Eigen/UmfPackSupport>
#endif

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <numeric>
#include <set>
#include <unordered_map>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// The parameterization method of the unfolding (CGAL's Surface_mesh_parameterization).
enum class Parameterization_method
{
  mean_value,          ///< Floater's mean-value coordinates, fixed convex border (the default; one-to-one)
  symmetric_mean_value,///< mean-value weights averaged over each edge's two ends, fixed convex border
                       ///< (one-to-one; a symmetric system, so Cholesky instead of LU)
  tutte_barycentric,   ///< Tutte's barycentric (uniform) mapping, fixed convex border (one-to-one)
  discrete_conformal,  ///< Eck et al.'s discrete conformal map (cotangent weights), fixed border
  discrete_authalic,   ///< Desbrun et al.'s discrete authalic map, fixed border
  lscm,                ///< least-squares conformal maps, free border (two vertices pinned)
  arap                 ///< as-rigid-as-possible (Liu et al. 2008), free border, local/global iterations
                       ///< started from the mean-value map on the circle; the last iterate without folds
};

/// The name of a method as the report and the command line spell it.
inline const char* parameterization_method_name(Parameterization_method method)
{
  switch(method)
  {
  case Parameterization_method::mean_value: return "mean-value";
  case Parameterization_method::symmetric_mean_value: return "symmetric-mean-value";
  case Parameterization_method::tutte_barycentric: return "tutte-barycentric";
  case Parameterization_method::discrete_conformal: return "discrete-conformal";
  case Parameterization_method::discrete_authalic: return "discrete-authalic";
  case Parameterization_method::lscm: return "lscm";
  case Parameterization_method::arap: return "arap";
  }
  return "unknown";
}

/// Parses a name written by `parameterization_method_name()`.
/// \throws std::invalid_argument for an unknown name.
inline Parameterization_method parameterization_method_from_name(const std::string& name)
{
  for(Parameterization_method m : {Parameterization_method::mean_value, Parameterization_method::symmetric_mean_value,
                                   Parameterization_method::tutte_barycentric,
                                   Parameterization_method::discrete_conformal,
                                   Parameterization_method::discrete_authalic, Parameterization_method::lscm,
                                   Parameterization_method::arap})
    if(name == parameterization_method_name(m))
      return m;
  throw std::invalid_argument("unknown parameterization method '" + name +
    "' (expected mean-value, symmetric-mean-value, tutte-barycentric, discrete-conformal, discrete-authalic, lscm or arap)");
}

/// The convex shape the border is fixed on, for the fixed-border methods (mean-value, symmetric
/// mean-value, Tutte, discrete conformal, discrete authalic); free-border methods (LSCM, ARAP) ignore it.
enum class Border_shape
{
  circle,   ///< by arc length on a circle
  square    ///< by arc length on a square, the first corner at the border vertex SMP starts from
};

/// What `unfold()` does when the chosen method gives a folded map: a triangle with a signed UV
/// area <= 0, or (free-border methods) a border that crosses itself, or SMP's own "not one-to-one" or
/// "non-convex border" failure.
enum class Fold_policy
{
  fall_back_to_mean_value, ///< unfold again with mean-value on the circle (one-to-one) and say so in
                           ///< `Unfolding_result::fallback_reason`
  fail,                    ///< return `Unfolding_status::not_one_to_one`, `uv` untouched
  keep                     ///< return the folded map with status `ok` (the fold count is in the distortion)
};

/// Options of `unfold()`.
struct Unfolding_options
{
  /// The parameterization method (Surface_mesh_parameterization's, or the package's symmetric mean-value
  /// weights).
  Parameterization_method method = Parameterization_method::mean_value;
  /// The convex shape the border is fixed on (fixed-border methods only).
  Border_shape border = Border_shape::circle;
  /// CGAL puts a circular border on the circle of centre (0.5, 0.5) and radius 0.5 (a square
  /// border on [0, 1]^2). When true, the result is mapped by uv -> 2 uv - (1, 1): the unit circle
  /// centred at the origin (the square [-1, 1]^2). Free-border results are left as they are.
  bool rescale_to_unit_circle = true;
  /// Iterations of ARAP.
  unsigned int arap_iterations = 50;
  /// What a folded map leads to.
  Fold_policy on_fold = Fold_policy::fall_back_to_mean_value;
};

/// The outcome of `unfold()`. Codes from `not_a_disk` on are found before SMP is called;
/// the SMP-specific ones map CGAL's `Error_code` (whose `get_error_message()` is off by one
/// from code 4 on, so the messages here are the package's own).
enum class Unfolding_status
{
  /// the disk was unfolded; `uv` holds the map
  ok,
  /// the mesh has no faces
  empty_mesh,
  /// a face is not a triangle (the message names it)
  not_triangle_mesh,
  /// the halfedge connectivity of the mesh is not valid
  invalid_connectivity,
  /// a vertex is not manifold (the message names it)
  non_manifold_vertex,
  /// the mesh cut along the seam has several connected components
  several_components,
  /// the mesh cut along the seam is not a topological disk
  not_a_disk,
  /// SMP: the border has too few vertices for the border parameterizer
  border_too_short,
  /// SMP: the border is not convex
  non_convex_border,
  /// SMP: the linear system could not be solved
  cannot_solve_linear_system,
  /// the map is not one-to-one (SMP's check, or a fold with `Fold_policy::fail`)
  not_one_to_one,
  /// SMP: a parameter is invalid
  wrong_parameter,
  /// the parameterizer produced a non-finite UV (the message names the vertex)
  non_finite_result,
  /// SMP failed with another error code
  other_parameterization_error
};

/// The distortion of a parameterization (Sander, Snyder, Gortler, Hoppe 2001, "Texture mapping
/// progressive meshes"), with the UV area scaled to equal the 3D area, so that an isometry up to
/// scale gives `l2_stretch == linf_stretch == 1`. This is not CGAL's `compute_L2_stretch` (a
/// per-vertex area ratio).
struct Distortion
{
  /// sqrt( sum_T A(T) (Γ_T² + γ_T²) / 2 / sum_T A(T) ), A(T) the 3D area, Γ_T >= γ_T the singular
  /// values of the map UV -> 3D on T; >= 1, and 1 exactly for a similarity.
  double l2_stretch = std::numeric_limits<double>::quiet_NaN();
  /// max_T Γ_T.
  double linf_stretch = std::numeric_limits<double>::quiet_NaN();
  /// Triangles whose signed UV area is <= 0 (their stretch is measured on the mirrored map, and a
  /// zero-area one makes both stretches infinite).
  std::size_t flipped_triangles = 0;
  double surface_area = 0.;  ///< total 3D area
  double uv_area = 0.;       ///< total unsigned UV area, before scaling
};

/// The combinatorics of the unfolded mesh (the faces glued along every edge that is not a seam).
struct Unfolded_topology
{
  std::size_t vertices = 0;   ///< vertices of the seam mesh (a seam vertex counts once per copy)
  /// Edges of the seam mesh (a seam edge counts once per side).
  std::size_t edges = 0;
  /// Faces.
  std::size_t faces = 0;
  /// V - E + F of the seam mesh.
  long euler_characteristic = 0;
  /// Boundary cycles of the seam mesh (1 for a disk).
  std::size_t boundaries = 0;
  /// Connected components.
  std::size_t components = 0;
  /// One component, one boundary, Euler characteristic 1: a topological disk.
  bool is_disk() const { return components == 1 && boundaries == 1 && euler_characteristic == 1; }
};

/// What `unfold()` returns.
struct Unfolding_result
{
  /// `ok`, or what went wrong.
  Unfolding_status status = Unfolding_status::ok;
  std::string message;                   ///< what went wrong, or "success"
  int parameterization_error_code = 0;   ///< CGAL's `Error_code` when SMP was called
  Parameterization_method method = Parameterization_method::mean_value;  ///< the method of the map in `uv`
  Parameterization_method requested_method = Parameterization_method::mean_value; ///< `Unfolding_options::method`
  /// Why the map in `uv` is not the requested method's (its folds), or empty.
  std::string fallback_reason;
  /// The distortion of the requested method's folded map, when it was measured before the fallback.
  Distortion rejected_distortion;
  /// The combinatorics of the unfolded mesh.
  Unfolded_topology topology;
  /// The distortion of the map in `uv`.
  Distortion distortion;
  /// Whether `status` is `ok`.
  bool ok() const { return status == Unfolding_status::ok; }
  /// Whether the map is not the requested method's (see `fallback_reason`).
  bool has_fallen_back() const { return !fallback_reason.empty(); }
};

/// Computes the Sander et al.\ stretch and the flipped triangles of a parameterization given per
/// corner: `get(uv, h)` is the UV of the corner `target(h)` in the face `face(h)` (halfedges
/// without a face are not read). Faces must be triangles. Cost: O(F).
///
/// \param tm the parameterized mesh.
/// \param uv the UV of each corner.
/// \tparam CornerUVMap readable property map, key `halfedge_descriptor`, value a 2D point with
///         `x()` and `y()`.
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class CornerUVMap, class NamedParameters = parameters::Default_named_parameters>
Distortion compute_distortion(const TriangleMesh& tm, CornerUVMap uv,
                              const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  Vpm vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                             get_const_property_map(vertex_point, tm));

  Distortion result;
  double weighted_sum = 0.;
  double max_stretch = 0.;
  bool degenerate = false;
  for(auto f : faces(tm))
  {
    const auto h0 = halfedge(f, tm);
    const auto h1 = next(h0, tm);
    const auto h2 = next(h1, tm);
    const auto& q1 = get(vpm, target(h0, tm));
    const auto& q2 = get(vpm, target(h1, tm));
    const auto& q3 = get(vpm, target(h2, tm));
    const auto p1 = get(uv, h0), p2 = get(uv, h1), p3 = get(uv, h2);
    const double s1 = CGAL::to_double(p1.x()), t1 = CGAL::to_double(p1.y());
    const double s2 = CGAL::to_double(p2.x()), t2 = CGAL::to_double(p2.y());
    const double s3 = CGAL::to_double(p3.x()), t3 = CGAL::to_double(p3.y());
    const double signed_uv_area = 0.5 * ((s2 - s1) * (t3 - t1) - (s3 - s1) * (t2 - t1));

    const double a[3] = {CGAL::to_double(q2.x()) - CGAL::to_double(q1.x()),
                         CGAL::to_double(q2.y()) - CGAL::to_double(q1.y()),
                         CGAL::to_double(q2.z()) - CGAL::to_double(q1.z())};
    const double b[3] = {CGAL::to_double(q3.x()) - CGAL::to_double(q1.x()),
                         CGAL::to_double(q3.y()) - CGAL::to_double(q1.y()),
                         CGAL::to_double(q3.z()) - CGAL::to_double(q1.z())};
    const double cross[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const double area = 0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    result.surface_area += area;
    result.uv_area += std::abs(signed_uv_area);
    if(signed_uv_area <= 0.) ++result.flipped_triangles;
    if(signed_uv_area == 0.) { degenerate = true; continue; }

    // Partial derivatives of the affine map UV -> 3D (Sander et al., section 3).
    const double inv = 1. / (2. * signed_uv_area);
    double Ss[3], St[3];
    const double Q1[3] = {CGAL::to_double(q1.x()), CGAL::to_double(q1.y()), CGAL::to_double(q1.z())};
    const double Q2[3] = {CGAL::to_double(q2.x()), CGAL::to_double(q2.y()), CGAL::to_double(q2.z())};
    const double Q3[3] = {CGAL::to_double(q3.x()), CGAL::to_double(q3.y()), CGAL::to_double(q3.z())};
    for(int k = 0; k < 3; ++k)
    {
      Ss[k] = (Q1[k] * (t2 - t3) + Q2[k] * (t3 - t1) + Q3[k] * (t1 - t2)) * inv;
      St[k] = (Q1[k] * (s3 - s2) + Q2[k] * (s1 - s3) + Q3[k] * (s2 - s1)) * inv;
    }
    const double ea = Ss[0] * Ss[0] + Ss[1] * Ss[1] + Ss[2] * Ss[2];
    const double eb = Ss[0] * St[0] + Ss[1] * St[1] + Ss[2] * St[2];
    const double ec = St[0] * St[0] + St[1] * St[1] + St[2] * St[2];
    const double root = std::sqrt((ea - ec) * (ea - ec) + 4. * eb * eb);
    const double largest = std::sqrt(0.5 * (ea + ec + root));
    weighted_sum += area * 0.5 * (ea + ec);
    max_stretch = (std::max)(max_stretch, largest);
  }
  if(result.surface_area <= 0. || result.uv_area <= 0.)
    return result;
  // Scaling UV by s divides the stretch by s; s = sqrt(A_3D / A_UV) equalises the areas.
  const double scale = std::sqrt(result.uv_area / result.surface_area);
  if(degenerate)
  {
    result.l2_stretch = result.linf_stretch = std::numeric_limits<double>::infinity();
    return result;
  }
  result.l2_stretch = std::sqrt(weighted_sum / result.surface_area) * scale;
  result.linf_stretch = max_stretch * scale;
  return result;
}

namespace internal {

// UV map of a Seam_mesh: a seam-mesh vertex is represented by a halfedge of the underlying mesh,
// so the UVs live in a halfedge-keyed map of that mesh (the layout CGAL's examples use).
template <class SeamMesh, class HalfedgeUVMap>
struct Seam_vertex_uv_map
{
  typedef typename boost::graph_traits<SeamMesh>::vertex_descriptor key_type;
  typedef typename boost::property_traits<HalfedgeUVMap>::value_type value_type;
  typedef value_type reference;
  typedef boost::read_write_property_map_tag category;
  HalfedgeUVMap map;
  friend value_type get(const Seam_vertex_uv_map& m, const key_type& v) { return get(m.map, v.hd.tmhd); }
  friend void put(const Seam_vertex_uv_map& m, const key_type& v, const value_type& p) { put(m.map, v.hd.tmhd, p); }
};

// A vertex property map of a Seam_mesh stored in a flat array: a seam-mesh vertex is represented
// by one halfedge of the underlying mesh (the same one for every descriptor of that vertex), and
// the value lives at that halfedge's index. SMP's parameterize() otherwise makes its vertex index
// and "parameterized" maps dynamic properties, which a Seam_mesh keeps in hash maps.
template <class SeamMesh, class Value>
struct Seam_vertex_array_map
{
  typedef typename boost::graph_traits<SeamMesh>::vertex_descriptor key_type;
  typedef Value value_type;
  typedef Value reference;
  typedef boost::read_write_property_map_tag category;
  typedef typename CGAL::GetInitializedHalfedgeIndexMap<typename SeamMesh::Triangle_mesh>::const_type Halfedge_index_map;

  Halfedge_index_map halfedge_index;
  std::shared_ptr<std::vector<Value> > values;

  Seam_vertex_array_map(const SeamMesh& mesh, const Value& initial)
    : halfedge_index(CGAL::get_initialized_halfedge_index_map(mesh.mesh())),
      values(std::make_shared<std::vector<Value> >(std::size_t(num_halfedges(mesh.mesh())), initial))
  {}

  friend Value get(const Seam_vertex_array_map& m, const key_type& v)
  {
    return (*m.values)[std::size_t(get(m.halfedge_index, v.hd.tmhd))];
  }
  friend void put(const Seam_vertex_array_map& m, const key_type& v, const Value& value)
  {
    (*m.values)[std::size_t(get(m.halfedge_index, v.hd.tmhd))] = value;
  }
};

inline std::string smp_error_message(int code)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  switch(code)
  {
  case SMP::OK: return "success";
  case SMP::ERROR_EMPTY_MESH: return "the parameterizer found the mesh empty";
  case SMP::ERROR_NON_TRIANGULAR_MESH: return "the parameterizer found a face that is not a triangle";
  case SMP::ERROR_NO_TOPOLOGICAL_DISC: return "the parameterizer found that the cut mesh is not a topological disk";
  case SMP::ERROR_NO_TOPOLOGICAL_BALL: return "the parameterizer found that the mesh is not a topological ball";
  case SMP::ERROR_BORDER_TOO_SHORT: return "the border is too short for this border parameterization";
  case SMP::ERROR_NON_CONVEX_BORDER: return "this parameterization method requires a convex border";
  case SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM: return "the parameterizer could not solve its linear system";
  case SMP::ERROR_NO_1_TO_1_MAPPING: return "the parameterization is not one-to-one";
  case SMP::ERROR_WRONG_PARAMETER: return "the parameterizer received an unexpected parameter";
  }
  return "unknown parameterization error " + std::to_string(code);
}

inline Unfolding_status smp_status(int code)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  switch(code)
  {
  case SMP::OK: return Unfolding_status::ok;
  case SMP::ERROR_EMPTY_MESH: return Unfolding_status::empty_mesh;
  case SMP::ERROR_NON_TRIANGULAR_MESH: return Unfolding_status::not_triangle_mesh;
  case SMP::ERROR_NO_TOPOLOGICAL_DISC: return Unfolding_status::not_a_disk;
  case SMP::ERROR_BORDER_TOO_SHORT: return Unfolding_status::border_too_short;
  case SMP::ERROR_NON_CONVEX_BORDER: return Unfolding_status::non_convex_border;
  case SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM: return Unfolding_status::cannot_solve_linear_system;
  case SMP::ERROR_NO_1_TO_1_MAPPING: return Unfolding_status::not_one_to_one;
  case SMP::ERROR_WRONG_PARAMETER: return Unfolding_status::wrong_parameter;
  }
  return Unfolding_status::other_parameterization_error;
}

// A model of SMP's `SparseLinearAlgebraWithFactorTraits_d` for the fixed-border parameterizers.
// - It factors each matrix once: they call `linear_solver(A, Bu, Xu, D)` and then
//   `linear_solver(A, Bv, Xv, D)` with the same A, and `CGAL::Eigen_solver_traits` factors it both
//   times. The factorization is reused when the matrix has the same address, size and entries as the
//   last one (compared entry by entry: O(nnz), far less than a factorization).
// - It eliminates the rows whose only entry is on the diagonal (SMP's "u = constant" rows of the
//   border vertices), and factors what is left with a sparse Cholesky (CHOLMOD) when it is symmetric
//   and definite (Tutte and discrete conformal weights; SMP writes them with a negative diagonal),
//   with a sparse LU (UMFPACK) otherwise (mean-value, authalic) or when the Cholesky fails. SMP's
//   default (BiCGSTAB + incomplete LU) is iterative, with a tolerance, and no faster here.
class Factor_once_solver_traits
{
public:
  typedef double NT;
  typedef CGAL::Eigen_vector<double> Vector;
  typedef CGAL::Eigen_sparse_matrix<double> Matrix;
  typedef Matrix::EigenType Eigen_matrix;

  Factor_once_solver_traits() : m_state(std::make_shared<State>()) {}

  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    D = 1;
    if(!factor(A, D)) return false;
    return linear_solver(B, X);
  }

  bool factor(const Matrix& A, NT& D)
  {
    D = 1;
    const Eigen_matrix& M = A.eigen_object();
    State& state = *m_state;
    if(state.factored && state.matrix == &A && same_entries(state.copy, M))
      return true;
    state = State();
    state.copy = M;
    state.copy.makeCompressed();
    state.matrix = &A;
    try { state.factored = state.factor(); }
    catch(const internal::Linear_solver_error&) { state.factored = false; }
    return state.factored;
  }

  bool linear_solver(const Vector& B, Vector& X)
  {
    if(!m_state->factored || B.size() != m_state->copy.rows()) return false;
    try { X = m_state->solve(B); }
    catch(const internal::Linear_solver_error&) { return false; }
    return X.allFinite();
  }

  /// Whether the last factorization was a Cholesky (for tests and reports).
  bool used_cholesky() const { return m_state->cholesky != nullptr; }

private:
  struct State
  {
    const Matrix* matrix = nullptr;
    Eigen_matrix copy;
    std::vector<Eigen::Index> free_index; // row -> index among the free rows, or -1 if fixed
    Eigen::VectorXd fixed_diagonal;       // diagonal entry of the fixed rows (0 for free ones)
    internal::Sparse_matrix free_block;    // sign * A restricted to the free rows and columns (UMFPACK
                                           // keeps a reference to the matrix it factored)
    internal::Sparse_matrix free_to_fixed; // A restricted to free rows x fixed columns
    double sign = 1.;                      // the free block is factored as sign * A_FF
    std::unique_ptr<internal::Symmetric_sparse_solver> cholesky;
    std::unique_ptr<internal::General_sparse_solver> lu;
    bool factored = false;

    bool factor()
    {
      const Eigen::Index n = copy.rows();
      std::vector<int> entries_in_row(static_cast<std::size_t>(n), 0);
      fixed_diagonal = Eigen::VectorXd::Zero(n);
      for(Eigen::Index c = 0; c < copy.outerSize(); ++c)
        for(Eigen_matrix::InnerIterator it(copy, c); it; ++it)
          if(it.value() != 0.)
          {
            ++entries_in_row[static_cast<std::size_t>(it.row())];
            if(it.row() == c) fixed_diagonal[c] = it.value();
          }
      free_index.assign(static_cast<std::size_t>(n), -1);
      Eigen::Index number_free = 0;
      for(Eigen::Index i = 0; i < n; ++i)
      {
        const bool fixed = entries_in_row[static_cast<std::size_t>(i)] == 1 && fixed_diagonal[i] != 0.;
        if(fixed) continue;
        fixed_diagonal[i] = 0.;
        free_index[static_cast<std::size_t>(i)] = number_free++;
      }
      std::vector<Eigen::Triplet<double> > ff, fb;
      double diagonal_sum = 0.;
      for(Eigen::Index c = 0; c < copy.outerSize(); ++c)
        for(Eigen_matrix::InnerIterator it(copy, c); it; ++it)
        {
          const Eigen::Index r = free_index[static_cast<std::size_t>(it.row())];
          if(r < 0) continue;
          const Eigen::Index fc = free_index[static_cast<std::size_t>(c)];
          if(fc >= 0)
          {
            ff.emplace_back(static_cast<int>(r), static_cast<int>(fc), it.value());
            if(r == fc) diagonal_sum += it.value();
          }
          else
            fb.emplace_back(static_cast<int>(r), static_cast<int>(c), it.value());
        }
      internal::Sparse_matrix& A_ff = free_block;
      A_ff.resize(number_free, number_free);
      A_ff.setFromTriplets(ff.begin(), ff.end());
      free_to_fixed.resize(number_free, n);
      free_to_fixed.setFromTriplets(fb.begin(), fb.end());
      if(number_free == 0) return true;
      sign = diagonal_sum < 0. ? -1. : 1.;
      const internal::Sparse_matrix transposed = A_ff.transpose();
      const bool symmetric = (A_ff - transposed).norm() <= 1e-12 * A_ff.norm();
      if(symmetric)
      {
        if(sign < 0.) A_ff = -A_ff;
        cholesky.reset(new internal::Symmetric_sparse_solver());
        try { cholesky->compute(A_ff); return true; }
        catch(const internal::Linear_solver_error&) { cholesky.reset(); }
        if(sign < 0.) A_ff = -A_ff;
      }
      sign = 1.;
      lu.reset(new internal::General_sparse_solver());
      lu->compute(A_ff);
      return true;
    }

    Eigen::VectorXd solve(const Eigen::VectorXd& b) const
    {
      const Eigen::Index n = copy.rows();
      Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
      for(Eigen::Index i = 0; i < n; ++i)
        if(free_index[static_cast<std::size_t>(i)] < 0) x[i] = b[i] / fixed_diagonal[i];
      Eigen::VectorXd rhs(free_to_fixed.rows());
      for(Eigen::Index i = 0; i < n; ++i)
        if(free_index[static_cast<std::size_t>(i)] >= 0) rhs[free_index[static_cast<std::size_t>(i)]] = b[i];
      rhs -= free_to_fixed * x;
      if(rhs.size() > 0)
      {
        const Eigen::VectorXd y = cholesky ? cholesky->solve(Eigen::VectorXd(sign * rhs)) : lu->solve(rhs);
        for(Eigen::Index i = 0; i < n; ++i)
          if(free_index[static_cast<std::size_t>(i)] >= 0) x[i] = y[free_index[static_cast<std::size_t>(i)]];
      }
      return x;
    }
  };

  static bool same_entries(const Eigen_matrix& a, const Eigen_matrix& b)
  {
    if(a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros() || !b.isCompressed())
      return false;
    const Eigen::Index nnz = a.nonZeros();
    return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
           std::equal(a.innerIndexPtr(), a.innerIndexPtr() + nnz, b.innerIndexPtr()) &&
           std::equal(a.valuePtr(), a.valuePtr() + nnz, b.valuePtr());
  }

  // Shared so that copies of the traits (SMP stores its own) see one factorization.
  std::shared_ptr<State> m_state;
};

// Floater's mean-value weight of the edge ij at its end i, and at its end j, for the faces (k, j, i)
// and (i, j, l): the tangents of the half angles the edge makes with the two neighbouring edges at
// that end, over the edge's length (SMP's mean-value weight, without trigonometry).
template <class Point_3>
std::pair<double, double> mean_value_edge_weights(const Point_3& point_i, const Point_3& point_j,
                                                  const Point_3& point_k, const Point_3& point_l)
{
  const Vector3d p_i = to_vector3d(point_i), p_j = to_vector3d(point_j);
  const Vector3d p_k = to_vector3d(point_k), p_l = to_vector3d(point_l);
  const Vector3d ij = sub3(p_j, p_i), ji = sub3(p_i, p_j);
  const double length = norm3(ij);
  return {(tan_half_angle(ij, sub3(p_k, p_i)) + tan_half_angle(ij, sub3(p_l, p_i))) / length,
          (tan_half_angle(ji, sub3(p_k, p_j)) + tan_half_angle(ji, sub3(p_l, p_j))) / length};
}

// SMP's fixed-border scheme after the border parameterizer has run: the inner vertices' system
// sum_j w_ij (u_i - u_j) = 0, assembled directly from one pass over the edges (`weights(i, j, k, l)`
// gives the weight in row i and in row j, for the faces (k, j, i) and (i, j, l)), the border's UVs
// moved to the right-hand side, and solved for both coordinates at once: by
// `Symmetric_sparse_solver` if `symmetric` (the weights of both rows are equal), by
// `General_sparse_solver` otherwise. SMP's generic `Fixed_border_parameterizer_3::parameterize()`
// traverses the component into hash sets, asks for every weight twice (with a circulator per
// vertex) and goes through the solver traits; on the 1M-vertex genus-10 disk it spent 3.5 s besides
// the factorization. Returns ERROR_NO_TOPOLOGICAL_DISC for an edge with an inner end on a border,
// ERROR_CANNOT_SOLVE_LINEAR_SYSTEM if the factorization or the solve fails.
template <class SeamMesh, class VertexUVMap, class VertexIndexMap, class VertexParameterizedMap, class EdgeWeights>
CGAL::Surface_mesh_parameterization::Error_code
solve_inner_vertices(SeamMesh& mesh, VertexUVMap uvmap, VertexIndexMap vimap, VertexParameterizedMap vpmap,
                     const EdgeWeights& weights, bool symmetric)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  typedef typename boost::graph_traits<SeamMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<SeamMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::property_traits<VertexUVMap>::value_type Point_2;

  // inner vertices (not parameterized by the border parameterizer), numbered 0..m-1
  const std::size_t n = static_cast<std::size_t>(num_vertices(mesh));
  std::vector<Eigen::Index> inner(n, -1);
  std::vector<vertex_descriptor> inner_vertices;
  for(vertex_descriptor v : vertices(mesh))
    if(!get(vpmap, v))
    {
      inner[static_cast<std::size_t>(get(vimap, v))] = Eigen::Index(inner_vertices.size());
      inner_vertices.push_back(v);
    }
  const Eigen::Index m = Eigen::Index(inner_vertices.size());
  if(m == 0) return SMP::OK;

  // one visit per edge with an inner end (such an edge has two faces: it is not on the border)
  const auto points = get(CGAL::vertex_point, mesh);
  std::vector<Eigen::Triplet<double> > entries;
  entries.reserve(std::size_t(7 * m));
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(m);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  for(auto e : edges(mesh))
  {
    const halfedge_descriptor h = halfedge(e, mesh);
    const vertex_descriptor v_i = source(h, mesh), v_j = target(h, mesh);
    const Eigen::Index i = inner[static_cast<std::size_t>(get(vimap, v_i))];
    const Eigen::Index j = inner[static_cast<std::size_t>(get(vimap, v_j))];
    if(i < 0 && j < 0) continue;
    if(is_border(h, mesh) || is_border(opposite(h, mesh), mesh)) return SMP::ERROR_NO_TOPOLOGICAL_DISC;
    // h runs i -> j, so next(h) ends at the third vertex of face (i, j, l)
    const std::pair<double, double> w = weights(get(points, v_i), get(points, v_j),
                                                get(points, target(next(opposite(h, mesh), mesh), mesh)),
                                                get(points, target(next(h, mesh), mesh)));
    // row a gets w_a (u_a - u_b): -w_a at column b, or w_a u_b on the right if b is fixed
    auto add = [&](Eigen::Index a, double w_a, Eigen::Index b, vertex_descriptor v_b) {
      if(a < 0) return;
      diagonal[a] += w_a;
      if(b >= 0) { entries.emplace_back(int(a), int(b), -w_a); return; }
      const Point_2 q = get(uvmap, v_b);
      rhs(a, 0) += w_a * CGAL::to_double(q.x());
      rhs(a, 1) += w_a * CGAL::to_double(q.y());
    };
    add(i, w.first, j, v_j);
    add(j, w.second, i, v_i);
  }
  for(Eigen::Index i = 0; i < m; ++i) entries.emplace_back(int(i), int(i), diagonal[i]);
  internal::Sparse_matrix A(m, m);
  A.setFromTriplets(entries.begin(), entries.end());
  std::vector<Eigen::Triplet<double> >().swap(entries); // freed before the factorization, the peak
  Eigen::MatrixXd x;
  try
  {
    if(symmetric)
    {
      internal::Symmetric_sparse_solver solver;
      solver.compute(A);
      x = solver.solve(rhs);
    }
    else
    {
      internal::General_sparse_solver solver;
      solver.compute(A);
      x = solver.solve(rhs);
    }
  }
  catch(const internal::Linear_solver_error&) { return SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM; }
  if(!x.allFinite()) return SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  for(Eigen::Index i = 0; i < m; ++i)
  {
    put(uvmap, inner_vertices[std::size_t(i)], Point_2(x(i, 0), x(i, 1)));
    put(vpmap, inner_vertices[std::size_t(i)], true);
  }
  return SMP::OK;
}

/// SMP's mean-value coordinates parameterizer (Floater 2003), or its symmetric variant, with the
/// package's `parameterize()` (`solve_inner_vertices`).
///
/// - Mean-value weights (`symmetric_weights` false, `Mean_value_parameterizer_3`): the same weights
///   and the same system as SMP's generic fixed-border scheme, which the base class still offers and
///   the tests use as the reference. Each end of an edge sees its own angles, so the system is not
///   symmetric and is factored by LU.
/// - Symmetric mean-value weights (`Symmetric_mean_value_parameterizer_3`): w_ij = (mv_ij + mv_ji) / 2,
///   mv_ij the mean-value weight of the edge ij at vertex i. Every weight is positive, so the map onto
///   a convex border is one-to-one (Tutte-Floater), and the system is symmetric and definite, so it is
///   factored by Cholesky instead of LU, which is faster, at the price of shape
///   preservation a little below mean-value's (the weights average the two ends' views of each edge).
///   The package's addition to SMP's family, for `Parameterization_method::symmetric_mean_value`;
///   `compute_w_ij` gives these weights to SMP's generic scheme too.
///
/// `SolverTraits` is only used by the base class's generic scheme. Precondition of `parameterize()`:
/// the mesh is one connected component, with `bhd` on its only border cycle (what `unfold()` checks
/// before it runs a parameterizer).
template <class SeamMesh, class BorderParameterizer, class SolverTraits, bool symmetric_weights>
class Mean_value_family_parameterizer_3
  : public CGAL::Surface_mesh_parameterization::Mean_value_coordinates_parameterizer_3<SeamMesh, BorderParameterizer, SolverTraits>
{
  typedef CGAL::Surface_mesh_parameterization::Mean_value_coordinates_parameterizer_3<SeamMesh, BorderParameterizer, SolverTraits> Base;
  typedef typename boost::graph_traits<SeamMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_map<SeamMesh, CGAL::vertex_point_t>::const_type Point_map;
  typedef typename boost::property_traits<Point_map>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel::FT NT;

public:
  typedef typename boost::graph_traits<SeamMesh>::halfedge_descriptor halfedge_descriptor;

  explicit Mean_value_family_parameterizer_3(BorderParameterizer border = BorderParameterizer(),
                                             SolverTraits solver = SolverTraits())
    : Base(border, solver)
  {}

  /// See the class comment. Returns SMP's error codes: the border parameterizer's, or those of
  /// `solve_inner_vertices`.
  template <class VertexUVMap, class VertexIndexMap, class VertexParameterizedMap>
  CGAL::Surface_mesh_parameterization::Error_code
  parameterize(SeamMesh& mesh, halfedge_descriptor bhd, VertexUVMap uvmap, VertexIndexMap vimap,
               VertexParameterizedMap vpmap)
  {
    const CGAL::Surface_mesh_parameterization::Error_code status =
        this->get_border_parameterizer().parameterize(mesh, bhd, uvmap, vimap, vpmap);
    if(status != CGAL::Surface_mesh_parameterization::OK) return status;
    return solve_inner_vertices(mesh, uvmap, vimap, vpmap, &Mean_value_family_parameterizer_3::weights, symmetric_weights);
  }

protected:
  NT compute_w_ij(const SeamMesh& mesh, vertex_descriptor v_i,
                  CGAL::Vertex_around_target_circulator<SeamMesh> v_j) const override
  {
    if(!symmetric_weights) return Base::compute_w_ij(mesh, v_i, v_j);
    // the two faces of the edge ij are (k, j, i) and (i, j, l), k and l the neighbours of i before
    // and after j; the weight at j sees the same two faces
    CGAL::Vertex_around_target_circulator<SeamMesh> v_k = v_j, v_l = v_j;
    --v_k;
    ++v_l;
    const Point_map points = get(CGAL::vertex_point, mesh);
    return NT(weights(get(points, v_i), get(points, *v_j), get(points, *v_k), get(points, *v_l)).first);
  }

private:
  // The weights of the edge ij in row i and in row j, for the faces (k, j, i) and (i, j, l).
  static std::pair<double, double> weights(const Point_3& p_i, const Point_3& p_j, const Point_3& p_k, const Point_3& p_l)
  {
    const std::pair<double, double> w = mean_value_edge_weights(p_i, p_j, p_k, p_l);
    if(!symmetric_weights) return w;
    const double average = (w.first + w.second) / 2;
    return {average, average};
  }
};

template <class SeamMesh, class BorderParameterizer, class SolverTraits>
using Mean_value_parameterizer_3 = Mean_value_family_parameterizer_3<SeamMesh, BorderParameterizer, SolverTraits, false>;

template <class SeamMesh, class BorderParameterizer, class SolverTraits>
using Symmetric_mean_value_parameterizer_3 = Mean_value_family_parameterizer_3<SeamMesh, BorderParameterizer, SolverTraits, true>;

// Runs a fixed-border parameterizer of SMP's family on the seam mesh, one connected disk (which
// unfold() checks first): what SMP::parameterize(mesh, parameterizer, bhd, uv) does, with the vertex
// index and "parameterized" maps in flat arrays (Seam_vertex_array_map) instead of hash maps, and
// the indices numbered over all vertices instead of by a traversal of the component.
template <class SeamMesh, class UVMap, class BorderParameterizer>
int run_fixed_border(SeamMesh& mesh, typename boost::graph_traits<SeamMesh>::halfedge_descriptor bhd,
                     UVMap uv, Parameterization_method method, BorderParameterizer border)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  typedef Factor_once_solver_traits Solver;
  Seam_vertex_array_map<SeamMesh, int> index(mesh, -1);
  Seam_vertex_array_map<SeamMesh, bool> parameterized(mesh, false);
  int count = 0;
  for(auto v : vertices(mesh)) put(index, v, count++);
  auto run = [&](auto parameterizer) { return parameterizer.parameterize(mesh, bhd, uv, index, parameterized); };
  switch(method)
  {
  case Parameterization_method::mean_value:
    return run(Mean_value_parameterizer_3<SeamMesh, BorderParameterizer, Solver>(border));
  case Parameterization_method::symmetric_mean_value:
    return run(Symmetric_mean_value_parameterizer_3<SeamMesh, BorderParameterizer, Solver>(border));
  case Parameterization_method::tutte_barycentric:
    return run(SMP::Barycentric_mapping_parameterizer_3<SeamMesh, BorderParameterizer, Solver>(border));
  case Parameterization_method::discrete_conformal:
    return run(SMP::Discrete_conformal_map_parameterizer_3<SeamMesh, BorderParameterizer, Solver>(border));
  case Parameterization_method::discrete_authalic:
    return run(SMP::Discrete_authalic_parameterizer_3<SeamMesh, BorderParameterizer, Solver>(border));
  default:
    return SMP::ERROR_WRONG_PARAMETER;
  }
}

// Whether the closed polygon `cycle` (consecutive points, the last joined to the first) is simple: no
// two non-adjacent sides meet. Sides are bucketed in a uniform grid of about one side per cell, so
// the cost is O(n) for a polygon whose sides have similar lengths (O(n^2) at worst).
inline bool is_simple_polygon(const std::vector<Eigen::Vector2d>& cycle)
{
  const std::size_t n = cycle.size();
  if(n < 4) return n == 3;
  Eigen::Vector2d low = cycle[0], high = cycle[0];
  double perimeter = 0.;
  for(std::size_t i = 0; i < n; ++i)
  {
    low = low.cwiseMin(cycle[i]);
    high = high.cwiseMax(cycle[i]);
    perimeter += (cycle[(i + 1) % n] - cycle[i]).norm();
  }
  const double cell = (std::max)(perimeter / double(n), 1e-300);
  const long columns = long((high.x() - low.x()) / cell) + 1;
  std::unordered_map<long long, std::vector<std::size_t> > grid;
  auto cell_of = [&](const Eigen::Vector2d& p) {
    return std::make_pair(long((p.x() - low.x()) / cell), long((p.y() - low.y()) / cell));
  };
  for(std::size_t i = 0; i < n; ++i)
  {
    const auto a = cell_of(cycle[i]), b = cell_of(cycle[(i + 1) % n]);
    for(long x = (std::min)(a.first, b.first); x <= (std::max)(a.first, b.first); ++x)
      for(long y = (std::min)(a.second, b.second); y <= (std::max)(a.second, b.second); ++y)
        grid[(long long)y * columns + x].push_back(i);
  }
  auto orientation = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    const double d = (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
    return (d > 0.) - (d < 0.);
  };
  auto on_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (std::min)(p.x(), q.x()) <= r.x() && r.x() <= (std::max)(p.x(), q.x()) &&
           (std::min)(p.y(), q.y()) <= r.y() && r.y() <= (std::max)(p.y(), q.y());
  };
  auto meet = [&](std::size_t i, std::size_t j) {
    const Eigen::Vector2d &p1 = cycle[i], &q1 = cycle[(i + 1) % n], &p2 = cycle[j], &q2 = cycle[(j + 1) % n];
    const int o1 = orientation(p1, q1, p2), o2 = orientation(p1, q1, q2);
    const int o3 = orientation(p2, q2, p1), o4 = orientation(p2, q2, q1);
    if(o1 != o2 && o3 != o4) return true;
    return (o1 == 0 && on_segment(p1, q1, p2)) || (o2 == 0 && on_segment(p1, q1, q2)) ||
           (o3 == 0 && on_segment(p2, q2, p1)) || (o4 == 0 && on_segment(p2, q2, q1));
  };
  for(const auto& bucket : grid)
  {
    const std::vector<std::size_t>& sides = bucket.second;
    for(std::size_t a = 0; a < sides.size(); ++a)
      for(std::size_t b = a + 1; b < sides.size(); ++b)
      {
        const std::size_t i = sides[a], j = sides[b];
        const bool adjacent = (i + 1) % n == j || (j + 1) % n == i;
        if(!adjacent && meet(i, j)) return false;
      }
  }
  return true;
}

// A triangle of the ARAP energy: its corners' indices, their isometric 2D coordinates, and the weight
// of side (k+1, k+2), the cotangent at corner k (1 for a degenerate triangle, whose cotangents are
// unbounded).
struct Arap_triangle
{
  Eigen::Index v[3];
  Eigen::Vector2d x[3];
  double w[3];
};

template <class SeamMesh, class VertexIndexMap>
std::vector<Arap_triangle> arap_triangles(SeamMesh& mesh, VertexIndexMap index)
{
  std::vector<Arap_triangle> triangles;
  const auto points = get(CGAL::vertex_point, mesh);
  for(auto f : faces(mesh))
  {
    Arap_triangle t;
    Vector3d p[3];
    auto h = halfedge(f, mesh);
    for(int k = 0; k < 3; ++k, h = next(h, mesh))
    {
      t.v[k] = get(index, target(h, mesh));
      p[k] = to_vector3d(get(points, target(h, mesh)));
    }
    const Vector3d e1 = sub3(p[1], p[0]), e2 = sub3(p[2], p[0]);
    const double l1 = norm3(e1);
    const double double_area = norm3(cross3(e1, e2));
    t.x[0] = Eigen::Vector2d(0., 0.);
    t.x[1] = Eigen::Vector2d(l1, 0.);
    t.x[2] = Eigen::Vector2d(l1 > 0. ? dot3(e1, e2) / l1 : 0., l1 > 0. ? double_area / l1 : 0.);
    const bool degenerate = !(double_area > 1e-12 * (dot3(e1, e1) + dot3(e2, e2)));
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Vector2d a = t.x[(k + 1) % 3] - t.x[k], b = t.x[(k + 2) % 3] - t.x[k];
      t.w[k] = degenerate ? 1. : a.dot(b) / std::abs(a.x() * b.y() - a.y() * b.x());
    }
    triangles.push_back(t);
  }
  return triangles;
}

// The cotangent Laplacian of the triangles with vertex 0 pinned (rows and columns 1..n-1): positive
// definite for a connected mesh, since each triangle adds its own (semi-definite) Dirichlet energy.
inline Sparse_matrix pinned_arap_laplacian(const std::vector<Arap_triangle>& triangles, Eigen::Index n)
{
  std::vector<Eigen::Triplet<double> > entries;
  for(const Arap_triangle& t : triangles)
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Index i = t.v[(k + 1) % 3] - 1, j = t.v[(k + 2) % 3] - 1;
      if(i >= 0) entries.emplace_back(int(i), int(i), t.w[k]);
      if(j >= 0) entries.emplace_back(int(j), int(j), t.w[k]);
      if(i >= 0 && j >= 0)
      {
        entries.emplace_back(int(i), int(j), -t.w[k]);
        entries.emplace_back(int(j), int(i), -t.w[k]);
      }
    }
  Sparse_matrix L(n - 1, n - 1);
  L.setFromTriplets(entries.begin(), entries.end());
  return L;
}

// One local/global iteration of ARAP on U (n x 2, row 0 pinned): the rotation closest to each
// triangle's map, then the Poisson system of the factored `pinned_arap_laplacian`.
// \throws Linear_solver_error when the solve fails.
inline void arap_iteration(const std::vector<Arap_triangle>& triangles, const Symmetric_sparse_solver& solver,
                           Eigen::MatrixXd& U)
{
  const Eigen::Index n = U.rows();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 2);
  for(const Arap_triangle& t : triangles)
  {
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Index i = t.v[(k + 1) % 3], j = t.v[(k + 2) % 3];
      S += t.w[k] * (U.row(i) - U.row(j)).transpose() * (t.x[(k + 1) % 3] - t.x[(k + 2) % 3]).transpose();
    }
    const double angle = std::atan2(S(1, 0) - S(0, 1), S(0, 0) + S(1, 1));
    Eigen::Matrix2d R;
    R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Index i = t.v[(k + 1) % 3], j = t.v[(k + 2) % 3];
      const Eigen::Vector2d r = t.w[k] * (R * (t.x[(k + 1) % 3] - t.x[(k + 2) % 3]));
      B.row(i) += r.transpose();
      B.row(j) -= r.transpose();
      // the pinned vertex's terms go to the right-hand side
      if(i == 0 && j > 0) B.row(j) += t.w[k] * U.row(0);
      if(j == 0 && i > 0) B.row(i) += t.w[k] * U.row(0);
    }
  }
  const Eigen::MatrixXd solution = solver.solve(Eigen::MatrixXd(B.bottomRows(n - 1)));
  if(!solution.allFinite()) throw Linear_solver_error("ARAP: the global step gave a non-finite solution");
  U.bottomRows(n - 1) = solution;
}

// As-rigid-as-possible parameterization (Liu, Zhang, Xu, Gotsman, Gortler 2008), local/global, with
// cotangent weights and one vertex pinned, started from the mean-value map of the disk on the
// circle. SMP's ARAP_parameterizer_3 starts from a mean-value map too, but keeps its last iterate,
// whose free border may cross itself on a cut disk (it then fails with "non-convex border"). Here
// every iterate is checked and the last one with no flipped triangle and a simple border is kept.
// Returns SMP's codes: OK, those of the mean-value start, ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, or
// ERROR_NO_1_TO_1_MAPPING when no iterate is free of folds. Cost: one Cholesky factorization, then per
// iteration an O(F) local step, two back-solves and an O(F) check.
template <class SeamMesh, class UVMap>
int run_arap(SeamMesh& mesh, typename boost::graph_traits<SeamMesh>::halfedge_descriptor bhd, UVMap uv,
             unsigned int iterations)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  typedef typename boost::graph_traits<SeamMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_traits<UVMap>::value_type Point_2;
  const int start = run_fixed_border(mesh, bhd, uv, Parameterization_method::mean_value,
                                     SMP::Circular_border_arc_length_parameterizer_3<SeamMesh>());
  if(start != SMP::OK) return start;

  Seam_vertex_array_map<SeamMesh, Eigen::Index> index(mesh, -1);
  std::vector<vertex_descriptor> by_index;
  for(vertex_descriptor v : vertices(mesh)) { put(index, v, Eigen::Index(by_index.size())); by_index.push_back(v); }
  const Eigen::Index n = Eigen::Index(by_index.size());
  const std::vector<Arap_triangle> triangles = arap_triangles(mesh, index);
  std::vector<Eigen::Index> border;
  for(auto h : CGAL::halfedges_around_face(bhd, mesh)) border.push_back(get(index, target(h, mesh)));
  auto is_valid = [&](const Eigen::MatrixXd& X) {
    for(const Arap_triangle& t : triangles)
    {
      const Eigen::Vector2d a = (X.row(t.v[1]) - X.row(t.v[0])).transpose();
      const Eigen::Vector2d b = (X.row(t.v[2]) - X.row(t.v[0])).transpose();
      if(!(a.x() * b.y() - a.y() * b.x() > 0.)) return false;
    }
    std::vector<Eigen::Vector2d> cycle;
    for(Eigen::Index i : border) cycle.push_back(Eigen::Vector2d(X(i, 0), X(i, 1)));
    return is_simple_polygon(cycle);
  };

  Eigen::MatrixXd U(n, 2), best;
  for(Eigen::Index i = 0; i < n; ++i)
  {
    const Point_2 q = get(uv, by_index[std::size_t(i)]);
    U(i, 0) = CGAL::to_double(q.x());
    U(i, 1) = CGAL::to_double(q.y());
  }
  try
  {
    const Sparse_matrix L = pinned_arap_laplacian(triangles, n);
    Symmetric_sparse_solver solver;
    solver.compute(L);
    for(unsigned int iteration = 0; iteration < iterations; ++iteration)
    {
      arap_iteration(triangles, solver, U);
      if(is_valid(U)) best = U;
    }
  }
  catch(const Linear_solver_error&) { return SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM; }
  if(best.rows() == 0) return SMP::ERROR_NO_1_TO_1_MAPPING;
  for(Eigen::Index i = 0; i < n; ++i) put(uv, by_index[std::size_t(i)], Point_2(best(i, 0), best(i, 1)));
  return SMP::OK;
}


// Sets `result.status` and `result.message`; returns false.
inline bool unfolding_failure(Unfolding_result& result, Unfolding_status status, const std::string& message)
{
  result.status = status;
  result.message = message;
  return false;
}

// The input checks of `unfold()`: some faces, valid connectivity, triangles, no pinched vertex.
// Returns false, with `result` saying why, when one fails. O(n).
template <class TriangleMesh>
bool check_unfolding_input(const TriangleMesh& tm, Unfolding_result& result)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  if(faces(tm).empty())
    return unfolding_failure(result, Unfolding_status::empty_mesh, "the mesh has no faces");
  if(!CGAL::is_valid_polygon_mesh(tm))
    return unfolding_failure(result, Unfolding_status::invalid_connectivity,
                             "the halfedge connectivity of the mesh is not valid");
  auto vertex_index = CGAL::get_initialized_vertex_index_map(tm);
  auto face_index = CGAL::get_initialized_face_index_map(tm);
  for(typename GT::face_descriptor f : faces(tm))
    if(!CGAL::is_triangle(halfedge(f, tm), tm))
      return unfolding_failure(result, Unfolding_status::not_triangle_mesh,
                               "face " + std::to_string(get(face_index, f)) + " is not a triangle");
  // A pinched vertex has more incoming halfedges than its umbrella, or two border halfedges in it
  // (PMP::is_non_manifold_vertex costs O(n) per vertex, so count instead: O(n) in all).
  std::vector<std::size_t> incoming(num_vertices(tm), 0);
  for(typename GT::halfedge_descriptor h : halfedges(tm))
    ++incoming[get(vertex_index, target(h, tm))];
  for(typename GT::vertex_descriptor v : vertices(tm))
  {
    if(halfedge(v, tm) == GT::null_halfedge()) continue;
    std::size_t umbrella = 0, border_halfedges = 0;
    for(typename GT::halfedge_descriptor h : CGAL::halfedges_around_target(v, tm))
    {
      ++umbrella;
      if(is_border(h, tm)) ++border_halfedges;
    }
    // Two holes at one vertex pinch it even when one cycle links its fans.
    if(umbrella != incoming[get(vertex_index, v)] || border_halfedges > 1)
      return unfolding_failure(result, Unfolding_status::non_manifold_vertex,
                               "vertex " + std::to_string(get(vertex_index, v)) + " is non-manifold (pinched)");
  }
  return true;
}

// Seam maps of the Seam_mesh: border edges are not seams; seam vertices are exactly the endpoints of
// seam edges (Seam_mesh's precondition). Returns the number of seam edges. O(n).
template <class TriangleMesh, class SeamEdgeMap, class SeamMeshEdgeMap, class SeamMeshVertexMap>
std::size_t mark_seam(const TriangleMesh& tm, SeamEdgeMap seam, SeamMeshEdgeMap seam_edges,
                      SeamMeshVertexMap seam_vertices)
{
  for(auto v : vertices(tm)) put(seam_vertices, v, false);
  std::size_t number_of_seam_edges = 0;
  for(auto e : edges(tm))
  {
    const bool is_seam = get(seam, e) && !is_border(e, tm);
    put(seam_edges, e, is_seam);
    if(is_seam)
    {
      ++number_of_seam_edges;
      put(seam_vertices, source(e, tm), true);
      put(seam_vertices, target(e, tm), true);
    }
  }
  return number_of_seam_edges;
}

// The number of connected components of the faces glued along the edges that are not seams.
// O(n log n) (`Union_find`).
template <class TriangleMesh, class SeamMeshEdgeMap>
std::size_t number_of_glued_components(const TriangleMesh& tm, SeamMeshEdgeMap seam_edges)
{
  auto face_index = CGAL::get_initialized_face_index_map(tm);
  Union_find glued(num_faces(tm));
  std::size_t components = num_faces(tm);
  for(auto e : edges(tm))
  {
    if(is_border(e, tm) || get(seam_edges, e)) continue;
    const auto h = halfedge(e, tm);
    if(glued.unite(get(face_index, face(h, tm)), get(face_index, face(opposite(h, tm), tm)))) --components;
  }
  return components;
}

// The vertices, edges, faces, Euler characteristic and boundaries of `seam_mesh` into `topology`.
// Returns a halfedge of its first boundary (a default one when it has none). O(n log n).
template <class SeamMesh, class TriangleMesh>
typename boost::graph_traits<SeamMesh>::halfedge_descriptor
measure_seam_mesh(SeamMesh& seam_mesh, const TriangleMesh& tm, Unfolded_topology& topology)
{
  typedef boost::graph_traits<SeamMesh> SGT;
  typedef typename SGT::halfedge_descriptor seam_halfedge_descriptor;
  topology.vertices = static_cast<std::size_t>(num_vertices(seam_mesh));
  topology.edges = static_cast<std::size_t>(num_edges(seam_mesh));
  topology.faces = static_cast<std::size_t>(num_faces(seam_mesh));
  topology.euler_characteristic = static_cast<long>(topology.vertices) - static_cast<long>(topology.edges) +
                                  static_cast<long>(topology.faces);
  seam_halfedge_descriptor border_halfedge;
  bool has_border = false;
  std::set<seam_halfedge_descriptor> visited;
  for(seam_halfedge_descriptor h : halfedges(seam_mesh))
  {
    if(face(h, seam_mesh) != SGT::null_face() || visited.count(h)) continue;
    if(!has_border) { border_halfedge = h; has_border = true; }
    ++topology.boundaries;
    seam_halfedge_descriptor c = h;
    std::size_t guard = 0;
    do
    {
      visited.insert(c);
      c = next(c, seam_mesh);
    } while(c != h && ++guard <= 2 * num_halfedges(tm));
  }
  return border_halfedge;
}

// Runs `options.method` on the disk `seam_mesh` with border `bhd`; `fixed_border` says whether the
// method fixes the border first. Returns SMP's `Error_code`. Cost: the method's sparse solves.
template <class SeamMesh, class SeamVertexUVMap>
int parameterize_disk(SeamMesh& seam_mesh, typename boost::graph_traits<SeamMesh>::halfedge_descriptor bhd,
                      SeamVertexUVMap uv, const Unfolding_options& options, bool& fixed_border)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  fixed_border = false;
  switch(options.method)
  {
  case Parameterization_method::mean_value:
  case Parameterization_method::symmetric_mean_value:
  case Parameterization_method::tutte_barycentric:
  case Parameterization_method::discrete_conformal:
  case Parameterization_method::discrete_authalic:
    fixed_border = true;
    if(options.border == Border_shape::circle)
      return run_fixed_border(seam_mesh, bhd, uv, options.method,
                              SMP::Circular_border_arc_length_parameterizer_3<SeamMesh>());
    return run_fixed_border(seam_mesh, bhd, uv, options.method,
                            SMP::Square_border_arc_length_parameterizer_3<SeamMesh>());
  case Parameterization_method::lscm:
    return SMP::parameterize(seam_mesh, SMP::LSCM_parameterizer_3<SeamMesh>(), bhd, uv);
  case Parameterization_method::arap:
    return run_arap(seam_mesh, bhd, uv, options.arap_iterations);
  }
  return SMP::OK;
}

// The UV of every corner of `tm` (`halfedge_uv` of the Seam_mesh vertex at the corner, mapped from
// [0, 1]^2 to [-1, 1]^2 when `rescale`) into `corner_uv`. Returns false, with `result` saying why,
// at a non-finite UV. O(F).
template <class TriangleMesh, class SeamMesh, class HalfedgeUVMap>
bool read_corner_uvs(const TriangleMesh& tm, const SeamMesh& seam_mesh, HalfedgeUVMap halfedge_uv,
                     HalfedgeUVMap corner_uv, bool rescale, Unfolding_result& result)
{
  typedef typename boost::graph_traits<SeamMesh>::halfedge_descriptor seam_halfedge_descriptor;
  typedef typename boost::property_traits<HalfedgeUVMap>::value_type Point_2;
  auto vertex_index = CGAL::get_initialized_vertex_index_map(tm);
  for(auto f : faces(tm))
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto corner = target(seam_halfedge_descriptor(h), seam_mesh);
      Point_2 p = get(halfedge_uv, corner.hd.tmhd);
      if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())))
        return unfolding_failure(result, Unfolding_status::non_finite_result,
                                 "the parameterizer produced a non-finite UV at vertex " +
                                 std::to_string(get(vertex_index, target(h, tm))));
      put(corner_uv, h, rescale ? Point_2(2 * p.x() - 1, 2 * p.y() - 1) : p);
    }
  return true;
}

// Whether the border of the unfolded `seam_mesh` (through `bhd`) is a simple polygon. O(b log b)
// for b border vertices.
template <class SeamMesh, class HalfedgeUVMap>
bool has_simple_border(const SeamMesh& seam_mesh, typename boost::graph_traits<SeamMesh>::halfedge_descriptor bhd,
                       HalfedgeUVMap halfedge_uv)
{
  std::vector<Eigen::Vector2d> cycle;
  for(auto h : CGAL::halfedges_around_face(bhd, seam_mesh))
  {
    const auto p = get(halfedge_uv, target(h, seam_mesh).hd.tmhd);
    cycle.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  }
  return is_simple_polygon(cycle);
}

} // namespace internal

/// Unfolds the mesh `tm` cut along the seam edges (`get(seam, e) == true`) into the plane with
/// CGAL's Surface_mesh_parameterization on a `CGAL::Seam_mesh`, and measures the result.
/// The seam is the cut-graph γ as edges of the (refined) mesh: it may branch, end inside the
/// surface, and join boundaries; seam marks on border edges are ignored. The faces glued along
/// every other edge must form one disk (Euler characteristic 1, one boundary), which is checked
/// before the parameterizer is called, as are triangle faces, valid connectivity, manifold
/// vertices and a single connected component (SMP asserts or fails obscurely otherwise).
///
/// On success `uv` holds, for every halfedge `h` with a face, the UV of corner `target(h)` of
/// `face(h)`: a vertex on the seam has one UV per side of the seam. On failure `uv` is left
/// untouched and the status says why.
///
/// A folded map (a triangle of signed UV area <= 0, or a free border that crosses itself) is not a
/// valid unfolding: by default (`Fold_policy::fall_back_to_mean_value`) the disk is unfolded again
/// with mean-value on the circle, and `result.method`, `result.requested_method` and
/// `result.fallback_reason` say so; `Fold_policy::fail` returns `not_one_to_one` instead.
///
/// The parameterizers read the mesh's internal vertex point map (`get(CGAL::vertex_point, tm)`:
/// SMP's mean-value weights cannot take another one), and so does the distortion measure here.
///
/// Cost: the sparse solve of the chosen method (one for the fixed-border methods and LSCM,
/// `arap_iterations` for ARAP) plus O(n) for the checks and the measures.
///
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map.
/// \tparam SeamEdgeMap readable property map, key `edge_descriptor`, value `bool`.
/// \tparam CornerUVMap writable property map, key `halfedge_descriptor`, value a `Point_2` of the
///         mesh's kernel.
template <class TriangleMesh, class SeamEdgeMap, class CornerUVMap>
Unfolding_result unfold(const TriangleMesh& tm, SeamEdgeMap seam, CornerUVMap uv,
                        const Unfolding_options& options = Unfolding_options())
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type Vpm;
  typedef typename boost::property_traits<Vpm>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Kernel;
  typedef typename Kernel::Point_2 Point_2;

  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<bool> >::const_type Seam_edge_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<bool> >::const_type Seam_vertex_map;
  typedef CGAL::Seam_mesh<TriangleMesh, Seam_edge_map, Seam_vertex_map> Seam_mesh;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<Point_2> >::const_type
    Halfedge_uv_map;

  Unfolding_result result;
  result.method = result.requested_method = options.method;
  auto fail = [&](Unfolding_status status, const std::string& message) {
    internal::unfolding_failure(result, status, message);
    return result;
  };
  if(!internal::check_unfolding_input(tm, result))
    return result;

  // The Seam_mesh, and the components and boundaries of the faces glued along non-seam edges.
  Seam_edge_map seam_edges = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  Seam_vertex_map seam_vertices = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
  const std::size_t number_of_seam_edges = internal::mark_seam(tm, seam, seam_edges, seam_vertices);
  result.topology.components = internal::number_of_glued_components(tm, seam_edges);
  Seam_mesh seam_mesh(tm, seam_edges, seam_vertices);
  seam_mesh.set_seam_edges_number(static_cast<typename Seam_mesh::edges_size_type>(number_of_seam_edges));
  const auto border_halfedge = internal::measure_seam_mesh(seam_mesh, tm, result.topology);
  if(result.topology.components != 1)
    return fail(Unfolding_status::several_components, "the cut mesh has " +
                std::to_string(result.topology.components) + " connected components; one disk is needed");
  if(!result.topology.is_disk())
    return fail(Unfolding_status::not_a_disk, "the mesh cut along the seam is not a disk: Euler characteristic " +
                std::to_string(result.topology.euler_characteristic) + ", " +
                std::to_string(result.topology.boundaries) + " boundaries (a disk has 1 and 1)");

  Halfedge_uv_map halfedge_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), tm);
  internal::Seam_vertex_uv_map<Seam_mesh, Halfedge_uv_map> seam_uv{halfedge_uv};
  bool fixed_border = false;
  const int code = internal::parameterize_disk(seam_mesh, border_halfedge, seam_uv, options, fixed_border);
  result.parameterization_error_code = code;
  // A folded map: the policy decides (mean-value on the circle is one-to-one, so it is the fallback).
  auto fold = [&](const std::string& what) {
    const std::string reason = std::string("the ") + parameterization_method_name(options.method) +
                               " unfolding folds (" + what + ")";
    if(options.on_fold == Fold_policy::fall_back_to_mean_value && options.method != Parameterization_method::mean_value)
    {
      Unfolding_options fallback = options;
      fallback.method = Parameterization_method::mean_value;
      Unfolding_result again = unfold(tm, seam, uv, fallback);
      again.requested_method = options.method;
      again.fallback_reason = reason + "; mean-value was used instead";
      again.rejected_distortion = result.distortion;
      return again;
    }
    return fail(Unfolding_status::not_one_to_one, reason);
  };
  if(code == SMP::ERROR_NO_1_TO_1_MAPPING || code == SMP::ERROR_NON_CONVEX_BORDER)
    return fold(internal::smp_error_message(code));
  if(code != SMP::OK)
    return fail(internal::smp_status(code), internal::smp_error_message(code));

  // The UVs of every corner, checked finite, then measured before they are written to `uv`.
  Halfedge_uv_map corner_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), tm);
  if(!internal::read_corner_uvs(tm, seam_mesh, halfedge_uv, corner_uv,
                                fixed_border && options.rescale_to_unit_circle, result))
    return result;
  result.distortion = compute_distortion(tm, corner_uv);
  if(options.on_fold != Fold_policy::keep)
  {
    if(result.distortion.flipped_triangles > 0)
      return fold(std::to_string(result.distortion.flipped_triangles) + " flipped triangles");
    if(!fixed_border && !internal::has_simple_border(seam_mesh, border_halfedge, halfedge_uv))
      return fold("its border crosses itself");
  }
  for(face_descriptor f : faces(tm))
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      put(uv, h, get(corner_uv, h));
  result.status = Unfolding_status::ok;
  result.message = "success";
  return result;
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_UNFOLD_H
