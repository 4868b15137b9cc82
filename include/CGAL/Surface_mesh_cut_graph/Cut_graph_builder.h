// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

/// \file Cut_graph_builder.h
/// Section 2.2 of Patanè, Spagnuolo, Falcidieno, "Families of cut-graphs for bordered meshes with
/// arbitrary genus": from the genus-0 surface M* with b̄ boundaries (the output of the handle
/// cutter) to one disk M̄, by b̄ - 1 link paths, each the pre-image of the shortest segment between
/// the outer boundary of a planar embedding and the nearest remaining hole (Fig. 5).

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_CUT_GRAPH_BUILDER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_CUT_GRAPH_BUILDER_H

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Curve_straightening.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_graph.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Mesh_surgery.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Planar_embedding.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// Weights of the planar embeddings (see `internal::Embedding_weights`): mean-value (default),
/// Floater's shape-preserving, uniform, cotangent (may fold: then redone with mean-value).
using internal::Embedding_weights;

/// Where a link path may start (section 2.2, "Joining boundary components with or without
/// bifurcations" and "with a given source point"; Fig. 6).
enum class Link_variant
{
  /// p anywhere on the current outer boundary, earlier link paths included (Fig. 6a).
  bifurcations,
  /// p only on parts of the outer boundary that came from boundaries of M*, never on a link path
  /// nor at a link path's end (Fig. 6b): the schema has 4b̄ - 4 sides.
  no_bifurcations,
  /// Every link path starts at a source vertex s (Fig. 6c). If s lies on a boundary of M*, b̄ - 1
  /// link paths (3b̄ - 2 sides); if s is interior, s is joined to each of the b̄ boundaries
  /// (b̄ link paths, 3b̄ sides).
  source_point
};

/// When the planar embedding is solved.
enum class Embedding_schedule
{
  /// The paper's: re-embed the current surface (outer boundary on the circle) after each link.
  paper,
  /// One embedding of M* for all links; the uv of the vertices created by the surgery is
  /// interpolated, so later segments see earlier link paths as slits. Valid for the bifurcation
  /// variant by the closest-pair argument (METHOD_NOTES "One embedding can serve several links").
  /// For the other variants a segment may have to cross a slit: the builder then re-embeds for that
  /// step (counted in `Cut_graph_statistics::number_of_embeddings`). The argument needs an embedding
  /// that double precision resolves everywhere, so with bifurcations and no outer boundary given the
  /// circle holds a central boundary of M* rather than the longest one when the longest lies much
  /// farther from some other boundary (see `Cut_graph_builder`); a surface too long for any single
  /// embedding still re-embeds where a segment cannot be traced.
  single
};

inline const char* link_variant_name(Link_variant v)
{
  switch(v) {
    case Link_variant::bifurcations: return "bifurcations";
    case Link_variant::no_bifurcations: return "no-bifurcations";
    case Link_variant::source_point: return "source";
  }
  return "unknown";
}

inline const char* embedding_schedule_name(Embedding_schedule s)
{
  return s == Embedding_schedule::paper ? "paper" : "single";
}

/// Options of `Cut_graph_builder::build()`.
template <class TriangleMesh>
struct Cut_graph_builder_options
{
  typedef boost::graph_traits<TriangleMesh> GT;

  Link_variant variant = Link_variant::bifurcations;
  Embedding_schedule schedule = Embedding_schedule::paper;
  Embedding_weights weights = Embedding_weights::mean_value;
  /// The source vertex s of M* for `Link_variant::source_point` (required there, ignored otherwise).
  typename GT::vertex_descriptor source_point = GT::null_vertex();
  /// A border halfedge of M* on the boundary put on the unit circle; null: the longest boundary
  /// (with the single schedule and bifurcations, a central one if the longest is far off centre).
  /// With a source point on a boundary, that boundary is used instead.
  typename GT::halfedge_descriptor outer_boundary = GT::null_halfedge();
  /// Relative snapping tolerance of the inserted link paths (see `internal::Surgery_options`).
  double snap_tolerance = 0.05;
  /// Shorten each link path, before it is inserted, to the shortest path through the faces it
  /// crosses with the same ends (a geodesic of that strip of faces, `internal::straighten_curve`).
  /// Off: the link path is the pre-image of the straight segment, as in the paper.
  bool straighten_links = true;
  /// Growth guard: `build()` stops with std::runtime_error once the disk has more than
  /// `maximum_growth` times the vertices of M* plus `growth_allowance` vertices. Cutting along the
  /// link paths copies their vertices and splits the faces they cross, so the disk normally stays
  /// within a few times M*. Through a source point every path leaves s, side by side with the
  /// others, and each face crossing costs two vertices: 4x on elephant-with-holes (109 boundaries),
  /// 25x on cheese.off (266 boundaries, an M* made mostly of thin strips between meridians); the
  /// limit is checked before that surgery, from the number of crossings. Link paths that must
  /// squeeze between earlier ones (the one-at-a-time fallback) can double the disk every few links
  /// instead, and the guard turns that into a clear error.
  double maximum_growth = 32.;
  std::size_t growth_allowance = 200000;
};

/// Figures of one run of the builder.
struct Cut_graph_statistics
{
  /// b̄: boundaries of M*.
  std::size_t input_boundaries = 0;
  /// Link paths inserted (b̄ - 1; b̄ with an interior source point; 1 for a closed M*).
  std::size_t link_paths = 0;
  /// Link paths that start on an earlier link path (only in the bifurcation variant).
  std::size_t bifurcations = 0;
  /// Sparse solves of a planar embedding (a cached embedding of M* counts once per builder; none
  /// through a source point, whose link paths follow a tree of the dual graph).
  std::size_t number_of_embeddings = 0;
  /// Steps of the single schedule that needed a fresh embedding because the segment met a slit.
  std::size_t reembeddings = 0;
  /// Link paths that could not be traced as a straight segment of the embedding and were laid
  /// along a shortest interior edge path between the same kinds of boundaries instead.
  std::size_t edge_path_fallbacks = 0;
  /// Link paths shortened by `Cut_graph_builder_options::straighten_links`.
  std::size_t straightened_links = 0;
  /// Cotangent embeddings that folded and were redone with mean-value weights.
  std::size_t cotangent_fallbacks = 0;
  /// Largest number of flipped triangles over the embeddings used (0 for a bijective embedding).
  std::size_t flipped_triangles = 0;
  /// Largest number of flipped virtual fan triangles (holes that are not star-shaped).
  std::size_t flipped_fan_triangles = 0;
  /// 3D length of the link paths, and of the whole cut-graph γ (link paths + meridians) on the
  /// refined mesh.
  double link_path_length = 0.;
  double cut_length = 0.;
  /// M* is closed (b̄ = 0): γ is a single slit along a shortest edge path between two far vertices.
  bool closed_input = false;
  /// Wall-clock times, milliseconds.
  double embedding_ms = 0., linking_ms = 0., surgery_ms = 0., output_ms = 0.;
};

/// The output of the builder: the disk M̄ with a label on each border halfedge, the refined (uncut)
/// surface with γ as seam edges, γ as 3D polylines, and the figures.
template <class TriangleMesh,
          class Point = typename boost::property_traits<
              typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type>
struct Cut_graph
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<Boundary_label> >::type
      Label_map;

  /// M̄: M* refined along the link paths and cut open along them; one boundary.
  TriangleMesh disk;
  /// Label of every border halfedge of `disk`: the boundary of M* it comes from (input boundary
  /// α_j or meridian side γ_i^±), or link path Γ_k^+ (walked from its start p to its end q,
  /// `is_reversed == false`) / Γ_k^- (`is_reversed == true`).
  Label_map labels;
  /// The border halfedges of `disk` in boundary order (`next`), starting anywhere.
  std::vector<halfedge_descriptor> disk_boundary;

  /// The surface before the cut by γ: `disk` glued back along the link paths and, when the builder
  /// was given the meridian gluing (`Cut_graph_builder::set_vertex_gluing`), along the meridians.
  /// Its faces are those of `disk`.
  TriangleMesh refined_mesh;
  /// γ as edges of `refined_mesh` (for `CGAL::Seam_mesh`, see `mark_seam_edges`).
  std::vector<edge_descriptor> seam_edges;
  /// Vertex and face correspondences from `disk` to `refined_mesh` (several disk vertices, the
  /// copies made by the cuts, map to one refined vertex).
  std::vector<std::pair<vertex_descriptor, vertex_descriptor> > disk_to_refined_vertices;
  std::vector<std::pair<face_descriptor, face_descriptor> > disk_to_refined_faces;
  /// γ as 3D polylines: maximal chains of seam edges between vertices where the seam does not
  /// continue as a simple curve (ends, branchings, the input boundaries); closed chains repeat
  /// their first point at the end.
  std::vector<std::vector<Point> > polylines;

  Cut_graph_statistics statistics;

  /// Writes `true` on the seam edges of `refined_mesh` and `false` on the others (`seam_map`: a
  /// writable edge property map of `refined_mesh` with value type bool). O(E).
  template <class SeamEdgeMap>
  void mark_seam_edges(SeamEdgeMap seam_map) const
  {
    for(edge_descriptor e : edges(refined_mesh)) put(seam_map, e, false);
    for(edge_descriptor e : seam_edges) put(seam_map, e, true);
  }
};

