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
#include <CGAL/Surface_mesh_cut_graph/internal/Closed_surface_slit.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Cut_graph_output.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Dijkstra_linker.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_graph.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Planar_embedding.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Segment_linker.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Source_tree_linker.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>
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
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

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
  /// variant: each segment joins a closest pair of points between the part already linked (its
  /// boundaries and link paths) and another boundary, and such a segment crosses no earlier slit.
  /// For the other variants a segment may have to cross a slit: the builder then re-embeds for that
  /// step (counted in `Cut_graph_statistics::number_of_embeddings`). The argument needs an embedding
  /// that double precision resolves everywhere, so with bifurcations and no outer boundary given the
  /// circle holds a central boundary of M* rather than the longest one when the longest lies much
  /// farther from some other boundary (see `Cut_graph_builder`); a surface too long for any single
  /// embedding still re-embeds where a segment cannot be traced.
  single
};

/// The name of `v` on the command line ("bifurcations", "no-bifurcations", "source").
inline const char* link_variant_name(Link_variant v)
{
  switch(v) {
    case Link_variant::bifurcations: return "bifurcations";
    case Link_variant::no_bifurcations: return "no-bifurcations";
    case Link_variant::source_point: return "source";
  }
  return "unknown";
}

/// The name of `s` on the command line ("paper", "single").
inline const char* embedding_schedule_name(Embedding_schedule s)
{
  return s == Embedding_schedule::paper ? "paper" : "single";
}

/// How the link paths are found (the paper's section 2.2 and the hybrid variant of section 3).
enum class Linker
{
  /// Pre-images of straight segments in a planar embedding, through faces (refines the mesh).
  planar,
  /// Shortest edge paths (Dijkstra) with weights λ·length + (1 − λ)·(inverse stretch of the planar
  /// embedding of M*), along the edges of M*: no refinement, one embedding (none for λ = 1).
  dijkstra,
  /// Shortest edge paths by length from the longest boundary, joined to the closest one, merged,
  /// repeated: no planar parameterization at all.
  dijkstra_without_parameterization
};

/// The name of `linker` on the command line ("planar", "dijkstra", "dijkstra-no-param").
inline const char* linker_name(Linker linker)
{
  switch(linker) {
    case Linker::planar: return "planar";
    case Linker::dijkstra: return "dijkstra";
    case Linker::dijkstra_without_parameterization: return "dijkstra-no-param";
  }
  return "?";
}

/// Options of `Cut_graph_builder::build()`.
template <class TriangleMesh>
struct Cut_graph_builder_options
{
  /// The graph traits of the mesh.
  typedef boost::graph_traits<TriangleMesh> GT;

