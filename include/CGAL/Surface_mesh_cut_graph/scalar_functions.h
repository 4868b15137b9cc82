// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The scalar fields f : V -> R whose Reeb graph drives the cut-graph construction (paper, sections
// 2.1 and 3, Fig. 4): height, geodesic distance, integral geodesic distance, geodesic distance from
// curvature extrema, harmonic field, Laplacian eigenfunctions, and user fields.
//
// Conventions of every function here: the mesh comes first, the result is written into a writable
// vertex property map with a floating-point value type, package options come as an options struct,
// CGAL's own options (vertex_point_map, vertex_index_map) as a named-parameter pack last. Every
// function is deterministic (no random seeds: fixed start vectors; ties broken by vertex index), accepts meshes with
// boundary, and throws std::invalid_argument (bad input) or std::runtime_error (a numerical failure)
// with a message naming the problem. Vertex indices in options and messages are those of the vertex
// index map (`CGAL::get_initialized_vertex_index_map`), i.e. the order of `vertices(tm)` for
// `Surface_mesh` and for a freshly read `Polyhedron_3`.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_SCALAR_FUNCTIONS_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_SCALAR_FUNCTIONS_H

#include <CGAL/Surface_mesh_cut_graph/internal/Cotangent_laplacian.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_graph.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Heat_method.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Sparse_linear_solvers.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_SPECTRA
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#endif

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <functional>
#include <istream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphFunctions
/// @{

namespace internal {

/// The vertices of `tm` in the order of the vertex index map, after checking that the indices are
/// exactly 0..n-1.
template <class TriangleMesh, class VertexIndexMap>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertices_by_index(const TriangleMesh& tm, const VertexIndexMap& vim)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
  std::vector<vertex_descriptor> result(n);
  std::vector<bool> seen(n, false);
  for(vertex_descriptor v : vertices(tm))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if(i >= n || seen[i])
      throw std::invalid_argument("scalar function: the vertex index map is not a bijection onto 0.." +
                                  std::to_string(n == 0 ? 0 : n - 1));
    seen[i] = true;
    result[i] = v;
  }
  return result;
}

template <class TriangleMesh>
void check_scalar_function_input(const TriangleMesh& tm, const char* what)
{
  if(num_vertices(tm) == 0)
    throw std::invalid_argument(std::string(what) + ": the mesh has no vertex");
  if(num_faces(tm) == 0)
    throw std::invalid_argument(std::string(what) + ": the mesh has no face");
  if(!CGAL::is_triangle_mesh(tm))
    throw std::invalid_argument(std::string(what) + ": the mesh is not a triangle mesh "
                                "(triangulate it first, e.g. with CGAL::Polygon_mesh_processing::triangulate_faces)");
}

/// Dijkstra over the edge graph with Euclidean edge lengths; returns the distance of every vertex
/// (by index) from the sources. Cost O(n log n).
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
std::vector<double> edge_graph_distances(const TriangleMesh& tm, const VertexPointMap& vpm,
                                         const VertexIndexMap& vim,
                                         const std::vector<std::size_t>& sources)
{
  return Edge_graph(tm, vpm, vim, vertices_by_index(tm, vim)).distances(sources);
}

/// Index of the largest finite value (first one on ties).
inline std::size_t index_of_maximum(const std::vector<double>& values)
{
  std::size_t best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  for(std::size_t i = 0; i < values.size(); ++i)
    if(std::isfinite(values[i]) && values[i] > best_value) { best_value = values[i]; best = i; }
  return best;
}

/// Farthest-point sampling on the edge graph (Euclidean edge lengths): the first sample is the
/// vertex farthest from vertex 0, each next one the vertex farthest from the samples chosen so far
/// (ties: the smallest index; a vertex of a component without a sample counts as infinitely far,
/// so every component gets a sample before any gets a second). Returns min(count, n) distinct vertex
/// indices. Cost: one Dijkstra from vertex 0, then one per sample that only goes on where it brings
/// a vertex closer to the samples (the new sample's region of nearest vertices and its rim), so
/// about n log(count) vertex visits in all after the first two.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
std::vector<std::size_t> farthest_point_sampling(const TriangleMesh& tm, const VertexPointMap& vpm,
                                                 const VertexIndexMap& vim, std::size_t count)
{
  const Edge_graph graph(tm, vpm, vim, vertices_by_index(tm, vim));
  const std::size_t n = graph.number_of_vertices();
  std::size_t next = index_of_maximum(graph.distances({0}));
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> samples;
  while(samples.size() < (std::min)(count, n))
  {
    samples.push_back(next);
    graph.lower_distances({next}, nearest);
    nearest[next] = -1; // never chosen twice, even with zero-length edges
    next = 0;
    for(std::size_t i = 1; i < n; ++i) if(nearest[i] > nearest[next]) next = i; // infinity first
  }
  return samples;
}

/// Two far-apart vertices by a double sweep of Dijkstra on the edge graph: a is the farthest from
/// vertex 0, b the farthest from a. Cost: two Dijkstra runs.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
std::pair<std::size_t, std::size_t> far_apart_vertices(const TriangleMesh& tm, const VertexPointMap& vpm,
                                                       const VertexIndexMap& vim)
{
  const Edge_graph graph(tm, vpm, vim, vertices_by_index(tm, vim));
  const std::size_t a = index_of_maximum(graph.distances({0}));
  const std::size_t b = index_of_maximum(graph.distances({a}));
  return {a, b};
}

template <class TriangleMesh, class NamedParameters>
struct Scalar_function_maps
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vertex_point_map;
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh, NamedParameters>::const_type Vertex_index_map;

  Scalar_function_maps(const TriangleMesh& tm, const NamedParameters& np)
    : vpm(parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                       get_const_property_map(CGAL::vertex_point, tm))),
      vim(CGAL::get_initialized_vertex_index_map(tm, np))
  {}

  Vertex_point_map vpm;
  Vertex_index_map vim;
};

template <class TriangleMesh, class FunctionMap>
void write_by_index(const TriangleMesh& tm, const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& by_index,
                    const Eigen::VectorXd& values, FunctionMap fmap)
{
  typedef typename boost::property_traits<FunctionMap>::value_type Value;
  CGAL_USE(tm);
  for(std::size_t i = 0; i < by_index.size(); ++i) put(fmap, by_index[i], static_cast<Value>(values[Eigen::Index(i)]));
}

} // namespace internal

// -------------------------------------------------------------------------------------------------
// 1. Height function
// -------------------------------------------------------------------------------------------------

/// Options of `height_function()`.
struct Height_function_options
{
  /// Direction of the height (need not be unit; must not be zero). Unset: the principal axis of the
  /// vertex positions (eigenvector of the largest eigenvalue of their covariance), oriented so that
  /// its largest-magnitude component is positive.
  std::optional<std::array<double, 3> > direction;
};

/// The principal axis of the vertex positions of `tm` (unit vector; see `Height_function_options`).
/// Cost O(n). Precondition: `tm` has a vertex.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::array<double, 3> principal_axis(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  if(num_vertices(tm) == 0) throw std::invalid_argument("principal_axis: the mesh has no vertex");
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  // one pass; positions are taken relative to the first vertex so that the sums of squares do not
  // lose the spread to a large offset
  const internal::Vector3d origin = internal::to_vector3d(get(maps.vpm, *vertices(tm).begin()));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_of_squares = Eigen::Matrix3d::Zero();
  for(auto v : vertices(tm))
  {
    const internal::Vector3d p = internal::sub3(internal::to_vector3d(get(maps.vpm, v)), origin);
    const Eigen::Vector3d d(p[0], p[1], p[2]);
    sum += d;
    sum_of_squares.noalias() += d * d.transpose();
  }
  const double count = double(num_vertices(tm));
  const Eigen::Matrix3d covariance = sum_of_squares / count - (sum / count) * (sum / count).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d axis = solver.eigenvectors().col(2); // eigenvalues ascending
  int largest = 0;
  for(int i = 1; i < 3; ++i) if(std::abs(axis[i]) > std::abs(axis[largest]) + 1e-12) largest = i;
  if(axis[largest] < 0) axis = -axis;
  return {axis[0], axis[1], axis[2]};
}

/// Height function f(v) = <p(v), d> along a unit direction d (the given direction normalised, or the
/// principal axis of the vertices). Writes f into `fmap` and returns d. Cost O(n).
/// Throws std::invalid_argument for an empty mesh or a zero / non-finite direction.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `tm`}
///     \cgalParamType{a readable property map, key `vertex_descriptor`, value a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
std::array<double, 3> height_function(const TriangleMesh& tm, FunctionMap fmap,
                                      const Height_function_options& options = Height_function_options(),
                                      const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::property_traits<FunctionMap>::value_type Value;
  if(num_vertices(tm) == 0) throw std::invalid_argument("height_function: the mesh has no vertex");
  std::array<double, 3> d;
  if(options.direction)
  {
    d = *options.direction;
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if(!(length > 0) || !std::isfinite(length))
      throw std::invalid_argument("height_function: the direction is zero or not finite");
    for(double& c : d) c /= length;
  }
  else
    d = principal_axis(tm, np);
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  for(auto v : vertices(tm))
  {
    const internal::Vector3d p = internal::to_vector3d(get(maps.vpm, v));
    put(fmap, v, static_cast<Value>(p[0] * d[0] + p[1] * d[1] + p[2] * d[2]));
  }
  return d;
}

// -------------------------------------------------------------------------------------------------
// 2. Geodesic distance (heat method)
// -------------------------------------------------------------------------------------------------

namespace internal {
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_CHOLMOD
typedef CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double> > > Heat_method_solver;
#else
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Heat_method_solver;
#endif

/// Tag of the `Geodesic_distance_field` constructor for a field computed once (see there).
struct Single_field_tag {};
} // namespace internal