namespace internal {
namespace cut_graph_builder_detail {

typedef std::array<double, 2> Uv;

// The exact orientation of three uv points, shared with the planar embedding's flip count.
using internal::planar_embedding_detail::uv_orientation;
inline CGAL::Orientation orient(const Uv& a, const Uv& b, const Uv& c) { return uv_orientation(a, b, c); }
inline double signed_area(const Uv& a, const Uv& b, const Uv& c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// A static bounding-volume hierarchy over 2D segments, for exact nearest-segment queries.
/// Build O(m log m), query O(log m) on well-spread input.
class Segment_tree
{
public:
  struct Segment { Uv a, b; std::size_t id; };
  struct Nearest { std::size_t id = std::numeric_limits<std::size_t>::max(); double t = 0.; double squared_distance = std::numeric_limits<double>::infinity(); };

  void build(std::vector<Segment> segments)
  {
    m_segments = std::move(segments);
    m_nodes.clear();
    m_order.resize(m_segments.size());
    for(std::size_t i = 0; i < m_order.size(); ++i) m_order[i] = i;
    if(!m_segments.empty()) build_node(0, m_segments.size());
  }
  bool empty() const { return m_segments.empty(); }
  const Segment& segment(std::size_t i) const { return m_segments[i]; }

  /// Nearest segment to p (index into the segment list, parameter from a to b, squared distance).
  Nearest nearest(const Uv& p) const
  {
    Nearest best;
    if(m_nodes.empty()) return best;
    std::vector<std::size_t> stack(1, 0);
    while(!stack.empty())
    {
      const Node& node = m_nodes[stack.back()];
      stack.pop_back();
      if(box_distance(node, p) >= best.squared_distance) continue;
      if(node.left == npos)
      {
        for(std::size_t k = node.begin; k < node.end; ++k)
        {
          const Segment& s = m_segments[m_order[k]];
          double t;
          const double d = point_segment(p, s.a, s.b, t);
          if(d < best.squared_distance) { best.squared_distance = d; best.t = t; best.id = m_order[k]; }
        }
        continue;
      }
      const double dl = box_distance(m_nodes[node.left], p), dr = box_distance(m_nodes[node.right], p);
      if(dl < dr) { stack.push_back(node.right); stack.push_back(node.left); }
      else { stack.push_back(node.left); stack.push_back(node.right); }
    }
    return best;
  }

  static double point_segment(const Uv& p, const Uv& a, const Uv& b, double& t)
  {
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len2 = dx * dx + dy * dy;
    t = len2 > 0. ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0.;
    t = std::min(1., std::max(0., t));
    const double x = a[0] + t * dx - p[0], y = a[1] + t * dy - p[1];
    return x * x + y * y;
  }

private:
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  struct Node { double lo[2], hi[2]; std::size_t begin, end, left = npos, right = npos; };

  static double box_distance(const Node& n, const Uv& p)
  {
    double d = 0.;
    for(int c = 0; c < 2; ++c)
    {
      const double e = std::max(0., std::max(n.lo[c] - p[c], p[c] - n.hi[c]));
      d += e * e;
    }
    return d;
  }

  std::size_t build_node(std::size_t begin, std::size_t end)
  {
    const std::size_t index = m_nodes.size();
    m_nodes.push_back(Node());
    Node node;
    node.begin = begin;
    node.end = end;
    node.lo[0] = node.lo[1] = std::numeric_limits<double>::infinity();
    node.hi[0] = node.hi[1] = -std::numeric_limits<double>::infinity();
    for(std::size_t k = begin; k < end; ++k)
    {
      const Segment& s = m_segments[m_order[k]];
      for(int c = 0; c < 2; ++c)
      {
        node.lo[c] = std::min(node.lo[c], std::min(s.a[c], s.b[c]));
        node.hi[c] = std::max(node.hi[c], std::max(s.a[c], s.b[c]));
      }
    }
    if(end - begin > 4)
    {
      const int axis = (node.hi[0] - node.lo[0] >= node.hi[1] - node.lo[1]) ? 0 : 1;
      const std::size_t middle = begin + (end - begin) / 2;
      std::nth_element(m_order.begin() + static_cast<std::ptrdiff_t>(begin),
                       m_order.begin() + static_cast<std::ptrdiff_t>(middle),
                       m_order.begin() + static_cast<std::ptrdiff_t>(end),
                       [&](std::size_t x, std::size_t y) {
                         return m_segments[x].a[axis] + m_segments[x].b[axis] <
                                m_segments[y].a[axis] + m_segments[y].b[axis];
                       });
      node.left = build_node(begin, middle);
      node.right = build_node(middle, end);
    }
    m_nodes[index] = node;
    return index;
  }

  std::vector<Segment> m_segments;
  std::vector<std::size_t> m_order;
  std::vector<Node> m_nodes;
};

} // namespace cut_graph_builder_detail
} // namespace internal

/// Links the boundaries of a genus-0 surface M* into one disk (section 2.2 of the paper, Fig. 5):
/// b̄ - 1 times, embed the current surface in the plane (its outer boundary on the unit circle,
/// the other holes closed by virtual fans, `internal/Planar_embedding.h`), take the shortest
/// segment [p, q] between the allowed part of the outer boundary and the nearest remaining hole
/// (exact closest pair of polylines, with a bounding-volume hierarchy of the boundary segments),
/// trace it face by face to its pre-image on the mesh (the link path Γ, through triangles),
/// insert Γ as edges and cut along it.
///
/// The builder keeps a reference to M* and caches the embedding of M* (per outer boundary and
/// weights), so several members of the family (variants, schedules, source points) built from one
/// builder share that solve. A further linking strategy (e.g. a Dijkstra hybrid on the mesh graph,
/// section 3) would replace the segment search and tracing of `build()` and reuse the rest
/// (surgery, labels, outputs).
///
/// The single schedule's one embedding must resolve every hole. A barycentric embedding shrinks
/// the surface exponentially with its distance from the circle along tube-like parts, so with the
/// circle at one end of a long M* the far holes collapse below double precision, where closest
/// pairs are decided by round-off and segments cannot be traced (the genus-10 plate from its
/// longest boundary: ten holes within 1e-13 of one uv point). With bifurcations and no outer
/// boundary given, that schedule therefore puts on the circle the most central boundary of M*
/// (smallest largest edge-path distance to the other boundaries), unless the longest one is about
/// as central (`central_border_loop`, three Dijkstra sweeps).
///
/// Link ends are put on vertices of the boundaries (the closest points are snapped to the nearer
/// end of their boundary edge), so that no boundary edge of M* is split: two sides of a meridian
/// stay vertex-to-vertex compatible and the schema's corners are vertices of M*.
///
/// Fallback: the Tutte embedding shrinks exponentially along long tubes of M* (e.g. the torus
/// knot cut along one meridian is a long cylinder whose two boundaries are its two ends), so far
/// from the outer boundary whole regions collapse to one point in double precision, with flipped
/// and degenerate triangles; the straight segment then cannot be traced. Such a link path is laid
/// along a shortest edge path (3D lengths, multi-source Dijkstra, O(n log n)) from the allowed
/// starts to any other boundary through interior vertices and edges only, and counted in
/// `Cut_graph_statistics::edge_path_fallbacks`.
///
/// Through a source point the planar embedding is not used: all link paths are built at once, as
/// a shortest-path tree from s in the dual graph of M* whose branches carry their paths side by
/// side, inserted by one surgery (each path crosses the faces of M* on its way, never those an
/// earlier path made). Only s itself is a link start, not the partner copy of s across a meridian
/// through s: every link then leaves a corner of the word at s, and the schema keeps 3b̄ - 2 sides
/// (3b̄ for an interior s). If some boundary cannot be reached through the dual graph, the links
/// are made one at a time from s and the copies of s the earlier cuts made, by segments of the
/// embedding and, where a segment meets a linked hole, by routed paths (`edge_path_fallbacks`).
///
/// A closed M* (b̄ = 0, a sphere) is cut along one slit, the paper's schema γ₁γ₁⁻¹: the shortest
/// edge path (Dijkstra, 3D edge lengths) from a vertex a to the vertex b farthest from it, where
/// a is the source point if one is given, otherwise the vertex farthest from the first vertex
/// (a double sweep, so a and b are far apart); if that path is a single edge a b (tiny meshes such
/// as a tetrahedron), the slit is a -> c -> b through an opposite vertex c of the edge, so that the
/// disk has at least 4 border edges. It counts as one link path.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` (triangles only), e.g. `Surface_mesh` or
///         `Polyhedron_3`.
/// \tparam VertexPointMap the vertex point map of M* (the outputs use the internal point maps of
///         the meshes they create).
template <class TriangleMesh,
          class VertexPointMap = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>
class Cut_graph_builder
{
public:
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef Cut_graph_builder_options<TriangleMesh> Options;
  typedef internal::cut_graph_builder_detail::Uv Uv;

  /// Reads M* and the labels of its border halfedges (`labels`: a readable halfedge property map
  /// with value type `Boundary_label`, read on border halfedges only). The mesh must outlive the
  /// builder and stay unchanged. Cost: O(n).
  /// \pre `m_star` is a connected triangle mesh of genus 0 (any number of boundaries).
  template <class BoundaryLabelMap>
  Cut_graph_builder(const TriangleMesh& m_star, BoundaryLabelMap labels, VertexPointMap vpm)
    : m_mesh(m_star), m_vpm(vpm), m_vim(CGAL::get_initialized_vertex_index_map(m_star))
  {
    initialize();
    read_labels(labels);
  }

  /// Same, with the internal vertex point map of `m_star`.
  template <class BoundaryLabelMap>
  Cut_graph_builder(const TriangleMesh& m_star, BoundaryLabelMap labels)
    : m_mesh(m_star), m_vpm(get(CGAL::vertex_point, m_star)), m_vim(CGAL::get_initialized_vertex_index_map(m_star))
  {
    initialize();
    read_labels(labels);
  }

  /// Same, for a genus-0 input whose boundaries are all input boundaries: boundary j (in the
  /// order of `halfedges(m_star)`) is labelled α_j.
  explicit Cut_graph_builder(const TriangleMesh& m_star)
    : m_mesh(m_star), m_vpm(get(CGAL::vertex_point, m_star)), m_vim(CGAL::get_initialized_vertex_index_map(m_star))
  {
    initialize();
    for(std::size_t k = 0; k < m_indexed.border_loops.size(); ++k)
      for(Boundary_label& label : m_border_labels[k])
      {
        label.kind = Boundary_label::input_boundary;
        label.index = k;
        label.is_reversed = false;
      }
  }

  /// Tells which vertices of M* are one point of the surface before the handle cuts (the two
  /// copies of a meridian vertex): `gluing` is a readable vertex property map of M* with an
  /// integer value; vertices with equal values are glued in `Cut_graph::refined_mesh`, which then
  /// is the input surface refined along γ, with the meridians among the seam edges. Without it
  /// every vertex of M* is its own point. Cost: O(n).
  template <class VertexGluingMap>
  void set_vertex_gluing(VertexGluingMap gluing)
  {
    std::map<std::size_t, std::size_t> compress;
    for(std::size_t i = 0; i < m_indexed.vertices.size(); ++i)
    {
      const std::size_t key = static_cast<std::size_t>(get(gluing, m_indexed.vertices[i]));
      auto it = compress.insert(std::make_pair(key, compress.size())).first;
      m_gluing[i] = it->second;
    }
  }

  /// b̄, the number of boundaries of M*.
  std::size_t number_of_boundaries() const { return m_indexed.border_loops.size(); }

  /// Builds the disk M̄ and the cut-graph γ for `options` into `output` (whose meshes are
  /// cleared first). Cost: the embeddings (one sparse factorization each: b̄ - 1 with the paper's
  /// schedule, usually 1 with the single one, none when the cached embedding of M* serves), plus
  /// O(n) per link for the bookkeeping and O(boundary size * log) for each closest pair. Through a
  /// source point: no embedding, O(F log F) for the tree of link paths and one surgery, linear in
  /// the number of faces the paths cross.
  /// \throws std::invalid_argument for a missing or invalid source point or outer boundary, and
  ///         std::runtime_error if a segment cannot be traced even on a fresh embedding and no
  ///         interior edge path joins the allowed starts to another boundary either, or if the disk
  ///         would outgrow `Cut_graph_builder_options::maximum_growth`.
  template <class Point>
  void build(const Options& options, Cut_graph<TriangleMesh, Point>& output) const;

private:
  typedef internal::Indexed_triangle_mesh<TriangleMesh> Indexed;

  template <class BoundaryLabelMap>
  void read_labels(BoundaryLabelMap labels)
  {
    for(std::size_t k = 0; k < m_indexed.border_loops.size(); ++k)
    {
      halfedge_descriptor h = m_indexed.border_loop_halfedges[k];
      for(std::size_t l = 0; l < m_indexed.border_loops[k].size(); ++l, h = next(h, m_mesh))
        m_border_labels[k][l] = get(labels, h);
    }
  }

  void initialize()
  {
    internal::build_indexed_triangle_mesh(m_mesh, m_vpm, m_indexed);
    m_border_labels.resize(m_indexed.border_loops.size());
    for(std::size_t k = 0; k < m_indexed.border_loops.size(); ++k)
      m_border_labels[k].resize(m_indexed.border_loops[k].size());
    m_gluing.resize(m_indexed.vertices.size());
    for(std::size_t i = 0; i < m_gluing.size(); ++i) m_gluing[i] = i;
  }

  // O(1): the index map is initialized once, in the constructor (initializing it checks or fills
  // all n indices, which must not happen per query).
  std::size_t index_of_vertex(vertex_descriptor v) const
  {
    return static_cast<std::size_t>(get(m_vim, v));
  }

  const internal::Flat_planar_embedding& cached_embedding(std::size_t outer, Embedding_weights weights,
                                                          bool& computed) const
  {
    const std::pair<std::size_t, int> key(outer, static_cast<int>(weights));
    auto it = m_embeddings.find(key);
    computed = (it == m_embeddings.end());
    if(computed)
    {
      internal::Planar_embedding_options eo;
      eo.weights = weights;
      it = m_embeddings.emplace(key, internal::compute_flat_planar_embedding(m_indexed, outer, eo)).first;
    }
    return it->second;
  }

