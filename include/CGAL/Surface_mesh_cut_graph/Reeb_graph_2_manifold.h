// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_REEB_GRAPH_2_MANIFOLD_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_REEB_GRAPH_2_MANIFOLD_H

#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Iso_contours.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Union_find.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Kernel_traits.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphReeb
/// @{

/// Options of `Reeb_graph_2_manifold`.
struct Reeb_graph_options
{
  /// Number of uniformly spaced levels in the open range (min f, max f); ignored when `levels` is
  /// not empty. A default level that equals f at a vertex is moved half-way to the next larger
  /// value of f, so that default contours never touch a vertex geometrically.
  std::size_t number_of_levels = 16;
  /// Explicit levels (any order, duplicates removed); they override `number_of_levels`.
  std::vector<double> levels;
  /// Add levels inside strips of positive genus until none is left (section 2.1 of the paper).
  bool refine = true;
  /// Maximal number of refinement passes; each pass rebuilds the graph in O(n + m).
  std::size_t maximum_refinements = 64;
  /// Maximal number of levels added to one strip in one pass (at quantiles of its vertex values).
  std::size_t levels_per_refinement = 4;
};

/// \brief The Reeb graph R_G of a scalar field f on a triangle mesh, by slicing f at a finite set of
/// levels (section 2.1 of Patanè, Spagnuolo, Falcidieno, "Families of cut-graphs for bordered meshes
/// with arbitrary genus"; the discretisation of Biasotti 2004).
///
/// Model.
/// - Levels a_0 < ... < a_{L-1}. The tie rule is a symbolic perturbation: vertex v is above a_j iff
///   f(v) >= a_j (the level is a_j - epsilon), so a contour never passes through a vertex
///   combinatorially (see `internal/Iso_contours.h`).
/// - Intervals: interval i is [a_{i-1}, a_i) with a_{-1} = -infinity and a_L = +infinity
///   (interval 0 lies below the first level, interval L above the last one).
/// - Every connected component of the iso-contour f^{-1}(a_j) is a *contour node*: a closed loop or
///   an open arc from a border edge to a border edge, stored as a `Surface_curve` with its length.
/// - A *strip* is a connected component of the region of the mesh whose f lies in one interval. Its
///   boundary is made of the contours that bound it from below or from above (and of pieces of the
///   mesh border). A strip that touches exactly two contours is one *arc* between them. A strip that
///   touches one contour (it holds a minimum or a maximum), none (a component of the mesh that no
///   level crosses) or three or more (it holds saddles) is a *critical region*: it gets a *strip
///   node* of its own (no contour; its centroid is the centroid of its vertices) joined by one arc to
///   each of its contours. So contour nodes have degree 2 (internal), strip nodes of one contour are
///   terminal, strip nodes of three or more contours are branching.
/// - Arcs go upwards in f: the source is the lower end (for a strip node, its contours below it are
///   sources and those above are targets; two contours at one level: the lower node index first).
/// - Topological correctness: the genus of every strip is computed with the Euler formula on its
///   complex of (face, interval) pieces; a strip of genus > 0 hides a handle between two levels, and
///   levels are added inside it (between distinct values of f at its vertices) until no strip of
///   positive genus is left. Then Proposition 1 holds: the graph has exactly g independent loops on
///   a closed connected mesh of genus g, and between g and 2g + b - 1 with b >= 1 boundaries. A strip
///   whose vertices all have the same value of f (a plateau carrying genus) cannot be split by any
///   level: it is reported by `number_of_unresolved_strips()`.
/// - Several connected components are allowed: each one gets its own part of the graph, and
///   `number_of_loops()` is the sum over components. Isolated vertices are ignored.
///
/// Cost: O(n log L + m) per pass (n the size of the mesh, L the number of levels, m the number of
/// contour points and of (face, interval) pieces): a binary search per vertex, a union-find over the
/// pieces, and a few linear passes over flat arrays (no sort of the vertices, no associative
/// container); refinement repeats the pass (0 to 3 times on CGAL's data set with 16 levels), and sorts
/// only the values of the vertices of the strips it splits. This is within the paper's
/// O(n log n + m).
///
/// Vertices are numbered 0..n-1 in the order of `vertices(tm)` (`value(i)` is f at vertex i).
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \tparam VertexScalarMap a readable property map from vertices to a number type convertible to double.
/// \tparam VertexPointMap a readable property map from vertices to points (default: the internal one).
template <class TriangleMesh, class VertexScalarMap,
          class VertexPointMap = typename CGAL::GetVertexPointMap<TriangleMesh>::const_type>
class Reeb_graph_2_manifold
{
public:
  /// The graph traits of the mesh.
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  /// Vertex type of the mesh.
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  /// Halfedge type of the mesh.
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  /// Face type of the mesh.
  typedef typename Graph_traits::face_descriptor face_descriptor;
  /// Point type of the vertex point map.
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;