/// Which implementation of the heat method (Crane, Weischedel and Wardetzky 2013) computes geodesic
/// distances.
enum class Geodesic_distance_method
{
  /// `heat_method`; for a set of sources where its heat step breaks the discrete maximum principle
  /// (negative heat somewhere: slivers, obtuse triangles along a boundary), `cgal_intrinsic_delaunay`
  /// instead (built on first need, then kept), unless that fails too (underflow), in which case the
  /// package's result stands. Smooth meshes never pay for CGAL's precomputation.
  automatic,
  /// The package's own (internal/Heat_method.h) on the mesh as is: one symbolic analysis and two
  /// factorizations, a time step that cannot underflow, cost O(n) + two back-solves per source set.
  heat_method,
  /// CGAL's `Heat_method_3` on the intrinsic Delaunay triangulation: robust to slivers (negative
  /// cotangent weights), but two factorizations from scratch, underflow far from the sources on
  /// large meshes (t = h^2; reported as std::runtime_error), O(n x number of sources) per source set.
  cgal_intrinsic_delaunay,
  /// CGAL's `Heat_method_3` on the mesh as is (no degenerate faces allowed); same limits as above.
  cgal_direct
};

/// The names of the methods in enum order, as accepted by `parse_geodesic_distance_method`.
inline const std::vector<std::string>& geodesic_distance_method_names()
{
  static const std::vector<std::string> names = {"auto", "heat", "cgal-idt", "cgal-direct"};
  return names;
}

/// The name of `method` on the command line ("auto", "heat", "cgal-idt", "cgal-direct").
inline std::string to_string(Geodesic_distance_method method)
{
  return geodesic_distance_method_names()[std::size_t(method)];
}

/// The method named `name`, or nothing if it names none.
inline std::optional<Geodesic_distance_method> parse_geodesic_distance_method(const std::string& name)
{
  const std::vector<std::string>& names = geodesic_distance_method_names();
  for(std::size_t i = 0; i < names.size(); ++i)
    if(names[i] == name) return Geodesic_distance_method(i);
  return std::nullopt;
}

/// Options of the geodesic-distance functions.
///
/// `automatic` watches the maximum principle rather than the count of negative cotangent weights
/// (which `internal::Cotangent_laplacian_statistics` has) because the count misleads: the generated
/// plates of the tests and benchmarks have 15-18% negative weights, yet their heat stays positive
/// and the package's distances agree with CGAL's direct mode to 1e-5; CGAL's mech-holes-shark.off
/// (12%) and cheese.off (16%) get negative heat next to obtuse triangles and errors of 20-40%.
struct Geodesic_distance_options
{
  /// Which implementation computes the distances.
  Geodesic_distance_method method = Geodesic_distance_method::automatic;
  /// The package's method: use a second thread (TBB) for the symbolic analysis beside the other
  /// precomputation, and for one of the two factorizations: at once with the other one for
  /// simplicial factors (meshes below `internal::cholmod_supernodal_threshold` vertices), beside
  /// the first field's heat solve and gradients for supernodal ones (see
  /// `internal::Heat_method::factorize`); for a single field (`geodesic_distance_function`), the
  /// gradients beside the second factorization (`internal::Heat_method::single_field`). The
  /// results are the same either way; false keeps everything on the calling thread.
  bool parallel = true;
};

/// Geodesic distances from sets of source vertices by the heat method, with its precomputation done
/// once in the constructor and reused for every later set of sources; this is how several fields
/// share it (integral geodesic distance, curvature-extrema distance, a family of cut-graphs).
///
/// The implementation is chosen by `Geodesic_distance_options::method` (see
/// `Geodesic_distance_method`); the default runs the package's own heat method
/// (`internal::Heat_method`, which documents its time step, boundary conditions and shift) and falls
/// back to CGAL's intrinsic Delaunay mode for a set of sources whose heat is not positive.
/// Cost, package method: construction = cotangent Laplacian + one Dijkstra sweep + one symbolic
/// analysis + two numerical sparse Cholesky factorizations of the Laplacian's pattern (with
/// `Geodesic_distance_options::parallel`, above `internal::cholmod_supernodal_threshold` vertices,
/// the second one is made by the first `compute`, beside its heat solve: see
/// `internal::Heat_method::factorize`); `geodesic_distance_function` makes the two
/// factorizations into one factor's storage instead;
/// `compute` = two back-solves + O(n + number of sources). CGAL's modes: construction = two factorizations from
/// scratch (and, intrinsic Delaunay, edge flips); `compute` = two back-solves + O(n x number of
/// sources) (CGAL 5.5 takes the minimum over the sources vertex by vertex).
/// Precondition: a triangle mesh (checked: std::invalid_argument); distances are meaningful within
/// the connected components that hold a source only. The mesh must outlive this object and stay
/// unchanged. CGAL's modes throw std::runtime_error when their heat underflows (non-finite
/// distances, seen on 1M-vertex meshes); the package's method does not underflow.
template <class TriangleMesh,
          class VertexPointMap = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>
class Geodesic_distance_field
{
public:
  /// Vertex type of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  /// Prepares the fields on `tm` with its internal vertex points (see the next constructor).
  explicit Geodesic_distance_field(const TriangleMesh& tm,
                                   const Geodesic_distance_options& options = Geodesic_distance_options())
    : Geodesic_distance_field(tm, get(CGAL::vertex_point, tm), options)
  {}

  /// Prepares the fields on `tm` with the points of `vpm`: the factorizations of the chosen method, once
  /// for every later `compute()`. The mesh is kept by reference and must outlive the field.
  /// \throws std::invalid_argument if `tm` is not a triangle mesh.
  Geodesic_distance_field(const TriangleMesh& tm, VertexPointMap vpm,
                          const Geodesic_distance_options& options = Geodesic_distance_options())
    : Geodesic_distance_field(tm, vpm, options, false)
  {}

  /// For the package's functions that compute one field and drop the object (geodesic_distance_function,
  /// curvature_extrema_geodesic_function): the package's method then factors at the first `compute`,
  /// one matrix after the other into the same storage (`internal::Heat_method::single_field`), and
  /// the object serves that one `compute` only (a second throws std::logic_error).
  Geodesic_distance_field(const TriangleMesh& tm, VertexPointMap vpm, const Geodesic_distance_options& options,
                          internal::Single_field_tag)
    : Geodesic_distance_field(tm, vpm, options, true)
  {}

private:
  Geodesic_distance_field(const TriangleMesh& tm, VertexPointMap vpm, const Geodesic_distance_options& options,
                          bool single_field)
    : m_tm(tm), m_vpm(vpm), m_vim(CGAL::get_initialized_vertex_index_map(tm)),
      m_is_automatic(options.method == Geodesic_distance_method::automatic),
      m_method(m_is_automatic ? Geodesic_distance_method::heat_method : options.method),
      m_single_field(single_field)
  {
    internal::check_scalar_function_input(tm, "Geodesic_distance_field");
    internal::Serial_openmp_scope serial; // CGAL's modes factor with CHOLMOD too
    switch(m_method)
    {
      case Geodesic_distance_method::automatic: // resolved above
      case Geodesic_distance_method::heat_method:
        m_by_index = internal::vertices_by_index(tm, m_vim);
        m_own.reset(new internal::Heat_method(tm, vpm, m_vim, options.parallel));
        if(!m_single_field) m_own->factorize();
        break;
      case Geodesic_distance_method::cgal_intrinsic_delaunay:
        m_intrinsic_delaunay.reset(new Cgal_intrinsic_delaunay(tm, vpm));
        break;
      case Geodesic_distance_method::cgal_direct:
        m_direct.reset(new Cgal_direct(tm, vpm));
        break;
    }
  }

public:
  /// Writes into `dmap` the estimated geodesic distance from the nearest of `sources` (a range of
  /// vertex descriptors); the smallest value at a source is 0. Throws std::invalid_argument if
  /// `sources` is empty.
  template <class VertexRange, class DistanceMap>
  void compute(const VertexRange& sources, DistanceMap dmap)
  {
    internal::Serial_openmp_scope serial; // CGAL's modes factor with CHOLMOD too
    if(m_own)
    {
      std::vector<std::size_t> indices;
      for(vertex_descriptor v : sources) indices.push_back(static_cast<std::size_t>(get(m_vim, v)));
      if(indices.empty()) throw std::invalid_argument("geodesic distance: no source vertex given");
      std::size_t negative_heat = 0;
      if(m_single_field && m_single_field_used)
        throw std::logic_error("Geodesic_distance_field: a second compute() on a field made for one");
      m_single_field_used = m_single_field;
      const Eigen::VectorXd distances =
          m_single_field ? m_own->single_field(indices, &negative_heat) : m_own->distances(indices, &negative_heat);
      m_method = Geodesic_distance_method::heat_method;
      if(m_is_automatic && negative_heat > 0)
      {
        try
        {
          if(!m_intrinsic_delaunay) m_intrinsic_delaunay.reset(new Cgal_intrinsic_delaunay(m_tm, m_vpm));
          compute_with_cgal(*m_intrinsic_delaunay, sources, dmap);
          m_method = Geodesic_distance_method::cgal_intrinsic_delaunay;
          return;
        }
        catch(const std::exception&) {} // CGAL failed too (underflow, factorization): keep ours
      }
      internal::write_by_index(m_tm, m_by_index, distances, dmap);
    }
    else if(m_intrinsic_delaunay) compute_with_cgal(*m_intrinsic_delaunay, sources, dmap);
    else compute_with_cgal(*m_direct, sources, dmap);
  }

  /// Distance from one source vertex.
  template <class DistanceMap>
  void compute(vertex_descriptor source, DistanceMap dmap)
  {
    compute(std::vector<vertex_descriptor>(1, source), dmap);
  }