  // The boundary put on the circle for the single schedule (see `Embedding_schedule::single`):
  // the longest one, as in the paper, unless another boundary is much more central. A barycentric
  // embedding shrinks the surface exponentially with its distance from the circle along tube-like
  // parts (about tenfold per unit of length along the 1 x 1 bars of the generated plates), so on a
  // long M* the holes far from the circle collapse below double precision: on the genus-10 plate at
  // 100k vertices, the longest boundary lies near one end, the ten holes at the other end share one
  // uv point within 1e-13 (1496 flipped triangles), one closest pair there is decided by round-off
  // and the next cannot be traced, and the builder must re-embed (a second factorization, 4 s at
  // 1M vertices). The paper's schedule re-embeds anyway, from an outer boundary that grows along the
  // surface. Centrality: the largest 3D edge-path distance to another boundary, estimated by a
  // double sweep (multi-source Dijkstra from the longest boundary, from the boundary farthest from
  // it, a, and from the boundary farthest from a, b: the eccentricity of a boundary is about the
  // larger of its distances from a and from b). The longest boundary stays unless the most central
  // one's eccentricity is below 3/4 of its own, so that the embedding of M* is still shared with
  // the paper's schedule where the choice hardly matters. Computed once: O(n log n).
  std::size_t central_border_loop() const
  {
    if(m_central_loop != Indexed::npos) return m_central_loop;
    const std::size_t loops = m_indexed.border_loops.size();
    const std::size_t longest = internal::longest_border_loop(m_indexed);
    m_central_loop = longest;
    if(loops < 3) return m_central_loop; // with two boundaries, either is as central as the other
    const internal::Edge_graph graph(m_indexed.points, m_indexed.triangles, m_indexed.border_loops);
    // Distance of every boundary from boundary `from`: the smallest over its vertices.
    auto loop_distances = [&](std::size_t from) {
      const std::vector<double> distance = graph.distances(m_indexed.border_loops[from]);
      std::vector<double> result(loops, std::numeric_limits<double>::infinity());
      for(std::size_t k = 0; k < loops; ++k)
        for(std::size_t i : m_indexed.border_loops[k]) result[k] = (std::min)(result[k], distance[i]);
      return result;
    };
    auto farthest = [](const std::vector<double>& d) {
      return std::size_t(std::max_element(d.begin(), d.end()) - d.begin());
    };
    const std::vector<double> from_longest = loop_distances(longest);
    const std::size_t a = farthest(from_longest);
    const std::vector<double> from_a = loop_distances(a);
    const std::vector<double> from_b = loop_distances(farthest(from_a));
    std::size_t best = longest;
    double best_eccentricity = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < loops; ++k)
    {
      const double eccentricity = (std::max)(from_a[k], from_b[k]);
      if(eccentricity < best_eccentricity) { best_eccentricity = eccentricity; best = k; }
    }
    const double longest_eccentricity = from_longest[a];
    if(best_eccentricity < 0.75 * longest_eccentricity) m_central_loop = best;
    return m_central_loop;
  }

  const TriangleMesh& m_mesh;
  VertexPointMap m_vpm;
  typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type m_vim;
  Indexed m_indexed;
  std::vector<std::vector<Boundary_label> > m_border_labels;
  std::vector<std::size_t> m_gluing;
  mutable std::map<std::pair<std::size_t, int>, internal::Flat_planar_embedding> m_embeddings;
  mutable std::size_t m_central_loop = Indexed::npos; // see `central_border_loop`
};

namespace internal {
namespace cut_graph_builder_detail {

// The per-run state: the working disk and its maps. Everything the surgery creates is kept up to
// date by the visitor.
template <class TriangleMesh, class LabelMap>
struct Link_state
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Uv> >::type Uv_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::type Id_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::pair<std::size_t, std::size_t> > >::type Stamp_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<bool> >::type Flag_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<bool> >::type Vertex_flag_map;

  TriangleMesh& tm;
  LabelMap labels;
  Uv_map uv;
  Id_map uncut;      // the point of the uncut surface the vertex stands for
  Stamp_map stamp;   // (step + 1, position along the link path of that step)
  Flag_map labelled; // border halfedge with a label
  Vertex_flag_map is_source; // the source vertex s and the copies the link cuts make of it
  std::size_t next_uncut_id = 0;
  bool uv_valid = false;

  Link_state(TriangleMesh& m, LabelMap l)
    : tm(m), labels(l),
      uv(get(CGAL::dynamic_vertex_property_t<Uv>(), m)),
      uncut(get(CGAL::dynamic_vertex_property_t<std::size_t>(), m)),
      stamp(get(CGAL::dynamic_vertex_property_t<std::pair<std::size_t, std::size_t> >(), m)),
      labelled(get(CGAL::dynamic_halfedge_property_t<bool>(), m)),
      is_source(get(CGAL::dynamic_vertex_property_t<bool>(), m))
  {}
};

template <class TriangleMesh, class State>
struct Link_visitor : public Surgery_visitor_base<TriangleMesh>
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  State& state;
  explicit Link_visitor(State& s) : state(s) {}

  void after_split_edge(vertex_descriptor v, vertex_descriptor a, vertex_descriptor b, double t)
  {
    const Uv ua = get(state.uv, a), ub = get(state.uv, b);
    put(state.uv, v, Uv{(1. - t) * ua[0] + t * ub[0], (1. - t) * ua[1] + t * ub[1]});
    put(state.uncut, v, state.next_uncut_id++);
    put(state.stamp, v, std::make_pair(std::size_t(0), std::size_t(0)));
    put(state.is_source, v, false);
    // A split border edge (not expected: link ends are snapped to vertices): both halves keep
    // the label of the old edge.
    for(halfedge_descriptor h : halfedges_around_target(v, state.tm))
    {
      if(!is_border(h, state.tm)) continue;
      const halfedge_descriptor n = next(h, state.tm);
      if(get(state.labelled, h) && !get(state.labelled, n)) { put(state.labels, n, get(state.labels, h)); put(state.labelled, n, true); }
      else if(!get(state.labelled, h) && get(state.labelled, n)) { put(state.labels, h, get(state.labels, n)); put(state.labelled, h, true); }
    }
  }
  void after_vertex_duplicated(vertex_descriptor original, vertex_descriptor copy)
  {
    put(state.uv, copy, get(state.uv, original));
    put(state.uncut, copy, get(state.uncut, original));
    put(state.stamp, copy, get(state.stamp, original));
    put(state.is_source, copy, get(state.is_source, original));
  }
};

} // namespace cut_graph_builder_detail
} // namespace internal