  /// An index that is not set (no strip, no node).
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  /// Classification of a node by its degree d (section 2.1): terminal (d <= 1), internal (d = 2),
  /// branching (d >= 3).
  enum class Node_kind { terminal, internal, branching };

  /// A node of the graph: a contour (a connected component of a level set) or the strip node of a critical
  /// region.
  struct Node
  {
    /// Whether the node is a contour node (`true`) or a strip node (`false`).
    bool has_contour = false;              // a contour node (true) or a strip node (false)
    /// The contour, as a curve over the edges of the mesh; empty for a strip node.
    Surface_curve<TriangleMesh> contour;   // empty for a strip node
    /// A contour node's level; a strip node's height in f: the lowest value of its strip for a minimum
    /// region, the highest for a maximum region, the middle of the range otherwise.
    double level = 0.;                     // contour: its level; strip node: see `Strip::node`
    /// A contour node's index in `levels()`; a strip node's interval index.
    std::size_t level_index = 0;           // contour: index of its level; strip node: interval index
    /// 3D length of the contour (0 for a strip node).
    double length = 0.;                    // 3D length of the contour (0 for strip nodes)
    /// Whether the contour is a closed loop (`true`) or an open arc from border edge to border edge.
    bool is_closed = false;                // closed loop (true) or open arc ending on border edges
    /// The length-weighted centroid of the contour, or the centroid of the strip's vertices.
    Point_3 centroid;                      // length-weighted centroid of the contour, or of the strip's vertices
    /// The node's kind, from its degree.
    Node_kind kind = Node_kind::terminal;
    /// The number of arcs at the node.
    std::size_t degree = 0;
    /// A strip node's strip; `none` for a contour node.
    std::size_t strip = none;              // strip node: its strip
    /// A contour node's strip below it (interval `level_index`).
    std::size_t strip_below = none;        // contour node: the strip below it (interval level_index)
    /// A contour node's strip above it (interval `level_index + 1`).
    std::size_t strip_above = none;        // contour node: the strip above it (interval level_index + 1)
  };

  /// An arc of the graph: a strip between two contours, or the link of a strip node to one of its contours.
  struct Arc
  {
    ///@{
    /// The node indices of the ends, `source` the lower one in f.
    std::size_t source = 0, target = 0;    // node indices, source lower in f
    ///@}
    /// The strip that the arc runs through.
    std::size_t strip = 0;                 // the strip the arc runs through
  };

  /// A connected component of the part of the mesh where f lies in one interval between consecutive levels.
  struct Strip
  {
    /// The interval index i: between `levels()[i - 1]` and `levels()[i]`.
    std::size_t level_index = 0;           // interval index: between levels[i-1] and levels[i]
    /// The faces that meet the strip (a face crossed by a level belongs to several strips).
    std::vector<face_descriptor> faces;    // faces meeting this strip
    /// The genus of the strip, from the Euler formula; positive when a handle hides between two levels.
    int genus = 0;
    /// The Euler characteristic of the strip as a surface with boundary.
    long euler_characteristic = 0;         // of the strip as a surface with boundary
    /// The boundary cycles of the strip (contours and pieces of the mesh border).
    std::size_t number_of_boundary_cycles = 0;
    /// The mesh vertices inside the strip.
    std::size_t number_of_vertices = 0;    // mesh vertices inside the strip
    /// The contour nodes on the strip's boundary.
    std::vector<std::size_t> contours;     // contour nodes on its boundary
    /// The strip node of a critical region, or `none` for a strip that is one arc.
    std::size_t node = none;               // its strip node (critical region), or none for an arc strip
    /// The arcs through the strip.
    std::vector<std::size_t> arcs;         // arcs through the strip
    ///@{
    /// The range of f over the strip's vertices (0 and 0 when it has none).
    double minimum = 0., maximum = 0.;     // range of f over its vertices (when it has some)
    ///@}
  };

  /// The graph as a Boost graph: vertex i is node i, the edge of index j is arc j.
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                boost::property<boost::edge_index_t, std::size_t> > Graph;