  /// Where a link path may start.
  Link_variant variant = Link_variant::bifurcations;
  /// How the link paths are found.
  Linker linker = Linker::planar;
  /// λ of `Linker::dijkstra`, in [0, 1].
  double dijkstra_lambda = 0.5;
  /// When the planar embedding is solved (planar linker).
  Embedding_schedule schedule = Embedding_schedule::paper;
  /// The weights of the planar embeddings.
  Embedding_weights weights = Embedding_weights::mean_value;
  /// The source vertex s of M* for `Link_variant::source_point` (required there, ignored otherwise).
  typename GT::vertex_descriptor source_point = GT::null_vertex();
  /// A border halfedge of M* on the boundary put on the unit circle; null: the longest boundary
  /// (with the single schedule and bifurcations, a central one if the longest is far off centre).
  /// With a source point on a boundary, that boundary is used instead.
  typename GT::halfedge_descriptor outer_boundary = GT::null_halfedge();
  /// Relative snapping tolerance of the inserted link paths (see `internal::Surgery_options`).
  double snap_tolerance = default_snap_tolerance;
  /// Where a link path crosses an edge closer than this (relative parameter) to an interior vertex,
  /// the vertex moves onto the path along that edge instead of the path bending to the vertex, so
  /// that neither a sliver nor a zigzag is left (see `internal::Surgery_options::move_tolerance`).
  /// The surface moves by at most `vertex_move_deviation`. 0: no move.
  double vertex_move_tolerance = default_move_tolerance;
  /// How far a vertex move may move the surface, relative to the shortest edge at the vertex (see
  /// `internal::Surgery_options::move_deviation`); 0: only vertices whose move leaves the surface as
  /// it was (a flat part of the mesh) move.
  double vertex_move_deviation = default_move_deviation;
  /// Shorten each link path, before it is inserted, to the shortest path through the faces it
  /// crosses with the same ends (a geodesic of that strip of faces, `internal::straighten_curve`).
  /// Off: the link path is the pre-image of the straight segment, as in the paper.
  bool straighten_links = true;
  /// With `straighten_links`: let the shortened link leave the faces it crosses over interior
  /// vertices, until it is a locally shortest curve of the surface with the same ends (a geodesic:
  /// both side angles at least pi wherever it passes through a vertex). Off: it stays in its faces.
  bool geodesic_links = true;
  /// Split the faces of the disk whose three corners lie on the cut, which an unfolding with a fixed
  /// border flattens (see `internal::Working_disk::split_border_faces`). The Dijkstra linkers keep
  /// the faces of M* and skip it.
  bool split_border_faces = true;
  /// Flip the interior edges between coplanar faces of the disk (the pieces of one input face that
  /// the inserted curves leave) where the other diagonal raises the smallest angle, so that the
  /// refinement leaves fewer slivers; the surface and the cut do not move
  /// (`internal::Working_disk::flip_flat_edges`). The Dijkstra linkers keep the edges of M* and skip it.
  bool flip_flat_edges = true;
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
  /// See `maximum_growth`.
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
  /// Faces of the disk with three corners on the cut, split (`split_border_faces`).
  std::size_t border_faces_split = 0;
  /// Edges of the disk flipped between coplanar faces (`flip_flat_edges`).
  std::size_t flat_edges_flipped = 0;
  /// Vertices moved onto link paths (`vertex_move_tolerance`).
  std::size_t vertices_moved = 0;
  /// Cotangent embeddings that folded and were redone with mean-value weights.
  std::size_t cotangent_fallbacks = 0;
  /// Largest number of flipped triangles over the embeddings used (0 for a bijective embedding).
  std::size_t flipped_triangles = 0;
  /// Largest number of flipped virtual fan triangles (holes that are not star-shaped).
  std::size_t flipped_fan_triangles = 0;
  /// 3D length of the link paths.
  double link_path_length = 0.;
  /// 3D length of the whole cut-graph γ (link paths + meridians) on the refined mesh.
  double cut_length = 0.;
  /// M* is closed (b̄ = 0): γ is a single slit along a shortest edge path between two far vertices.
  bool closed_input = false;
  ///@{
  /// Wall-clock times, milliseconds: the embeddings, the tracing of the link paths, the surgery, the
  /// output (disk, refined mesh, polylines).
  double embedding_ms = 0., linking_ms = 0., surgery_ms = 0., output_ms = 0.;
  ///@}
};

namespace internal {

// Whether moving a mesh keeps its descriptors valid (Surface_mesh: indices, its property arrays
// move with it). Polyhedron_3 has no move constructor: its "move" is a copy with new handles.
template <class TriangleMesh>
struct Moves_keep_descriptors : std::false_type {};
template <class P>
struct Moves_keep_descriptors<CGAL::Surface_mesh<P> > : std::true_type {};

} // namespace internal

/// The output of the builder: the disk M̄ with a label on each border halfedge, the refined (uncut)
/// surface with γ as seam edges, γ as 3D polylines, and the figures.
///
/// Copies are deep and moves transfer the meshes: the labels, the boundary, the seam edges and the
/// correspondences of a copy or of a moved-to value refer to its own meshes, so it outlives the
/// original. (The label map is a dynamic property map of `disk`, which keeps that mesh by
/// reference: the implicit copy and move would share it.)
template <class TriangleMesh,
          class Point = typename boost::property_traits<
              typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type>
struct Cut_graph
{
  /// The graph traits of the mesh.
  typedef boost::graph_traits<TriangleMesh> GT;
  /// Vertex type of the mesh.
  typedef typename GT::vertex_descriptor vertex_descriptor;
  /// Halfedge type of the mesh.
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  /// Edge type of the mesh.
  typedef typename GT::edge_descriptor edge_descriptor;
  /// Face type of the mesh.
  typedef typename GT::face_descriptor face_descriptor;
  /// The map of the labels of the disk's border halfedges.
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
  /// Face correspondence from `disk` to `refined_mesh`.
  std::vector<std::pair<face_descriptor, face_descriptor> > disk_to_refined_faces;
  /// γ as 3D polylines: maximal chains of seam edges between vertices where the seam does not
  /// continue as a simple curve (ends, branchings, the input boundaries); closed chains repeat
  /// their first point at the end.
  std::vector<std::vector<Point> > polylines;

