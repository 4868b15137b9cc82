// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

/// \file Cut_graph_family.h
/// The family of cut-graphs of a mesh for one scalar field f (section 3 of Patanè, Spagnuolo,
/// Falcidieno, "Families of cut-graphs for bordered meshes with arbitrary genus"): the options of a
/// member (the meridian of each handle, the join, the embedding weights, the linker, the unfolding),
/// its result, the measures and criteria that rank members, the enumeration of the family and the
/// search that improves a member handle by handle. `compute_cut_graph()` (compute_cut_graph.h) is the
/// one-call facade for one member.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_CUT_GRAPH_FAMILY_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_CUT_GRAPH_FAMILY_H

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/Cut_graph_builder.h>
#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Polygonal_schema.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/measure_cut.h>
#include <CGAL/Surface_mesh_cut_graph/unfold.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/graph/graph_traits.hpp>

#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_TBB
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// The choices that make one member of a family of cut-graphs (section 3 of the paper: the
/// meridian of each handle, the constraints on the link paths, the weights of the embedding), and
/// the unfolding of the resulting disk. The field f and its Reeb graph are fixed by the family.
struct Cut_graph_options
{
  /// Which contour of each handle becomes its meridian (`Handle_cutter_options::meridian`).
  Meridian_choice meridian = Meridian_choice::shortest;
  std::size_t meridian_index = 0; ///< with `Meridian_choice::index`
  /// The meridian of each handle on its own: entry k is the position of the k-th handle cut's
  /// contour along its path (see `Handle_cutter_options::handle_meridians`); the handles past the
  /// end, or with `Handle_cutter_options::rule_meridian`, follow `meridian`.
  std::vector<std::size_t> handle_meridians;
  /// Where the link paths may start (`Link_variant`).
  Link_variant join = Link_variant::bifurcations;
  /// How the link paths are found: planar segments through faces (the paper's section 2.2), or
  /// edge paths by Dijkstra's algorithm (section 3's hybrid variant), see `Linker`.
  Linker linker = Linker::planar;
  /// λ of `Linker::dijkstra`: the weight of edge length against the stretch of the embedding.
  double dijkstra_lambda = 0.5;
  /// The single-embedding schedule serves the bifurcation variant with one sparse solve (see
  /// `Embedding_schedule`); the paper's re-embeds after each link.
  Embedding_schedule schedule = Embedding_schedule::single;
  /// The weights of the planar embedding: mean-value, Floater's shape-preserving, uniform or cotangent.
  Embedding_weights weights = Embedding_weights::mean_value;
  /// Index (in the order of `vertices(input)`) of the source point s of `Link_variant::source_point`.
  std::size_t source_vertex = (std::numeric_limits<std::size_t>::max)();
  /// Relative parameter along an edge under which inserted crossings snap to the vertex.
  double snap_tolerance = default_snap_tolerance;
  /// How far the vertices moved onto the meridians and link paths (crossings closer than
  /// `default_move_tolerance` to them) may move the surface, relative to the longest edge at the
  /// vertex; 0: only moves that leave the surface as it was (flat parts of the mesh).
  double vertex_move_deviation = default_move_deviation;
  /// The whole cut along input edges, the refined surface being the input itself: each handle is cut
  /// along the edges beside its meridian (`Handle_cutter_options::along_edges`) and the link paths
  /// are Dijkstra paths (`Linker::planar` is then taken as `Linker::dijkstra`). A handle whose
  /// contours give no simple edge walk is cut along its contour, which refines the faces it crosses
  /// (`Handle_cut::along_edges` is false for it); so does a link from a copy of the source point
  /// (`Link_variant::source_point`) that has no interior edge left (`Cut_graph_statistics::edge_path_fallbacks`).
  bool edges_only = false;
  /// Shorten each link path within the faces it crosses (see `Cut_graph_builder_options`); off:
  /// the pre-image of a straight segment of the embedding, as in the paper.
  bool straighten_links = true;
  /// With `straighten_links`: shorten each link to a geodesic of the surface, not only of the faces
  /// it crosses (see `Cut_graph_builder_options::geodesic_links`).
  bool geodesic_links = true;
  /// How the disk is unfolded.
  Unfolding_options unfolding;
};

/// Wall-clock times of the stages, in milliseconds (a stage reused from an earlier member of the
/// family counts 0 there).
struct Cut_graph_timings
{
  ///@{
  /// The Reeb graph, the handle cuts, the link paths, the polygonal schema, the unfolding, and the
  /// whole member.
  double reeb_graph = 0., handle_cuts = 0., cut_graph = 0., schema = 0., unfolding = 0., total = 0.;
  ///@}
};

/// Everything one member of the family gives: the refined surface with γ as seam edges and its
/// unfolding, the disk M̄, the polygonal schema, and the figures of every stage.
template <class TriangleMesh>
struct Cut_graph_result
{
  /// The graph traits of the mesh.
  typedef boost::graph_traits<TriangleMesh> GT;
  /// Halfedge type of the mesh.
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  /// The internal vertex point map of the mesh.
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type Vpm;
  /// The point type of the mesh.
  typedef typename boost::property_traits<Vpm>::value_type Point_3;
  /// The UV point type: the 2D point of the mesh's kernel.
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel::Point_2 Point_2;