template <class TriangleMesh, class VertexPointMap>
template <class Point>
void Cut_graph_builder<TriangleMesh, VertexPointMap>::build(const Options& options,
                                                            Cut_graph<TriangleMesh, Point>& out) const
{
  using namespace internal::cut_graph_builder_detail;
  typedef typename Cut_graph<TriangleMesh, Point>::Label_map Label_map;
  typedef Link_state<TriangleMesh, Label_map> State;
  typedef std::chrono::steady_clock Clock;
  auto ms_since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  const std::size_t npos = Indexed::npos;

  out.statistics = Cut_graph_statistics();
  Cut_graph_statistics& stats = out.statistics;
  // Release the previous label map before the mesh it lives in is cleared: clearing a Surface_mesh
  // frees all its property arrays, and the old map's deleter would later remove the array it
  // remembers by address, which may by then be a new array of the same address (the labels of
  // this build): a use after free when a Cut_graph is built into twice (seen as an intermittent
  // double free in GrowthGuardGivesAClearError).
  out.labels = typename Cut_graph<TriangleMesh, Point>::Label_map();
  clear(out.disk);
  clear(out.refined_mesh);
  out.seam_edges.clear();
  out.disk_boundary.clear();
  out.disk_to_refined_vertices.clear();
  out.disk_to_refined_faces.clear();
  out.polylines.clear();

  const std::size_t n_star = m_indexed.vertices.size();
  const std::size_t loops_star = m_indexed.border_loops.size();
  stats.input_boundaries = loops_star;

  // Validate the options against M*.
  std::size_t source_index = npos;
  if(options.variant == Link_variant::source_point)
  {
    if(options.source_point == GT::null_vertex())
      throw std::invalid_argument("Cut_graph_builder: the source-point variant needs a source vertex");
    source_index = index_of_vertex(options.source_point);
    if(source_index >= n_star || m_indexed.vertices[source_index] != options.source_point)
      throw std::invalid_argument("Cut_graph_builder: the source vertex is not a vertex of M*");
  }
  std::size_t outer_star = npos;
  if(loops_star > 0)
  {
    if(source_index != npos && m_indexed.loop_of_vertex[source_index] != npos)
      outer_star = m_indexed.loop_of_vertex[source_index];
    else if(options.outer_boundary != GT::null_halfedge())
    {
      if(!is_border(options.outer_boundary, m_mesh))
        throw std::invalid_argument("Cut_graph_builder: the outer boundary halfedge is not a border halfedge of M*");
      outer_star = m_indexed.loop_of_vertex[index_of_vertex(source(options.outer_boundary, m_mesh))];
    }
    else if(options.schedule == Embedding_schedule::single && options.variant == Link_variant::bifurcations)
      outer_star = central_border_loop(); // one embedding must resolve every hole
    else
      outer_star = internal::longest_border_loop(m_indexed);
  }

  // The working disk: a copy of M* with its labels, gluing ids and (cached) embedding.
  std::vector<vertex_descriptor> disk_vertex(n_star);
  std::vector<halfedge_descriptor> disk_loop_start(loops_star);
  {
    const auto& vim = m_vim;
    std::unordered_map<std::size_t, std::size_t> loop_start_of_source; // M* vertex index -> loop
    for(std::size_t k = 0; k < loops_star; ++k)
      loop_start_of_source[m_indexed.border_loops[k][0]] = k;
    CGAL::copy_face_graph(m_mesh, out.disk,
        CGAL::parameters::vertex_point_map(m_vpm)
            .vertex_to_vertex_output_iterator(boost::make_function_output_iterator(
                [&](const std::pair<vertex_descriptor, vertex_descriptor>& p) {
                  disk_vertex[static_cast<std::size_t>(get(vim, p.first))] = p.second;
                }))
            .halfedge_to_halfedge_output_iterator(boost::make_function_output_iterator(
                [&](const std::pair<halfedge_descriptor, halfedge_descriptor>& p) {
                  if(!is_border(p.first, m_mesh)) return;
                  auto it = loop_start_of_source.find(static_cast<std::size_t>(get(vim, source(p.first, m_mesh))));
                  if(it != loop_start_of_source.end() && m_indexed.border_loop_halfedges[it->second] == p.first)
                    disk_loop_start[it->second] = p.second;
                })));
  }
  TriangleMesh& disk = out.disk;
  out.labels = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), disk);
  State state(disk, out.labels);
  for(halfedge_descriptor h : halfedges(disk)) put(state.labelled, h, false);
  for(std::size_t i = 0; i < n_star; ++i)
  {
    put(state.uncut, disk_vertex[i], m_gluing[i]);
    put(state.stamp, disk_vertex[i], std::make_pair(std::size_t(0), std::size_t(0)));
  }
  state.next_uncut_id = n_star;
  for(std::size_t k = 0; k < loops_star; ++k)
  {
    halfedge_descriptor h = disk_loop_start[k];
    for(std::size_t l = 0; l < m_border_labels[k].size(); ++l, h = next(h, disk))
    {
      put(out.labels, h, m_border_labels[k][l]);
      put(state.labelled, h, true);
    }
  }
  const vertex_descriptor s = (source_index != npos) ? disk_vertex[source_index] : GT::null_vertex();
  // Only s itself and the copies that the link cuts make of it are link starts. A meridian through
  // s leaves a second copy of the same surface point on the partner side of the meridian; a link
  // from there would split that side (one extra side: eight.off had 11 instead of 3b̄ - 2 = 10).
  for(vertex_descriptor v : vertices(disk)) put(state.is_source, v, v == s);
  auto vpm = get(CGAL::vertex_point, disk);
  auto point_of = [&](vertex_descriptor v) {
    const auto& p = get(vpm, v);
    return std::array<double, 3>{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  auto length3 = [](const std::array<double, 3>& x, const std::array<double, 3>& y) {
    return std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]));
  };
  auto distance3 = [&](vertex_descriptor a, vertex_descriptor b) { return length3(point_of(a), point_of(b)); };
  auto edge_midpoint = [&](halfedge_descriptor h) {
    const std::array<double, 3> a = point_of(source(h, disk)), b = point_of(target(h, disk));
    return std::array<double, 3>{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
  };

  Link_visitor<TriangleMesh, State> visitor(state);
  internal::Surgery_options surgery_options;
  surgery_options.snap_tolerance = options.snap_tolerance;
  std::size_t step = 0; // link paths inserted so far

  // Cuts along the chains of halfedges `paths` (each from its start to its end), then labels the
  // new border halfedges Γ_k^± by the direction along their path, k counting from `step`. Several
  // paths are cut at once only when they all start at one vertex (the source point) and are
  // disjoint elsewhere: an edge at a copy of that vertex (`is_source`, not its partner across a
  // meridian, which may end a path) takes its path from its other end.
  auto cut_and_label = [&](const std::vector<std::vector<halfedge_descriptor> >& paths) {
    typedef std::pair<std::size_t, std::size_t> Stamp;
    const std::size_t first = step + 1, last = step + paths.size(); // stamps of the new paths
    for(std::size_t k = 0; k < paths.size(); ++k)
      for(std::size_t i = 0; i < paths[k].size(); ++i)
      {
        put(state.stamp, source(paths[k][i], disk), Stamp(first + k, i));
        put(state.stamp, target(paths[k][i], disk), Stamp(first + k, i + 1));
        stats.link_path_length += distance3(source(paths[k][i], disk), target(paths[k][i], disk));
      }
    const vertex_descriptor start = source(paths.front().front(), disk);
    const bool shared_start = paths.size() > 1;
    std::vector<edge_descriptor> cut_edges;
    std::size_t new_sides = 0;
    for(const std::vector<halfedge_descriptor>& path : paths)
      for(halfedge_descriptor h : path) cut_edges.push_back(edge(h, disk));
    internal::cut_along_edges(disk, cut_edges, vpm, visitor);
    // Every border halfedge at a vertex of the paths; the unlabelled ones are the new sides.
    halfedge_descriptor b = halfedge(start, disk);
    if(!is_border(b, disk))
      for(halfedge_descriptor h : halfedges_around_target(start, disk))
        if(is_border(h, disk)) { b = h; break; }
    if(!is_border(b, disk))
      throw std::runtime_error("Cut_graph_builder: internal error, the cut left its first vertex inside");
    for(halfedge_descriptor h : halfedges_around_face(b, disk))
    {
      if(get(state.labelled, h)) continue;
      Stamp ps = get(state.stamp, source(h, disk)), pt = get(state.stamp, target(h, disk));
      if(shared_start && get(state.is_source, source(h, disk))) ps = Stamp(pt.first, 0);
      if(shared_start && get(state.is_source, target(h, disk))) pt = Stamp(ps.first, 0);
      if(ps.first != pt.first || ps.first < first || ps.first > last)
        throw std::runtime_error("Cut_graph_builder: internal error, an unlabelled border edge off the link paths");
      Boundary_label label;
      label.kind = Boundary_label::link_path;
      label.index = ps.first - 1;
      label.is_reversed = pt.second < ps.second;
      put(out.labels, h, label);
      put(state.labelled, h, true);
      ++new_sides;
    }
    if(new_sides != 2 * cut_edges.size())
      throw std::runtime_error("Cut_graph_builder: internal error, the link paths do not all lie on one boundary after the cut");
    step += paths.size();
    stats.link_paths += paths.size();
  };

  if(loops_star == 0)
  {
    // Closed M*: one slit along a shortest edge path between two far-apart vertices.
    stats.closed_input = true;
    const Clock::time_point t0 = Clock::now();
    auto dijkstra = [&](vertex_descriptor from, std::vector<halfedge_descriptor>* path_to_farthest) {
      auto dist = get(CGAL::dynamic_vertex_property_t<double>(), disk);
      auto pred = get(CGAL::dynamic_vertex_property_t<halfedge_descriptor>(), disk);
      for(vertex_descriptor v : vertices(disk)) { put(dist, v, std::numeric_limits<double>::infinity()); put(pred, v, GT::null_halfedge()); }
      typedef std::pair<double, vertex_descriptor> Item;
      auto greater = [](const Item& a, const Item& b) { return a.first > b.first; };
      std::priority_queue<Item, std::vector<Item>, decltype(greater)> queue(greater);
      put(dist, from, 0.);
      queue.push(Item(0., from));
      vertex_descriptor farthest = from;
      double far = 0.;
      while(!queue.empty())
      {
        const Item it = queue.top();
        queue.pop();
        if(it.first > get(dist, it.second)) continue;
        if(it.first > far) { far = it.first; farthest = it.second; }
        for(halfedge_descriptor h : halfedges_around_target(it.second, disk))
        {
          const vertex_descriptor w = source(h, disk);
          const double d = it.first + distance3(w, it.second);
          if(d < get(dist, w)) { put(dist, w, d); put(pred, w, opposite(h, disk)); queue.push(Item(d, w)); }
        }
      }
      if(path_to_farthest)
      {
        path_to_farthest->clear();
        for(vertex_descriptor v = farthest; v != from; v = source(get(pred, v), disk))
          path_to_farthest->push_back(get(pred, v));
        std::reverse(path_to_farthest->begin(), path_to_farthest->end());
      }
      return farthest;
    };
    vertex_descriptor a = (s != GT::null_vertex()) ? s : dijkstra(*vertices(disk).begin(), nullptr);
    std::vector<halfedge_descriptor> path;
    dijkstra(a, &path);
    if(path.empty())
      throw std::runtime_error("Cut_graph_builder: closed M* with a single vertex cannot be cut");
    if(path.size() == 1)
    {
      // A one-edge slit cuts the sphere into a disk whose boundary has two edges (a digon), which
      // the seam-mesh unfolding rejects: go a -> c -> b instead, through the shorter of the two
      // opposite vertices of the edge (a simple path, since c differs from a and b).
      const halfedge_descriptor ab = path.front();
      const vertex_descriptor va = source(ab, disk), vb = target(ab, disk);
      const vertex_descriptor c1 = target(next(ab, disk), disk);
      const vertex_descriptor c2 = target(next(opposite(ab, disk), disk), disk);
      const vertex_descriptor c = (distance3(va, c1) + distance3(c1, vb) <= distance3(va, c2) + distance3(c2, vb)) ? c1 : c2;
      const halfedge_descriptor ac = halfedge(va, c, disk).first, cb = halfedge(c, vb, disk).first;
      path.assign({ac, cb});
    }
    stats.linking_ms += ms_since(t0);
    const Clock::time_point t1 = Clock::now();
    cut_and_label(std::vector<std::vector<halfedge_descriptor> >(1, path));
    stats.surgery_ms += ms_since(t1);
  }
  else
  {
    // Representatives of the current boundary loops; `base` is the one holding the outer boundary
    // (or the source point); npos while an interior source point is not linked yet.
    std::vector<halfedge_descriptor> loops(disk_loop_start.begin(), disk_loop_start.end());
    std::size_t base = outer_star;
    const bool source_variant = options.variant == Link_variant::source_point;
    const bool s_interior = source_variant && m_indexed.loop_of_vertex[source_index] == npos;
    if(s_interior) base = npos;
    bool uv_fresh = false; // the uv map is a solve of the current surface (no surgery since)
    // The cost of one face crossed by a routed source link (`shortest_source_route`): twice the
    // mean edge length of M*, so that running along k edges of free surface is cheaper than
    // crossing about k/2 faces next to an earlier link.
    double crossing_penalty = 0.;
    if(source_variant)
    {
      for(edge_descriptor e : edges(disk)) crossing_penalty += distance3(source(halfedge(e, disk), disk), target(halfedge(e, disk), disk));
      crossing_penalty *= 2. / double((std::max)(std::size_t(1), std::size_t(num_edges(disk))));
    }

    auto embed = [&](std::size_t outer_loop_representative_index) {
      const Clock::time_point t0 = Clock::now();
      internal::Flat_planar_embedding local;
      const internal::Flat_planar_embedding* embedding = nullptr;
      Indexed indexed;
      if(step == 0)
      {
        // The surface is still M*: the cached embedding of M* serves.
        bool computed = false; // the loops are still those of M*, in the same order
        embedding = &cached_embedding(outer_loop_representative_index, options.weights, computed);
        for(std::size_t i = 0; i < n_star; ++i) put(state.uv, disk_vertex[i], embedding->uv[i]);
        if(computed) ++stats.number_of_embeddings;
      }
      else
      {
        internal::build_indexed_triangle_mesh(disk, vpm, indexed);
        const vertex_descriptor v = source(loops[outer_loop_representative_index], disk);
        std::size_t i = 0;
        while(i < indexed.vertices.size() && indexed.vertices[i] != v) ++i;
        internal::Planar_embedding_options eo;
        eo.weights = options.weights;
        local = internal::compute_flat_planar_embedding(indexed, indexed.loop_of_vertex[i], eo);
        embedding = &local;
        for(std::size_t j = 0; j < indexed.vertices.size(); ++j) put(state.uv, indexed.vertices[j], local.uv[j]);
        ++stats.number_of_embeddings;
      }
      const internal::Planar_embedding_report& r = embedding->report;
      if(r.fell_back_to_mean_value) ++stats.cotangent_fallbacks;
      stats.flipped_triangles = std::max(stats.flipped_triangles, r.flipped_triangles);
      stats.flipped_fan_triangles = std::max(stats.flipped_fan_triangles, r.flipped_fan_triangles);
      state.uv_valid = true;
      uv_fresh = true;
      stats.embedding_ms += ms_since(t0);
    };

    auto is_link_junction = [&](vertex_descriptor v) {
      for(halfedge_descriptor h : halfedges_around_target(v, disk))
      {
        if(is_border(h, disk) && get(state.labels, h).kind == Boundary_label::link_path) return true;
        if(is_border(opposite(h, disk), disk) && get(state.labels, opposite(h, disk)).kind == Boundary_label::link_path) return true;
      }
      return false;
    };

    // Walks from vertex state or edge state towards q; see the method notes "Tracing a segment".
    // Returns false if the segment leaves the surface (meets a boundary before q).
    auto trace = [&](vertex_descriptor vp, vertex_descriptor vq, Surface_curve<TriangleMesh>& curve) {
      curve.points.clear();
      curve.is_closed = false;
      const Uv P = get(state.uv, vp), Q = get(state.uv, vq);
      // A face around v (or around one of its copies at the same uv, for the single schedule's
      // slits) whose corner contains the direction towards Q: returns the halfedge h with
      // target(h) == v of that face, and how the segment leaves the corner.
      enum Way_out { none, through_opposite_edge, along_next, along_previous };
      auto leave_vertex = [&](vertex_descriptor v, halfedge_descriptor& corner) -> Way_out {
        const Uv V = get(state.uv, v);
        for(halfedge_descriptor h : halfedges_around_target(v, disk))
        {
          if(is_border(h, disk)) continue;
          const vertex_descriptor u = source(h, disk), w = target(next(h, disk), disk);
          const Uv U = get(state.uv, u), W = get(state.uv, w);
          const CGAL::Orientation ow = orient(V, W, Q), ou = orient(V, U, Q);
          corner = h;
          if(ow == CGAL::LEFT_TURN && ou == CGAL::RIGHT_TURN) return through_opposite_edge;
          if(ow == CGAL::COLLINEAR && (W[0] - V[0]) * (Q[0] - V[0]) + (W[1] - V[1]) * (Q[1] - V[1]) > 0. && ou == CGAL::RIGHT_TURN)
            return along_next;
          if(ou == CGAL::COLLINEAR && (U[0] - V[0]) * (Q[0] - V[0]) + (U[1] - V[1]) * (Q[1] - V[1]) > 0. && ow == CGAL::LEFT_TURN)
            return along_previous;
        }
        return none;
      };
      auto push_vertex = [&](halfedge_descriptor h_to_v) {
        Edge_point<TriangleMesh> ep;
        ep.halfedge = h_to_v;
        ep.t = 1.;
        curve.points.push_back(ep);
      };
      auto push_crossing = [&](halfedge_descriptor e) { // e = x -> y crossed by the line P Q
        const double ox = signed_area(P, Q, get(state.uv, source(e, disk)));
        const double oy = signed_area(P, Q, get(state.uv, target(e, disk)));
        double t = (ox != oy) ? ox / (ox - oy) : 0.5;
        t = std::min(1. - 1e-12, std::max(1e-12, t));
        // The surgery snaps crossings near a vertex to it; near a border vertex that would make the
        // link path touch a boundary (or slide along it to a link end): keep such crossings just
        // outside the snapping range.
        const double keep = std::min(0.5, 1.01 * options.snap_tolerance);
        if(t < keep && is_border(source(e, disk), disk)) t = keep;
        if(t > 1. - keep && is_border(target(e, disk), disk)) t = 1. - keep;
        Edge_point<TriangleMesh> ep;
        ep.halfedge = e;
        ep.t = t;
        curve.points.push_back(ep);
      };

      // Start: vp or a copy at the same uv.
      vertex_descriptor v = vp;
      halfedge_descriptor corner = GT::null_halfedge();
      Way_out way_out = leave_vertex(v, corner);
      if(way_out == none)
      {
        const std::size_t id = get(state.uncut, vp);
        // Copies of vp are border vertices with the same uncut id and the same uv; for the source
        // point, copies of s itself, not of its partner across a meridian (see `is_source`).
        const bool is_source_copy = get(state.is_source, vp);
        for(std::size_t r = 0; r < loops.size() && way_out == none; ++r)
          for(halfedge_descriptor b : halfedges_around_face(loops[r], disk))
          {
            const vertex_descriptor c = target(b, disk);
            if(c == vp || get(state.uncut, c) != id || get(state.uv, c) != P) continue;
            if(get(state.is_source, c) != is_source_copy) continue;
            way_out = leave_vertex(c, corner);
            if(way_out != none) { v = c; break; }
          }
        if(way_out == none) return false;
      }
      push_vertex(corner); // target(corner) == v
      const std::size_t guard = 4 * num_faces(disk) + 16;
      halfedge_descriptor entry = GT::null_halfedge(); // edge state: halfedge of the current face crossed into
      for(std::size_t iteration = 0; iteration < guard; ++iteration)
      {
        if(entry == GT::null_halfedge())
        {
          // Vertex state at v, leaving through `way_out` of the face of `corner`.
          const halfedge_descriptor h = corner;
          if(way_out == along_next || way_out == along_previous)
          {
            const halfedge_descriptor along = (way_out == along_next) ? next(h, disk) : opposite(h, disk); // v -> w or v -> u
            const vertex_descriptor w = target(along, disk);
            push_vertex(along);
            if(w == vq) return true;
            if(is_border(w, disk)) return false;
            v = w;
            way_out = leave_vertex(v, corner);
            if(way_out == none) return false;
            continue;
          }
          const halfedge_descriptor crossed = next(next(h, disk), disk); // w -> u
          if(target(next(h, disk), disk) == vq) { push_vertex(next(h, disk)); return true; }
          if(source(h, disk) == vq) { push_vertex(opposite(h, disk)); return true; }
          push_crossing(crossed);
          entry = opposite(crossed, disk);
          if(is_border(entry, disk)) return false;
        }
        // Edge state: entered the face of `entry` (x -> y, x left of P Q, y right).
        const halfedge_descriptor g = entry;
        const vertex_descriptor z = target(next(g, disk), disk);
        if(z == vq) { push_vertex(next(g, disk)); return true; }
        const CGAL::Orientation o = orient(P, Q, get(state.uv, z));
        if(o == CGAL::COLLINEAR)
        {
          push_vertex(next(g, disk));
          if(is_border(z, disk)) return false;
          v = z;
          entry = GT::null_halfedge();
          way_out = leave_vertex(v, corner);
          if(way_out == none) return false;
          continue;
        }
        const halfedge_descriptor crossed = (o == CGAL::LEFT_TURN) ? next(g, disk) : next(next(g, disk), disk);
        push_crossing(crossed);
        entry = opposite(crossed, disk);
        if(is_border(entry, disk)) return false;
      }
      return false;
    };

    // Multi-source Dijkstra (3D edge lengths) from `starts` to the nearest vertex of a loop other
    // than `base`, through interior vertices and interior edges only, so that the path is a simple
    // chord of the surface like a traced segment. Fills `curve` (vertex points), its ends and the
    // loop reached. O(n log n).
    // With `leave_through_faces`, a start may also leave through the middle of the edge opposite
    // to it in one of its faces, to the far corner of the face beyond: a start whose only face is
    // an ear (both neighbours on the boundary; e.g. the copies of s after several links through a
    // source point) has no interior edge, but that step still is a chord. It splits two faces.
    auto shortest_interior_edge_path = [&](const std::vector<vertex_descriptor>& starts, bool leave_through_faces,
                                           Surface_curve<TriangleMesh>& curve,
                                           vertex_descriptor& vp, vertex_descriptor& vq, std::size_t& reached_loop) {
      auto loop_of = get(CGAL::dynamic_vertex_property_t<std::size_t>(), disk);
      auto dist = get(CGAL::dynamic_vertex_property_t<double>(), disk);
      auto pred = get(CGAL::dynamic_vertex_property_t<halfedge_descriptor>(), disk);
      // For a vertex reached from a start through a face: the edge crossed (from the start's face,
      // so its source and target are the two other corners of that face); null otherwise.
      auto crossed = get(CGAL::dynamic_vertex_property_t<halfedge_descriptor>(), disk);
      for(vertex_descriptor v : vertices(disk))
      {
        put(loop_of, v, npos);
        put(dist, v, std::numeric_limits<double>::infinity());
        put(pred, v, GT::null_halfedge());
        put(crossed, v, GT::null_halfedge());
      }
      for(std::size_t r = 0; r < loops.size(); ++r)
        for(halfedge_descriptor b : halfedges_around_face(loops[r], disk)) put(loop_of, target(b, disk), r);
      typedef std::pair<double, vertex_descriptor> Item;
      auto greater = [](const Item& x, const Item& y) { return x.first > y.first; };
      std::priority_queue<Item, std::vector<Item>, decltype(greater)> queue(greater);
      for(vertex_descriptor v : starts) { put(dist, v, 0.); queue.push(Item(0., v)); }
      vertex_descriptor reached = GT::null_vertex();
      while(!queue.empty())
      {
        const Item it = queue.top();
        queue.pop();
        if(it.first > get(dist, it.second)) continue;
        const std::size_t r = get(loop_of, it.second);
        if(get(pred, it.second) != GT::null_halfedge() && r != npos && r != base) { reached = it.second; break; }
        if(get(pred, it.second) != GT::null_halfedge() && r != npos) continue; // back on the base loop
        for(halfedge_descriptor h : halfedges_around_source(it.second, disk))
        {
          if(is_border(h, disk) || is_border(opposite(h, disk), disk)) continue; // a boundary edge
          const vertex_descriptor w = target(h, disk);
          const double d = it.first + distance3(it.second, w);
          if(d < get(dist, w)) { put(dist, w, d); put(pred, w, h); put(crossed, w, GT::null_halfedge()); queue.push(Item(d, w)); }
        }
        if(!leave_through_faces || get(pred, it.second) != GT::null_halfedge()) continue;
        // A start: through the midpoint of the opposite edge x -> y of each of its faces (h runs
        // start -> x) to the corner z of the face beyond, if z is interior or on another loop.
        for(halfedge_descriptor h : halfedges_around_source(it.second, disk))
        {
          if(is_border(h, disk)) continue;
          const halfedge_descriptor xy = next(h, disk);
          if(is_border(opposite(xy, disk), disk)) continue;
          const vertex_descriptor z = target(next(opposite(xy, disk), disk), disk);
          if(is_border(z, disk) && (get(loop_of, z) == npos || get(loop_of, z) == base)) continue;
          if(z == it.second) continue;
          const std::array<double, 3> m = edge_midpoint(xy);
          const double d = it.first + length3(point_of(it.second), m) + length3(m, point_of(z));
          if(d < get(dist, z))
          {
            put(dist, z, d);
            put(pred, z, h); // only its source (the start) is read back
            put(crossed, z, xy);
            queue.push(Item(d, z));
          }
        }
      }
      if(reached == GT::null_vertex()) return false;
      // The vertices from the goal back to the start; a step reached through a face is the only
      // one whose halfedge does not point at its vertex (see `crossed`).
      std::vector<vertex_descriptor> chain;
      for(vertex_descriptor v = reached; get(pred, v) != GT::null_halfedge(); v = source(get(pred, v), disk))
        chain.push_back(v);
      std::reverse(chain.begin(), chain.end());
      curve.points.clear();
      curve.is_closed = false;
      Edge_point<TriangleMesh> ep;
      ep.t = 1.;
      ep.halfedge = opposite(get(pred, chain.front()), disk); // target: the start vertex
      curve.points.push_back(ep);
      for(vertex_descriptor v : chain)
      {
        if(get(crossed, v) != GT::null_halfedge())
        {
          ep.halfedge = get(crossed, v);
          ep.t = 0.5;
          curve.points.push_back(ep);
          ep.halfedge = next(opposite(get(crossed, v), disk), disk); // target: v, in the face beyond
          ep.t = 1.;
          curve.points.push_back(ep);
          continue;
        }
        ep.halfedge = get(pred, v);
        curve.points.push_back(ep);
      }
      vp = source(get(pred, chain.front()), disk);
      vq = reached;
      reached_loop = get(loop_of, reached);
      return true;
    };

    // The source variant's link when the straight segment from s cannot be traced in the current
    // embedding (it meets a linked hole, which still is a hole of the plane domain). A fresh
    // embedding would put the copies of s at the ends of the earlier link paths, and the next
    // segment would run alongside them, crossing every edge their insertion made: the mesh then
    // doubles every few links (elephant-with-holes, b̄ = 109: 2942 vertices of M* to 680k; cheese,
    // b̄ = 266: millions). Instead, a multi-source Dijkstra from the copies of s whose nodes are
    // the vertices and the edge midpoints of the disk, to the nearest vertex of another loop, with
    // 3D lengths plus `crossing_penalty` for each face crossed (each crossing adds a vertex and
    // splits two faces). The path follows interior edges where the surface is free, and crosses
    // faces only where earlier links leave no interior vertex, near s; no path gains by squeezing
    // along an earlier one, so each link adds O(its crossings) vertices.
    // Steps inside a face (u, v, w): vertex v to w along an interior edge; v to the midpoint of
    // the opposite edge; a midpoint into the face beyond its edge, to the far corner or to the
    // midpoint of one of the two other edges. Border vertices are entered only as goals.
    // Fills `curve` and its ends; false if no goal can be reached. O(n log n).
    auto shortest_source_route = [&](const std::vector<vertex_descriptor>& starts, Surface_curve<TriangleMesh>& curve_out,
                                     vertex_descriptor& vp_out, vertex_descriptor& vq_out, std::size_t& reached_loop) {
      const double infinity = std::numeric_limits<double>::infinity();
      // How a node was reached: from a vertex (`from_vertex`) or from the midpoint of the edge of
      // `from_edge`; `face_side` is the halfedge of that edge in the face the step crossed (null
      // for a step along an edge).
      struct Step
      {
        vertex_descriptor from_vertex = GT::null_vertex();
        halfedge_descriptor from_edge = GT::null_halfedge();
        halfedge_descriptor face_side = GT::null_halfedge();
      };
      auto loop_of = get(CGAL::dynamic_vertex_property_t<std::size_t>(), disk);
      auto vertex_distance = get(CGAL::dynamic_vertex_property_t<double>(), disk);
      auto edge_distance = get(CGAL::dynamic_edge_property_t<double>(), disk);
      auto vertex_step = get(CGAL::dynamic_vertex_property_t<Step>(), disk);
      auto is_start = get(CGAL::dynamic_vertex_property_t<bool>(), disk);
      auto edge_step = get(CGAL::dynamic_edge_property_t<Step>(), disk);
      for(vertex_descriptor v : vertices(disk))
      {
        put(loop_of, v, npos);
        put(vertex_distance, v, infinity);
        put(is_start, v, false);
      }
      for(edge_descriptor e : edges(disk)) put(edge_distance, e, infinity);
      for(std::size_t r = 0; r < loops.size(); ++r)
        for(halfedge_descriptor b : halfedges_around_face(loops[r], disk)) put(loop_of, target(b, disk), r);
      auto is_goal = [&](vertex_descriptor v) { return get(loop_of, v) != npos && get(loop_of, v) != base; };
      auto is_interior_edge = [&](halfedge_descriptor h) {
        return !is_border(h, disk) && !is_border(opposite(h, disk), disk);
      };
      // Nodes in the queue: a vertex, or an edge (its midpoint) given by one of its halfedges.
      struct Item { double d; vertex_descriptor v; halfedge_descriptor e; };
      auto greater = [](const Item& x, const Item& y) { return x.d > y.d; };
      std::priority_queue<Item, std::vector<Item>, decltype(greater)> queue(greater);
      auto relax_vertex = [&](vertex_descriptor w, double d, const Step& step_in) {
        if(is_border(w, disk) && !is_goal(w)) return;
        if(d >= get(vertex_distance, w)) return;
        put(vertex_distance, w, d);
        put(vertex_step, w, step_in);
        queue.push(Item{d, w, GT::null_halfedge()});
      };
      auto relax_edge = [&](halfedge_descriptor g, double d, const Step& step_in) {
        if(!is_interior_edge(g) || d >= get(edge_distance, edge(g, disk))) return;
        put(edge_distance, edge(g, disk), d);
        put(edge_step, edge(g, disk), step_in);
        queue.push(Item{d, GT::null_vertex(), g});
      };
      for(vertex_descriptor v : starts)
      {
        put(vertex_distance, v, 0.);
        put(vertex_step, v, Step());
        put(is_start, v, true);
        queue.push(Item{0., v, GT::null_halfedge()});
      }
      vertex_descriptor reached = GT::null_vertex();
      while(!queue.empty() && reached == GT::null_vertex())
      {
        const Item it = queue.top();
        queue.pop();
        if(it.v != GT::null_vertex())
        {
          const vertex_descriptor v = it.v;
          if(it.d > get(vertex_distance, v)) continue;
          if(is_goal(v)) { reached = v; break; }
          const std::array<double, 3> pv = point_of(v);
          for(halfedge_descriptor h : halfedges_around_target(v, disk))
          {
            if(is_border(h, disk)) continue;
            const halfedge_descriptor vw = next(h, disk), wu = next(vw, disk);
            Step along;
            along.from_vertex = v;
            if(is_interior_edge(vw)) relax_vertex(target(vw, disk), it.d + length3(pv, point_of(target(vw, disk))), along);
            Step across = along;
            across.face_side = wu;
            relax_edge(wu, it.d + length3(pv, edge_midpoint(wu)) + crossing_penalty, across);
          }
          continue;
        }
        const halfedge_descriptor e = it.e;
        if(it.d > get(edge_distance, edge(e, disk))) continue;
        // Into the face beyond the edge: the side of the edge not in the face it was entered from.
        const halfedge_descriptor entered = get(edge_step, edge(e, disk)).face_side;
        const halfedge_descriptor g = opposite(entered, disk); // x -> y in the face beyond
        if(is_border(g, disk)) continue;
        const std::array<double, 3> pm = edge_midpoint(g);
        Step across;
        across.from_edge = g;
        across.face_side = g;
        const halfedge_descriptor yz = next(g, disk), zx = next(yz, disk);
        relax_vertex(target(yz, disk), it.d + length3(pm, point_of(target(yz, disk))), across);
        Step to_yz = across, to_zx = across;
        to_yz.face_side = yz;
        to_zx.face_side = zx;
        relax_edge(yz, it.d + length3(pm, edge_midpoint(yz)) + crossing_penalty, to_yz);
        relax_edge(zx, it.d + length3(pm, edge_midpoint(zx)) + crossing_penalty, to_zx);
      }
      if(reached == GT::null_vertex()) return false;
      // Walk back from the goal to a start; every crossing step names its face, and a face
      // crossed twice would make the curve touch itself there.
      std::vector<Edge_point<TriangleMesh> > points;
      std::vector<face_descriptor> crossed_faces;
      Edge_point<TriangleMesh> ep;
      ep.halfedge = halfedge(reached, disk);
      ep.t = 1.;
      points.push_back(ep);
      Step step_back = get(vertex_step, reached);
      vertex_descriptor start = GT::null_vertex();
      for(std::size_t guard = 0; guard <= num_vertices(disk) + num_edges(disk); ++guard)
      {
        if(step_back.face_side != GT::null_halfedge()) crossed_faces.push_back(face(step_back.face_side, disk));
        if(step_back.from_vertex != GT::null_vertex())
        {
          const vertex_descriptor u = step_back.from_vertex;
          ep.halfedge = halfedge(u, disk);
          ep.t = 1.;
          points.push_back(ep);
          if(get(is_start, u)) { start = u; break; }
          step_back = get(vertex_step, u);
        }
        else if(step_back.from_edge != GT::null_halfedge())
        {
          ep.halfedge = step_back.from_edge;
          ep.t = 0.5;
          points.push_back(ep);
          step_back = get(edge_step, edge(step_back.from_edge, disk));
        }
        else
          return false;
      }
      if(start == GT::null_vertex()) return false;
      std::sort(crossed_faces.begin(), crossed_faces.end());
      if(std::adjacent_find(crossed_faces.begin(), crossed_faces.end()) != crossed_faces.end()) return false;
      std::reverse(points.begin(), points.end());
      curve_out.points = points;
      curve_out.is_closed = false;
      vp_out = start;
      vq_out = reached;
      reached_loop = get(loop_of, reached);
      return true;
    };

    // The source variant's link paths, all at once (Fig. 6c), so that no path has to squeeze
    // between the cuts of earlier ones (issue 6: one path after the other, cheese.off grew to 1.9M
    // vertices after 115 of its 265 links). They follow a shortest-path tree from s to the nearest
    // vertex of every boundary but the one through s, in the dual graph: faces joined across
    // interior edges, a face reached at the midpoint of its entry edge, 3D lengths. The dual graph
    // needs no interior vertex, so s may lie in a strip of faces without any. The faces around s are
    // the roots, left by their edge opposite s; a face (x, y, z) entered by x y is left by z x and
    // y z, and its far corner z may end a path; a neighbour of s on a boundary ends one along their
    // edge. An entry edge carries one curve per path below it, side by side: in the order from x to
    // y, the curves that leave by z x, the one that ends at z, those that leave by y z, so that no
    // two cross in any face, and curve j of n crosses the edge at t = (j + 1) / (n + 1). The curves
    // meet only at s and each ends on its own boundary: cut open, they give the word
    // γ₁Γ₁γ₂Γ₁⁻¹Γ₂γ₃Γ₂⁻¹… of 3b̄ - 2 sides (3b̄ for an interior s). Each crossing adds a vertex, so the
    // disk grows by twice the summed lengths of the paths in faces (cheese.off: M* 100,863
    // vertices, 1.19M crossings, 2.49M disk vertices; most of its M* are thin strips between
    // meridians, so edge paths through interior vertices, tried as a minimum-cost flow, saved 0.2%).
    // Fills `curves` in label order and returns the number of crossings; npos if a boundary cannot
    // be reached (the one-at-a-time route below then serves). Cost: O(F log F) for the tree, plus
    // the number of crossings.
    auto source_tree_curves = [&](std::vector<Surface_curve<TriangleMesh> >& curves) -> std::size_t {
      curves.clear();
      const double infinity = std::numeric_limits<double>::infinity();
      auto loop_of = get(CGAL::dynamic_vertex_property_t<std::size_t>(), disk);
      for(vertex_descriptor v : vertices(disk)) put(loop_of, v, npos);
      for(std::size_t r = 0; r < loops.size(); ++r)
        for(halfedge_descriptor b : halfedges_around_face(loops[r], disk)) put(loop_of, target(b, disk), r);
      auto is_goal = [&](vertex_descriptor v) { return get(loop_of, v) != npos && get(loop_of, v) != base; };
      // Per face: distance to the midpoint of its entry edge, the entry halfedge (in the face),
      // whether it is settled (the roots from the start), the curves through it, the label of the
      // first one, and the boundary whose path ends at its far corner.
      auto distance = get(CGAL::dynamic_face_property_t<double>(), disk);
      auto entry = get(CGAL::dynamic_face_property_t<halfedge_descriptor>(), disk);
      auto settled = get(CGAL::dynamic_face_property_t<bool>(), disk);
      auto through = get(CGAL::dynamic_face_property_t<std::size_t>(), disk);
      auto first_curve = get(CGAL::dynamic_face_property_t<std::size_t>(), disk);
      auto goal_at = get(CGAL::dynamic_face_property_t<std::size_t>(), disk);
      for(face_descriptor f : faces(disk))
      {
        put(distance, f, infinity);
        put(entry, f, GT::null_halfedge());
        put(settled, f, false);
        put(through, f, 0);
        put(goal_at, f, npos);
      }
      // The end of the path to each boundary: its vertex, and the face whose far corner it is (null:
      // the edge from s).
      struct Goal { double d; vertex_descriptor z; face_descriptor f; };
      std::vector<Goal> goals(loops.size(), Goal{infinity, GT::null_vertex(), GT::null_face()});
      auto offer = [&](vertex_descriptor z, double d, face_descriptor f) {
        if(is_goal(z) && d < goals[get(loop_of, z)].d) goals[get(loop_of, z)] = Goal{d, z, f};
      };
      typedef std::pair<double, face_descriptor> Item;
      auto greater = [](const Item& x, const Item& y) { return x.first > y.first; };
      std::priority_queue<Item, std::vector<Item>, decltype(greater)> queue(greater);
      auto relax = [&](halfedge_descriptor into, double d) { // into: the entry halfedge, in the face beyond
        if(is_border(into, disk)) return;
        const face_descriptor f = face(into, disk);
        if(get(settled, f) || d >= get(distance, f)) return;
        put(distance, f, d);
        put(entry, f, into);
        queue.push(Item(d, f));
      };
      const std::array<double, 3> ps = point_of(s);
      for(halfedge_descriptor h : halfedges_around_target(s, disk))
        if(!is_border(h, disk)) put(settled, face(h, disk), true); // the roots
      for(halfedge_descriptor h : halfedges_around_target(s, disk))
      {
        offer(source(h, disk), length3(ps, point_of(source(h, disk))), GT::null_face());
        if(is_border(h, disk)) continue;
        const halfedge_descriptor opposite_s = next(next(h, disk), disk);
        relax(opposite(opposite_s, disk), length3(ps, edge_midpoint(opposite_s)));
      }
      while(!queue.empty())
      {
        const Item it = queue.top();
        queue.pop();
        const face_descriptor f = it.second;
        if(get(settled, f)) continue;
        put(settled, f, true);
        const halfedge_descriptor xy = get(entry, f), yz = next(xy, disk), zx = next(yz, disk);
        const std::array<double, 3> m = edge_midpoint(xy);
        offer(target(yz, disk), it.first + length3(m, point_of(target(yz, disk))), f);
        relax(opposite(zx, disk), it.first + length3(m, edge_midpoint(zx)));
        relax(opposite(yz, disk), it.first + length3(m, edge_midpoint(yz)));
      }
      // The parent of a tree face: the face across its entry edge (a root, or a tree face).
      auto parent = [&](face_descriptor f) { return face(opposite(get(entry, f), disk), disk); };
      auto is_tree_child = [&](halfedge_descriptor side) { // side: a halfedge of a face, towards the child
        const halfedge_descriptor into = opposite(side, disk);
        return !is_border(into, disk) && get(entry, face(into, disk)) == into && get(through, face(into, disk)) > 0;
      };
      std::size_t number_of_curves = 0, crossings = 0;
      for(std::size_t r = 0; r < loops.size(); ++r)
      {
        if(r == base) continue;
        if(goals[r].z == GT::null_vertex()) return npos;
        ++number_of_curves;
        if(goals[r].f == GT::null_face()) continue;
        put(goal_at, goals[r].f, r);
        for(face_descriptor f = goals[r].f; get(entry, f) != GT::null_halfedge(); f = parent(f))
        {
          put(through, f, get(through, f) + 1);
          ++crossings;
        }
      }
      // Labels, top down: around s, an edge to a boundary takes the next label, and the face beyond
      // the edge opposite s the next `through` ones; the curves through a face (x, y, z) entered by
      // x y, from `first_curve` on, are those of the child across z x, the one ending at z, those
      // of the child across y z.
      std::vector<std::size_t> loop_of_curve(number_of_curves, npos);
      std::size_t next_label = 0;
      std::vector<face_descriptor> stack;
      for(halfedge_descriptor h : halfedges_around_target(s, disk))
      {
        const vertex_descriptor a = source(h, disk);
        if(is_goal(a) && goals[get(loop_of, a)].z == a && goals[get(loop_of, a)].f == GT::null_face())
          loop_of_curve[next_label++] = get(loop_of, a);
        if(is_border(h, disk) || !is_tree_child(next(next(h, disk), disk))) continue;
        const face_descriptor root_child = face(opposite(next(next(h, disk), disk), disk), disk);
        put(first_curve, root_child, next_label);
        next_label += get(through, root_child);
        stack.assign(1, root_child);
        while(!stack.empty())
        {
          const face_descriptor f = stack.back();
          stack.pop_back();
          const halfedge_descriptor xy = get(entry, f), yz = next(xy, disk), zx = next(yz, disk);
          std::size_t label = get(first_curve, f);
          if(is_tree_child(zx))
          {
            const face_descriptor child = face(opposite(zx, disk), disk);
            put(first_curve, child, label);
            label += get(through, child);
            stack.push_back(child);
          }
          if(get(goal_at, f) != npos) loop_of_curve[label++] = get(goal_at, f);
          if(is_tree_child(yz))
          {
            const face_descriptor child = face(opposite(yz, disk), disk);
            put(first_curve, child, label);
            stack.push_back(child);
          }
        }
      }
      if(next_label != number_of_curves)
        throw std::runtime_error("Cut_graph_builder: internal error, the source tree lost a link path");
      // Each curve: s, its crossings from the root down, its end.
      std::vector<face_descriptor> branch;
      curves.resize(number_of_curves);
      for(std::size_t k = 0; k < number_of_curves; ++k)
      {
        const Goal& goal = goals[loop_of_curve[k]];
        Surface_curve<TriangleMesh>& curve = curves[k];
        curve.is_closed = false;
        Edge_point<TriangleMesh> ep;
        ep.halfedge = halfedge(s, disk);
        ep.t = 1.;
        curve.points.push_back(ep);
        branch.clear();
        if(goal.f != GT::null_face())
          for(face_descriptor f = goal.f; get(entry, f) != GT::null_halfedge(); f = parent(f)) branch.push_back(f);
        for(std::size_t i = branch.size(); i-- > 0;)
        {
          ep.halfedge = get(entry, branch[i]);
          ep.t = double(k - get(first_curve, branch[i]) + 1) / double(get(through, branch[i]) + 1);
          curve.points.push_back(ep);
        }
        ep.halfedge = halfedge(goal.z, disk);
        ep.t = 1.;
        curve.points.push_back(ep);
      }
      return crossings;
    };

    // The growth guard (`Cut_graph_builder_options::maximum_growth`) on a disk of `size` vertices
    // after `links` link paths (`predicted`: before the surgery); `why` ends the message.
    auto check_growth = [&](std::size_t size, std::size_t links, bool predicted, const std::string& why) {
      if(double(size) <= options.maximum_growth * double(n_star) + double(options.growth_allowance))
        return;
      std::ostringstream message;
      message << "Cut_graph_builder: the disk " << (predicted ? "would grow to " : "grew to ") << size
              << " vertices after " << links
              << " link paths (M* has " << n_star << " vertices and " << loops_star << " boundaries; the limit is "
              << options.maximum_growth << "x + " << options.growth_allowance << "): " << why;
      throw std::runtime_error(message.str());
    };

    bool linked_through_tree = false;
    if(source_variant)
    {
      const Clock::time_point t0 = Clock::now();
      std::vector<Surface_curve<TriangleMesh> > curves;
      const std::size_t crossings = source_tree_curves(curves);
      stats.linking_ms += ms_since(t0);
      linked_through_tree = (crossings != npos);
      if(linked_through_tree && !curves.empty())
      {
        // Known before any surgery: each crossing becomes a vertex and the cut doubles it; s and the
        // path ends get a copy per path.
        check_growth(num_vertices(disk) + 2 * crossings + 2 * curves.size(), curves.size(), true,
                     "the link paths through the source point, a tree of shortest paths side by side, cross " +
                         std::to_string(crossings) + " edges of M*");
        const Clock::time_point t1 = Clock::now();
        internal::Surgery_options tree_surgery = surgery_options;
        tree_surgery.open_curves_may_share_ends = true;
        const std::vector<std::vector<halfedge_descriptor> > paths =
            internal::insert_curves(disk, curves, vpm, tree_surgery, visitor);
        for(const std::vector<halfedge_descriptor>& path : paths)
          if(path.empty()) throw std::runtime_error("Cut_graph_builder: a link path through the source point has no edge");
        cut_and_label(paths);
        stats.surgery_ms += ms_since(t1);
      }
    }

    while(!linked_through_tree)
    {
      // Current loops: mark each border vertex with its loop.
      const Clock::time_point t_link = Clock::now();
      if(source_variant && base == npos)
      {
        // s interior: it becomes a border vertex after its first link.
        if(is_border(s, disk))
          for(std::size_t r = 0; r < loops.size(); ++r)
            for(halfedge_descriptor b : halfedges_around_face(loops[r], disk))
              if(target(b, disk) == s) base = r;
      }
      const bool done = (base != npos && loops.size() == 1);
      if(done) break;

      bool traced = false;
      Surface_curve<TriangleMesh> curve;
      std::size_t target_loop = npos;
      vertex_descriptor vp = GT::null_vertex(), vq = GT::null_vertex();
      std::vector<vertex_descriptor> allowed_starts; // the allowed link starts of the last attempt
      for(int attempt = 0; attempt < 2 && !traced; ++attempt)
      {
        const bool need_embedding = !state.uv_valid || attempt == 1 ||
                                    (options.schedule == Embedding_schedule::paper && !uv_fresh);
        if(need_embedding)
        {
          if(attempt == 1 && uv_fresh)
            break; // a fresh embedding already failed
          if(attempt == 1) ++stats.reembeddings;
          stats.linking_ms += ms_since(t_link);
          embed(base == npos ? outer_star : base);
        }
        const Clock::time_point t0 = Clock::now();
        // Allowed set A (segments and/or points) on the base loop, targets T: the other loops.
        std::vector<Segment_tree::Segment> a_segments, t_segments;
        std::vector<halfedge_descriptor> a_halfedges, t_halfedges;
        std::vector<std::pair<Uv, vertex_descriptor> > a_points;
        std::vector<std::size_t> t_loop_of_segment;
        for(std::size_t r = 0; r < loops.size(); ++r)
        {
          if(r == base) continue;
          for(halfedge_descriptor b : halfedges_around_face(loops[r], disk))
          {
            t_segments.push_back(Segment_tree::Segment{get(state.uv, source(b, disk)), get(state.uv, target(b, disk)),
                                                       t_segments.size()});
            t_halfedges.push_back(b);
            t_loop_of_segment.push_back(r);
          }
        }
        // Without bifurcations, A is the part of the base loop that came from M*, minus the edges
        // that touch a link end (so that no two link ends meet and p never has to move onto one);
        // only if nothing is left are those edges allowed again.
        for(int strict = 1; strict >= 0 && a_points.empty() && a_segments.empty(); --strict)
        {
          if(base == npos) break;
          for(halfedge_descriptor b : halfedges_around_face(loops[base], disk))
          {
            const vertex_descriptor x = source(b, disk), y = target(b, disk);
            if(source_variant)
            {
              if(get(state.is_source, y)) a_points.emplace_back(get(state.uv, y), y);
              continue;
            }
            if(options.variant == Link_variant::no_bifurcations)
            {
              if(get(state.labels, b).kind == Boundary_label::link_path) continue;
              if(strict && (is_link_junction(x) || is_link_junction(y))) continue;
            }
            a_segments.push_back(Segment_tree::Segment{get(state.uv, x), get(state.uv, y), a_segments.size()});
            a_halfedges.push_back(b);
            if(options.variant == Link_variant::bifurcations || !is_link_junction(y))
              a_points.emplace_back(get(state.uv, y), y);
          }
        }
        if(source_variant && base == npos) a_points.emplace_back(get(state.uv, s), s);
        allowed_starts.clear();
        for(const auto& ap : a_points) allowed_starts.push_back(ap.second);
        if(t_segments.empty()) throw std::runtime_error("Cut_graph_builder: internal error, no target boundary");
        if(a_points.empty() && a_segments.empty())
          throw std::runtime_error("Cut_graph_builder: no allowed part of the outer boundary is left");
        Segment_tree t_tree, a_tree;
        t_tree.build(t_segments);
        a_tree.build(a_segments);
        // Exact closest pair of two sets of disjoint segments: it is attained at an end point of
        // one of them, so query each end point against the other set. The ends are then put on
        // the nearer vertex of their edge (the other one is kept as a second choice).
        double best = std::numeric_limits<double>::infinity();
        vertex_descriptor vp_other = GT::null_vertex(), vq_other = GT::null_vertex();
        vp = vq = GT::null_vertex();
        for(const auto& ap : a_points)
        {
          const Segment_tree::Nearest nq = t_tree.nearest(ap.first);
          if(nq.squared_distance < best)
          {
            best = nq.squared_distance;
            vp = ap.second;
            vp_other = GT::null_vertex();
            const halfedge_descriptor e = t_halfedges[nq.id];
            vq = (nq.t < 0.5) ? source(e, disk) : target(e, disk);
            vq_other = (nq.t < 0.5) ? target(e, disk) : source(e, disk);
            target_loop = t_loop_of_segment[nq.id];
          }
        }
        if(!a_tree.empty())
          for(std::size_t k = 0; k < t_segments.size(); ++k)
          {
            const Segment_tree::Nearest np = a_tree.nearest(t_segments[k].b);
            if(np.squared_distance < best)
            {
              best = np.squared_distance;
              const halfedge_descriptor e = a_halfedges[np.id];
              vertex_descriptor first = (np.t < 0.5) ? source(e, disk) : target(e, disk);
              vertex_descriptor second = (np.t < 0.5) ? target(e, disk) : source(e, disk);
              if(options.variant == Link_variant::no_bifurcations && is_link_junction(first)) std::swap(first, second);
              vp = first;
              vp_other = second;
              vq = target(t_halfedges[k], disk);
              vq_other = GT::null_vertex();
              target_loop = t_loop_of_segment[k];
            }
          }
        if(vp == GT::null_vertex() || vq == GT::null_vertex())
          throw std::runtime_error("Cut_graph_builder: no closest pair found");
        traced = trace(vp, vq, curve);
        // Moving an end to a vertex can, rarely, make the segment graze a boundary: try the other
        // vertices of the two edges.
        if(!traced && vq_other != GT::null_vertex()) { traced = trace(vp, vq_other, curve); if(traced) vq = vq_other; }
        if(!traced && vp_other != GT::null_vertex() &&
           !(options.variant == Link_variant::no_bifurcations && is_link_junction(vp_other)))
        {
          traced = trace(vp_other, vq, curve);
          if(traced) vp = vp_other;
        }
        // Through s, a segment that meets a linked hole is replaced by a routed path in the same
        // surface, not by a fresh embedding (see `shortest_source_route`).
        if(!traced && source_variant)
        {
          traced = shortest_source_route(allowed_starts, curve, vp, vq, target_loop);
          if(traced) ++stats.edge_path_fallbacks;
        }
        stats.linking_ms += ms_since(t0);
      }
      if(!traced)
      {
        // The straight segment could not be traced (see `Cut_graph_statistics::edge_path_fallbacks`):
        // link instead along a shortest edge path (3D lengths) through interior vertices and edges,
        // from an allowed start to a vertex of another boundary.
        traced = shortest_interior_edge_path(allowed_starts, false, curve, vp, vq, target_loop);
        if(!traced) traced = shortest_interior_edge_path(allowed_starts, true, curve, vp, vq, target_loop);
        if(!traced)
          throw std::runtime_error("Cut_graph_builder: link path " + std::to_string(step) +
                                   ": no segment can be traced and no interior edge path joins the allowed "
                                   "part of the outer boundary to another boundary");
        ++stats.edge_path_fallbacks;
      }
      if(options.variant == Link_variant::bifurcations && is_link_junction(vp)) ++stats.bifurcations;

      if(options.straighten_links)
      {
        internal::Straightening_options straightening;
        straightening.border_clearance = (std::max)(straightening.border_clearance, 1.01 * options.snap_tolerance);
        if(internal::straighten_curve(disk, vpm, curve, straightening)) ++stats.straightened_links;
      }
      const Clock::time_point t1 = Clock::now();
      std::vector<Surface_curve<TriangleMesh> > curves(1, curve);
      std::vector<std::vector<halfedge_descriptor> > paths =
          internal::insert_curves(disk, curves, vpm, surgery_options, visitor);
      if(paths.empty() || paths[0].empty())
        throw std::runtime_error("Cut_graph_builder: link path " + std::to_string(step) + " has no edge");
      uv_fresh = false;
      if(options.schedule == Embedding_schedule::paper) state.uv_valid = false;
      cut_and_label(paths);
      stats.surgery_ms += ms_since(t1);
      check_growth(num_vertices(disk), step, false, std::string("the link paths ") + (source_variant ? "through the source point " : "") +
                   "cross ever more edges between the earlier ones on this mesh" +
                   (source_variant ? "; the bifurcation variant does not" : ""));
      // The target loop merged into the base loop (a slit from an interior s leaves it as the base).
      if(base == npos)
        base = target_loop;
      else
      {
        loops.erase(loops.begin() + static_cast<std::ptrdiff_t>(target_loop));
        if(target_loop < base) --base;
      }
    }
  }

  // Outputs.
  const Clock::time_point t_out = Clock::now();
  {
    halfedge_descriptor start = GT::null_halfedge();
    for(halfedge_descriptor h : halfedges(disk))
      if(is_border(h, disk)) { start = h; break; }
    if(start != GT::null_halfedge())
      for(halfedge_descriptor h : halfedges_around_face(start, disk)) out.disk_boundary.push_back(h);
  }
  // The refined mesh: the disk's faces with the copies of each uncut point merged.
  {
    // Uncut ids are dense: the gluing classes of M* (below n_star) and one per new vertex.
    std::vector<vertex_descriptor> refined_of_uncut(state.next_uncut_id, GT::null_vertex());
    auto rvpm = get(CGAL::vertex_point, out.refined_mesh);
    reserve(out.refined_mesh, static_cast<typename GT::vertices_size_type>(num_vertices(disk)),
            static_cast<typename GT::edges_size_type>(num_edges(disk)),
            static_cast<typename GT::faces_size_type>(num_faces(disk)));
    out.disk_to_refined_vertices.reserve(num_vertices(disk));
    for(vertex_descriptor v : vertices(disk))
    {
      const std::size_t id = get(state.uncut, v);
      if(refined_of_uncut[id] == GT::null_vertex())
      {
        const vertex_descriptor r = add_vertex(out.refined_mesh);
        put(rvpm, r, get(vpm, v));
        refined_of_uncut[id] = r;
      }
      out.disk_to_refined_vertices.emplace_back(v, refined_of_uncut[id]);
    }
    // Faces in breadth-first order over the disk, so that each new face meets the added ones along
    // an edge where possible (Euler::add_face copes with the remaining pinched intermediate fans).
    auto visited = get(CGAL::dynamic_face_property_t<bool>(), disk);
    for(face_descriptor f : faces(disk)) put(visited, f, false);
    std::vector<vertex_descriptor> corners;
    for(face_descriptor seed : faces(disk))
    {
      if(get(visited, seed)) continue;
      std::queue<face_descriptor> queue;
      queue.push(seed);
      put(visited, seed, true);
      while(!queue.empty())
      {
        const face_descriptor f = queue.front();
        queue.pop();
        corners.clear();
        for(halfedge_descriptor h : halfedges_around_face(halfedge(f, disk), disk))
          corners.push_back(refined_of_uncut[get(state.uncut, target(h, disk))]);
        const face_descriptor rf = CGAL::Euler::add_face(corners, out.refined_mesh);
        if(rf == boost::graph_traits<TriangleMesh>::null_face())
          throw std::runtime_error("Cut_graph_builder: gluing the disk back failed at a face (non-manifold gluing)");
        out.disk_to_refined_faces.emplace_back(f, rf);
        for(halfedge_descriptor h : halfedges_around_face(halfedge(f, disk), disk))
        {
          const halfedge_descriptor o = opposite(h, disk);
          if(!is_border(o, disk) && !get(visited, face(o, disk))) { put(visited, face(o, disk), true); queue.push(face(o, disk)); }
        }
      }
    }
    // Seam edges: border edges of the disk that are interior in the refined mesh.
    for(halfedge_descriptor b : out.disk_boundary)
    {
      const vertex_descriptor x = refined_of_uncut[get(state.uncut, source(b, disk))];
      const vertex_descriptor y = refined_of_uncut[get(state.uncut, target(b, disk))];
      // b runs x -> y outside the disk; the refined face next to it holds y -> x.
      const std::pair<halfedge_descriptor, bool> hr = halfedge(y, x, out.refined_mesh);
      if(!hr.second)
        throw std::runtime_error("Cut_graph_builder: internal error, a disk border edge is missing in the refined mesh");
      if(is_border(opposite(hr.first, out.refined_mesh), out.refined_mesh)) continue;
      // Each seam edge appears twice on the disk boundary (its two sides): keep it once.
      if(get(state.uncut, source(b, disk)) < get(state.uncut, target(b, disk)))
        out.seam_edges.push_back(edge(hr.first, out.refined_mesh));
    }
    // Polylines: chains of seam edges between vertices of seam degree != 2.
    auto seam_flag = get(CGAL::dynamic_edge_property_t<bool>(), out.refined_mesh);
    auto used = get(CGAL::dynamic_edge_property_t<bool>(), out.refined_mesh);
    for(edge_descriptor e : edges(out.refined_mesh)) { put(seam_flag, e, false); put(used, e, false); }
    for(edge_descriptor e : out.seam_edges) put(seam_flag, e, true);
    auto seam_degree = [&](vertex_descriptor v) {
      std::size_t d = 0;
      for(halfedge_descriptor h : halfedges_around_target(v, out.refined_mesh))
        if(get(seam_flag, edge(h, out.refined_mesh))) ++d;
      return d;
    };
    auto walk = [&](halfedge_descriptor h) { // h: first seam halfedge, walked from its source
      std::vector<Point> line(1, get(rvpm, source(h, out.refined_mesh)));
      while(true)
      {
        put(used, edge(h, out.refined_mesh), true);
        const vertex_descriptor v = target(h, out.refined_mesh);
        line.push_back(get(rvpm, v));
        stats.cut_length += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(rvpm, source(h, out.refined_mesh)), get(rvpm, v))));
        if(seam_degree(v) != 2) break;
        halfedge_descriptor nh = GT::null_halfedge();
        for(halfedge_descriptor g : halfedges_around_source(v, out.refined_mesh))
          if(get(seam_flag, edge(g, out.refined_mesh)) && !get(used, edge(g, out.refined_mesh))) { nh = g; break; }
        if(nh == GT::null_halfedge()) break; // closed chain
        h = nh;
      }
      out.polylines.push_back(line);
    };
    for(edge_descriptor e : out.seam_edges)
    {
      if(get(used, e)) continue;
      for(int side = 0; side < 2; ++side)
      {
        const halfedge_descriptor h = side == 0 ? halfedge(e, out.refined_mesh) : opposite(halfedge(e, out.refined_mesh), out.refined_mesh);
        if(seam_degree(source(h, out.refined_mesh)) != 2) { walk(h); break; }
      }
    }
    // Remaining: chains that start at seam-degree-2 vertices only (closed loops), and the pieces
    // of chains with both ends at degree != 2 starting from the other end (walked above).
    for(edge_descriptor e : out.seam_edges)
    {
      if(get(used, e)) continue;
      const halfedge_descriptor h = halfedge(e, out.refined_mesh);
      if(seam_degree(source(h, out.refined_mesh)) != 2)
        walk(h);
      else if(seam_degree(target(h, out.refined_mesh)) != 2)
        walk(opposite(h, out.refined_mesh));
      else
        walk(h);
    }
  }
  stats.output_ms += ms_since(t_out);
}

/// One-call form: builds the disk M̄ and the cut-graph γ of `m_star` (labels of its border
/// halfedges in `labels`) into `output`. See `Cut_graph_builder`.
template <class TriangleMesh, class BoundaryLabelMap, class Point>
void build_cut_graph(const TriangleMesh& m_star, BoundaryLabelMap labels, Cut_graph<TriangleMesh, Point>& output,
                     const Cut_graph_builder_options<TriangleMesh>& options = Cut_graph_builder_options<TriangleMesh>())
{
  Cut_graph_builder<TriangleMesh> builder(m_star, labels);
  builder.build(options, output);
}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_CUT_GRAPH_BUILDER_H