  /// Distances from each of `sources` on its own (a range of vertex descriptors; one field per
  /// source vertex), handed in order to `visit(k, dmap)`: k the position of the source in `sources`,
  /// `dmap` a readable vertex property map of that field, valid during the call only. Same values as
  /// `compute(sources[k], ...)` for each k, computed faster by the package's method: it solves for
  /// up to `fields_per_block(n)` sources at once (one traversal of each factor for the whole block,
  /// see `internal::Heat_method::distances`). CGAL's modes compute one field after the other.
  template <class VertexRange, class Visitor>
  void compute_each(const VertexRange& sources, const Visitor& visit)
  {
    if(m_single_field) throw std::logic_error("Geodesic_distance_field: compute_each() on a field made for one");
    const std::vector<vertex_descriptor> all(std::begin(sources), std::end(sources));
    if(!m_own)
    {
      std::vector<double> field(m_by_index.empty() ? std::size_t(num_vertices(m_tm)) : m_by_index.size());
      const auto dmap = boost::make_iterator_property_map(field.begin(), m_vim);
      for(std::size_t k = 0; k < all.size(); ++k) { compute(all[k], dmap); visit(k, dmap); }
      return;
    }
    internal::Serial_openmp_scope serial;
    const std::size_t block = fields_per_block(m_own->number_of_vertices());
    for(std::size_t first = 0; first < all.size(); first += block)
    {
      std::vector<std::vector<std::size_t> > sets;
      for(std::size_t k = first; k < (std::min)(all.size(), first + block); ++k)
        sets.push_back(std::vector<std::size_t>(1, static_cast<std::size_t>(get(m_vim, all[k]))));
      std::vector<std::size_t> negative_heat;
      Eigen::MatrixXd fields = m_own->distances(sets, negative_heat);
      for(std::size_t j = 0; j < sets.size(); ++j)
      {
        m_method = Geodesic_distance_method::heat_method;
        if(m_is_automatic && negative_heat[j] > 0)
        {
          // as compute() does: this source's field by CGAL's intrinsic Delaunay mode, if it succeeds
          std::vector<double> field(m_own->number_of_vertices());
          const auto dmap = boost::make_iterator_property_map(field.begin(), m_vim);
          try
          {
            if(!m_intrinsic_delaunay) m_intrinsic_delaunay.reset(new Cgal_intrinsic_delaunay(m_tm, m_vpm));
            compute_with_cgal(*m_intrinsic_delaunay, std::vector<vertex_descriptor>(1, all[first + j]), dmap);
            m_method = Geodesic_distance_method::cgal_intrinsic_delaunay;
            visit(first + j, dmap);
            continue;
          }
          catch(const std::exception&) {} // CGAL failed too: keep ours
        }
        visit(first + j, boost::make_iterator_property_map(fields.col(Eigen::Index(j)).data(), m_vim));
      }
    }
  }

  /// How many single-source fields `compute_each` solves at once on a mesh of n vertices: up to 16,
  /// and at most 4 million values per dense block (three such blocks are alive at once: 96 MB).
  static std::size_t fields_per_block(std::size_t n)
  {
    return (std::max)(std::size_t(1), (std::min)(std::size_t(16), std::size_t(4000000) / (std::max)(n, std::size_t(1))));
  }

  /// The method that computed the last field (never `automatic`: for it, `heat_method` or
  /// `cgal_intrinsic_delaunay`); before any `compute`, the one the constructor prepared.
  Geodesic_distance_method method() const { return m_method; }

  /// The mesh the fields are computed on.
  const TriangleMesh& triangle_mesh() const { return m_tm; }

private:
  typedef CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<
    TriangleMesh, CGAL::Heat_method_3::Intrinsic_Delaunay, VertexPointMap, internal::Heat_method_solver> Cgal_intrinsic_delaunay;
  typedef CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<
    TriangleMesh, CGAL::Heat_method_3::Direct, VertexPointMap, internal::Heat_method_solver> Cgal_direct;
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type Vertex_index_map;

  template <class Heat, class VertexRange, class DistanceMap>
  void compute_with_cgal(Heat& heat, const VertexRange& sources, DistanceMap dmap)
  {
    heat.clear_sources();
    std::size_t count = 0;
    for(vertex_descriptor v : sources) { heat.add_source(v); ++count; }
    if(count == 0) throw std::invalid_argument("geodesic distance: no source vertex given");
    heat.estimate_geodesic_distances(dmap);
    // CGAL 5.5 normalises the heat gradient face by face and divides by zero where the heat has
    // underflowed to exactly 0 (far from the sources on large or fine meshes, t = h^2); the NaNs
    // then spread through the Poisson solve. Report it instead of returning garbage.
    // (CGAL's minimum over the sources starts from DBL_MAX, which a NaN never replaces)
    std::size_t non_finite = 0;
    for(vertex_descriptor v : vertices(m_tm))
    {
      const double value = static_cast<double>(get(dmap, v));
      if(!std::isfinite(value) || value >= (std::numeric_limits<double>::max)()) ++non_finite;
    }
    if(non_finite > 0)
      throw std::runtime_error("geodesic distance: CGAL's heat method returned " + std::to_string(non_finite) + " of " +
                               std::to_string(num_vertices(m_tm)) + " distances that are not finite (its heat kernel "
                               "underflows far from the sources on this large or finely meshed surface; the "
                               "package's method, Geodesic_distance_method::heat_method, does not)");
  }

  const TriangleMesh& m_tm;
  VertexPointMap m_vpm;
  Vertex_index_map m_vim;
  bool m_is_automatic;
  Geodesic_distance_method m_method;
  std::vector<vertex_descriptor> m_by_index;
  std::unique_ptr<internal::Heat_method> m_own;
  std::unique_ptr<Cgal_intrinsic_delaunay> m_intrinsic_delaunay;
  std::unique_ptr<Cgal_direct> m_direct;
  bool m_single_field = false, m_single_field_used = false;
};

namespace internal {

template <class TriangleMesh, class VertexPointMap, class Body>
void with_geodesic_field(const TriangleMesh& tm, const VertexPointMap& vpm, const Geodesic_distance_options& options,
                         const Body& body)
{
  Geodesic_distance_field<TriangleMesh, VertexPointMap> field(tm, vpm, options, Single_field_tag());
  body(field);
}

template <class TriangleMesh, class VertexIndexMap>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertices_from_indices(const TriangleMesh& tm, const VertexIndexMap& vim, const std::vector<std::size_t>& indices,
                      const char* what)
{
  const auto by_index = vertices_by_index(tm, vim);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> result;
  for(std::size_t i : indices)
  {
    if(i >= by_index.size())
      throw std::invalid_argument(std::string(what) + ": vertex index " + std::to_string(i) +
                                  " is out of range (the mesh has " + std::to_string(by_index.size()) + " vertices)");
    result.push_back(by_index[i]);
  }
  return result;
}

} // namespace internal

/// Geodesic distance from the nearest of the given source vertices (heat method, see
/// `Geodesic_distance_field`, which to use instead when several fields share the precomputation).
/// Cost, package method: one symbolic analysis + two numerical factorizations, one after the other
/// into the same storage (`internal::Heat_method::single_field`: one factor's memory) + two
/// back-solves; CGAL's modes: a `Geodesic_distance_field` construction + two back-solves. Throws
/// std::invalid_argument if `sources` is empty or the mesh is not a triangle mesh.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `tm`}
///     \cgalParamType{a readable property map, key `vertex_descriptor`, value a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class VertexRange, class FunctionMap,
          class NamedParameters = parameters::Default_named_parameters>
void geodesic_distance_function(const TriangleMesh& tm, const VertexRange& sources, FunctionMap fmap,
                                const Geodesic_distance_options& options = Geodesic_distance_options(),
                                const NamedParameters& np = parameters::default_values())
{
  internal::check_scalar_function_input(tm, "geodesic_distance_function");
  if(std::begin(sources) == std::end(sources))
    throw std::invalid_argument("geodesic_distance_function: no source vertex given");
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  internal::with_geodesic_field(tm, maps.vpm, options, [&](auto& field) { field.compute(sources, fmap); });
}

// -------------------------------------------------------------------------------------------------
// 3. Integral geodesic distance (Hilaga et al. 2001)
// -------------------------------------------------------------------------------------------------

/// Options of `integral_geodesic_distance_function()`.
struct Integral_geodesic_distance_options
{
  /// Number of base vertices, chosen by farthest-point sampling (>= 1).
  std::size_t number_of_base_vertices = 16;
  /// How each base vertex's geodesic distance is computed.
  Geodesic_distance_options geodesic;
};

/// Integral geodesic distance mu(v) = sum_b g(v, b) over base vertices b spread by farthest-point
/// sampling (`internal::farthest_point_sampling` on the edge graph: the first base is the vertex
/// farthest from vertex 0, each next one maximises the edge-graph distance to the bases chosen so
/// far, as in Hilaga et al.), then normalised to [0, 1] by (mu - min) / (max - min) (0 everywhere if
/// mu is constant). Writes the field into `fmap`; returns the indices of the base vertices.
/// Cost: the sampling (about log(number_of_base_vertices) Dijkstra runs' worth, on a second thread
/// beside the rest with `options.geodesic.parallel` and TBB) + one heat-method precomputation (package method: one symbolic analysis + two numerical factorizations) + two
/// back-solves with up to 16 right-hand sides per 16 bases (`Geodesic_distance_field::compute_each`)
/// + O(n) per base.
/// Throws std::invalid_argument if number_of_base_vertices is 0 or the mesh is not a triangle mesh.
/// Precondition: a connected mesh (otherwise distances across components are meaningless).
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
std::vector<std::size_t>
integral_geodesic_distance_function(const TriangleMesh& tm, FunctionMap fmap,
                                    const Integral_geodesic_distance_options& options = Integral_geodesic_distance_options(),
                                    const NamedParameters& np = parameters::default_values())
{
  internal::check_scalar_function_input(tm, "integral_geodesic_distance_function");
  if(options.number_of_base_vertices == 0)
    throw std::invalid_argument("integral_geodesic_distance_function: number_of_base_vertices must be at least 1");
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  const auto by_index = internal::vertices_by_index(tm, maps.vim);
  // the sampling (Dijkstra, no BLAS) beside the field's precomputation
  std::vector<std::size_t> bases;
  std::unique_ptr<Geodesic_distance_field<TriangleMesh, typename decltype(maps)::Vertex_point_map> > field;
  internal::run_together(options.geodesic.parallel,
                         [&] { bases = internal::farthest_point_sampling(tm, maps.vpm, maps.vim, options.number_of_base_vertices); },
                         [&] { field.reset(new Geodesic_distance_field<TriangleMesh, typename decltype(maps)::Vertex_point_map>(
                                 tm, maps.vpm, options.geodesic)); });
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> base_vertices;
  for(std::size_t b : bases) base_vertices.push_back(by_index[b]);

  Eigen::VectorXd sum = Eigen::VectorXd::Zero(Eigen::Index(by_index.size()));
  field->compute_each(base_vertices, [&](std::size_t, const auto& dmap) {
    for(std::size_t i = 0; i < by_index.size(); ++i) sum[Eigen::Index(i)] += get(dmap, by_index[i]);
  });
  const double lo = sum.minCoeff(), hi = sum.maxCoeff();
  if(!std::isfinite(lo) || !std::isfinite(hi))
    throw std::runtime_error("integral_geodesic_distance_function: the heat method returned non-finite distances");
  if(hi > lo) sum = (sum.array() - lo) / (hi - lo);
  else sum.setZero();
  internal::write_by_index(tm, by_index, sum, fmap);
  return bases;
}