  /// The topology of the input.
  Mesh_topology input_topology;
  /// The handle cuts (section 2.1) and the topology of M* after them.
  std::vector<Handle_cut> handle_cuts;
  /// Reeb graphs rebuilt on the cut surface after a merging cut (`Handle_cutter::number_of_rebuilds()`).
  std::size_t reeb_graph_rebuilds = 0;
  /// The topology of M*, after the handle cuts: genus 0.
  Mesh_topology genus0_topology;
  /// The disk M̄ and its labels, the refined input surface with γ (`cut_graph.refined_mesh`,
  /// `cut_graph.seam_edges`), γ as polylines, the linking figures.
  Cut_graph<TriangleMesh, Point_3> cut_graph;
  /// The topology of the disk M̄: one component, one boundary, Euler characteristic 1.
  Mesh_topology disk_topology;
  /// The polygonal schema read along the boundary of M̄.
  Polygonal_schema schema;
  /// The surface the schema's word glues back to (it must have the input's genus and boundaries).
  Glued_surface glued_schema;
  /// The outcome of the unfolding and its distortion.
  Unfolding_result unfolding;
  /// UV of each corner of `cut_graph.refined_mesh`: `uv[k]` belongs to the k-th halfedge h of
  /// `halfedges(refined_mesh)` (in that iteration order) and is the UV of corner `target(h)` of
  /// `face(h)`; border halfedges get (0, 0). `uv` is empty when the unfolding failed.
  std::vector<Point_2> uv;
  /// The time of each stage.
  Cut_graph_timings timings;

  /// Copies `uv` into a writable halfedge property map `uv_map` of `cut_graph.refined_mesh`. O(n).
  template <class CornerUVMap>
  void copy_uv(CornerUVMap uv_map) const
  {
    std::size_t k = 0;
    for(halfedge_descriptor h : halfedges(cut_graph.refined_mesh))
      put(uv_map, h, uv.at(k++));
  }
};


/// What makes a member of a family the best one (section 3 of the paper): the shortest cut, the
/// least distorted unfolding (Sander et al.\ 2001 stretch, L2 or Linf), or a compromise of length
/// and L2 stretch (`mix`, weighted by `Member_selection::lambda`).
enum class Member_criterion
{
  /// the total length of the cut (`Member_summary::cut_length`)
  cut_length,
  /// the L2 stretch of the unfolding
  l2_stretch,
  /// the L∞ stretch of the unfolding
  linf_stretch,
  /// λ·length + (1 − λ)·L2, both normalised over the valid members (`Member_selection::lambda`)
  mix
};

/// The name of `criterion` on the command line (`cut_graph --select`).
inline const char* member_criterion_name(Member_criterion criterion)
{
  switch(criterion)
  {
  case Member_criterion::cut_length: return "length";
  case Member_criterion::l2_stretch: return "l2";
  case Member_criterion::linf_stretch: return "linf";
  case Member_criterion::mix: return "mix";
  }
  return "unknown";
}

/// A criterion and, for `Member_criterion::mix`, its weight λ in [0, 1]: the score of a member is
/// λ·length' + (1 − λ)·L2', where x' is min-max normalised over the valid members of the family,
/// (x − min) / (max − min) (0 when all are equal). λ = 1 ranks by length alone, λ = 0 by L2 alone.
struct Member_selection
{
  /// The criterion.
  Member_criterion criterion = Member_criterion::cut_length;
  /// λ of `Member_criterion::mix`, in [0, 1]: the weight of the cut length against the L2 stretch.
  double lambda = 0.5;
};

/// One member of a selection: its options, whether it could be built and unfolded without a flipped
/// triangle, and its figures.
struct Member_summary
{
  /// The options of the member.
  Cut_graph_options options;
  /// Whether the member was built and unfolded without a flipped triangle.
  bool valid = false;
  std::string error; ///< why the member is not valid (empty if it is)
  ///@{
  /// The length of the cut and the L2 and L∞ stretch of the unfolding.
  double cut_length = 0., l2_stretch = 0., linf_stretch = 0.;
  ///@}
  /// Flipped triangles of the unfolding.
  std::size_t flipped_triangles = 0;
  std::size_t bifurcations = 0;   ///< link paths that start on an earlier link path
  std::size_t schema_sides = 0;   ///< sides of the polygonal schema
  /// Smoothness of the cut: total turning along the seam, in degrees, per bounding-box diagonal of
  /// cut length (`Cut_measures::turning_per_diagonal` of `measure_cut()`).
  double turning_per_diagonal = 0.;
  ///@{
  /// Per handle cut: the position of its contour along its path of contours, and the path's size
  /// (the number of meridian candidates of that handle).
  std::vector<std::size_t> meridian_positions, meridian_candidates;
  ///@}
  /// The time to compute the member.
  double milliseconds = 0.;

  /// The value of a criterion that ranks members on its own.
  /// \pre `criterion != Member_criterion::mix` (a mix is normalised over a family: `selection_scores()`).
  double value(Member_criterion criterion) const
  {
    CGAL_precondition(criterion != Member_criterion::mix);
    switch(criterion)
    {
    case Member_criterion::cut_length: return cut_length;
    case Member_criterion::l2_stretch: return l2_stretch;
    case Member_criterion::linf_stretch: return linf_stretch;
    case Member_criterion::mix: break;
    }
    return cut_length;
  }
};