  /// Builds the Reeb graph of `f` on `tm`.
  /// \pre `tm` is a triangle mesh with manifold vertices; f is finite at every vertex.
  /// \throws std::invalid_argument naming the face or vertex when that is not so.
  /// Cost: see the class documentation.
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the points of the vertices of `tm`}
  ///     \cgalParamType{`VertexPointMap`}
  ///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  template <class NamedParameters = parameters::Default_named_parameters>
  Reeb_graph_2_manifold(const TriangleMesh& tm, VertexScalarMap f,
                        const Reeb_graph_options& options = Reeb_graph_options(),
                        const NamedParameters& np = parameters::default_values())
    : tm_(&tm), f_(f),
      vpm_(parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                        get_const_property_map(CGAL::vertex_point, tm))),
      mesh_(tm)
  {
    build(options);
  }

  /// Number of nodes.
  std::size_t number_of_nodes() const { return nodes_.size(); }
  /// Number of arcs.
  std::size_t number_of_arcs() const { return arcs_.size(); }
  /// Number of strips.
  std::size_t number_of_strips() const { return strips_.size(); }
  /// Node `i`. \throws std::out_of_range if `i >= number_of_nodes()`.
  const Node& node(std::size_t i) const { return nodes_.at(i); }
  /// Arc `i`. \throws std::out_of_range if `i >= number_of_arcs()`.
  const Arc& arc(std::size_t i) const { return arcs_.at(i); }
  /// Strip `i`. \throws std::out_of_range if `i >= number_of_strips()`.
  const Strip& strip(std::size_t i) const { return strips_.at(i); }
  /// All nodes, by index.
  const std::vector<Node>& nodes() const { return nodes_; }
  /// All arcs, by index.
  const std::vector<Arc>& arcs() const { return arcs_; }
  /// All strips, by index.
  const std::vector<Strip>& strips() const { return strips_; }

  /// The levels, sorted increasingly (after refinement).
  const std::vector<double>& levels() const { return levels_; }
  /// The graph: vertex i is node i, the edge of index j (property `boost::edge_index`) is arc j.
  const Graph& graph() const { return graph_; }

  /// Number of independent loops (cycle rank) of the graph: arcs - nodes + connected components.
  std::size_t number_of_loops() const { return arcs_.size() + number_of_components_ - nodes_.size(); }
  /// Number of connected components of the graph (one per connected component of the mesh).
  std::size_t number_of_components() const { return number_of_components_; }
  /// The arcs that lie on a cycle of the graph (the arcs that are not bridges), sorted: the candidate
  /// handle arcs. A cut along a contour of a bridge would disconnect the surface. Cost: O(V + E).
  const std::vector<std::size_t>& cycle_arcs() const { return cycle_arcs_; }
  /// Whether arc `arc` is a bridge (on no cycle): cutting a contour of its strip disconnects the surface.
  /// \throws std::out_of_range for a bad index.
  bool is_bridge(std::size_t arc) const { return !on_cycle_.at(arc); }
  /// The strips that are critical regions (those with a strip node).
  std::vector<std::size_t> critical_strips() const
  {
    std::vector<std::size_t> result;
    for(std::size_t s = 0; s < strips_.size(); ++s)
      if(strips_[s].node != none) result.push_back(s);
    return result;
  }

  /// Number of refinement passes that added levels.
  std::size_t number_of_refinements() const { return number_of_refinements_; }
  /// Strips still of positive genus: plateaus of f that no level can split, or left over when
  /// `maximum_refinements` was reached or `refine` was off. Proposition 1 holds when this is 0.
  std::size_t number_of_unresolved_strips() const
  {
    std::size_t count = 0;
    for(const Strip& s : strips_)
      if(s.genus > 0) ++count;
    return count;
  }

  /// The mesh the graph was built on (kept by reference: it must outlive the graph).
  const TriangleMesh& mesh() const { return *tm_; }
  /// The scalar field f.
  VertexScalarMap function() const { return f_; }
  /// The vertex point map.
  VertexPointMap vertex_point_map() const { return vpm_; }

  /// Value of f at vertex index i of the flat numbering (order of `vertices(mesh())`).
  double value(std::size_t vertex_index) const { return values_[vertex_index]; }