// -------------------------------------------------------------------------------------------------
// 4. Geodesic distance from curvature extrema (Mortara and Patanè 2002)
// -------------------------------------------------------------------------------------------------

/// Which discrete curvature (`Discrete_curvatures`) picks the extrema: the Gaussian or the mean curvature.
enum class Curvature_kind { gaussian, mean };

/// Options of `curvature_extrema_geodesic_function()`.
struct Curvature_extrema_options
{
  /// Which curvature's extrema are the sources.
  Curvature_kind curvature = Curvature_kind::gaussian;
  /// Only extrema whose |curvature| is at least this quantile (in [0, 1]) of |curvature| over the
  /// interior vertices are kept: a scale-free threshold.
  double quantile = 0.9;
  /// Keep at most this many extrema, those of largest |curvature| (0: keep all).
  std::size_t maximum_number_of_extrema = 0;
  /// How the geodesic distance from the extrema is computed.
  Geodesic_distance_options geodesic;
};

/// Per-vertex discrete curvatures, by vertex index.
struct Discrete_curvatures
{
  /// Angle defect / lumped area: (2 pi - sum of angles) / A at an interior vertex,
  /// (pi - sum of angles) / A at a boundary vertex (geodesic curvature of the border).
  std::vector<double> gaussian;
  /// Mean curvature H = <(L X)_v, n_v> / (2 A_v), L the cotangent stiffness matrix, X the positions,
  /// n_v the unit area-weighted normal (so 1 on a unit sphere with outward orientation). Meaningful at
  /// interior vertices only.
  std::vector<double> mean;
  /// Whether each vertex is on the border (its curvatures are then not meaningful).
  std::vector<bool> is_border;
};

/// Discrete Gaussian and mean curvatures (see `Discrete_curvatures`). Cost O(n).
/// Throws std::invalid_argument if the mesh is not a triangle mesh or a vertex has zero area.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Discrete_curvatures discrete_curvatures(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  internal::check_scalar_function_input(tm, "discrete_curvatures");
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  const auto by_index = internal::vertices_by_index(tm, maps.vim);
  const std::size_t n = by_index.size();
  const Eigen::VectorXd area = internal::lumped_vertex_areas(tm, maps.vpm, maps.vim);
  const internal::Sparse_matrix L = internal::cotangent_stiffness_matrix(tm, maps.vpm, maps.vim);
  Eigen::MatrixXd X(Eigen::Index(n), 3);
  for(std::size_t i = 0; i < n; ++i)
  {
    const internal::Vector3d p = internal::to_vector3d(get(maps.vpm, by_index[i]));
    X.row(Eigen::Index(i)) << p[0], p[1], p[2];
  }
  const Eigen::MatrixXd LX = L * X;

  std::vector<double> angle_sum(n, 0.);
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(Eigen::Index(n), 3);
  std::array<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, 3> hs;
  for(auto f : faces(tm))
  {
    const std::array<std::size_t, 3> id = internal::triangle_vertex_indices(tm, f, maps.vim, hs);
    internal::Vector3d p[3];
    for(int k = 0; k < 3; ++k) p[k] = internal::to_vector3d(get(maps.vpm, target(hs[k], tm)));
    const internal::Vector3d c = internal::cross3(internal::sub3(p[1], p[0]), internal::sub3(p[2], p[0]));
    for(int k = 0; k < 3; ++k)
    {
      const internal::Vector3d u = internal::sub3(p[(k + 1) % 3], p[k]), v = internal::sub3(p[(k + 2) % 3], p[k]);
      // atan2 is accurate for angles near 0 and pi, unlike acos of the normalised dot product
      angle_sum[id[k]] += std::atan2(internal::norm3(internal::cross3(u, v)), internal::dot3(u, v));
      normal.row(Eigen::Index(id[k])) += Eigen::RowVector3d(c[0], c[1], c[2]);
    }
  }
  Discrete_curvatures result;
  result.gaussian.resize(n);
  result.mean.resize(n);
  result.is_border.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!(area[Eigen::Index(i)] > 0))
      throw std::invalid_argument("discrete_curvatures: vertex " + std::to_string(i) +
                                  " has zero area (isolated, or only in degenerate faces)");
    result.is_border[i] = CGAL::is_border(by_index[i], tm) != boost::none;
    const double full = result.is_border[i] ? CGAL_PI : 2 * CGAL_PI;
    result.gaussian[i] = (full - angle_sum[i]) / area[Eigen::Index(i)];
    const double normal_length = normal.row(Eigen::Index(i)).norm();
    result.mean[i] = normal_length > 0 ? LX.row(Eigen::Index(i)).dot(normal.row(Eigen::Index(i))) /
                                             (2 * area[Eigen::Index(i)] * normal_length)
                                       : 0.;
  }
  return result;
}

/// Indices of the strict local extrema (maxima and minima, comparing (value, index) so ties cannot
/// hide an extremum or make two) of `options.curvature` among interior vertices, with |curvature| at
/// least the `options.quantile` quantile, largest |curvature| first. Cost O(n log n).
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<std::size_t> curvature_extrema(const TriangleMesh& tm,
                                           const Curvature_extrema_options& options = Curvature_extrema_options(),
                                           const NamedParameters& np = parameters::default_values())
{
  if(!(options.quantile >= 0 && options.quantile <= 1))
    throw std::invalid_argument("curvature_extrema: quantile must lie in [0, 1], got " + std::to_string(options.quantile));
  const Discrete_curvatures curvatures = discrete_curvatures(tm, np);
  const std::vector<double>& c = options.curvature == Curvature_kind::gaussian ? curvatures.gaussian : curvatures.mean;
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  const auto by_index = internal::vertices_by_index(tm, maps.vim);
  const std::size_t n = by_index.size();

  std::vector<double> magnitudes;
  for(std::size_t i = 0; i < n; ++i) if(!curvatures.is_border[i]) magnitudes.push_back(std::abs(c[i]));
  if(magnitudes.empty()) return {};
  std::sort(magnitudes.begin(), magnitudes.end());
  const double threshold = magnitudes[std::size_t(std::floor(options.quantile * double(magnitudes.size() - 1)))];

  std::vector<std::size_t> extrema;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(curvatures.is_border[i] || std::abs(c[i]) < threshold) continue;
    bool is_max = true, is_min = true;
    for(auto w : CGAL::vertices_around_target(halfedge(by_index[i], tm), tm))
    {
      const std::size_t j = static_cast<std::size_t>(get(maps.vim, w));
      const bool j_below = c[j] < c[i] || (c[j] == c[i] && j < i);
      if(j_below) is_min = false; else is_max = false;
    }
    if(is_max || is_min) extrema.push_back(i);
  }
  std::sort(extrema.begin(), extrema.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(c[a]) > std::abs(c[b]) || (std::abs(c[a]) == std::abs(c[b]) && a < b);
  });
  if(options.maximum_number_of_extrema > 0 && extrema.size() > options.maximum_number_of_extrema)
    extrema.resize(options.maximum_number_of_extrema);
  return extrema;
}

/// Geodesic distance from the curvature extrema of `curvature_extrema()` (the distance to the nearest
/// one). Writes the field into `fmap`; returns the extrema's indices.
/// Cost: O(n log n) + one heat-method precomputation (as `geodesic_distance_function`) + two back-solves + O(n + number of extrema)
/// (CGAL's modes: O(n x number of extrema), since CGAL 5.5 takes the minimum over the sources vertex
/// by vertex; with the tens of thousands of extrema of a noisy 1M-vertex mesh that ran for minutes).
/// Throws std::runtime_error if no extremum passes the threshold (lower `options.quantile`).
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
std::vector<std::size_t>
curvature_extrema_geodesic_function(const TriangleMesh& tm, FunctionMap fmap,
                                    const Curvature_extrema_options& options = Curvature_extrema_options(),
                                    const NamedParameters& np = parameters::default_values())
{
  internal::check_scalar_function_input(tm, "curvature_extrema_geodesic_function");
  const std::vector<std::size_t> extrema = curvature_extrema(tm, options, np);
  if(extrema.empty())
    throw std::runtime_error("curvature_extrema_geodesic_function: no curvature extremum above the " +
                             std::to_string(options.quantile) + " quantile (lower the quantile)");
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  const auto sources = internal::vertices_from_indices(tm, maps.vim, extrema, "curvature_extrema_geodesic_function");
  internal::with_geodesic_field(tm, maps.vpm, options.geodesic, [&](auto& field) { field.compute(sources, fmap); });
  return extrema;
}

// -------------------------------------------------------------------------------------------------
// 5. Harmonic field (Ni et al. 2004)
// -------------------------------------------------------------------------------------------------

/// Options of `harmonic_function()`.
struct Harmonic_function_options
{
  /// Indices of the vertices where f = 1 and where f = 0. Both empty: two far-apart vertices (double
  /// sweep of Dijkstra on the edge graph: the farthest vertex from vertex 0 gets 0, the farthest from
  /// that one gets 1). Otherwise both must be non-empty and disjoint.
  std::vector<std::size_t> maximum_vertices;
  /// See `maximum_vertices`.
  std::vector<std::size_t> minimum_vertices;
};