/// The score of each member for `selection` (smaller is better); invalid members score +infinity.
/// For `mix`, length and L2 are min-max normalised over the valid members (see `Member_selection`).
/// Cost: O(members).
inline std::vector<double> selection_scores(const std::vector<Member_summary>& members, const Member_selection& selection)
{
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> scores(members.size(), infinity);
  if(selection.criterion != Member_criterion::mix)
  {
    for(std::size_t k = 0; k < members.size(); ++k)
      if(members[k].valid) scores[k] = members[k].value(selection.criterion);
    return scores;
  }
  double low[2] = {infinity, infinity}, high[2] = {-infinity, -infinity};
  for(const Member_summary& m : members)
    if(m.valid)
      for(int i = 0; i < 2; ++i)
      {
        const double x = i == 0 ? m.cut_length : m.l2_stretch;
        low[i] = (std::min)(low[i], x);
        high[i] = (std::max)(high[i], x);
      }
  auto normalised = [&](double x, int i) { return high[i] > low[i] ? (x - low[i]) / (high[i] - low[i]) : 0.; };
  for(std::size_t k = 0; k < members.size(); ++k)
    if(members[k].valid)
      scores[k] = selection.lambda * normalised(members[k].cut_length, 0) +
                  (1. - selection.lambda) * normalised(members[k].l2_stretch, 1);
  return scores;
}

/// The index of the valid member with the smallest score for `selection` (ties: the earlier one),
/// or `members.size()` if no member is valid. Cost: O(members).
inline std::size_t select_member(const std::vector<Member_summary>& members, const Member_selection& selection)
{
  const std::vector<double> scores = selection_scores(members, selection);
  std::size_t chosen = members.size();
  for(std::size_t k = 0; k < members.size(); ++k)
    if(members[k].valid && (chosen == members.size() || scores[k] < scores[chosen]))
      chosen = k;
  return chosen;
}

/// The degrees of freedom `Cut_graph_family::enumerate_members` varies; the others keep the values
/// of the base member.
struct Family_variation
{
  /// The meridian of each handle on its own: the rule of the base member, and every contour of the
  /// handle's path (`Cut_graph_options::handle_meridians`).
  bool meridian = true;
  /// The join: bifurcations (single and paper schedules), no bifurcations, and the source point when
  /// the base member has one.
  bool join = false;
  bool weights = false;  ///< every `Embedding_weights`
  bool linker = false;   ///< planar, Dijkstra (λ of the base member), Dijkstra without parameterization, and Dijkstra with `Cut_graph_options::edges_only`
  bool unfolding = false; ///< every `Parameterization_method`
  /// Seed of the sample drawn when the cross product is larger than the requested size.
  unsigned int seed = 1;
};

/// The members `Cut_graph_family::compute_best` tries by default: both meridian choices, each with
/// bifurcations (single and paper schedules), without bifurcations, and the Dijkstra linker
/// (λ = 1/2, bifurcations); the other choices (weights, unfolding, snap tolerance) are those of
/// `base`. With a source point in `base`, its variant too.
inline std::vector<Cut_graph_options> standard_family_members(const Cut_graph_options& base = Cut_graph_options())
{
  std::vector<Cut_graph_options> members;
  for(Meridian_choice meridian : {Meridian_choice::shortest, Meridian_choice::middle})
  {
    struct Join { Link_variant variant; Embedding_schedule schedule; };
    for(const Join& join : {Join{Link_variant::bifurcations, Embedding_schedule::single},
                            Join{Link_variant::bifurcations, Embedding_schedule::paper},
                            Join{Link_variant::no_bifurcations, Embedding_schedule::paper}})
    {
      Cut_graph_options member = base;
      member.meridian = meridian;
      member.join = join.variant;
      member.schedule = join.schedule;
      member.linker = Linker::planar;
      members.push_back(member);
    }
    Cut_graph_options hybrid = base;
    hybrid.meridian = meridian;
    hybrid.join = Link_variant::bifurcations;
    hybrid.linker = Linker::dijkstra;
    members.push_back(hybrid);
    if(base.join == Link_variant::source_point)
    {
      Cut_graph_options member = base;
      member.meridian = meridian;
      members.push_back(member);
    }
  }
  return members;
}

/// The options of the two stages of one member: the handle cuts (section 2.1) and the link paths
/// (section 2.2). `derive_stage_options()` makes them from the user's options, and the stages read
/// theirs from here only.
template <class TriangleMesh>
struct Cut_graph_stage_options
{
  /// The handle cutter's, with the options of the Reeb graphs it rebuilds after a merging cut.
  Handle_cutter_options handle_cutter;
  /// The builder's, but for `source_point`, a vertex of M* that the handle cuts decide.
  Cut_graph_builder_options<TriangleMesh> builder;
};

/// The options of every stage of the member `options` of a family whose Reeb graph has the options
/// `reeb_options`: the Reeb graphs rebuilt by the handle cutter take those too. The meridian index
/// is kept only with `Meridian_choice::index` and trailing handles left to the rule are dropped, so
/// that equal cuts have equal options. `Cut_graph_options::edges_only` cuts the handles along edges
/// and takes `Linker::planar` as `Linker::dijkstra`. O(size of `options.handle_meridians`).
template <class TriangleMesh>
Cut_graph_stage_options<TriangleMesh> derive_stage_options(const Cut_graph_options& options,
                                                           const Reeb_graph_options& reeb_options)
{
  Cut_graph_stage_options<TriangleMesh> stages;
  Handle_cutter_options& cutter = stages.handle_cutter;
  cutter.meridian = options.meridian;
  cutter.meridian_index = options.meridian == Meridian_choice::index ? options.meridian_index : 0;
  cutter.handle_meridians = options.handle_meridians;
  while(!cutter.handle_meridians.empty() && cutter.handle_meridians.back() == Handle_cutter_options::rule_meridian)
    cutter.handle_meridians.pop_back();
  cutter.snap_tolerance = options.snap_tolerance;
  cutter.vertex_move_deviation = options.vertex_move_deviation;
  cutter.along_edges = options.edges_only;
  cutter.reeb_graph_options = reeb_options;
  Cut_graph_builder_options<TriangleMesh>& builder = stages.builder;
  builder.variant = options.join;
  builder.linker = options.edges_only && options.linker == Linker::planar ? Linker::dijkstra : options.linker;
  builder.dijkstra_lambda = options.dijkstra_lambda;
  builder.schedule = options.schedule;
  builder.weights = options.weights;
  builder.snap_tolerance = options.snap_tolerance;
  builder.vertex_move_deviation = options.vertex_move_deviation;
  builder.straighten_links = options.straighten_links;
  builder.geodesic_links = options.geodesic_links;
  return stages;
}