  /// The figures of the run.
  Cut_graph_statistics statistics;

  Cut_graph() = default;
  /// A deep copy. O(n log n) for n elements of the two meshes.
  Cut_graph(const Cut_graph& other) { copy_from(other); }
  /// Takes `other`'s meshes, which is left empty. O(b) for b border halfedges of `disk` when moving a
  /// `TriangleMesh` keeps its descriptors (`CGAL::Surface_mesh`), otherwise a deep copy.
  Cut_graph(Cut_graph&& other) { move_from(other); }
  /// A deep copy. O(n log n).
  Cut_graph& operator=(const Cut_graph& other)
  {
    if(this != &other)
    {
      clear_all();
      copy_from(other);
    }
    return *this;
  }
  /// See the move constructor.
  Cut_graph& operator=(Cut_graph&& other)
  {
    if(this != &other) move_from(other);
    return *this;
  }

  /// Writes `true` on the seam edges of `refined_mesh` and `false` on the others (`seam_map`: a
  /// writable edge property map of `refined_mesh` with value type bool). O(E).
  template <class SeamEdgeMap>
  void mark_seam_edges(SeamEdgeMap seam_map) const
  {
    for(edge_descriptor e : edges(refined_mesh)) put(seam_map, e, false);
    for(edge_descriptor e : seam_edges) put(seam_map, e, true);
  }

private:
  // Empties every member; the label map is released before the disk it lives in is cleared (see
  // `Cut_graph_builder::clear_output`).
  void clear_all()
  {
    labels = Label_map();
    clear(disk);
    clear(refined_mesh);
    disk_boundary.clear();
    seam_edges.clear();
    disk_to_refined_vertices.clear();
    disk_to_refined_faces.clear();
    polylines.clear();
    statistics = Cut_graph_statistics();
  }

  // Copies `from` into `to`, recording where each element went.
  static void copy_mesh(const TriangleMesh& from, TriangleMesh& to, std::map<vertex_descriptor, vertex_descriptor>& v2v,
                        std::map<halfedge_descriptor, halfedge_descriptor>& h2h,
                        std::map<face_descriptor, face_descriptor>& f2f)
  {
    CGAL::copy_face_graph(from, to, CGAL::parameters::vertex_to_vertex_map(boost::make_assoc_property_map(v2v))
                                      .halfedge_to_halfedge_map(boost::make_assoc_property_map(h2h))
                                      .face_to_face_map(boost::make_assoc_property_map(f2f)));
  }

  // Copies `other` into this empty value, every descriptor mapped to the copied meshes.
  void copy_from(const Cut_graph& other)
  {
    std::map<vertex_descriptor, vertex_descriptor> disk_v, refined_v;
    std::map<halfedge_descriptor, halfedge_descriptor> disk_h, refined_h;
    std::map<face_descriptor, face_descriptor> disk_f, refined_f;
    copy_mesh(other.disk, disk, disk_v, disk_h, disk_f);
    copy_mesh(other.refined_mesh, refined_mesh, refined_v, refined_h, refined_f);
    if(!CGAL::is_empty(other.disk)) // a built value: its labels are set
    {
      labels = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), disk);
      for(halfedge_descriptor h : halfedges(other.disk))
        if(is_border(h, other.disk)) put(labels, disk_h.at(h), get(other.labels, h));
    }
    for(halfedge_descriptor h : other.disk_boundary) disk_boundary.push_back(disk_h.at(h));
    for(edge_descriptor e : other.seam_edges)
      seam_edges.push_back(edge(refined_h.at(halfedge(e, other.refined_mesh)), refined_mesh));
    for(const auto& vv : other.disk_to_refined_vertices)
      disk_to_refined_vertices.emplace_back(disk_v.at(vv.first), refined_v.at(vv.second));
    for(const auto& ff : other.disk_to_refined_faces)
      disk_to_refined_faces.emplace_back(disk_f.at(ff.first), refined_f.at(ff.second));
    polylines = other.polylines;
    statistics = other.statistics;
  }

  // Takes `other`'s content and leaves it empty. The labels are read, `other`'s map is released
  // while its disk still holds the map's array, and a new map is made on the moved disk.
  void move_from(Cut_graph& other)
  {
    clear_all();
    if(!internal::Moves_keep_descriptors<TriangleMesh>::value)
    {
      copy_from(other);
      other.clear_all();
      return;
    }
    const bool has_labels = !CGAL::is_empty(other.disk);
    std::vector<std::pair<halfedge_descriptor, Boundary_label> > border_labels;
    if(has_labels)
      for(halfedge_descriptor h : halfedges(other.disk))
        if(is_border(h, other.disk)) border_labels.emplace_back(h, get(other.labels, h));
    other.labels = Label_map();
    disk = std::move(other.disk);
    refined_mesh = std::move(other.refined_mesh);
    if(has_labels)
    {
      labels = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), disk);
      for(const auto& hl : border_labels) put(labels, hl.first, hl.second);
    }
    disk_boundary = std::move(other.disk_boundary);
    seam_edges = std::move(other.seam_edges);
    disk_to_refined_vertices = std::move(other.disk_to_refined_vertices);
    disk_to_refined_faces = std::move(other.disk_to_refined_faces);
    polylines = std::move(other.polylines);
    statistics = other.statistics;
    // A moved-from Surface_mesh keeps handles to the arrays it gave away: give it fresh ones.
    other.disk = TriangleMesh();
    other.refined_mesh = TriangleMesh();
    other.clear_all();
  }
};