/// Harmonic field: L f = 0 at the free vertices (L the cotangent stiffness matrix, Pinkall and
/// Polthier 1993; natural Neumann condition on the boundary), f = 1 at the maximum and f = 0 at the
/// minimum vertices. Writes f into `fmap`. With non-negative cotangent weights (a Delaunay mesh) f
/// obeys the maximum principle; obtuse triangles can make it overshoot slightly.
/// Cost: one sparse Cholesky factorization of the free block + one back-solve.
/// Throws std::invalid_argument for bad constraints (one set empty, overlap, index out of range, or a
/// connected component without any constrained vertex; the message names a vertex) and
/// std::runtime_error if the factorization fails.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `tm`}
///     \cgalParamType{a readable property map, key `vertex_descriptor`, value a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the indices of the vertices, 0 to n - 1, which number the constrained vertices of the options}
///     \cgalParamType{a readable property map, key `vertex_descriptor`, value `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if there is one, else the order of `vertices(tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
void harmonic_function(const TriangleMesh& tm, FunctionMap fmap,
                       const Harmonic_function_options& options = Harmonic_function_options(),
                       const NamedParameters& np = parameters::default_values())
{
  internal::check_scalar_function_input(tm, "harmonic_function");
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  const auto by_index = internal::vertices_by_index(tm, maps.vim);
  const std::size_t n = by_index.size();
  std::vector<std::size_t> maxima = options.maximum_vertices, minima = options.minimum_vertices;
  if(maxima.empty() && minima.empty())
  {
    const std::pair<std::size_t, std::size_t> ab = internal::far_apart_vertices(tm, maps.vpm, maps.vim);
    if(ab.first == ab.second)
      throw std::invalid_argument("harmonic_function: cannot choose two distinct far-apart vertices");
    minima.push_back(ab.first);
    maxima.push_back(ab.second);
  }
  if(maxima.empty() || minima.empty())
    throw std::invalid_argument("harmonic_function: needs at least one maximum and one minimum vertex "
                                "(a harmonic field with a single constraint value is constant)");
  std::vector<bool> constrained(n, false);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(Eigen::Index(n));
  for(int pass = 0; pass < 2; ++pass)
    for(std::size_t i : pass == 0 ? maxima : minima)
    {
      if(i >= n)
        throw std::invalid_argument("harmonic_function: vertex index " + std::to_string(i) +
                                    " is out of range (the mesh has " + std::to_string(n) + " vertices)");
      if(constrained[i] && values[Eigen::Index(i)] != (pass == 0 ? 1. : 0.))
        throw std::invalid_argument("harmonic_function: vertex " + std::to_string(i) +
                                    " is both a maximum and a minimum constraint");
      constrained[i] = true;
      values[Eigen::Index(i)] = pass == 0 ? 1. : 0.;
    }
  const internal::Sparse_matrix L = internal::cotangent_stiffness_matrix(tm, maps.vpm, maps.vim);
  Eigen::VectorXd f = values;
  if(std::count(constrained.begin(), constrained.end(), true) < std::ptrdiff_t(n))
  {
    const internal::Dirichlet_problem problem(L, constrained);
    f = problem.solve(values);
  }
  internal::write_by_index(tm, by_index, f, fmap);
}

// -------------------------------------------------------------------------------------------------
// 6. Laplacian eigenfunctions (Dong et al. 2006)
// -------------------------------------------------------------------------------------------------

/// The eigen solvers of `laplacian_spectrum()`. Both work on the shift-inverted pencil: one sparse
/// Cholesky factorization of L - sigma M, then back-solves.
enum class Laplacian_eigen_method
{
  /// Block Krylov iteration with thick restarts (a block Lanczos process with full
  /// re-orthogonalization): each step back-solves a block of `block_size` vectors at once, which on
  /// a supernodal factor costs about two single back-solves for four vectors (the factor is read
  /// once). A block of b vectors finds every member of an eigenvalue of multiplicity up to b, so no
  /// verification run is needed. Default: fewer back-solves than Spectra's Lanczos below.
  block_krylov,
  /// Spectra's shift-invert Lanczos (`SymGEigsShiftSolver`), one vector per back-solve, with
  /// `extra_eigenpairs` and a deflated verification run for repeated eigenvalues. The reference
  /// method. Needs Spectra (`CGAL_SURFACE_MESH_CUT_GRAPH_HAS_SPECTRA`); without it
  /// `block_krylov` runs instead, with its default sizes.
  lanczos
};

/// Options of the Laplacian eigen solvers.
struct Laplacian_eigen_options
{
  /// Which eigen solver.
  Laplacian_eigen_method method = Laplacian_eigen_method::block_krylov;
  /// Block Krylov: vectors per block; 0: the number of pairs asked for + 2, within [4, 8]. It bounds
  /// the multiplicity of an eigenvalue that is surely found in full (the unit sphere's l-th
  /// eigenvalue has multiplicity 2l + 1). Wider blocks cost more per step than they save in steps.
  std::size_t block_size = 0;
  /// Lanczos: eigenpairs computed beyond those asked for (Lanczos can miss members of a repeated
  /// eigenvalue when it stops at exactly the requested number).
  std::size_t extra_eigenpairs = 3;
  /// Basis size before a restart. Lanczos: 0 means max(2 nev + 1, nev + 16), nev = requested +
  /// extra. Block Krylov: 0 means 12 blocks (at least 48 vectors). Capped by the number of vertices.
  std::size_t krylov_dimension = 0;
  /// Lanczos restarts, or block Krylov steps (one block back-solve each).
  std::size_t maximum_iterations = 1000;
  /// A pair (lambda, x) has converged when |(L - sigma M)^{-1} M x - nu x|_M <= tolerance * nu,
  /// nu = 1 / (lambda - sigma): the residual of the shift-inverted problem, as Spectra measures it.
  double tolerance = 1e-10;
  /// Lanczos: after the first run, deflate the pairs found and run again to catch members of
  /// repeated eigenvalues it missed (repeated until nothing new is found). Costs one more short run
  /// (about extra_eigenpairs + 17 back-solves); turn off only when the spectrum is known to be simple.
  bool verify_multiplicities = true;
};

/// The smallest eigenpairs of the generalized problem L x = lambda M x (cotangent stiffness L, lumped
/// mass M), ascending. Eigenvectors are M-orthonormal (x_i^T M x_j = delta_ij) and indexed by vertex
/// index; each is signed so that its largest-magnitude entry (lowest index on ties) is positive.
/// With or without boundary, lambda_1 = 0 with a constant eigenvector (Neumann condition on the border).
struct Laplacian_spectrum
{
  /// The eigenvalues, ascending.
  std::vector<double> eigenvalues;
  /// The eigenvectors, one per eigenvalue, by vertex index.
  std::vector<std::vector<double> > eigenvectors;
};