/// \brief A family of cut-graphs of a mesh for one scalar field f (section 3 of the paper).
///
/// The Reeb graph of f is built once; the handle cuts are made once per meridian choice (the rule,
/// and the meridian of each handle, `Cut_graph_options::handle_meridians`), and the planar
/// embeddings of each M* are kept by its `Cut_graph_builder`, so a further member that keeps the
/// meridians costs only its link paths and its unfolding (the paper's O((2g + b - 1) n)); one with
/// new meridians costs its handle cuts too. Each distinct choice of meridians keeps one M* and its
/// builder (O(n) memory each) for the life of the family.
///
/// The family is enumerated by `enumerate_members` (the cross product of the degrees of freedom of
/// `Family_variation`, or a deterministic sample of it), ranked by `compute_best`, and improved
/// handle by handle by `search`. It is not thread-safe; `evaluate_all` and `compute_best` run
/// members in parallel themselves.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces and an internal vertex
///         point map (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`).
/// \tparam VertexScalarMap a readable vertex property map of `TriangleMesh` with value type `double`.
template <class TriangleMesh, class VertexScalarMap>
class Cut_graph_family
{
public:
  /// The graph traits of the mesh.
  typedef boost::graph_traits<TriangleMesh> GT;
  /// Vertex type of the mesh.
  typedef typename GT::vertex_descriptor vertex_descriptor;
  /// Halfedge type of the mesh.
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  /// The Reeb graph of f, shared by the members.
  typedef Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap> Reeb_graph;
  /// The handle cutter of a meridian choice.
  typedef Handle_cutter<TriangleMesh, VertexScalarMap> Cutter;
  /// The builder of the link paths on one M*.
  typedef Cut_graph_builder<TriangleMesh> Builder;
  /// The result of one member.
  typedef Cut_graph_result<TriangleMesh> Result;

  /// Checks the mesh and builds the Reeb graph of f. The mesh must outlive the family and stay
  /// unchanged. Cost: the Reeb graph, O(n log n + m).
  /// \throws std::invalid_argument if the mesh is not a connected manifold triangle mesh with
  ///         finite coordinates and no degenerate face (the message names the element).
  Cut_graph_family(const TriangleMesh& tm, VertexScalarMap f,
                   const Reeb_graph_options& reeb_options = Reeb_graph_options())
    : tm_(tm), reeb_options_(reeb_options)
  {
    const std::vector<Mesh_problem> problems = check_mesh(tm, true, 3);
    if(!problems.empty())
    {
      std::string message = "the mesh cannot be cut: ";
      for(std::size_t i = 0; i < problems.size(); ++i)
        message += (i ? "; " : "") + problems[i].message;
      throw std::invalid_argument(message);
    }
    input_topology_ = compute_mesh_topology(tm);
    const auto start = std::chrono::steady_clock::now();
    reeb_graph_.reset(new Reeb_graph(tm, f, reeb_options));
    reeb_graph_ms_ = internal::milliseconds_since(start);
  }

  /// The Reeb graph of f.
  const Reeb_graph& reeb_graph() const { return *reeb_graph_; }
  /// The time it took to build the Reeb graph, in milliseconds.
  double reeb_graph_milliseconds() const { return reeb_graph_ms_; }
  /// The topology of the input mesh.
  const Mesh_topology& input_topology() const { return input_topology_; }

  /// The handle cutter (M*) for a meridian choice, made on first use.
  const Cutter& handle_cutter(Meridian_choice choice, std::size_t index, double snap_tolerance,
                              double* milliseconds = nullptr)
  {
    Cut_graph_options options;
    options.meridian = choice;
    options.meridian_index = index;
    options.snap_tolerance = snap_tolerance;
    return *stage_for(key_of(options), milliseconds).cutter;
  }