private:
  typedef internal::Flat_triangle_mesh<TriangleMesh> Flat_mesh;
  typedef std::uint32_t Index;
  static constexpr Index no_index = internal::no_index;

  // Union-find whose roots are the smallest index of their set (internal/Union_find.h): then one
  // increasing pass relabels the sets in place.
  template <class Parents>
  static Index find(Parents& parent, Index x) { return internal::find_root(parent, x); }
  template <class Parents>
  static void unite(Parents& parent, Index a, Index b) { internal::unite_sets(parent, a, b); }
  template <class Parents>
  static Index relabel(Parents& parent) { return static_cast<Index>(internal::relabel_classes(parent)); }

  void build(const Reeb_graph_options& options)
  {
    const std::size_t nv = mesh_.number_of_vertices();
    values_.resize(nv);
    double minimum = std::numeric_limits<double>::infinity(), maximum = -minimum;
    for(std::size_t v = 0; v < nv; ++v)
    {
      const double x = static_cast<double>(get(f_, mesh_.vertex_handles[v]));
      if(!std::isfinite(x))
        throw std::invalid_argument("Reeb_graph_2_manifold: the scalar function is not finite at vertex " +
                                    std::to_string(v));
      values_[v] = x;
      if(mesh_.has_face[v])
      {
        minimum = std::min(minimum, x);
        maximum = std::max(maximum, x);
      }
    }

    levels_.clear();
    if(!options.levels.empty())
    {
      for(double a : options.levels)
        if(!std::isfinite(a))
          throw std::invalid_argument("Reeb_graph_2_manifold: a level is not finite");
      levels_ = options.levels;
      std::sort(levels_.begin(), levels_.end());
      levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
    }
    else if(minimum < maximum && options.number_of_levels > 0)
    {
      const std::size_t n = options.number_of_levels;
      for(std::size_t k = 0; k < n; ++k)
      {
        const double a = minimum + (maximum - minimum) * double(k + 1) / double(n + 1);
        if(a > minimum && a < maximum)
          levels_.push_back(a);
      }
      levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
      avoid_vertex_values();
    }

    number_of_refinements_ = 0;
    for(;;)
    {
      slice();
      if(!options.refine || number_of_refinements_ >= options.maximum_refinements)
        break;
      if(!refine_levels(std::max<std::size_t>(1, options.levels_per_refinement)))
        break;
      ++number_of_refinements_;
    }
    assemble_graph();
  }

  // Moves each default level equal to f at some vertex half-way to the next larger value of f.
  void avoid_vertex_values()
  {
    std::vector<char> hit(levels_.size(), 0);
    bool any = false;
    for(std::size_t v = 0; v < values_.size(); ++v)
    {
      auto it = std::lower_bound(levels_.begin(), levels_.end(), values_[v]);
      if(it != levels_.end() && *it == values_[v] && mesh_.has_face[v])
        hit[it - levels_.begin()] = any = true;
    }
    if(!any)
      return;
    for(std::size_t j = 0; j < levels_.size(); ++j)
    {
      if(!hit[j])
        continue;
      double next = std::numeric_limits<double>::infinity();
      for(std::size_t v = 0; v < values_.size(); ++v)
        if(values_[v] > levels_[j] && values_[v] < next && mesh_.has_face[v])
          next = values_[v];
      const double middle = 0.5 * (levels_[j] + next);
      if(middle > levels_[j] && middle < next)
        levels_[j] = middle;
    }
    std::sort(levels_.begin(), levels_.end());
    levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
  }

  Index piece(Index face, Index interval) const { return piece_offsets_[face] + (interval - face_low_[face]); }

  // One pass: intervals, strips (union-find over pieces), contours, Euler counts, genus.
  // O(number of (face, interval) pieces + contour points).
  void slice()
  {
    const std::size_t pieces = make_pieces();
    join_pieces_into_strips();
    std::vector<long> chi(strips_.size(), 0);
    std::vector<std::size_t> boundary_cycles(strips_.size(), 0);
    count_faces_and_vertices(chi);
    count_edges(chi);
    trace_contours(pieces);
    count_contour_cells(chi, boundary_cycles);
    count_border_cycles(boundary_cycles);
    set_strip_topology(chi, boundary_cycles);
  }

  // The interval of each vertex (the number of levels <= f(v)) and the pieces: face f meets the
  // intervals face_low_[f] .. face_high_[f]. Returns the number of pieces.
  // \throws std::invalid_argument if the pieces overflow 32-bit indices.
  std::size_t make_pieces()
  {
    const std::size_t nv = mesh_.number_of_vertices();
    const std::size_t nf = mesh_.number_of_faces();
    intervals_.resize(nv);
    for(std::size_t v = 0; v < nv; ++v)
      intervals_[v] = static_cast<Index>(std::upper_bound(levels_.begin(), levels_.end(), values_[v]) -
                                         levels_.begin());
    face_low_.resize(nf);
    face_high_.resize(nf);
    piece_offsets_.resize(nf + 1);
    std::size_t pieces = 0;
    for(std::size_t f = 0; f < nf; ++f)
    {
      const Index a = intervals_[mesh_.corner_vertices[3 * f]], b = intervals_[mesh_.corner_vertices[3 * f + 1]],
                  c = intervals_[mesh_.corner_vertices[3 * f + 2]];
      face_low_[f] = std::min(a, std::min(b, c));
      face_high_[f] = std::max(a, std::max(b, c));
      piece_offsets_[f] = static_cast<Index>(pieces);
      pieces += face_high_[f] - face_low_[f] + 1;
      if(pieces >= no_index)
        throw std::invalid_argument("Reeb_graph_2_manifold: too many (face, interval) pieces for 32-bit indices");
    }
    piece_offsets_[nf] = static_cast<Index>(pieces);
    return pieces;
  }

  // Strips: pieces of one interval are joined across an interior edge whose range covers it.
  // Sets piece_strip_ and one empty strip per class.
  void join_pieces_into_strips()
  {
    const std::size_t ns = 3 * mesh_.number_of_faces();
    piece_strip_.resize(piece_offsets_.back());
    std::iota(piece_strip_.begin(), piece_strip_.end(), Index(0));
    for(Index s = 0; s < ns; ++s)
    {
      const Index o = mesh_.opposite_slot(s);
      if(o == no_index || o < s)
        continue;
      const Index ia = intervals_[mesh_.slot_source(s)], ib = intervals_[mesh_.slot_target(s)];
      const Index lo = std::min(ia, ib), hi = std::max(ia, ib);
      const Index f1 = s / 3, f2 = o / 3;
      for(Index k = lo; k <= hi; ++k)
        unite(piece_strip_, piece(f1, k), piece(f2, k));
    }
    strips_.assign(relabel(piece_strip_), Strip());
  }

  // F and V of each strip's Euler characteristic: its pieces, and each vertex in the strip of its
  // interval among the pieces of any incident face (which sets vertex_strip_ and the strip's range).
  void count_faces_and_vertices(std::vector<long>& chi)
  {
    const std::size_t nv = mesh_.number_of_vertices();
    const std::size_t nf = mesh_.number_of_faces();
    for(std::size_t f = 0; f < nf; ++f)
      for(Index k = face_low_[f]; k <= face_high_[f]; ++k)
      {
        Strip& strip = strips_[piece_strip_[piece(Index(f), k)]];
        strip.level_index = k;
        ++chi[piece_strip_[piece(Index(f), k)]]; // F
      }
    vertex_strip_.assign(nv, no_index);
    for(Index s = 0; s < 3 * nf; ++s)
    {
      const Index v = mesh_.corner_vertices[s];
      vertex_strip_[v] = piece_strip_[piece(s / 3, intervals_[v])];
    }
    for(std::size_t v = 0; v < nv; ++v)
      if(vertex_strip_[v] != no_index)
      {
        Strip& strip = strips_[vertex_strip_[v]];
        if(strip.number_of_vertices == 0)
          strip.minimum = strip.maximum = values_[v];
        else
        {
          strip.minimum = std::min(strip.minimum, values_[v]);
          strip.maximum = std::max(strip.maximum, values_[v]);
        }
        ++strip.number_of_vertices;
        ++chi[vertex_strip_[v]];
      }
  }

  // E of each strip's Euler characteristic: the pieces of each edge (counted once, from a face that holds it).
  void count_edges(std::vector<long>& chi) const
  {
    const std::size_t ns = 3 * mesh_.number_of_faces();
    for(Index s = 0; s < ns; ++s)
    {
      const Index o = mesh_.opposite_slot(s);
      if(o != no_index && o < s)
        continue;
      const Index ia = intervals_[mesh_.slot_source(s)], ib = intervals_[mesh_.slot_target(s)];
      const Index lo = std::min(ia, ib), hi = std::max(ia, ib);
      for(Index k = lo; k <= hi; ++k)
        --chi[piece_strip_[piece(s / 3, k)]];
    }
  }

  // Contours, level by level: faces crossing level j are those with low <= j < high.
  void trace_contours(std::size_t pieces)
  {
    const std::size_t nf = mesh_.number_of_faces();
    const std::size_t L = levels_.size();
    contours_.clear();
    std::vector<Index> count(L + 1, 0);
    for(std::size_t f = 0; f < nf; ++f)
      for(Index j = face_low_[f]; j < face_high_[f]; ++j)
        ++count[j + 1];
    std::partial_sum(count.begin(), count.end(), count.begin());
    std::vector<Index> crossing_faces(count[L]);
    std::vector<Index> fill(count.begin(), count.end() - 1);
    for(std::size_t f = 0; f < nf; ++f)
      for(Index j = face_low_[f]; j < face_high_[f]; ++j)
        crossing_faces[fill[j]++] = Index(f);

    internal::Large_vector<char> visited(pieces, 0); // piece (f, j) stands for the crossing of level j in face f
    internal::Contour_trace trace;
    for(Index j = 0; j < L; ++j)
    {
      auto is_above = [&](Index v) { return intervals_[v] > j; };
      auto mark = [&](Index f) { visited[piece(f, j)] = 1; };
      for(Index i = count[j]; i < count[j + 1]; ++i)
      {
        const Index f = crossing_faces[i];
        if(visited[piece(f, j)])
          continue;
        internal::trace_contour(mesh_, f, is_above, mark, trace);
        contours_.emplace_back();
        Contour& c = contours_.back();
        c.level_index = j;
        c.strip_below = piece_strip_[piece(f, j)];
        c.strip_above = piece_strip_[piece(f, j + 1)];
        internal::make_contour_curve(*tm_, mesh_, values_, vpm_, levels_[j], trace, c.curve, c.length, c.centroid);
        if(!trace.is_closed)
        {
          c.first_border_slot = trace.first_entry_slot;
          c.last_border_slot = trace.exit_slots.back();
        }
      }
    }
  }

  // Contour cells: a closed contour has as many points as segments, an open one one point more. A
  // closed contour is a boundary cycle of both its strips. Lists the contours of each strip.
  void count_contour_cells(std::vector<long>& chi, std::vector<std::size_t>& boundary_cycles)
  {
    for(const Contour& c : contours_)
    {
      if(c.curve.is_closed)
      {
        ++boundary_cycles[c.strip_below];
        ++boundary_cycles[c.strip_above];
      }
      else
      {
        ++chi[c.strip_below];
        ++chi[c.strip_above];
      }
      strips_[c.strip_below].contours.push_back(&c - contours_.data());
      strips_[c.strip_above].contours.push_back(&c - contours_.data());
    }
  }

  // Boundary cycles through the mesh border: union-find over the border edge pieces and the two sides
  // of each open contour (below: element 2c, above: 2c + 1 after the border pieces).
  void count_border_cycles(std::vector<std::size_t>& boundary_cycles) const
  {
    const std::vector<Index>& border_slots = mesh_.border_slots;
    std::vector<Index> border_offsets(border_slots.size() + 1, 0);
    for(std::size_t b = 0; b < border_slots.size(); ++b)
    {
      const Index s = border_slots[b];
      const Index ia = intervals_[mesh_.slot_source(s)], ib = intervals_[mesh_.slot_target(s)];
      border_offsets[b + 1] = border_offsets[b] + (std::max(ia, ib) - std::min(ia, ib) + 1);
    }
    const std::size_t border_pieces = border_offsets.back();
    if(border_pieces == 0)
      return;
    auto border_piece = [&](Index b, Index k) {
      const Index s = border_slots[b];
      const Index lo = std::min(intervals_[mesh_.slot_source(s)], intervals_[mesh_.slot_target(s)]);
      return border_offsets[b] + (k - lo);
    };
    std::vector<Index> open;
    for(std::size_t c = 0; c < contours_.size(); ++c)
      if(!contours_[c].curve.is_closed) open.push_back(Index(c));
    std::vector<Index> parent(border_pieces + 2 * open.size());
    std::iota(parent.begin(), parent.end(), Index(0));
    for(std::size_t b = 0; b < border_slots.size(); ++b)
    {
      const Index k = intervals_[mesh_.slot_source(border_slots[b])];
      unite(parent, border_piece(Index(b), k), border_piece(mesh_.next_border_edges[b], k));
    }
    for(std::size_t i = 0; i < open.size(); ++i)
    {
      const Contour& c = contours_[open[i]];
      const Index below = Index(border_pieces + 2 * i), above = below + 1;
      const Index j = Index(c.level_index);
      for(Index s : {c.first_border_slot, c.last_border_slot})
      {
        const Index b = mesh_.border_number(s);
        unite(parent, below, border_piece(b, j));
        unite(parent, above, border_piece(b, j + 1));
      }
    }
    for(std::size_t b = 0; b < border_slots.size(); ++b)
    {
      const Index s = border_slots[b];
      const Index lo = std::min(intervals_[mesh_.slot_source(s)], intervals_[mesh_.slot_target(s)]);
      const Index hi = std::max(intervals_[mesh_.slot_source(s)], intervals_[mesh_.slot_target(s)]);
      for(Index k = lo; k <= hi; ++k)
      {
        const Index x = border_offsets[b] + (k - lo);
        if(find(parent, x) == x) // roots are the smallest element: a border piece
          ++boundary_cycles[piece_strip_[piece(s / 3, k)]];
      }
    }
  }

  // The Euler characteristic, boundary cycles and genus of each strip.
  // \throws std::runtime_error if a strip's counts give no genus (an internal error).
  void set_strip_topology(const std::vector<long>& chi, const std::vector<std::size_t>& boundary_cycles)
  {
    for(std::size_t s = 0; s < strips_.size(); ++s)
    {
      Strip& strip = strips_[s];
      strip.euler_characteristic = chi[s];
      strip.number_of_boundary_cycles = boundary_cycles[s];
      const long twice_genus = 2 - chi[s] - long(boundary_cycles[s]);
      if(twice_genus < 0 || twice_genus % 2 != 0)
        throw std::runtime_error("Reeb_graph_2_manifold: internal error, strip " + std::to_string(s) +
                                 " has Euler characteristic " + std::to_string(chi[s]) + " and " +
                                 std::to_string(boundary_cycles[s]) + " boundary cycles");
      strip.genus = int(twice_genus / 2);
    }
  }

  // Adds levels inside the strips of positive genus; false when none can be added.
  bool refine_levels(std::size_t per_strip)
  {
    std::vector<Index> bad(strips_.size(), no_index);
    std::vector<std::vector<double> > values;
    for(std::size_t s = 0; s < strips_.size(); ++s)
      if(strips_[s].genus > 0 && strips_[s].minimum < strips_[s].maximum)
      {
        bad[s] = Index(values.size());
        values.emplace_back();
        values.back().reserve(strips_[s].number_of_vertices);
      }
    if(values.empty())
      return false;
    for(std::size_t v = 0; v < values_.size(); ++v)
      if(vertex_strip_[v] != no_index && bad[vertex_strip_[v]] != no_index)
        values[bad[vertex_strip_[v]]].push_back(values_[v]);
    const std::size_t before = levels_.size();
    for(std::vector<double>& x : values)
    {
      std::sort(x.begin(), x.end());
      x.erase(std::unique(x.begin(), x.end()), x.end());
      // Gaps between consecutive distinct values, taken at quantiles.
      const std::size_t gaps = x.size() - 1;
      const std::size_t count = std::min(per_strip, gaps);
      for(std::size_t i = 0; i < count; ++i)
      {
        const std::size_t g = (gaps * (2 * i + 1)) / (2 * count);
        const double middle = 0.5 * (x[g] + x[g + 1]);
        levels_.push_back(middle > x[g] && middle < x[g + 1] ? middle : x[g + 1]);
      }
    }
    std::sort(levels_.begin(), levels_.end());
    levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
    return levels_.size() > before;
  }

  void assemble_graph()
  {
    nodes_.clear();
    arcs_.clear();
    typedef typename Kernel_traits<Point_3>::Kernel::FT FT;
    for(std::size_t c = 0; c < contours_.size(); ++c)
    {
      Contour& contour = contours_[c];
      Node node;
      node.has_contour = true;
      node.contour = std::move(contour.curve);
      node.level = levels_[contour.level_index];
      node.level_index = contour.level_index;
      node.length = contour.length;
      node.is_closed = node.contour.is_closed;
      node.centroid = Point_3(FT(contour.centroid[0]), FT(contour.centroid[1]), FT(contour.centroid[2]));
      node.strip_below = contour.strip_below;
      node.strip_above = contour.strip_above;
      nodes_.push_back(std::move(node));
    }
    // Centroids of the strips' vertices.
    std::vector<std::array<double, 3> > sums(strips_.size(), {0., 0., 0.});
    for(std::size_t v = 0; v < values_.size(); ++v)
      if(vertex_strip_[v] != no_index)
        for(int k = 0; k < 3; ++k)
        {
          const auto& p = get(vpm_, mesh_.vertex_handles[v]);
          const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
          sums[vertex_strip_[v]][k] += x[k];
        }

    auto add_arc = [&](std::size_t a, std::size_t b, std::size_t s) {
      Arc arc;
      arc.source = a;
      arc.target = b;
      arc.strip = s;
      strips_[s].arcs.push_back(arcs_.size());
      arcs_.push_back(arc);
    };
    for(std::size_t s = 0; s < strips_.size(); ++s)
    {
      Strip& strip = strips_[s];
      const std::vector<std::size_t>& cs = strip.contours;
      if(cs.size() == 2)
      {
        std::size_t a = cs[0], b = cs[1];
        if(std::make_pair(nodes_[b].level_index, b) < std::make_pair(nodes_[a].level_index, a))
          std::swap(a, b);
        add_arc(a, b, s);
        continue;
      }
      Node node;
      node.has_contour = false;
      node.level_index = strip.level_index;
      bool below = false, above = false;
      for(std::size_t c : cs)
        (nodes_[c].level_index + 1 == strip.level_index ? below : above) = true;
      // A minimum region sits at its lowest value, a maximum region at its highest one.
      node.level = (above && !below) ? strip.minimum
                 : (below && !above) ? strip.maximum
                 : 0.5 * (strip.minimum + strip.maximum);
      node.strip = s;
      const double n = double(std::max<std::size_t>(1, strip.number_of_vertices));
      node.centroid = Point_3(FT(sums[s][0] / n), FT(sums[s][1] / n), FT(sums[s][2] / n));
      strip.node = nodes_.size();
      nodes_.push_back(std::move(node));
      for(std::size_t c : cs)
      {
        if(nodes_[c].level_index + 1 == strip.level_index) // the contour is below the strip
          add_arc(c, strip.node, s);
        else
          add_arc(strip.node, c, s);
      }
    }
    contours_.clear();

    // Faces of each strip (a face meets a strip in at most one piece).
    {
      std::vector<std::size_t> count(strips_.size(), 0);
      for(Index p : piece_strip_)
        ++count[p];
      for(std::size_t s = 0; s < strips_.size(); ++s)
        strips_[s].faces.reserve(count[s]);
      for(std::size_t f = 0; f < mesh_.number_of_faces(); ++f)
        for(Index k = face_low_[f]; k <= face_high_[f]; ++k)
          strips_[piece_strip_[piece(Index(f), k)]].faces.push_back(mesh_.face_handles[f]);
    }

    // Boost graph, degrees and kinds.
    graph_ = Graph(nodes_.size());
    for(std::size_t a = 0; a < arcs_.size(); ++a)
    {
      boost::add_edge(arcs_[a].source, arcs_[a].target, a, graph_);
      ++nodes_[arcs_[a].source].degree;
      ++nodes_[arcs_[a].target].degree;
    }
    for(Node& node : nodes_)
      node.kind = node.degree <= 1 ? Node_kind::terminal
                : node.degree == 2 ? Node_kind::internal : Node_kind::branching;

    find_bridges();
  }

  // Bridges by an iterative depth-first search with low links; parallel arcs are distinct edges
  // (the parent is skipped by arc, not by node).
  void find_bridges()
  {
    const std::size_t n = nodes_.size();
    std::vector<std::vector<std::pair<std::size_t, std::size_t> > > adjacency(n);
    for(std::size_t a = 0; a < arcs_.size(); ++a)
    {
      adjacency[arcs_[a].source].emplace_back(arcs_[a].target, a);
      adjacency[arcs_[a].target].emplace_back(arcs_[a].source, a);
    }
    std::vector<std::size_t> order(n, none), low(n, 0), parent_arc(n, none), position(n, 0);
    on_cycle_.assign(arcs_.size(), true);
    number_of_components_ = 0;
    std::size_t time = 0;
    std::vector<std::size_t> stack;
    for(std::size_t root = 0; root < n; ++root)
    {
      if(order[root] != none)
        continue;
      ++number_of_components_;
      order[root] = low[root] = time++;
      stack.push_back(root);
      while(!stack.empty())
      {
        const std::size_t u = stack.back();
        if(position[u] < adjacency[u].size())
        {
          const auto [w, a] = adjacency[u][position[u]++];
          if(a == parent_arc[u])
            continue;
          if(order[w] == none)
          {
            order[w] = low[w] = time++;
            parent_arc[w] = a;
            stack.push_back(w);
          }
          else
            low[u] = std::min(low[u], order[w]);
        }
        else
        {
          stack.pop_back();
          if(parent_arc[u] != none)
          {
            const Arc& arc = arcs_[parent_arc[u]];
            const std::size_t p = arc.source == u ? arc.target : arc.source;
            low[p] = std::min(low[p], low[u]);
            if(low[u] > order[p])
              on_cycle_[parent_arc[u]] = false;
          }
        }
      }
    }
    cycle_arcs_.clear();
    for(std::size_t a = 0; a < arcs_.size(); ++a)
      if(on_cycle_[a]) cycle_arcs_.push_back(a);
  }

  struct Contour
  {
    Surface_curve<TriangleMesh> curve;
    double length = 0.;
    std::array<double, 3> centroid = {0., 0., 0.};
    std::size_t level_index = 0;
    Index strip_below = 0, strip_above = 0;
    Index first_border_slot = no_index, last_border_slot = no_index;
  };

  const TriangleMesh* tm_;
  VertexScalarMap f_;
  VertexPointMap vpm_;
  Flat_mesh mesh_;

  std::vector<double> levels_;
  internal::Large_vector<double> values_;
  internal::Large_vector<Index> intervals_, face_low_, face_high_, piece_offsets_, piece_strip_, vertex_strip_;
  std::vector<Contour> contours_;

  std::vector<Node> nodes_;
  std::vector<Arc> arcs_;
  std::vector<Strip> strips_;
  Graph graph_;
  std::vector<std::size_t> cycle_arcs_;
  std::vector<bool> on_cycle_;
  std::size_t number_of_components_ = 0;
  std::size_t number_of_refinements_ = 0;
};

/// @}

// Class template argument deduction: `Reeb_graph_2_manifold graph(mesh, f);`
template <class TriangleMesh, class VertexScalarMap>
Reeb_graph_2_manifold(const TriangleMesh&, VertexScalarMap)
  -> Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap>;
template <class TriangleMesh, class VertexScalarMap>
Reeb_graph_2_manifold(const TriangleMesh&, VertexScalarMap, const Reeb_graph_options&)
  -> Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap>;

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_REEB_GRAPH_2_MANIFOLD_H