namespace internal {

/// y = (L - sigma M)^{-1} z through a sparse Cholesky factorization, the operation Spectra's
/// generalized shift-invert mode needs (it passes z = M x). With a deflation basis V (M-orthonormal
/// columns) it applies P (L - sigma M)^{-1} M P instead, P = I - V V^T M, whose spectrum is that of the
/// pencil restricted to the M-complement of V (V itself maps to 0): this is how eigenvalues that
/// Lanczos missed are looked for. The factorization is kept across solver runs.
class Shift_invert_operator
{
public:
  typedef double Scalar;
  Shift_invert_operator(const Sparse_matrix& L, const Sparse_matrix& M) : m_L(L), m_M(M) {}
  Eigen::Index rows() const { return m_L.rows(); }
  Eigen::Index cols() const { return m_L.cols(); }
  void set_shift(double sigma)
  {
    if(m_solver.is_factored() && sigma == m_sigma) return;
    const Sparse_matrix A = m_L - sigma * m_M;
    m_solver.compute(A);
    m_sigma = sigma;
  }
  void set_deflation(const Eigen::MatrixXd& V)
  {
    m_V = V;
    if(V.cols() == 0) m_MV.resize(0, 0);
    else m_MV = m_M * V;
  }
  void perform_op(const double* x_in, double* y_out) const
  {
    Eigen::Map<const Eigen::VectorXd> z(x_in, m_L.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, m_L.rows());
    if(m_V.cols() == 0) { y = m_solver.solve(Eigen::VectorXd(z)); return; }
    const Eigen::VectorXd projected = z - m_MV * (m_V.transpose() * z); // M P x from z = M x
    const Eigen::VectorXd solved = m_solver.solve(projected);
    y = solved - m_V * (m_MV.transpose() * solved);
  }

private:
  const Sparse_matrix& m_L;
  const Sparse_matrix& m_M;
  Symmetric_sparse_solver m_solver;
  double m_sigma = 0;
  Eigen::MatrixXd m_V, m_MV;
};

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_SPECTRA
/// One run of shift-invert Lanczos for the `nev` eigenpairs nearest sigma of the (deflated) pencil;
/// eigenvalues ascending, eigenvectors M-normalised.
inline std::pair<Eigen::VectorXd, Eigen::MatrixXd>
lanczos_run(Shift_invert_operator& op, const Sparse_matrix& M, double sigma, Eigen::Index nev, Eigen::Index ncv,
            const Laplacian_eigen_options& options)
{
  Spectra::SparseSymMatProd<double> mass_product(M);
  Spectra::SymGEigsShiftSolver<Shift_invert_operator, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert> solver(op, mass_product, nev, ncv, sigma);
  solver.init(); // fixed seed: deterministic
  const Eigen::Index converged = solver.compute(Spectra::SortRule::LargestMagn, Eigen::Index(options.maximum_iterations),
                                                options.tolerance, Spectra::SortRule::SmallestAlge);
  if(solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("laplacian_spectrum: the Lanczos iteration did not converge (" + std::to_string(converged) +
                             " of " + std::to_string(nev) + " eigenpairs); raise maximum_iterations or krylov_dimension");
  Eigen::MatrixXd vectors = solver.eigenvectors();
  for(Eigen::Index k = 0; k < vectors.cols(); ++k)
    vectors.col(k) /= std::sqrt(vectors.col(k).dot(M * vectors.col(k))); // Spectra's scaling is not documented
  return {solver.eigenvalues(), vectors};
}
#endif // CGAL_SURFACE_MESH_CUT_GRAPH_HAS_SPECTRA

/// A fixed pseudo-random value in [-1, 1) for entry (i, j) of a start block (splitmix64 of the
/// position): deterministic on every platform, unlike the standard distributions.
inline double start_block_entry(std::uint64_t i, std::uint64_t j)
{
  std::uint64_t z = i * 0x9E3779B97F4A7C15ull + (j + 1) * 0xD1B54A32D192ED03ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * (2. / 9007199254740992.) - 1.;
}

/// M-orthonormalizes the columns of W (M = diag(mass)) against the basis columns Q and among
/// themselves: W_in = Q C + W_out R with R upper triangular. Classical Gram-Schmidt against Q with
/// a second pass when a column loses most of its norm (the "twice is enough" rule), modified
/// Gram-Schmidt within the block. A column that falls into the span (an invariant subspace was
/// found) is replaced by a fresh start column, with R(c, c) = 0, so the block keeps its width.
inline void block_orthonormalize(const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::VectorXd& mass,
                                 Eigen::MatrixXd& W, Eigen::MatrixXd& C, Eigen::MatrixXd& R,
                                 std::uint64_t& fresh_columns)
{
  const Eigen::Index b = W.cols();
  auto m_norm = [&](const Eigen::VectorXd& x) { return std::sqrt(x.dot(mass.cwiseProduct(x))); };
  Eigen::VectorXd before(b);
  for(Eigen::Index c = 0; c < b; ++c) before[c] = m_norm(W.col(c));
  C = Eigen::MatrixXd::Zero(Q.cols(), b);
  R = Eigen::MatrixXd::Zero(b, b);
  for(int pass = 0; pass < 2 && Q.cols() > 0; ++pass)
  {
    const Eigen::MatrixXd coefficients = Q.transpose() * (W.array().colwise() * mass.array()).matrix();
    W.noalias() -= Q * coefficients;
    C += coefficients;
    bool lost = false;
    for(Eigen::Index c = 0; c < b; ++c) lost = lost || m_norm(W.col(c)) < 0.7 * before[c];
    if(!lost) break;
    for(Eigen::Index c = 0; c < b; ++c) before[c] = m_norm(W.col(c));
  }
  for(Eigen::Index c = 0; c < b; ++c)
  {
    bool fresh = false;
    for(int attempt = 0; attempt < 4; ++attempt)
    {
      const double start = m_norm(W.col(c));
      for(int pass = 0; pass < 2; ++pass)
        for(Eigen::Index d = 0; d < c; ++d)
        {
          const double r = W.col(d).dot(mass.cwiseProduct(W.col(c)));
          W.col(c) -= r * W.col(d);
          if(!fresh) R(d, c) += r;
        }
      const double norm = m_norm(W.col(c));
      if(norm > 1e-10 * start && norm > 0)
      {
        if(!fresh) R(c, c) = norm;
        W.col(c) /= norm;
        break;
      }
      // In the span: a fresh column, orthogonalized against Q and the block (twice).
      fresh = true;
      for(Eigen::Index i = 0; i < W.rows(); ++i) W(i, c) = start_block_entry(std::uint64_t(i), fresh_columns);
      ++fresh_columns;
      for(int pass = 0; pass < 2 && Q.cols() > 0; ++pass)
        W.col(c) -= Q * (Q.transpose() * mass.cwiseProduct(W.col(c)));
      if(attempt == 3) throw std::runtime_error("laplacian_spectrum: the block Krylov basis cannot be extended");
    }
  }
}

/// The `wanted` eigenpairs of L x = lambda M x nearest above sigma (M = diag(mass), L - sigma M
/// positive definite), by block Krylov iteration on T = (L - sigma M)^{-1} M with thick restarts.
/// T is self-adjoint for the M inner product, so with an M-orthonormal basis Q the block Arnoldi
/// relation T Q_k = Q_k H_k + Q_new E reduces to a symmetric H_k; its Ritz pairs (nu, y) give
/// x = Q_k y, lambda = sigma + 1/nu, and the residual |T x - nu x|_M = |E y| without a solve. A
/// restart keeps the best Ritz vectors and the newest block (a Krylov-Schur restart: the relation
/// holds with the Ritz values on the diagonal). Eigenvalues ascending, eigenvectors M-orthonormal.
inline std::pair<Eigen::VectorXd, Eigen::MatrixXd>
block_krylov_eigenpairs(const Sparse_matrix& L, const Eigen::VectorXd& mass, double sigma, Eigen::Index wanted,
                        const Laplacian_eigen_options& options)
{
  const Eigen::Index n = L.rows();
  const Eigen::Index b = options.block_size > 0 ? Eigen::Index(options.block_size)
                                                : (std::min)(Eigen::Index(8), (std::max)(Eigen::Index(4), wanted + 2));
  Eigen::Index max_columns = options.krylov_dimension > 0 ? Eigen::Index(options.krylov_dimension)
                                                          : (std::max)(Eigen::Index(48), 12 * b);
  if(max_columns < wanted + 3 * b)
    throw std::invalid_argument("laplacian_spectrum: krylov_dimension must be at least the pairs asked for + 3 blocks");
  if(n <= max_columns + b)
  {
    // Small meshes: the dense problem, M^{-1/2} L M^{-1/2} z = lambda z, x = M^{-1/2} z.
    const Eigen::VectorXd scale = mass.cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd S = scale.asDiagonal() * Eigen::MatrixXd(L) * scale.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(0.5 * (S + S.transpose()));
    if(dense.info() != Eigen::Success) throw std::runtime_error("laplacian_spectrum: the dense eigen solver failed");
    return {dense.eigenvalues().head(wanted), scale.asDiagonal() * dense.eigenvectors().leftCols(wanted)};
  }

  Symmetric_sparse_solver solver;
  solver.compute(L - sigma * diagonal_matrix(mass));

  Eigen::MatrixXd Q(n, max_columns);
  // H(:, 0:k) is the projection of T onto the first k basis columns, plus the rows of the block
  // that follows them (k + b rows).
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(max_columns + b, max_columns);
  std::uint64_t fresh_columns = std::uint64_t(b);
  Eigen::MatrixXd block(n, b), C, R;
  for(Eigen::Index j = 0; j < b; ++j)
    for(Eigen::Index i = 0; i < n; ++i) block(i, j) = start_block_entry(std::uint64_t(i), std::uint64_t(j));
  block_orthonormalize(Q.leftCols(0), mass, block, C, R, fresh_columns);
  Q.leftCols(b) = block;
  Eigen::Index columns = b; // the last block, Q(:, columns - b : columns), has no image yet

  for(std::size_t step = 0; step < options.maximum_iterations; ++step)
  {
    const Eigen::Index last = columns - b;
    Eigen::MatrixXd image = solver.solve(Eigen::MatrixXd(Q.middleCols(last, b).array().colwise() * mass.array()));
    block_orthonormalize(Q.leftCols(columns), mass, image, C, R, fresh_columns);
    H.block(0, last, columns, b) = C;
    H.block(columns, last, b, b) = R;

    const Eigen::Index k = columns;
    if(k < wanted)
    {
      Q.middleCols(k, b) = image;
      columns = k + b;
      continue;
    }
    const Eigen::MatrixXd projection = H.topLeftCorner(k, k);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(0.5 * (projection + projection.transpose()));
    if(ritz.info() != Eigen::Success) throw std::runtime_error("laplacian_spectrum: the Ritz eigenproblem failed");
    // nu = 1 / (lambda - sigma) > 0: the wanted pairs have the largest nu, i.e. the last columns.
    const Eigen::VectorXd nu = ritz.eigenvalues().reverse();
    const Eigen::MatrixXd Y = ritz.eigenvectors().rowwise().reverse();
    const Eigen::MatrixXd residuals = H.block(k, 0, b, k) * Y.leftCols(wanted);
    Eigen::Index converged = 0;
    while(converged < wanted && nu[converged] > 0 &&
          residuals.col(converged).norm() <= options.tolerance * nu[converged])
      ++converged;
    if(converged == wanted)
    {
      Eigen::VectorXd lambda(wanted);
      for(Eigen::Index i = 0; i < wanted; ++i) lambda[i] = sigma + 1. / nu[i];
      return {lambda, Q.leftCols(k) * Y.leftCols(wanted)};
    }
    if(k + b <= max_columns)
    {
      Q.middleCols(k, b) = image;
      columns = k + b;
      continue;
    }
    // Thick restart: keep the p best Ritz vectors and the newest block.
    const Eigen::Index p = (std::min)(k - b, (std::max)(wanted + b, k / 2));
    const Eigen::MatrixXd kept = Q.leftCols(k) * Y.leftCols(p);
    const Eigen::MatrixXd coupling = H.block(k, 0, b, k) * Y.leftCols(p);
    Q.leftCols(p) = kept;
    Q.middleCols(p, b) = image;
    H.setZero();
    for(Eigen::Index i = 0; i < p; ++i) H(i, i) = nu[i];
    H.block(p, 0, b, p) = coupling;
    columns = p + b;
  }
  throw std::runtime_error("laplacian_spectrum: the block Krylov iteration did not converge in " +
                           std::to_string(options.maximum_iterations) + " steps; raise maximum_iterations or krylov_dimension");
}

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_SPECTRA
/// Spectra's shift-invert Lanczos for the `wanted` smallest pairs, with the multiplicity
/// verification rounds of `Laplacian_eigen_options::verify_multiplicities`; ascending, M-normalised.
inline std::vector<std::pair<double, Eigen::VectorXd> >
lanczos_eigenpairs(const Sparse_matrix& L, const Sparse_matrix& M, double sigma, std::size_t wanted,
                   const Laplacian_eigen_options& options)
{
  const std::size_t n = std::size_t(L.rows());
  const Eigen::Index nev = Eigen::Index((std::min)(wanted + options.extra_eigenpairs, n - 1));
  Eigen::Index ncv = options.krylov_dimension > 0 ? Eigen::Index(options.krylov_dimension)
                                                  : (std::max)(2 * nev + 1, nev + 16);
  ncv = (std::min)(ncv, Eigen::Index(n));
  if(ncv <= nev)
    throw std::invalid_argument("laplacian_spectrum: krylov_dimension must exceed the number of eigenpairs computed");

  internal::Shift_invert_operator op(L, M);
  std::pair<Eigen::VectorXd, Eigen::MatrixXd> run = internal::lanczos_run(op, M, sigma, nev, ncv, options);
  std::vector<std::pair<double, Eigen::VectorXd> > pairs;
  for(Eigen::Index k = 0; k < run.first.size(); ++k) pairs.emplace_back(run.first[k], run.second.col(k));

  // Lanczos from one start vector may miss members of a repeated eigenvalue (exactly repeated ones on
  // symmetric meshes). Deflate what was found and look again below the largest wanted eigenvalue,
  // until nothing new turns up; each round finds at least one missing pair.
  for(std::size_t round = 0; options.verify_multiplicities && round <= wanted; ++round)
  {
    const std::size_t kept = (std::min)(wanted, pairs.size());
    const std::size_t remaining = n - kept;
    if(remaining < 2) break;
    Eigen::MatrixXd V(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(kept));
    for(std::size_t k = 0; k < kept; ++k) V.col(Eigen::Index(k)) = pairs[k].second;
    op.set_deflation(V);
    const std::size_t check_count = (std::min)(options.extra_eigenpairs + 1, remaining - 1);
    const Eigen::Index check_nev = static_cast<Eigen::Index>(check_count);
    const Eigen::Index check_ncv = (std::min)(Eigen::Index(remaining), (std::max)(2 * check_nev + 1, check_nev + 16));
    std::pair<Eigen::VectorXd, Eigen::MatrixXd> check = internal::lanczos_run(op, M, sigma, check_nev, check_ncv, options);
    op.set_deflation(Eigen::MatrixXd());
    const double largest_wanted = pairs[kept - 1].first;
    std::vector<std::pair<double, Eigen::VectorXd> > merged(pairs.begin(), pairs.begin() + std::ptrdiff_t(kept));
    bool found_missing = false;
    for(Eigen::Index k = 0; k < check.first.size(); ++k)
    {
      // a relative margin: a pair equal to largest_wanted only changes the basis of that eigenspace
      if(check.first[k] < largest_wanted - 1e-8 * (std::abs(largest_wanted) + 1e-300)) found_missing = true;
      merged.emplace_back(check.first[k], check.second.col(k));
    }
    if(!found_missing) break;
    std::stable_sort(merged.begin(), merged.end(),
                     [](const std::pair<double, Eigen::VectorXd>& a, const std::pair<double, Eigen::VectorXd>& b) { return a.first < b.first; });
    pairs.swap(merged);
  }
  return pairs;
}
#else
/// Built without Spectra: the block Krylov solver with its default sizes and the given tolerance
/// (the same pairs, to that tolerance); ascending, M-normalised.
inline std::vector<std::pair<double, Eigen::VectorXd> >
lanczos_eigenpairs(const Sparse_matrix& L, const Sparse_matrix& M, double sigma, std::size_t wanted,
                   const Laplacian_eigen_options& options)
{
  Laplacian_eigen_options block;
  block.tolerance = options.tolerance;
  const std::pair<Eigen::VectorXd, Eigen::MatrixXd> found =
      block_krylov_eigenpairs(L, Eigen::VectorXd(M.diagonal()), sigma, Eigen::Index(wanted), block);
  std::vector<std::pair<double, Eigen::VectorXd> > pairs;
  for(Eigen::Index k = 0; k < found.first.size(); ++k) pairs.emplace_back(found.first[k], found.second.col(k));
  return pairs;
}
#endif // CGAL_SURFACE_MESH_CUT_GRAPH_HAS_SPECTRA

} // namespace internal

/// The `number_of_eigenpairs` smallest eigenpairs of L x = lambda M x (see `Laplacian_spectrum`), by
/// shift-invert (shift sigma slightly negative, so that L - sigma M is positive definite) over one
/// sparse Cholesky factorization (CHOLMOD where available): block Krylov iteration by default,
/// Spectra's Lanczos on request (`Laplacian_eigen_options::method`).
/// Cost: one factorization, then for block Krylov one block back-solve per step (about 10 steps for
/// k = 2 at tolerance 1e-10 on the benchmark's plates, whatever their size), for Lanczos one
/// back-solve per Lanczos step plus a deflated verification run.
/// Throws std::invalid_argument for 0 pairs, too many pairs for the mesh, or a vertex of zero area;
/// std::runtime_error if the iteration does not converge.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Laplacian_spectrum laplacian_spectrum(const TriangleMesh& tm, std::size_t number_of_eigenpairs,
                                      const Laplacian_eigen_options& options = Laplacian_eigen_options(),
                                      const NamedParameters& np = parameters::default_values())
{
  internal::check_scalar_function_input(tm, "laplacian_spectrum");
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
  if(number_of_eigenpairs == 0)
    throw std::invalid_argument("laplacian_spectrum: ask for at least one eigenpair");
  if(number_of_eigenpairs + 1 > n)
    throw std::invalid_argument("laplacian_spectrum: " + std::to_string(number_of_eigenpairs) +
                                " eigenpairs asked for a mesh of " + std::to_string(n) + " vertices");
  (void)internal::vertices_by_index(tm, maps.vim); // checks the index map
  const internal::Sparse_matrix L = internal::cotangent_stiffness_matrix(tm, maps.vpm, maps.vim);
  const Eigen::VectorXd area = internal::lumped_vertex_areas(tm, maps.vpm, maps.vim);
  for(Eigen::Index i = 0; i < area.size(); ++i)
    if(!(area[i] > 0))
      throw std::invalid_argument("laplacian_spectrum: vertex " + std::to_string(i) +
                                  " has zero area (isolated, or only in degenerate faces)");
  const internal::Sparse_matrix M = internal::diagonal_matrix(area);

  // sigma: a millionth of the typical diagonal ratio L_ii / M_ii (~ 1 / h^2), scale-free; it keeps
  // L - sigma M well conditioned (~1e6 * n) while staying far below lambda_2 for moderate meshes.
  const double sigma = -1e-6 * L.diagonal().sum() / area.sum();
  std::vector<std::pair<double, Eigen::VectorXd> > pairs;
  if(options.method == Laplacian_eigen_method::block_krylov)
  {
    const std::pair<Eigen::VectorXd, Eigen::MatrixXd> found =
        internal::block_krylov_eigenpairs(L, area, sigma, Eigen::Index(number_of_eigenpairs), options);
    for(Eigen::Index k = 0; k < found.first.size(); ++k) pairs.emplace_back(found.first[k], found.second.col(k));
  }
  else
    pairs = internal::lanczos_eigenpairs(L, M, sigma, number_of_eigenpairs, options);
  if(pairs.size() < number_of_eigenpairs)
    throw std::runtime_error("laplacian_spectrum: fewer eigenpairs converged than asked for");

  Laplacian_spectrum result;
  for(std::size_t k = 0; k < number_of_eigenpairs; ++k)
  {
    Eigen::VectorXd x = pairs[k].second;
    Eigen::Index largest = 0;
    for(Eigen::Index i = 1; i < x.size(); ++i)
      if(std::abs(x[i]) > std::abs(x[largest]) * (1 + 1e-12)) largest = i;
    if(x[largest] < 0) x = -x;
    result.eigenvalues.push_back(pairs[k].first);
    result.eigenvectors.emplace_back(x.data(), x.data() + x.size());
  }
  return result;
}