  /// Computes the member of the family for `options` into `result`.
  /// \throws No_handle_cut_error when no contour of f can lower the genus (another f may do better),
  ///         std::invalid_argument for a bad source vertex, std::runtime_error if a stage fails.
  void compute(const Cut_graph_options& options, Result& result)
  {
    const auto start = std::chrono::steady_clock::now();
    result = Result();
    result.input_topology = input_topology_;
    result.timings.reeb_graph = first_member_ ? reeb_graph_ms_ : 0.;
    if(first_member_) first_member_ = false; // read only once false: `evaluate_all`'s threads share it

    // Section 2.1: M*, genus 0 (made once per meridian choice).
    double cut_ms = 0.;
    Stage& stage = stage_for(key_of(options), &cut_ms);
    result.timings.handle_cuts = cut_ms;
    result.handle_cuts = stage.cutter->cuts();
    result.reeb_graph_rebuilds = stage.cutter->number_of_rebuilds();
    result.genus0_topology = stage.cutter->result_topology();

    // Section 2.2: link paths, the disk and γ.
    auto link_start = std::chrono::steady_clock::now();
    Cut_graph_builder_options<TriangleMesh> builder_options = derive_stage_options<TriangleMesh>(options, reeb_options_).builder;
    if(options.join == Link_variant::source_point)
      builder_options.source_point = source_in_m_star(stage, options.source_vertex);
    stage.builder->build(builder_options, result.cut_graph);
    result.timings.cut_graph = internal::milliseconds_since(link_start);
    result.disk_topology = compute_mesh_topology(result.cut_graph.disk);

    // The polygonal schema of the disk, and the surface its word glues back to.
    auto schema_start = std::chrono::steady_clock::now();
    result.schema = compute_polygonal_schema(result.cut_graph.disk, result.cut_graph.labels);
    result.glued_schema = result.schema.glue();
    result.timings.schema = internal::milliseconds_since(schema_start);

    // Unfolding on a Seam_mesh of the refined surface over γ.
    auto unfold_start = std::chrono::steady_clock::now();
    const TriangleMesh& refined = result.cut_graph.refined_mesh;
    auto seam = get(CGAL::dynamic_edge_property_t<bool>(), refined);
    result.cut_graph.mark_seam_edges(seam);
    typedef typename Result::Point_2 Point_2;
    auto uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), refined);
    result.unfolding = unfold(refined, seam, uv, options.unfolding);
    if(result.unfolding.status == Unfolding_status::ok)
    {
      result.uv.reserve(num_halfedges(refined));
      for(halfedge_descriptor h : halfedges(refined))
        result.uv.push_back(is_border(h, refined) ? Point_2(0, 0) : get(uv, h));
    }
    result.timings.unfolding = internal::milliseconds_since(unfold_start);
    result.timings.total = internal::milliseconds_since(start) + result.timings.reeb_graph;
  }

  /// Computes the member for `options` into `scratch` and returns its summary: valid when it is
  /// built, its disk unfolds and no triangle is flipped; a member that throws is recorded as invalid
  /// with its message. Cost: `compute`, plus O(n) for the measures of the cut (`measure_cut()`).
  Member_summary evaluate(const Cut_graph_options& options, Result& scratch)
  {
    Member_summary summary;
    summary.options = options;
    const auto start = std::chrono::steady_clock::now();
    try
    {
      compute(options, scratch);
      summary.cut_length = scratch.cut_graph.statistics.cut_length;
      summary.l2_stretch = scratch.unfolding.distortion.l2_stretch;
      summary.linf_stretch = scratch.unfolding.distortion.linf_stretch;
      summary.flipped_triangles = scratch.unfolding.distortion.flipped_triangles;
      summary.bifurcations = scratch.cut_graph.statistics.bifurcations;
      summary.schema_sides = scratch.schema.number_of_sides();
      summary.turning_per_diagonal =
        measure_cut(scratch.cut_graph.refined_mesh, scratch.cut_graph.seam_edges).turning_per_diagonal;
      for(const Handle_cut& cut : scratch.handle_cuts)
      {
        summary.meridian_positions.push_back(cut.path_position);
        summary.meridian_candidates.push_back(cut.path_size);
      }
      if(scratch.unfolding.status != Unfolding_status::ok)
        summary.error = "the unfolding failed: " + scratch.unfolding.message;
      else if(summary.flipped_triangles > 0)
        summary.error = std::to_string(summary.flipped_triangles) + " flipped triangles in the unfolding";
      else
        summary.valid = true;
    }
    catch(const std::exception& e)
    {
      summary.error = e.what();
    }
    summary.milliseconds = internal::milliseconds_since(start);
    return summary;
  }

  /// The summaries of every member of `members` (see `evaluate`), in their order, computed on up to
  /// `threads` threads (with TBB; one without it). Deterministic: the members that share their handle
  /// cuts (one M* and its builder, which are not thread-safe) run on one thread in their order, and the
  /// groups run in parallel once their handle cuts are made (one after the other, first), so every
  /// figure but the times is the same on any number of threads.
  /// Cost: that of the members, divided among the threads by M*; the handle cuts are serial.
  std::vector<Member_summary> evaluate_all(const std::vector<Cut_graph_options>& members, std::size_t threads = 1)
  {
    std::vector<Member_summary> all(members.size());
    if(members.empty()) return all;
    Result scratch;
    all[0] = evaluate(members[0], scratch); // the first member: its Reeb graph time, its stage
    std::map<Stage_key, std::size_t> group_of;
    std::vector<std::vector<std::size_t> > groups;
    for(std::size_t k = 1; k < members.size(); ++k)
    {
      const Stage_key key = key_of(members[k]);
      auto found = group_of.find(key);
      if(found == group_of.end())
      {
        found = group_of.emplace(key, groups.size()).first;
        groups.emplace_back();
      }
      groups[found->second].push_back(k);
    }
    std::vector<bool> has_stage(groups.size(), false);
    for(const auto& entry : group_of)
    {
      try { stage_for(entry.first, nullptr); has_stage[entry.second] = true; }
      catch(const std::exception&) {} // its members record the failure below, one after the other
    }
    auto run_group = [&](std::size_t g) {
      Result own;
      for(std::size_t k : groups[g]) all[k] = evaluate(members[k], own);
    };
#ifdef CGAL_SURFACE_MESH_CUT_GRAPH_HAS_TBB
    if(threads > 1)
    {
      std::vector<std::size_t> parallel;
      for(std::size_t g = 0; g < groups.size(); ++g)
        if(has_stage[g]) parallel.push_back(g);
        else run_group(g);
      tbb::task_arena arena(static_cast<int>(threads));
      arena.execute([&] {
        tbb::parallel_for(std::size_t(0), parallel.size(), [&](std::size_t i) { run_group(parallel[i]); });
      });
      return all;
    }
#endif
    (void)threads;
    for(std::size_t g = 0; g < groups.size(); ++g) run_group(g);
    return all;
  }

  /// Computes every member of `members` (sharing the Reeb graph, the handle cuts per choice of
  /// meridians and the planar embeddings, see `evaluate`; on up to `threads` threads, see
  /// `evaluate_all`) and keeps in `best` the valid member with the smallest score for `selection`
  /// (`select_member()`; ties go to the earlier member).
  /// Returns the index of the selected member; `summaries` (if given) receives one entry per member.
  /// Cost: the members' link paths and unfoldings (see `compute`), and the selected member once more
  /// into `best` (its handle cuts and embeddings are cached by then): one result per thread is held
  /// at a time, since the selection needs every member's figures first.
  /// \throws std::invalid_argument if `members` is empty, std::runtime_error if no member is valid
  ///         (the message gives each member's reason).
  std::size_t compute_best(const std::vector<Cut_graph_options>& members, const Member_selection& selection,
                           Result& best, std::vector<Member_summary>* summaries = nullptr, std::size_t threads = 1)
  {
    if(members.empty()) throw std::invalid_argument("compute_best: no member to compute");
    std::vector<Member_summary> local;
    std::vector<Member_summary>& all = summaries ? *summaries : local;
    all = evaluate_all(members, threads);
    const std::size_t chosen = select_member(all, selection);
    if(chosen == members.size())
    {
      std::string message = "no member of the family could be built and unfolded:";
      for(std::size_t k = 0; k < all.size(); ++k)
        message += " [" + std::to_string(k) + "] " + all[k].error + ";";
      throw std::runtime_error(message);
    }
    compute(members[chosen], best);
    return chosen;
  }

  /// `compute_best` with a criterion that ranks members on its own.
  /// \pre `criterion != Member_criterion::mix` (give its λ in a `Member_selection`).
  std::size_t compute_best(const std::vector<Cut_graph_options>& members, Member_criterion criterion, Result& best,
                           std::vector<Member_summary>* summaries = nullptr, std::size_t threads = 1)
  {
    CGAL_precondition(criterion != Member_criterion::mix);
    Member_selection selection;
    selection.criterion = criterion;
    return compute_best(members, selection, best, summaries, threads);
  }

  /// The meridian candidates of each handle cut of the member `base`: entry k lists the values of
  /// `Cut_graph_options::handle_meridians[k]` worth trying, the base member's own first (its entry,
  /// or `Handle_cutter_options::rule_meridian`), then every other position along the handle's path
  /// of contours. Cost: the base member's handle cuts, once (cached).
  /// \throws what `compute` throws for the handle cuts.
  std::vector<std::vector<std::size_t> > meridian_candidates(const Cut_graph_options& base)
  {
    const Cutter& cutter = *stage_for(key_of(base), nullptr).cutter;
    std::vector<std::vector<std::size_t> > candidates;
    for(const Handle_cut& cut : cutter.cuts())
    {
      const std::size_t k = candidates.size();
      const std::size_t own = k < base.handle_meridians.size() ? base.handle_meridians[k]
                                                               : Handle_cutter_options::rule_meridian;
      // The shortest rule searches a level between the stored contours: all positions are other cuts.
      const bool own_is_stored = cut.choice != Meridian_choice::shortest;
      std::vector<std::size_t> handle(1, own);
      for(std::size_t p = 0; p < cut.path_size; ++p)
        if(p != own && !(own_is_stored && p == cut.path_position)) handle.push_back(p);
      candidates.push_back(handle);
    }
    return candidates;
  }

  /// Up to `size` members of the family around `base`, varying the degrees of freedom of `vary`
  /// (the others keep `base`'s values): the whole cross product when it has at most `size` members,
  /// else `size` distinct members drawn from it with `vary.seed` (the same every run; fewer if the
  /// draw keeps repeating). The first member is always `base` itself.
  /// Cost: the base member's handle cuts (see `meridian_candidates`), then O(size · g).
  /// \pre `size > 0`.
  std::vector<Cut_graph_options> enumerate_members(const Cut_graph_options& base, const Family_variation& vary,
                                                   std::size_t size)
  {
    CGAL_precondition(size > 0);
    const std::vector<std::vector<std::function<void(Cut_graph_options&)> > > axes = variation_axes(base, vary);
    std::size_t total = 1;
    for(const auto& axis : axes)
      total = total > size / axis.size() + 1 ? size + 1 : total * axis.size(); // saturates past `size`
    std::vector<std::vector<std::size_t> > digits;
    if(total <= size)
      for(std::size_t n = 0; n < total; ++n)
      {
        std::vector<std::size_t> d(axes.size());
        std::size_t rest = n;
        for(std::size_t a = axes.size(); a-- > 0;) { d[a] = rest % axes[a].size(); rest /= axes[a].size(); }
        digits.push_back(d);
      }
    else
    {
      std::mt19937 random(vary.seed); // the raw engine's output is the same on every platform
      std::set<std::vector<std::size_t> > seen;
      digits.push_back(std::vector<std::size_t>(axes.size(), 0));
      seen.insert(digits.back());
      for(std::size_t attempt = 0; digits.size() < size && attempt < 100 * size; ++attempt)
      {
        std::vector<std::size_t> d(axes.size());
        for(std::size_t a = 0; a < axes.size(); ++a) d[a] = random() % axes[a].size();
        if(seen.insert(d).second) digits.push_back(d);
      }
    }
    std::vector<Cut_graph_options> members;
    for(const std::vector<std::size_t>& d : digits)
    {
      Cut_graph_options member = base;
      for(std::size_t a = 0; a < axes.size(); ++a) axes[a][d[a]](member);
      members.push_back(member);
    }
    return members;
  }

  /// Improves the member `start` handle by handle (section 3's search of the family): for each handle
  /// in turn, tries each of its other meridian candidates (`meridian_candidates(start)`) with the
  /// other handles kept, and keeps the best change when it lowers the score; stops when a pass over
  /// all handles changes nothing, or after `maximum_members` members. For `Member_criterion::mix`
  /// the score is λ·length/length₀ + (1 − λ)·L2/L2₀, normalised by the starting member's figures
  /// (the family is not known in advance). `best` receives the member found; `visited` (if given)
  /// every member computed, the first being `start`. Returns the index of the result in `visited`;
  /// its score is never worse than that of `start`.
  /// Cost: per member tried, its handle cuts and its link paths and unfolding.
  /// \throws std::runtime_error if `start` is not a valid member (with its reason).
  std::size_t search(const Cut_graph_options& start, const Member_selection& selection, Result& best,
                     std::vector<Member_summary>* visited = nullptr, std::size_t maximum_members = 256)
  {
    std::vector<Member_summary> local;
    std::vector<Member_summary>& all = visited ? *visited : local;
    all.clear();
    Result scratch;
    all.push_back(evaluate(start, scratch));
    if(!all[0].valid) throw std::runtime_error("the search cannot start from an invalid member: " + all[0].error);
    const std::vector<std::vector<std::size_t> > candidates = meridian_candidates(start);
    const double length0 = all[0].cut_length > 0. ? all[0].cut_length : 1.;
    const double l2_0 = all[0].l2_stretch > 0. ? all[0].l2_stretch : 1.;
    auto score = [&](const Member_summary& m) {
      if(!m.valid) return std::numeric_limits<double>::infinity();
      if(selection.criterion == Member_criterion::mix)
        return selection.lambda * m.cut_length / length0 + (1. - selection.lambda) * m.l2_stretch / l2_0;
      return m.value(selection.criterion);
    };
    std::map<Stage_key, std::size_t> seen;
    Cut_graph_options current = start;
    current.handle_meridians.resize((std::max)(current.handle_meridians.size(), candidates.size()),
                                    Handle_cutter_options::rule_meridian);
    all[0].options = current; // the same member, with an entry per handle like the others
    seen[key_of(current)] = 0;
    std::size_t at = 0;
    for(bool improved = true; improved && all.size() < maximum_members;)
    {
      improved = false;
      for(std::size_t k = 0; k < candidates.size(); ++k)
      {
        std::size_t best_k = at;
        Cut_graph_options best_options = current;
        for(std::size_t c : candidates[k])
        {
          if(c == current.handle_meridians[k]) continue;
          Cut_graph_options trial = current;
          trial.handle_meridians[k] = c;
          auto found = seen.find(key_of(trial));
          std::size_t index = found == seen.end() ? all.size() : found->second;
          if(found == seen.end())
          {
            if(all.size() >= maximum_members) break;
            all.push_back(evaluate(trial, scratch));
            seen[key_of(trial)] = index;
          }
          if(score(all[index]) < score(all[best_k])) { best_k = index; best_options = trial; }
        }
        if(best_k != at) { at = best_k; current = best_options; improved = true; }
      }
    }
    compute(current, best);
    return at;
  }