/// Links the boundaries of a genus-0 surface M* into one disk (section 2.2 of the paper, Fig.\ 5):
/// b̄ - 1 times, embed the current surface in the plane (its outer boundary on the unit circle,
/// the other holes closed by virtual fans, `internal/Planar_embedding.h`), take the shortest
/// segment [p, q] between the allowed part of the outer boundary and the nearest remaining hole
/// (exact closest pair of polylines, with a bounding-volume hierarchy of the boundary segments),
/// trace it face by face to its pre-image on the mesh (the link path Γ, through triangles),
/// insert Γ as edges and cut along it.
///
/// The builder keeps a reference to M* and caches the embedding of M* (per outer boundary and
/// weights), so several members of the family (variants, schedules, source points) built from one
/// builder share that solve.
///
/// `build()` copies M* into a working disk (`internal::Working_disk`, which alone inserts curves,
/// cuts and labels) and hands it to one linker: the closed-surface slit, the source tree, the
/// segment linker of the paper's section 2.2 (`internal::Segment_linker`, with the edge-path
/// routers as its fallbacks), or the Dijkstra linker of its section 3 (`internal::Dijkstra_linker`,
/// `Cut_graph_builder_options::linker`); one output step then glues the disk back and reads the cut.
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
  /// The graph traits of the mesh.
  typedef boost::graph_traits<TriangleMesh> GT;
  /// Vertex type of the mesh.
  typedef typename GT::vertex_descriptor vertex_descriptor;
  /// Halfedge type of the mesh.
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  /// Edge type of the mesh.
  typedef typename GT::edge_descriptor edge_descriptor;
  /// Face type of the mesh.
  typedef typename GT::face_descriptor face_descriptor;
  /// The options of `build()`.
  typedef Cut_graph_builder_options<TriangleMesh> Options;
  /// A point (u, v) of the planar embedding, `std::array<double, 2>`.
  typedef internal::Uv Uv;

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

  // Empties `out`. The previous label map is released before the mesh it lives in is cleared:
  // clearing a Surface_mesh frees all its property arrays, and the old map's deleter would later
  // remove the array it remembers by address, which may by then be a new array of the same
  // address (the labels of this build): a use after free when a Cut_graph is built into twice.
  template <class Point>
  static void clear_output(Cut_graph<TriangleMesh, Point>& out)
  {
    out.statistics = Cut_graph_statistics();
    out.labels = typename Cut_graph<TriangleMesh, Point>::Label_map();
    clear(out.disk);
    clear(out.refined_mesh);
    out.seam_edges.clear();
    out.disk_boundary.clear();
    out.disk_to_refined_vertices.clear();
    out.disk_to_refined_faces.clear();
    out.polylines.clear();
  }

  // The index of the source vertex in M*, npos without one.
  std::size_t checked_source(const Options& options) const
  {
    if(options.variant != Link_variant::source_point) return Indexed::npos;
    if(options.source_point == GT::null_vertex())
      throw std::invalid_argument("Cut_graph_builder: the source-point variant needs a source vertex");
    const std::size_t index = index_of_vertex(options.source_point);
    if(index >= m_indexed.vertices.size() || m_indexed.vertices[index] != options.source_point)
      throw std::invalid_argument("Cut_graph_builder: the source vertex is not a vertex of M*");
    return index;
  }

  // The loop of M* that holds the outer boundary: that of a source point on a boundary, the one
  // given, a central one for the single schedule with bifurcations, otherwise the longest.
  std::size_t outer_loop(const Options& options, std::size_t source_index) const
  {
    if(m_indexed.border_loops.empty()) return Indexed::npos;
    if(source_index != Indexed::npos && m_indexed.loop_of_vertex[source_index] != Indexed::npos)
      return m_indexed.loop_of_vertex[source_index];
    if(options.outer_boundary != GT::null_halfedge())
    {
      if(!is_border(options.outer_boundary, m_mesh))
        throw std::invalid_argument("Cut_graph_builder: the outer boundary halfedge is not a border halfedge of M*");
      return m_indexed.loop_of_vertex[index_of_vertex(source(options.outer_boundary, m_mesh))];
    }
    if(options.linker == Linker::dijkstra_without_parameterization) return internal::longest_border_loop(m_indexed);
    if(options.schedule == Embedding_schedule::single && options.variant == Link_variant::bifurcations)
      return central_border_loop(); // one embedding must resolve every hole
    return internal::longest_border_loop(m_indexed);
  }

  // Copies M* into `disk`: the disk vertex of each vertex index of M*, and the disk halfedge that
  // starts each border loop of M*.
  void copy_m_star(TriangleMesh& disk, std::vector<vertex_descriptor>& disk_vertex,
                   std::vector<halfedge_descriptor>& loop_start) const
  {
    disk_vertex.assign(m_indexed.vertices.size(), GT::null_vertex());
    loop_start.assign(m_indexed.border_loops.size(), GT::null_halfedge());
    std::unordered_map<std::size_t, std::size_t> loop_start_of_source; // M* vertex index -> loop
    for(std::size_t k = 0; k < m_indexed.border_loops.size(); ++k) loop_start_of_source[m_indexed.border_loops[k][0]] = k;
    auto on_vertex = [&](const std::pair<vertex_descriptor, vertex_descriptor>& p) { disk_vertex[index_of_vertex(p.first)] = p.second; };
    auto on_halfedge = [&](const std::pair<halfedge_descriptor, halfedge_descriptor>& p) {
      if(!is_border(p.first, m_mesh)) return;
      auto it = loop_start_of_source.find(index_of_vertex(source(p.first, m_mesh)));
      if(it != loop_start_of_source.end() && m_indexed.border_loop_halfedges[it->second] == p.first)
        loop_start[it->second] = p.second;
    };
    CGAL::copy_face_graph(m_mesh, disk,
        CGAL::parameters::vertex_point_map(m_vpm)
            .vertex_to_vertex_output_iterator(boost::make_function_output_iterator(on_vertex))
            .halfedge_to_halfedge_output_iterator(boost::make_function_output_iterator(on_halfedge)));
  }

  // Sets the uv of every vertex of the working disk to its planar embedding with loop `loop_index`
  // on the circle: the cached embedding of M* while the disk is still M* (`first`), else a solve.
  template <class Disk>
  internal::Planar_embedding_report embed_disk(Disk& disk, const std::vector<vertex_descriptor>& disk_vertex,
                                               std::size_t loop_index, bool first, Embedding_weights weights,
                                               bool& solved) const
  {
    if(first)
    {
      const internal::Flat_planar_embedding& embedding = cached_embedding(loop_index, weights, solved);
      for(std::size_t i = 0; i < disk_vertex.size(); ++i) disk.set_uv(disk_vertex[i], embedding.uv[i]);
      return embedding.report;
    }
    Indexed indexed;
    internal::build_indexed_triangle_mesh(disk.mesh(), disk.vertex_point_map(), indexed);
    const vertex_descriptor v = source(disk.loops()[loop_index], disk.mesh());
    std::size_t i = 0;
    while(i < indexed.vertices.size() && indexed.vertices[i] != v) ++i;
    internal::Planar_embedding_options eo;
    eo.weights = weights;
    const internal::Flat_planar_embedding embedding = internal::compute_flat_planar_embedding(indexed, indexed.loop_of_vertex[i], eo);
    for(std::size_t j = 0; j < indexed.vertices.size(); ++j) disk.set_uv(indexed.vertices[j], embedding.uv[j]);
    solved = true;
    return embedding.report;
  }

  // The source variant's link paths all at once (`internal::Source_tree_linker`), so that no path
  // has to squeeze between the cuts of earlier ones. False if some boundary cannot be reached
  // through the dual graph (the disk is then unchanged).
  template <class Disk>
  bool link_through_source_tree(Disk& disk, vertex_descriptor s, const Options& options, Cut_graph_statistics& stats) const
  {
    typedef std::chrono::steady_clock Clock;
    const Clock::time_point t0 = Clock::now();
    std::vector<Surface_curve<TriangleMesh> > curves;
    internal::Source_tree_linker<TriangleMesh, typename Disk::Label_map> tree(disk, s);
    const std::size_t crossings = tree.link_paths(curves);
    stats.linking_ms += internal::milliseconds_since(t0);
    if(crossings == Indexed::npos) return false;
    if(curves.empty()) return true;
    // Known before any surgery: each crossing becomes a vertex and the cut doubles it; s and the
    // path ends get a copy per path.
    check_disk_growth(options, num_vertices(disk.mesh()) + 2 * crossings + 2 * curves.size(), curves.size(), true,
                      "the link paths through the source point, a tree of shortest paths side by side, cross " +
                          std::to_string(crossings) + " edges of M*");
    const Clock::time_point t1 = Clock::now();
    internal::Surgery_options surgery = surgery_options(options);
    surgery.open_curves_may_share_ends = true;
    disk.insert_and_cut(curves, surgery);
    stats.surgery_ms += internal::milliseconds_since(t1);
    return true;
  }

  // How the link paths are inserted: the snapping and moving tolerances of the options.
  static internal::Surgery_options surgery_options(const Options& options)
  {
    internal::Surgery_options surgery;
    surgery.snap_tolerance = options.snap_tolerance;
    surgery.move_tolerance = options.vertex_move_tolerance;
    surgery.move_deviation = options.vertex_move_deviation;
    return surgery;
  }

  // The growth guard (`Cut_graph_builder_options::maximum_growth`) on a disk of `size` vertices
  // after `links` link paths (`predicted`: before the surgery); `why` ends the message.
  void check_disk_growth(const Options& options, std::size_t size, std::size_t links, bool predicted,
                         const std::string& why) const
  {
    const std::size_t n_star = m_indexed.vertices.size();
    if(double(size) <= options.maximum_growth * double(n_star) + double(options.growth_allowance)) return;
    std::ostringstream message;
    message << "Cut_graph_builder: the disk " << (predicted ? "would grow to " : "grew to ") << size << " vertices after "
            << links << " link paths (M* has " << n_star << " vertices and " << m_indexed.border_loops.size()
            << " boundaries; the limit is " << options.maximum_growth << "x + " << options.growth_allowance << "): " << why;
    throw std::runtime_error(message.str());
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

template <class TriangleMesh, class VertexPointMap>
template <class Point>
void Cut_graph_builder<TriangleMesh, VertexPointMap>::build(const Options& options,
                                                            Cut_graph<TriangleMesh, Point>& out) const
{
  typedef typename Cut_graph<TriangleMesh, Point>::Label_map Label_map;
  typedef internal::Working_disk<TriangleMesh, Label_map> Disk;
  typedef std::chrono::steady_clock Clock;
  const std::size_t npos = Indexed::npos;
  clear_output(out);
  Cut_graph_statistics& stats = out.statistics;
  const std::size_t loops_star = m_indexed.border_loops.size();
  stats.input_boundaries = loops_star;
  const std::size_t source_index = checked_source(options);
  const std::size_t outer_star = outer_loop(options, source_index);

  std::vector<vertex_descriptor> disk_vertex;
  std::vector<halfedge_descriptor> loop_start;
  copy_m_star(out.disk, disk_vertex, loop_start);
  out.labels = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), out.disk);
  Disk disk(out.disk, out.labels);
  for(std::size_t i = 0; i < disk_vertex.size(); ++i) disk.set_uncut_point(disk_vertex[i], m_gluing[i]);
  disk.set_number_of_uncut_points(disk_vertex.size());
  for(std::size_t k = 0; k < loops_star; ++k)
  {
    halfedge_descriptor h = loop_start[k];
    for(std::size_t l = 0; l < m_border_labels[k].size(); ++l, h = next(h, out.disk)) disk.set_label(h, m_border_labels[k][l]);
  }
  // Only s itself and the copies that the link cuts make of it are link starts. A meridian through
  // s leaves a second copy of the same surface point on the partner side of the meridian; a link
  // from there would split that side (one extra side: eight.off had 11 instead of 3b̄ - 2 = 10).
  const vertex_descriptor s = (source_index != npos) ? disk_vertex[source_index] : GT::null_vertex();
  if(s != GT::null_vertex()) disk.set_source(s);
  const bool s_interior = s != GT::null_vertex() && m_indexed.loop_of_vertex[source_index] == npos;
  disk.set_loops(loop_start, s_interior ? npos : outer_star);
  if(loops_star == 0)
  {
    stats.closed_input = true;
    const Clock::time_point t0 = Clock::now();
    const std::vector<halfedge_descriptor> slit = internal::closed_surface_slit(disk, s);
    stats.linking_ms += internal::milliseconds_since(t0);
    const Clock::time_point t1 = Clock::now();
    disk.cut_and_label(std::vector<std::vector<halfedge_descriptor> >(1, slit));
    stats.surgery_ms += internal::milliseconds_since(t1);
  }
  else if(options.linker != Linker::planar)
  {
    internal::Dijkstra_linker_options linker_options;
    linker_options.lambda = options.linker == Linker::dijkstra ? options.dijkstra_lambda : 1.;
    linker_options.allowed_starts = s != GT::null_vertex() ? internal::Dijkstra_linker_options::source_copies
                                  : options.variant == Link_variant::no_bifurcations
                                      ? internal::Dijkstra_linker_options::base_loop_without_links
                                      : internal::Dijkstra_linker_options::whole_base_loop;
    auto embed = [&](std::size_t loop_index, bool first, bool& solved) {
      return embed_disk(disk, disk_vertex, loop_index, first, options.weights, solved);
    };
    internal::Dijkstra_linker<TriangleMesh, Label_map, Cut_graph_statistics, decltype(embed)> linker(
        disk, linker_options, stats, embed, outer_star, s);
    linker.link_all();
  }
  else if(!(s != GT::null_vertex() && link_through_source_tree(disk, s, options, stats)))
  {
    internal::Segment_linker_options linker_options;
    linker_options.allowed_starts = s != GT::null_vertex() ? internal::Segment_linker_options::source_copies
                                  : options.variant == Link_variant::no_bifurcations
                                      ? internal::Segment_linker_options::base_loop_without_links
                                      : internal::Segment_linker_options::whole_base_loop;
    linker_options.embed_before_every_link = options.schedule == Embedding_schedule::paper;
    linker_options.straighten_links = options.straighten_links;
    linker_options.geodesic_links = options.geodesic_links;
    linker_options.surgery = surgery_options(options);
    auto embed = [&](std::size_t loop_index, bool first, bool& solved) {
      return embed_disk(disk, disk_vertex, loop_index, first, options.weights, solved);
    };
    const std::string why = std::string("the link paths ") + (s != GT::null_vertex() ? "through the source point " : "") +
                            "cross ever more edges between the earlier ones on this mesh" +
                            (s != GT::null_vertex() ? "; the bifurcation variant does not" : "");
    auto check_growth = [&](std::size_t links) { check_disk_growth(options, num_vertices(out.disk), links, false, why); };
    internal::Segment_linker<TriangleMesh, Label_map, Cut_graph_statistics, decltype(embed)> linker(
        disk, linker_options, stats, embed, outer_star, s, check_growth);
    linker.link_all();
  }
  stats.link_paths = disk.number_of_link_paths();
  stats.vertices_moved = disk.number_of_moved_vertices();
  stats.link_path_length = disk.link_path_length();
  const Clock::time_point t_out = Clock::now();
  if(options.split_border_faces && options.linker == Linker::planar) stats.border_faces_split = disk.split_border_faces();
  if(options.flip_flat_edges && options.linker == Linker::planar) stats.flat_edges_flipped = disk.flip_flat_edges();
  internal::write_cut_graph_outputs(disk, out);
  stats.output_ms += internal::milliseconds_since(t_out);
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

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_CUT_GRAPH_BUILDER_H