/// Options of `laplacian_eigenfunction()`.
struct Laplacian_eigenfunction_options
{
  /// Which eigenfunction, counted from 1 in ascending eigenvalue order: 1 is the constant, 2 the
  /// Fiedler vector (default).
  std::size_t k = 2;
  /// The eigen solver and its options.
  Laplacian_eigen_options solver;
};

/// The k-th eigenfunction of L x = lambda M x (see `laplacian_spectrum`, which computes several k at
/// once). Writes it into `fmap` and returns lambda_k. Same cost and errors as `laplacian_spectrum`,
/// plus std::invalid_argument for k = 0.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
double laplacian_eigenfunction(const TriangleMesh& tm, FunctionMap fmap,
                               const Laplacian_eigenfunction_options& options = Laplacian_eigenfunction_options(),
                               const NamedParameters& np = parameters::default_values())
{
  if(options.k == 0)
    throw std::invalid_argument("laplacian_eigenfunction: k counts from 1 (1 = constant, 2 = Fiedler vector)");
  const Laplacian_spectrum spectrum = laplacian_spectrum(tm, options.k, options.solver, np);
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);
  const auto by_index = internal::vertices_by_index(tm, maps.vim);
  const std::vector<double>& x = spectrum.eigenvectors.back();
  internal::write_by_index(tm, by_index, Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size())), fmap);
  return spectrum.eigenvalues.back();
}

// -------------------------------------------------------------------------------------------------
// 7. User fields
// -------------------------------------------------------------------------------------------------

/// Checks a user field: every value finite. Throws std::invalid_argument naming the first bad vertex
/// (by index). Cost O(n). Any readable vertex property map is a scalar field; nothing to compute.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
void check_scalar_function(const TriangleMesh& tm, const FunctionMap& fmap,
                           const NamedParameters& np = parameters::default_values())
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for(auto v : vertices(tm))
    if(!std::isfinite(static_cast<double>(get(fmap, v))))
      throw std::invalid_argument("scalar function: the value at vertex " + std::to_string(get(vim, v)) + " is not finite");
}

/// Reads one value per vertex (in vertex-index order) from a text stream: numbers separated by white
/// space; '#' starts a comment that runs to the end of the line. Writes them into `fmap`.
/// Throws std::invalid_argument naming the line and the token for a non-number or a non-finite
/// value, and the two counts when the number of values differs from the number of vertices.
/// `source_name` is used in messages. Cost O(n).
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
void read_scalar_function(const TriangleMesh& tm, std::istream& input, FunctionMap fmap,
                          const std::string& source_name = "input",
                          const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::property_traits<FunctionMap>::value_type Value;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto by_index = internal::vertices_by_index(tm, vim);
  std::vector<double> values;
  values.reserve(by_index.size());
  std::string line;
  std::size_t line_number = 0;
  while(std::getline(input, line))
  {
    ++line_number;
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    std::istringstream tokens(line);
    std::string token;
    while(tokens >> token)
    {
      std::size_t used = 0;
      double value = 0;
      bool ok = true;
      try { value = std::stod(token, &used); } catch(const std::exception&) { ok = false; }
      if(!ok || used != token.size())
        throw std::invalid_argument(source_name + ", line " + std::to_string(line_number) + ": '" + token +
                                    "' is not a number");
      if(!std::isfinite(value))
        throw std::invalid_argument(source_name + ", line " + std::to_string(line_number) + ": '" + token +
                                    "' is not a finite number");
      values.push_back(value);
    }
  }
  if(input.bad())
    throw std::invalid_argument(source_name + ": read error");
  if(values.size() != by_index.size())
    throw std::invalid_argument(source_name + " has " + std::to_string(values.size()) + " values, but the mesh has " +
                                std::to_string(by_index.size()) + " vertices (one value per vertex expected)");
  for(std::size_t i = 0; i < values.size(); ++i) put(fmap, by_index[i], static_cast<Value>(values[i]));
}