private:
  typedef std::function<void(Cut_graph_options&)> Setter;

  // One axis of the cross product: `own` first, then the other values of `values`, each applied by `set`.
  template <class Value, class Set>
  static std::vector<Setter> axis_of(const Value& own, const std::vector<Value>& values, Set set)
  {
    std::vector<Setter> axis(1, [own, set](Cut_graph_options& o) { set(o, own); });
    for(const Value& value : values)
      if(!(value == own)) axis.push_back([value, set](Cut_graph_options& o) { set(o, value); });
    return axis;
  }

  // The axes of the cross product of `enumerate_members`: one per handle, then join, weights,
  // linker and unfolding, as `vary` asks.
  std::vector<std::vector<Setter> > variation_axes(const Cut_graph_options& base, const Family_variation& vary)
  {
    std::vector<std::vector<Setter> > axes;
    if(vary.meridian)
    {
      const std::vector<std::vector<std::size_t> > candidates = meridian_candidates(base);
      const std::size_t handles = candidates.size();
      for(std::size_t k = 0; k < handles; ++k)
        axes.push_back(axis_of(candidates[k].front(), candidates[k], [k, handles](Cut_graph_options& o, std::size_t c) {
          o.handle_meridians.resize((std::max)(o.handle_meridians.size(), handles), Handle_cutter_options::rule_meridian);
          o.handle_meridians[k] = c;
        }));
    }
    if(vary.join)
    {
      typedef std::pair<Link_variant, Embedding_schedule> Join;
      std::vector<Join> joins = {Join(Link_variant::bifurcations, Embedding_schedule::single),
                                 Join(Link_variant::bifurcations, Embedding_schedule::paper),
                                 Join(Link_variant::no_bifurcations, Embedding_schedule::paper)};
      if(base.source_vertex < static_cast<std::size_t>(num_vertices(tm_)))
        joins.push_back(Join(Link_variant::source_point, base.schedule));
      axes.push_back(axis_of(Join(base.join, base.schedule), joins, [](Cut_graph_options& o, const Join& j) {
        o.join = j.first;
        o.schedule = j.second;
      }));
    }
    if(vary.weights)
      axes.push_back(axis_of(base.weights,
                             std::vector<Embedding_weights>{Embedding_weights::mean_value, Embedding_weights::cotangent,
                                                            Embedding_weights::floater_shape_preserving,
                                                            Embedding_weights::uniform,
                                                            Embedding_weights::symmetric_mean_value},
                             [](Cut_graph_options& o, Embedding_weights w) { o.weights = w; }));
    if(vary.linker)
    {
      typedef std::pair<Linker, bool> Linking; // the linker, and whether the cut runs along edges only
      axes.push_back(axis_of(Linking(base.linker, base.edges_only),
                             std::vector<Linking>{Linking(Linker::planar, false), Linking(Linker::dijkstra, false),
                                                  Linking(Linker::dijkstra_without_parameterization, false),
                                                  Linking(Linker::dijkstra, true)},
                             [](Cut_graph_options& o, const Linking& l) {
                               o.linker = l.first;
                               o.edges_only = l.second;
                             }));
    }
    if(vary.unfolding)
      axes.push_back(axis_of(base.unfolding.method,
                             std::vector<Parameterization_method>{
                               Parameterization_method::mean_value, Parameterization_method::symmetric_mean_value,
                               Parameterization_method::tutte_barycentric, Parameterization_method::discrete_conformal,
                               Parameterization_method::discrete_authalic, Parameterization_method::lscm,
                               Parameterization_method::arap},
                             [](Cut_graph_options& o, Parameterization_method m) { o.unfolding.method = m; }));
    return axes;
  }

  struct Stage
  {
    std::unique_ptr<Cutter> cutter;
    std::unique_ptr<Builder> builder;
  };

  // What makes one M*: the options of its handle cutter, every field it reads.
  struct Stage_key
  {
    Handle_cutter_options cutter;
    static auto fields(const Handle_cutter_options& o)
    {
      const Reeb_graph_options& r = o.reeb_graph_options;
      return std::tie(o.meridian, o.meridian_index, o.handle_meridians, o.snap_tolerance, o.vertex_move_tolerance,
                      o.vertex_move_deviation, o.along_edges,
                      o.maximum_rounds, r.number_of_levels, r.levels, r.refine, r.maximum_refinements,
                      r.levels_per_refinement);
    }
    bool operator<(const Stage_key& other) const { return fields(cutter) < fields(other.cutter); }
  };

  // The key of equal M*s is one (see `derive_stage_options()`).
  Stage_key key_of(const Cut_graph_options& options) const
  {
    return Stage_key{derive_stage_options<TriangleMesh>(options, reeb_options_).handle_cutter};
  }

  Stage& stage_for(const Stage_key& key, double* milliseconds)
  {
    auto it = stages_.find(key);
    if(milliseconds) *milliseconds = 0.;
    if(it != stages_.end())
      return it->second;
    const auto start = std::chrono::steady_clock::now();
    Stage stage;
    stage.cutter.reset(new Cutter(*reeb_graph_, key.cutter));
    const TriangleMesh& m_star = stage.cutter->mesh();
    const Cutter& cutter = *stage.cutter;
    auto labels = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), m_star);
    for(halfedge_descriptor h : halfedges(m_star))
      put(labels, h, is_border(h, m_star) ? cutter.label(h) : Boundary_label());
    stage.builder.reset(new Builder(m_star, labels));
    stage.builder->set_vertex_gluing(meridian_gluing(cutter));
    if(milliseconds) *milliseconds = internal::milliseconds_since(start);
    return stages_.emplace(key, std::move(stage)).first->second;
  }

  // Copies of a meridian vertex in M* are one point of the input surface: a border halfedge and its
  // partner (the other side of the same cut, running the other way) glue their end vertices.
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::const_type
  meridian_gluing(const Cutter& cutter) const
  {
    const TriangleMesh& m_star = cutter.mesh();
    auto vertex_index = CGAL::get_initialized_vertex_index_map(m_star);
    internal::Disjoint_sets sets(num_vertices(m_star));
    for(halfedge_descriptor h : halfedges(m_star))
    {
      if(!is_border(h, m_star))
        continue;
      const halfedge_descriptor p = cutter.partner(h);
      if(p == GT::null_halfedge())
        continue;
      sets.unite(get(vertex_index, target(h, m_star)), get(vertex_index, source(p, m_star)));
      sets.unite(get(vertex_index, source(h, m_star)), get(vertex_index, target(p, m_star)));
    }
    auto gluing = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m_star);
    for(vertex_descriptor v : vertices(m_star))
      put(gluing, v, sets.find(get(vertex_index, v)));
    return gluing;
  }

  // The vertex of M* at input vertex `index` (one of its copies if a meridian passes through it).
  vertex_descriptor source_in_m_star(const Stage& stage, std::size_t index) const
  {
    if(index >= static_cast<std::size_t>(num_vertices(tm_)))
      throw std::invalid_argument("the source vertex " + (index == (std::numeric_limits<std::size_t>::max)()
                                    ? std::string("is not given")
                                    : std::to_string(index) + " does not exist (the mesh has " +
                                      std::to_string(num_vertices(tm_)) + " vertices)"));
    const Cutter& cutter = *stage.cutter;
    for(vertex_descriptor v : vertices(cutter.mesh()))
    {
      const Input_location location = cutter.input_location(v);
      const auto& corners = cutter.input_face_vertices(location.face);
      for(int i = 0; i < 3; ++i)
        if(location.barycentric[i] == 1. && corners[i] == index)
          return v;
    }
    throw std::invalid_argument("the source vertex " + std::to_string(index) +
                                " was moved by the handle cuts (it lies on a meridian crossing)");
  }

  const TriangleMesh& tm_;
  Mesh_topology input_topology_;
  std::unique_ptr<Reeb_graph> reeb_graph_;
  Reeb_graph_options reeb_options_; // of the Reeb graph of f and of those the handle cutters rebuild
  double reeb_graph_ms_ = 0.;
  bool first_member_ = true;
  std::map<Stage_key, Stage> stages_;
};

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_CUT_GRAPH_FAMILY_H