/// `read_scalar_function` from a file; throws std::invalid_argument if it cannot be opened.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index of each vertex, 0 to n - 1, which numbers the vertices in the options, the results and the messages}
///     \cgalParamType{a readable vertex property map whose value type is `std::size_t`}
///     \cgalParamDefault{the internal vertex index map if the mesh has one, else the order of `vertices(mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
void read_scalar_function(const TriangleMesh& tm, const std::string& path, FunctionMap fmap,
                          const NamedParameters& np = parameters::default_values())
{
  std::ifstream input(path);
  if(!input)
    throw std::invalid_argument("cannot open the scalar function file '" + path + "'");
  read_scalar_function(tm, input, fmap, "'" + path + "'", np);
}

// -------------------------------------------------------------------------------------------------
// Choosing a field by name (command line, pipelines)
// -------------------------------------------------------------------------------------------------

/// The scalar fields by name, for a field chosen at run time (the `cut_graph` program's `--function`).
enum class Scalar_function_kind { height, geodesic, integral_geodesic, curvature_geodesic, harmonic, eigen, file };

/// The names accepted by `parse_scalar_function_kind`, in enum order.
inline const std::vector<std::string>& scalar_function_kind_names()
{
  static const std::vector<std::string> names = {"height", "geodesic", "integral-geodesic", "curvature-geodesic",
                                                 "harmonic", "eigen", "file"};
  return names;
}

/// The name of `kind`, as `scalar_function_kind_names()` lists it.
inline std::string to_string(Scalar_function_kind kind)
{
  return scalar_function_kind_names()[std::size_t(kind)];
}

/// The kind named `name`; throws std::invalid_argument listing the valid names.
inline Scalar_function_kind parse_scalar_function_kind(const std::string& name)
{
  const std::vector<std::string>& names = scalar_function_kind_names();
  for(std::size_t i = 0; i < names.size(); ++i)
    if(names[i] == name) return Scalar_function_kind(i);
  std::string list;
  for(const std::string& s : names) list += (list.empty() ? "" : ", ") + s;
  throw std::invalid_argument("unknown scalar function '" + name + "' (expected one of: " + list + ")");
}

/// Usage text of the `KIND[:ARGS]` syntax of `compute_scalar_function`.
inline std::string scalar_function_syntax()
{
  return "height[:X,Y,Z]            height along a direction (default: principal axis)\n"
         "geodesic[:I[,J...]]       geodesic distance from vertices I, J... (default: a far-apart vertex)\n"
         "integral-geodesic[:N]     integral geodesic distance over N base vertices (default 16)\n"
         "curvature-geodesic[:gaussian|mean[,Q]]  geodesic distance from curvature extrema above quantile Q (default 0.9)\n"
         "  the three geodesic kinds take an optional last ':METHOD', one of auto (default: the package's\n"
         "  heat method, CGAL's intrinsic Delaunay one where the heat is not positive), heat, cgal-idt,\n"
         "  cgal-direct; e.g. geodesic:0:cgal-idt, integral-geodesic:cgal-direct\n"
         "harmonic[:MAX,MIN]        harmonic field, 1 at vertex MAX and 0 at MIN (default: two far-apart vertices)\n"
         "eigen[:K]                 K-th Laplacian eigenfunction (default 2, the Fiedler vector)\n"
         "file:PATH                 one value per vertex read from PATH\n";
}

namespace internal {

inline std::vector<std::string> split_arguments(const std::string& arguments)
{
  std::vector<std::string> parts;
  if(arguments.empty()) return parts;
  std::string part;
  std::istringstream stream(arguments);
  while(std::getline(stream, part, ',')) parts.push_back(part);
  if(arguments.back() == ',') parts.push_back("");
  return parts;
}

inline double parse_double_argument(const std::string& text, const std::string& spec)
{
  std::size_t used = 0;
  double value = 0;
  try { value = std::stod(text, &used); } catch(const std::exception&) { used = 0; }
  if(text.empty() || used != text.size() || !std::isfinite(value))
    throw std::invalid_argument("scalar function '" + spec + "': '" + text + "' is not a number");
  return value;
}

inline std::size_t parse_index_argument(const std::string& text, const std::string& spec)
{
  if(text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("scalar function '" + spec + "': '" + text + "' is not a non-negative integer");
  try { return static_cast<std::size_t>(std::stoull(text)); }
  catch(const std::exception&) {
    throw std::invalid_argument("scalar function '" + spec + "': '" + text + "' is too large");
  }
}

} // namespace internal

/// Computes the field named by `specification`, of the form `KIND[:ARGS]` (see
/// `scalar_function_syntax()`; vertex indices as in the vertex index map), into `fmap`.
/// Throws std::invalid_argument with a message for an unknown kind or bad arguments, and whatever the
/// chosen function throws. Cost: that of the chosen function.
template <class TriangleMesh, class FunctionMap, class NamedParameters = parameters::Default_named_parameters>
void compute_scalar_function(const TriangleMesh& tm, const std::string& specification, FunctionMap fmap,
                             const NamedParameters& np = parameters::default_values())
{
  const std::size_t colon = specification.find(':');
  const std::string name = specification.substr(0, colon);
  std::string arguments = colon == std::string::npos ? std::string() : specification.substr(colon + 1);
  bool has_arguments = colon != std::string::npos;
  const Scalar_function_kind kind = parse_scalar_function_kind(name);
  // the geodesic kinds take an optional last segment ":METHOD" (KIND:METHOD or KIND:ARGS:METHOD)
  Geodesic_distance_options geodesic;
  if(has_arguments && (kind == Scalar_function_kind::geodesic || kind == Scalar_function_kind::integral_geodesic ||
                       kind == Scalar_function_kind::curvature_geodesic))
  {
    const std::size_t last = arguments.rfind(':');
    const std::string tail = last == std::string::npos ? arguments : arguments.substr(last + 1);
    if(const std::optional<Geodesic_distance_method> method = parse_geodesic_distance_method(tail))
    {
      geodesic.method = *method;
      has_arguments = last != std::string::npos;
      arguments = has_arguments ? arguments.substr(0, last) : std::string();
    }
    else if(last != std::string::npos)
    {
      std::string list;
      for(const std::string& m : geodesic_distance_method_names()) list += (list.empty() ? "" : ", ") + m;
      throw std::invalid_argument("scalar function '" + specification + "': unknown geodesic method '" + tail +
                                  "' (expected one of: " + list + ")");
    }
  }
  // file paths may contain commas: do not split them
  const std::vector<std::string> args = kind == Scalar_function_kind::file ? std::vector<std::string>()
                                                                           : internal::split_arguments(arguments);
  if(has_arguments && kind != Scalar_function_kind::file && args.empty())
    throw std::invalid_argument("scalar function '" + specification + "': empty argument list after ':'");
  auto expect_count = [&](std::size_t low, std::size_t high, const char* what) {
    if(args.size() < low || args.size() > high)
      throw std::invalid_argument("scalar function '" + specification + "': expected " + what + ", got " +
                                  std::to_string(args.size()) + " argument(s)");
  };
  const internal::Scalar_function_maps<TriangleMesh, NamedParameters> maps(tm, np);

  switch(kind)
  {
    case Scalar_function_kind::height: {
      Height_function_options options;
      if(has_arguments)
      {
        expect_count(3, 3, "three direction components X,Y,Z");
        options.direction = std::array<double, 3>{internal::parse_double_argument(args[0], specification),
                                                  internal::parse_double_argument(args[1], specification),
                                                  internal::parse_double_argument(args[2], specification)};
      }
      height_function(tm, fmap, options, np);
      return;
    }
    case Scalar_function_kind::geodesic: {
      internal::check_scalar_function_input(tm, "geodesic distance");
      std::vector<std::size_t> indices;
      for(const std::string& a : args) indices.push_back(internal::parse_index_argument(a, specification));
      if(indices.empty()) indices.push_back(internal::far_apart_vertices(tm, maps.vpm, maps.vim).first);
      geodesic_distance_function(tm, internal::vertices_from_indices(tm, maps.vim, indices, "geodesic distance"), fmap,
                                 geodesic, np);
      return;
    }
    case Scalar_function_kind::integral_geodesic: {
      Integral_geodesic_distance_options options;
      options.geodesic = geodesic;
      if(has_arguments)
      {
        expect_count(1, 1, "the number of base vertices N");
        options.number_of_base_vertices = internal::parse_index_argument(args[0], specification);
        if(options.number_of_base_vertices == 0)
          throw std::invalid_argument("scalar function '" + specification + "': the number of base vertices must be at least 1");
      }
      integral_geodesic_distance_function(tm, fmap, options, np);
      return;
    }
    case Scalar_function_kind::curvature_geodesic: {
      Curvature_extrema_options options;
      options.geodesic = geodesic;
      if(has_arguments)
      {
        expect_count(1, 2, "gaussian|mean[,QUANTILE]");
        if(args[0] == "gaussian") options.curvature = Curvature_kind::gaussian;
        else if(args[0] == "mean") options.curvature = Curvature_kind::mean;
        else throw std::invalid_argument("scalar function '" + specification + "': curvature must be 'gaussian' or 'mean', got '" + args[0] + "'");
        if(args.size() == 2)
        {
          options.quantile = internal::parse_double_argument(args[1], specification);
          if(options.quantile < 0 || options.quantile > 1)
            throw std::invalid_argument("scalar function '" + specification + "': the quantile must lie in [0, 1]");
        }
      }
      curvature_extrema_geodesic_function(tm, fmap, options, np);
      return;
    }
    case Scalar_function_kind::harmonic: {
      Harmonic_function_options options;
      if(has_arguments)
      {
        expect_count(2, 2, "two vertex indices MAX,MIN");
        options.maximum_vertices.push_back(internal::parse_index_argument(args[0], specification));
        options.minimum_vertices.push_back(internal::parse_index_argument(args[1], specification));
      }
      harmonic_function(tm, fmap, options, np);
      return;
    }
    case Scalar_function_kind::eigen: {
      Laplacian_eigenfunction_options options;
      if(has_arguments)
      {
        expect_count(1, 1, "the eigenfunction number K");
        options.k = internal::parse_index_argument(args[0], specification);
        if(options.k == 0)
          throw std::invalid_argument("scalar function '" + specification + "': K counts from 1 (2 = Fiedler vector)");
      }
      laplacian_eigenfunction(tm, fmap, options, np);
      return;
    }
    case Scalar_function_kind::file: {
      if(arguments.empty())
        throw std::invalid_argument("scalar function '" + specification + "': expected file:PATH");
      read_scalar_function(tm, arguments, fmap, np);
      return;
    }
  }
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_SCALAR_FUNCTIONS_H
