// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_HANDLE_CUTTER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_HANDLE_CUTTER_H

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/Surface_curve.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_walk.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Meridian_search.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Mesh_surgery.h>

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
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

/// Which contour of a handle arc becomes its meridian (a degree of freedom of the family, section 2.1).
enum class Meridian_choice
{
  shortest, ///< the shortest contour along the path, its level searched between the sliced levels
  sliced_shortest, ///< the shortest of the sliced contours along the path (the paper's rule)
  middle,   ///< the contour in the middle of the path of internal nodes
  index     ///< the contour at position `Handle_cutter_options::meridian_index` along the path (clamped)
};

/// The name of `choice` on the command line ("shortest", "sliced", "middle", "index").
inline std::string to_string(Meridian_choice choice)
{
  switch(choice)
  {
    case Meridian_choice::shortest: return "shortest";
    case Meridian_choice::sliced_shortest: return "sliced";
    case Meridian_choice::middle: return "middle";
    default: return "index";
  }
}

/// Options of `Handle_cutter`.
struct Handle_cutter_options
{
  /// Which contour of each handle becomes its meridian.
  Meridian_choice meridian = Meridian_choice::shortest;
  std::size_t meridian_index = 0; ///< used with `Meridian_choice::index`
  /// The meridian of each handle on its own (a degree of freedom of the family, Fig.\ 7 c-l): entry k
  /// is the position, along its path of contours, of the contour cut on the k-th handle cut
  /// (`Handle_cut::meridian == k`; clamped to the path, the nearest eligible contour taken), as with
  /// `Meridian_choice::index`. Handles past the end, or with `rule_meridian`, follow `meridian`.
  std::vector<std::size_t> handle_meridians;
  /// The value of `handle_meridians` that leaves a handle to the rule `meridian`.
  static constexpr std::size_t rule_meridian = std::size_t(-1);
  /// Relative parameter along an edge under which a contour crossing snaps to the vertex.
  double snap_tolerance = default_snap_tolerance;
  /// Where a contour crosses an edge closer than this (relative parameter) to an interior vertex,
  /// the vertex may move onto the contour along that edge (f and its input location follow) instead
  /// of the contour bending to it, so that no sliver is left (see `vertex_move_deviation`); a crossing
  /// that close to a vertex the contour passes through anyway snaps to it. 0: crossings snap within
  /// `snap_tolerance` only.
  double vertex_move_tolerance = default_move_tolerance;
  /// How far such a move may move the surface, relative to the shortest edge at the vertex; 0: only
  /// moves that leave the surface as it was.
  double vertex_move_deviation = default_move_deviation;
  /// Cut along mesh edges: each chosen contour is replaced by the walk along the edges beside it
  /// (every crossing moved to the end of its edge below the level, or above it when that walk is not
  /// simple), so that the cut surface has the input's faces. A contour without a simple walk off the
  /// border, disjoint from the other cuts of its round, is cut as it is (`Handle_cut::along_edges`
  /// tells which cuts run along edges).
  bool along_edges = false;
  /// Options of the Reeb graphs rebuilt on the cut surface after a merging cut.
  Reeb_graph_options reeb_graph_options;
  /// Bound on the number of rounds (Reeb graph rebuilds + 1); each round makes progress.
  std::size_t maximum_rounds = 1000;
};

/// One cut made by `Handle_cutter`.
struct Handle_cut
{
  /// What the cut does to the surface.
  enum Kind
  {
    genus_lowering, ///< keeps the surface connected and lowers its genus by one
    merging         ///< an open contour between two different boundaries: merges them, genus unchanged
  };
  /// What the cut does to the surface.
  Kind kind = genus_lowering;
  std::size_t meridian = 0;      ///< index i of the labels gamma_i^+ / gamma_i^- of its two sides
  bool is_closed = true;         ///< closed loop (adds two boundaries) or open arc (adds one, or merges two)
  double level = 0.;             ///< value of f on the contour
  double length = 0.;            ///< 3D length of the inserted curve (after snapping)
  std::size_t round = 0;         ///< 0: on the caller's Reeb graph; r > 0: on the r-th rebuilt graph
  std::size_t reeb_node = 0;     ///< its contour node in the Reeb graph of its round
  std::size_t path_position = 0; ///< position of the contour among the internal nodes of its path
  std::size_t path_size = 0;     ///< number of contour nodes on the path
  Meridian_choice choice = Meridian_choice::shortest; ///< the rule that picked it
  std::size_t number_of_edges = 0; ///< edges of the refined mesh along the cut
  bool along_edges = false;        ///< runs along edges of the mesh it cut (`Handle_cutter_options::along_edges`)
};

/// Where a vertex of the cut surface lies on the input mesh: in input face `face` (index in the
/// order of `faces(input)`), with barycentric coordinates w.r.t. the corners
/// `source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f)))` of that face (their input
/// vertex indices are given by `Handle_cutter::input_face_vertices`). Vertices on an input edge
/// or vertex have the corresponding coordinates equal to 0.
struct Input_location
{
  /// The index of the input face, in the order of `faces(input)`.
  std::size_t face = 0;
  /// The barycentric coordinates in that face.
  std::array<double, 3> barycentric = {{1., 0., 0.}};
};

/// Thrown when no iso-contour of f can make progress towards genus 0.
struct No_handle_cut_error : std::runtime_error
{
  /// An error with the message `message`, which names the mesh's problem.
  explicit No_handle_cut_error(const std::string& message) : std::runtime_error(message) {}
};

/// \brief Cuts the g handles of a mesh along meridian iso-contours of a scalar field f (section 2.1
/// of Patanè, Spagnuolo, Falcidieno, "Families of cut-graphs for bordered meshes with arbitrary
/// genus"), giving a genus-0 surface M* with 2g + b boundaries when every meridian is a closed loop.
///
/// The walk of the paper: from the branching nodes of R_G, along the paths of internal (contour)
/// nodes, a path is a handle candidate when cutting one of its contours keeps M connected and lowers
/// the genus (of its connected component). Both conditions are decided on the graph, without trial
/// cuts: a set of contour cuts keeps M connected exactly when the Reeb graph with those contour nodes split in two stays
/// connected (a bridge check after each accepted cut, O(V + E) on the graph); a closed contour then
/// lowers the genus by one, and an open contour does when both its ends lie on the same boundary.
/// An open contour between two different boundaries merges them (genus unchanged): it is used only
/// when no genus-lowering contour is left, and the Reeb graph of f is then rebuilt on the cut
/// surface (f interpolated on the new vertices) before going on. All cuts of one round are inserted
/// into the mesh at once (`internal::insert_curves`, crossings near vertices snapped) and cut
/// (`internal::cut_along_edges`); the resulting topology is checked after each round.
///
/// Outputs: the cut surface `mesh()`, the list of cuts, a `Boundary_label` for every border
/// halfedge (input boundary alpha_j, or side gamma_i^+ / gamma_i^- of cut i) with the halfedge
/// of the other side (`partner`), and for every vertex its `Input_location` on the input mesh.
///
/// Cost: O(n) to copy the mesh and set up the input locations; per round, O(g R) for the walk
/// with its bridge checks (R the size of the Reeb graph), O(m log m) for the surgery (m the size of
/// the chosen contours) and O(n) for the topology check of the result; a rebuild after a merging
/// cut costs one Reeb graph construction.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` whose faces are triangles, with an internal
/// writable vertex point map (`Surface_mesh`, `Polyhedron_3`).
template <class TriangleMesh, class VertexScalarMap,
          class VertexPointMap = typename CGAL::GetVertexPointMap<TriangleMesh>::const_type>
class Handle_cutter
{
public:
  /// The graph traits of the mesh.
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  /// Vertex type of the mesh.
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  /// Halfedge type of the mesh.
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  /// Edge type of the mesh.
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  /// Face type of the mesh.
  typedef typename Graph_traits::face_descriptor face_descriptor;
  /// The Reeb graph the cutter walks.
  typedef Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap, VertexPointMap> Input_reeb_graph;

  /// Cuts a copy of `reeb_graph.mesh()` (the input stays untouched); `mesh()` is the copy.
  /// Several connected components are cut independently (each keeps connected).
  /// \throws `No_handle_cut_error` if no contour of f can lower the genus or merge two boundaries
  /// while genus is left; `std::runtime_error` if the cuts do not give the topology the Reeb graph
  /// predicts (a Reeb graph that does not match the mesh); `std::invalid_argument` from the surgery
  /// on contours that touch.
  explicit Handle_cutter(const Input_reeb_graph& reeb_graph,
                         const Handle_cutter_options& options = Handle_cutter_options())
    : options_(options), work_(&own_)
  {
    const TriangleMesh& input = reeb_graph.mesh();
    std::vector<std::pair<vertex_descriptor, vertex_descriptor> > v2v;
    v2v.reserve(num_vertices(input));
    // The copy constructor is much faster than copy_face_graph (it copies arrays instead of adding
    // elements one by one); it keeps the iteration order of Surface_mesh and Polyhedron_3, which is
    // checked (counts) before relying on it.
    own_ = input;
    if(num_vertices(own_) == num_vertices(input) && num_faces(own_) == num_faces(input))
    {
      auto it = vertices(own_).begin();
      for(vertex_descriptor v : vertices(input)) v2v.emplace_back(v, *it++);
      Work_point_map points = get(CGAL::vertex_point, own_);
      for(const auto& vv : v2v) put(points, vv.second, get(reeb_graph.vertex_point_map(), vv.first));
    }
    else
    {
      own_ = TriangleMesh();
      CGAL::copy_face_graph(input, own_,
                            parameters::vertex_point_map(reeb_graph.vertex_point_map())
                              .vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
    }
    initialize(reeb_graph, v2v);
    // Contour halfedges of the input, found in the copy by their end vertices (O(degree) each):
    // cheaper than a map of all halfedges when only the contours need translating.
    auto input_vertex_index = CGAL::get_initialized_vertex_index_map(input);
    std::vector<vertex_descriptor> copy_of(num_vertices(input));
    for(const auto& vv : v2v) copy_of[get(input_vertex_index, vv.first)] = vv.second;
    run(reeb_graph, [&](halfedge_descriptor h) {
      const std::pair<halfedge_descriptor, bool> c =
        halfedge(copy_of[get(input_vertex_index, source(h, input))],
                       copy_of[get(input_vertex_index, target(h, input))], own_);
      CGAL_assertion(c.second);
      return c.first;
    });
  }

  /// Cuts `tm` in place; `tm` must be the mesh of `reeb_graph` (which is invalid afterwards).
  /// \pre `&tm == &reeb_graph.mesh()` and the Reeb graph's vertex point map is the internal one of `tm`.
  Handle_cutter(TriangleMesh& tm, const Input_reeb_graph& reeb_graph,
                const Handle_cutter_options& options = Handle_cutter_options())
    : options_(options), work_(&tm)
  {
    if(&tm != &reeb_graph.mesh())
      throw std::invalid_argument("Handle_cutter: in-place cutting needs the mesh of the Reeb graph");
    std::vector<std::pair<vertex_descriptor, vertex_descriptor> > v2v;
    for(vertex_descriptor v : vertices(tm)) v2v.emplace_back(v, v);
    initialize(reeb_graph, v2v);
    run(reeb_graph, [](halfedge_descriptor h) { return h; });
  }

  Handle_cutter(const Handle_cutter&) = delete;
  Handle_cutter& operator=(const Handle_cutter&) = delete;

  /// The cut surface M* (the copy, or the caller's mesh when cutting in place).
  const TriangleMesh& mesh() const { return *work_; }
  /// The cuts, in the order they were made; cut i labels the sides gamma_i^+ and gamma_i^-.
  const std::vector<Handle_cut>& cuts() const { return cuts_; }
  /// The options the cutter was made with.
  const Handle_cutter_options& options() const { return options_; }
  /// The number of cuts: `cuts().size()`.
  std::size_t number_of_cuts() const { return cuts_.size(); }
  /// Number of Reeb graphs built on the cut surface (one per merging round).
  std::size_t number_of_rebuilds() const { return rebuilds_; }
  /// The topology of the input.
  const Mesh_topology& input_topology() const { return input_topology_; }
  /// The topology of M*.
  const Mesh_topology& result_topology() const { return result_topology_; }
  /// Boundaries M* must have according to the cuts: b + 2 per closed and + 1 per open
  /// genus-lowering cut, - 1 per merging cut.
  std::size_t expected_number_of_boundaries() const
  {
    long b = long(input_topology_.boundaries);
    for(const Handle_cut& cut : cuts_)
      b += cut.kind == Handle_cut::merging ? -1 : (cut.is_closed ? 2 : 1);
    return std::size_t(b);
  }

  /// The label of a border halfedge of `mesh()` (unset for non-border halfedges).
  Boundary_label label(halfedge_descriptor h) const { return get(labels_, h); }
  /// For a border halfedge on a side of a cut, the border halfedge of the other side along the same
  /// piece of curve (running the other way); the null halfedge for input boundaries. When a later
  /// round splits a side, every piece points to a halfedge of the other side that overlaps it.
  halfedge_descriptor partner(halfedge_descriptor h) const { return get(partners_, h); }
  /// Where vertex v of `mesh()` lies on the input mesh.
  Input_location input_location(vertex_descriptor v) const { return get(locations_, v); }
  /// Value of f at a vertex of `mesh()` (interpolated on the new vertices).
  double function_value(vertex_descriptor v) const { return get(values_, v); }
  /// Input vertex indices (order of `vertices(input)`) of the corners of input face `face`, in the
  /// order used by `Input_location::barycentric`.
  const std::array<std::size_t, 3>& input_face_vertices(std::size_t face) const { return input_faces_.at(face); }

private:
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<double> >::type Value_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Input_location> >::type Location_map;
  // Labels and partners live on border halfedges only: a sorted map is far smaller than a
  // property array over all halfedges (which also has to grow with every added edge).
  template <class Value>
  struct Border_map
  {
    std::map<halfedge_descriptor, Value> data;
    Value fallback;
    friend Value get(const Border_map& m, halfedge_descriptor h)
    {
      auto it = m.data.find(h);
      return it == m.data.end() ? m.fallback : it->second;
    }
    friend void put(Border_map& m, halfedge_descriptor h, const Value& v) { m.data[h] = v; }
  };
  typedef Border_map<Boundary_label> Label_map;
  typedef Border_map<halfedge_descriptor> Partner_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type Work_point_map;
  typedef Reeb_graph_2_manifold<TriangleMesh, Value_map, Work_point_map> Work_reeb_graph;

  // A contour node of a Reeb graph, on the working mesh.
  struct Candidate_node
  {
    bool has_contour = false;
    Surface_curve<TriangleMesh> curve;
    double level = 0., length = 0.;
    bool is_closed = false;
  };

  // The Reeb graph with some contour nodes split in two (the effect of the cuts decided so far).
  struct Split_graph
  {
    std::size_t number_of_nodes = 0;
    std::vector<std::pair<std::size_t, std::size_t> > arcs;
    std::vector<std::vector<std::size_t> > incident; // node -> arcs
    std::vector<bool> bridge;

    void compute_bridges()
    {
      // Iterative Tarjan lowpoint over a multigraph: skip the arc we came by, not the node.
      const std::size_t n = number_of_nodes;
      const std::size_t unset = std::size_t(-1);
      std::vector<std::size_t> order(n, unset), low(n, 0);
      bridge.assign(arcs.size(), false);
      std::size_t counter = 0;
      struct Frame { std::size_t node, via, next; };
      for(std::size_t root = 0; root < n; ++root)
      {
        if(order[root] != unset) continue;
        std::vector<Frame> stack(1, Frame{root, unset, 0});
        order[root] = low[root] = counter++;
        while(!stack.empty())
        {
          Frame& top = stack.back();
          if(top.next < incident[top.node].size())
          {
            const std::size_t a = incident[top.node][top.next++];
            if(a == top.via) continue;
            const std::size_t other = arcs[a].first == top.node ? arcs[a].second : arcs[a].first;
            if(order[other] == unset)
            {
              order[other] = low[other] = counter++;
              stack.push_back(Frame{other, a, 0});
            }
            else
              low[top.node] = (std::min)(low[top.node], order[other]);
          }
          else
          {
            const Frame done = top;
            stack.pop_back();
            if(!stack.empty())
            {
              Frame& parent = stack.back();
              low[parent.node] = (std::min)(low[parent.node], low[done.node]);
              if(low[done.node] > order[parent.node]) bridge[done.via] = true;
            }
          }
        }
      }
    }

    // Splits contour node c (degree 2): its second arc gets a new end node.
    void split(std::size_t c)
    {
      if(incident[c].size() < 2) return;
      const std::size_t a = incident[c][1];
      const std::size_t fresh = number_of_nodes++;
      incident.emplace_back();
      if(arcs[a].first == c) arcs[a].first = fresh; else arcs[a].second = fresh;
      incident[fresh].push_back(a);
      incident[c].erase(incident[c].begin() + 1);
      compute_bridges();
    }
  };

  struct Choice
  {
    std::size_t node = 0, position = 0, path_size = 0;
    Handle_cut::Kind kind = Handle_cut::genus_lowering;
    Surface_curve<TriangleMesh> curve; // the contour to cut: the node's, or one found between levels
    double level = 0.;
  };

  // Visitor of the surgery: carries f, input locations, labels and partners onto the new elements.
  struct Surgery_visitor : internal::Surgery_visitor_base<TriangleMesh>
  {
    Handle_cutter* self = nullptr;
    std::map<halfedge_descriptor, std::pair<std::size_t, halfedge_descriptor> > cut_edges; // canonical -> (cut, curve-oriented)

    void after_split_edge(vertex_descriptor v, vertex_descriptor a, vertex_descriptor b, double t)
    {
      TriangleMesh& tm = *self->work_;
      set_between(v, a, b, t);
      // A split border edge: the new border piece inherits the label and partner of the old one.
      std::vector<halfedge_descriptor> border;
      for(halfedge_descriptor h : halfedges_around_target(v, tm))
      {
        if(is_border(h, tm)) border.push_back(h);
        if(is_border(opposite(h, tm), tm)) border.push_back(opposite(h, tm));
      }
      Boundary_label label;
      halfedge_descriptor partner = Graph_traits::null_halfedge();
      for(halfedge_descriptor h : border)
        if(get(self->labels_, h).is_set()) { label = get(self->labels_, h); partner = get(self->partners_, h); }
      for(halfedge_descriptor h : border)
        if(!get(self->labels_, h).is_set()) { put(self->labels_, h, label); put(self->partners_, h, partner); }
    }
    void before_vertex_move(vertex_descriptor v, halfedge_descriptor e, double t)
    {
      set_between(v, source(e, *self->work_), target(e, *self->work_), t);
    }
    // f and the input location of v: those of the point (1 - t) a + t b.
    void set_between(vertex_descriptor v, vertex_descriptor a, vertex_descriptor b, double t)
    {
      put(self->values_, v, (1. - t) * get(self->values_, a) + t * get(self->values_, b));
      put(self->locations_, v, self->interpolate(get(self->locations_, a), get(self->locations_, b), t));
    }
    void after_vertex_duplicated(vertex_descriptor original, vertex_descriptor copy)
    {
      put(self->values_, copy, get(self->values_, original));
      put(self->locations_, copy, get(self->locations_, original));
    }
    void after_cut_edge(halfedge_descriptor kept, halfedge_descriptor fresh)
    {
      TriangleMesh& tm = *self->work_;
      auto it = cut_edges.find((std::min)(kept, opposite(kept, tm)));
      if(it == cut_edges.end()) return;
      const std::size_t i = it->second.first;
      const bool kept_is_along = (kept == it->second.second);
      // opposite(kept) runs against the curve when kept runs along it, and conversely.
      Boundary_label a, b;
      a.kind = b.kind = Boundary_label::meridian;
      a.index = b.index = i;
      a.is_reversed = kept_is_along;
      b.is_reversed = !kept_is_along;
      put(self->labels_, opposite(kept, tm), a);
      put(self->labels_, opposite(fresh, tm), b);
      put(self->partners_, opposite(kept, tm), opposite(fresh, tm));
      put(self->partners_, opposite(fresh, tm), opposite(kept, tm));
    }
  };

  template <class V2V>
  void initialize(const Input_reeb_graph& reeb_graph, const V2V& v2v)
  {
    TriangleMesh& tm = *work_;
    const TriangleMesh& input = reeb_graph.mesh();
    values_ = get(CGAL::dynamic_vertex_property_t<double>(), tm);
    locations_ = get(CGAL::dynamic_vertex_property_t<Input_location>(), tm);
    partners_.fallback = Graph_traits::null_halfedge();

    // Input numbering: vertices and faces in the order of the input's iteration.
    auto input_vertex_index = CGAL::get_initialized_vertex_index_map(input);
    auto input_face_index = CGAL::get_initialized_face_index_map(input);
    input_faces_.assign(num_faces(input), std::array<std::size_t, 3>());
    for(face_descriptor f : faces(input))
    {
      const std::size_t fi = get(input_face_index, f);
      const halfedge_descriptor h = halfedge(f, input);
      input_faces_[fi] = {{get(input_vertex_index, source(h, input)), get(input_vertex_index, target(h, input)),
                           get(input_vertex_index, target(next(h, input), input))}};
    }
    // Faces around each input vertex, in compressed rows.
    vertex_face_offsets_.assign(num_vertices(input) + 1, 0);
    for(const auto& corners : input_faces_)
      for(std::size_t c = 0; c < 3; ++c) ++vertex_face_offsets_[corners[c] + 1];
    for(std::size_t v = 0; v + 1 < vertex_face_offsets_.size(); ++v) vertex_face_offsets_[v + 1] += vertex_face_offsets_[v];
    vertex_faces_.assign(vertex_face_offsets_.back(), 0);
    {
      std::vector<std::size_t> fill(vertex_face_offsets_.begin(), vertex_face_offsets_.end() - 1);
      for(std::size_t fi = 0; fi < input_faces_.size(); ++fi)
        for(std::size_t c = 0; c < 3; ++c) vertex_faces_[fill[input_faces_[fi][c]]++] = fi;
    }
    for(const auto& vv : v2v)
    {
      const std::size_t vi = get(input_vertex_index, vv.first);
      put(values_, vv.second, double(get(reeb_graph.function(), vv.first)));
      Input_location location;
      if(vertex_face_offsets_[vi] < vertex_face_offsets_[vi + 1])
      {
        location.face = vertex_faces_[vertex_face_offsets_[vi]];
        for(std::size_t c = 0; c < 3; ++c) location.barycentric[c] = (input_faces_[location.face][c] == vi) ? 1. : 0.;
      }
      put(locations_, vv.second, location);
    }

    // Input boundaries alpha_j.
    input_topology_ = compute_mesh_topology(tm);
    std::size_t j = 0;
    for(halfedge_descriptor h : halfedges(tm))
    {
      if(!is_border(h, tm) || get(labels_, h).is_set()) continue;
      Boundary_label label;
      label.kind = Boundary_label::input_boundary;
      label.index = j++;
      for(halfedge_descriptor b : halfedges_around_face(h, tm)) put(labels_, b, label);
    }
  }

  // Re-expresses a location in input face `face`, when its support (the corners with a non-zero
  // coordinate) is made of corners of that face.
  bool express_in_face(const Input_location& location, std::size_t face, Input_location& result) const
  {
    result.face = face;
    result.barycentric = {{0., 0., 0.}};
    for(std::size_t c = 0; c < 3; ++c)
    {
      const double w = location.barycentric[c];
      if(w == 0.) continue;
      const std::size_t v = input_faces_[location.face][c];
      bool found = false;
      for(std::size_t d = 0; d < 3; ++d)
        if(input_faces_[face][d] == v) { result.barycentric[d] += w; found = true; }
      if(!found) return false;
    }
    return true;
  }

  Input_location interpolate(const Input_location& a, const Input_location& b, double t) const
  {
    // The two ends of a mesh edge lie on a common input face; look for it around their supports.
    std::vector<std::size_t> candidates = {a.face, b.face};
    for(std::size_t c = 0; c < 3; ++c)
      if(a.barycentric[c] != 0.)
      {
        const std::size_t v = input_faces_[a.face][c];
        for(std::size_t k = vertex_face_offsets_[v]; k < vertex_face_offsets_[v + 1]; ++k) candidates.push_back(vertex_faces_[k]);
      }
    for(std::size_t f : candidates)
    {
      Input_location ea, eb;
      if(express_in_face(a, f, ea) && express_in_face(b, f, eb))
      {
        Input_location result;
        result.face = f;
        for(std::size_t c = 0; c < 3; ++c) result.barycentric[c] = (1. - t) * ea.barycentric[c] + t * eb.barycentric[c];
        return result;
      }
    }
    // Not reached for edges of a refinement of the input; keep a's face as a fallback.
    return a;
  }

  // Boundary cycle index of every border halfedge of the working mesh.
  std::map<halfedge_descriptor, std::size_t> border_cycles() const
  {
    const TriangleMesh& tm = *work_;
    std::map<halfedge_descriptor, std::size_t> cycle;
    std::size_t k = 0;
    for(halfedge_descriptor h : halfedges(tm))
    {
      if(!is_border(h, tm) || cycle.count(h)) continue;
      for(halfedge_descriptor b : halfedges_around_face(h, tm)) cycle[b] = k;
      ++k;
    }
    return cycle;
  }

  // The boundary on which an end point of an open contour lies.
  std::size_t end_boundary(const Edge_point<TriangleMesh>& p, const std::map<halfedge_descriptor, std::size_t>& cycles) const
  {
    const TriangleMesh& tm = *work_;
    halfedge_descriptor h = p.halfedge;
    if(!is_border(h, tm)) h = opposite(h, tm);
    auto it = cycles.find(h);
    return it == cycles.end() ? std::size_t(-1) : it->second;
  }

  typedef internal::Meridian_level_search<TriangleMesh, Work_point_map> Level_search;

  // The rule and the position that pick the meridian of the k-th handle cut.
  Meridian_choice choice_for(std::size_t handle) const
  {
    return handle < options_.handle_meridians.size() &&
           options_.handle_meridians[handle] != Handle_cutter_options::rule_meridian
             ? Meridian_choice::index : options_.meridian;
  }
  std::size_t index_for(std::size_t handle) const
  {
    return choice_for(handle) == Meridian_choice::index && handle < options_.handle_meridians.size()
             ? options_.handle_meridians[handle] : options_.meridian_index;
  }

  // The choice of contour k of `path`. With `Meridian_choice::shortest`, the contour is the shortest
  // one isotopic to it between the levels of its neighbours on the path (`regular_range`), as long as
  // it is of the same kind: closed, or open between the same boundaries.
  Choice make_choice(const std::vector<Candidate_node>& nodes, const std::vector<std::size_t>& path, std::size_t k,
                     std::size_t handle, Handle_cut::Kind kind, std::unique_ptr<Level_search>& search,
                     const std::map<halfedge_descriptor, std::size_t>& cycles) const
  {
    const Candidate_node& node = nodes[path[k]];
    Choice choice{path[k], k, path.size(), kind, node.curve, node.level};
    if(choice_for(handle) != Meridian_choice::shortest || node.curve.points.empty())
      return choice;
    // Bounds: the neighbouring contours of the path, and the first critical or border vertex on
    // either side (beyond it the contour would change its topology).
    const double infinity = std::numeric_limits<double>::infinity();
    double lower = -infinity, upper = infinity;
    for(std::size_t neighbour : {k - 1, k + 1})
      if(neighbour < path.size())
        (nodes[path[neighbour]].level < node.level ? lower : upper) = nodes[path[neighbour]].level;
    if(!search) search.reset(new Level_search(*work_, values_, get(CGAL::vertex_point, *work_)));
    std::tie(lower, upper) = search->regular_range(node.curve, node.level, lower, upper);
    // Keep clear of the bounds: a contour next to a critical vertex passes closer to it than any
    // snapping tolerance, and on both sides of it near a saddle.
    const double margin = 0.1;
    lower = std::isfinite(lower) ? lower + margin * (node.level - lower) : node.level;
    upper = std::isfinite(upper) ? upper - margin * (upper - node.level) : node.level;
    if(!(lower < upper)) return choice;
    const std::pair<std::size_t, std::size_t> ends =
      node.is_closed ? std::make_pair(std::size_t(0), std::size_t(0))
                     : std::make_pair(end_boundary(node.curve.points.front(), cycles),
                                      end_boundary(node.curve.points.back(), cycles));
    auto accept = [&](const Surface_curve<TriangleMesh>& curve, bool is_closed) {
      if(is_closed != node.is_closed) return false;
      if(is_closed) return true;
      const std::size_t b1 = end_boundary(curve.points.front(), cycles), b2 = end_boundary(curve.points.back(), cycles);
      return (b1 == ends.first && b2 == ends.second) || (b1 == ends.second && b2 == ends.first);
    };
    const internal::Searched_contour<TriangleMesh> found =
      search->shortest(node.curve.points.front().halfedge, lower, upper, accept);
    if(found.found && found.length < node.length)
    {
      choice.curve = found.curve;
      choice.level = found.level;
    }
    return choice;
  }

  // The paths of contour nodes between strip nodes (each in series: cutting one contour of a path
  // decides for all of it), found by a walk from the branching nodes, then ordered by their shortest
  // contour, shortest first (ties: walk order). The order is that of the walk of section 2.1: the
  // first non-bridge path of a loop is cut, so taking the shortest first makes the choice of the
  // handle's arc a matter of geometry, not of the order of the mesh's vertices.
  std::vector<std::vector<std::size_t> > contour_paths(const std::vector<Candidate_node>& nodes, const Split_graph& graph) const
  {
    const std::vector<std::pair<std::size_t, std::size_t> >& arcs = graph.arcs;
    std::vector<std::vector<std::size_t> > paths;
    std::vector<bool> arc_seen(arcs.size(), false), node_seen(nodes.size(), false);
    std::vector<std::size_t> order;
    for(std::size_t i = 0; i < nodes.size(); ++i)
      if(!nodes[i].has_contour && graph.incident[i].size() >= 3) order.push_back(i);
    for(std::size_t i = 0; i < nodes.size(); ++i)
      if(!nodes[i].has_contour && graph.incident[i].size() < 3) order.push_back(i);
    for(std::size_t i = 0; i < nodes.size(); ++i)
      if(nodes[i].has_contour) order.push_back(i); // cycles without strip nodes (not expected)
    for(std::size_t root : order)
    {
      if(node_seen[root]) continue;
      std::vector<std::size_t> stack(1, root);
      node_seen[root] = true;
      while(!stack.empty())
      {
        const std::size_t s = stack.back();
        stack.pop_back();
        for(std::size_t a0 : graph.incident[s])
        {
          if(arc_seen[a0]) continue;
          std::vector<std::size_t> path;
          std::size_t a = a0, at = s;
          while(true)
          {
            arc_seen[a] = true;
            const std::size_t other = arcs[a].first == at ? arcs[a].second : arcs[a].first;
            if(!nodes[other].has_contour || graph.incident[other].size() != 2 || other == s)
            {
              if(!node_seen[other]) { node_seen[other] = true; stack.push_back(other); }
              break;
            }
            node_seen[other] = true;
            path.push_back(other);
            const std::size_t next_arc = graph.incident[other][0] == a ? graph.incident[other][1] : graph.incident[other][0];
            if(arc_seen[next_arc]) break;
            at = other;
            a = next_arc;
          }
          if(!path.empty()) paths.push_back(path);
        }
      }
    }
    auto shortest = [&](const std::vector<std::size_t>& path) {
      double l = std::numeric_limits<double>::infinity();
      for(std::size_t n : path) l = (std::min)(l, nodes[n].length);
      return l;
    };
    std::stable_sort(paths.begin(), paths.end(), [&](const std::vector<std::size_t>& x, const std::vector<std::size_t>& y) {
      return shortest(x) < shortest(y);
    });
    return paths;
  }

  // The walk of section 2.1 on one Reeb graph: returns the contours to cut in this round.
  std::vector<Choice> plan_round(const std::vector<Candidate_node>& nodes,
                                 const std::vector<std::pair<std::size_t, std::size_t> >& arcs, long genus) const
  {
    const std::map<halfedge_descriptor, std::size_t> cycles = border_cycles();
    Split_graph graph;
    graph.number_of_nodes = nodes.size();
    graph.arcs = arcs;
    graph.incident.assign(nodes.size(), std::vector<std::size_t>());
    for(std::size_t a = 0; a < arcs.size(); ++a)
    {
      graph.incident[arcs[a].first].push_back(a);
      graph.incident[arcs[a].second].push_back(a);
    }
    graph.compute_bridges();

    const std::vector<std::vector<std::size_t> > paths = contour_paths(nodes, graph);

    std::unique_ptr<Level_search> search; // built on the first use of this round
    std::vector<Choice> chosen;
    std::set<std::size_t> touched_boundaries; // boundaries changed by an open cut of this round
    std::vector<Choice> merging_candidates;
    long genus_left = genus;
    auto is_eligible_open = [&](std::size_t n, bool same) {
      const Candidate_node& node = nodes[n];
      if(node.is_closed || node.curve.points.empty()) return false;
      const std::size_t b1 = end_boundary(node.curve.points.front(), cycles);
      const std::size_t b2 = end_boundary(node.curve.points.back(), cycles);
      if(b1 == std::size_t(-1) || b2 == std::size_t(-1)) return false;
      if(touched_boundaries.count(b1) || touched_boundaries.count(b2)) return false;
      return same ? b1 == b2 : b1 != b2;
    };
    auto pick = [&](const std::vector<std::size_t>& path, const std::vector<bool>& eligible, std::size_t handle) {
      std::size_t best = std::size_t(-1);
      const Meridian_choice rule = choice_for(handle);
      if(rule == Meridian_choice::shortest || rule == Meridian_choice::sliced_shortest)
      {
        for(std::size_t k = 0; k < path.size(); ++k)
          if(eligible[k] && (best == std::size_t(-1) || nodes[path[k]].length < nodes[path[best]].length)) best = k;
        return best;
      }
      const std::size_t target = rule == Meridian_choice::middle
                                   ? path.size() / 2 : (std::min)(index_for(handle), path.size() - 1);
      for(std::size_t d = 0; d < path.size(); ++d)
      {
        if(target >= d && eligible[target - d]) return target - d;
        if(target + d < path.size() && eligible[target + d]) return target + d;
      }
      return best;
    };
    auto boundaries_of = [&](std::size_t n) {
      return std::make_pair(end_boundary(nodes[n].curve.points.front(), cycles),
                            end_boundary(nodes[n].curve.points.back(), cycles));
    };

    for(std::size_t p = 0; p < paths.size() && genus_left > 0; ++p)
    {
      const std::vector<std::size_t>& path = paths[p];
      // Every arc of a path is in series with the others: one bridge test decides for all.
      if(graph.bridge[graph.incident[path.front()][0]]) continue;
      std::vector<bool> lowering(path.size()), merging(path.size());
      bool any_lowering = false, any_merging = false;
      for(std::size_t k = 0; k < path.size(); ++k)
      {
        lowering[k] = nodes[path[k]].is_closed || is_eligible_open(path[k], true);
        merging[k] = is_eligible_open(path[k], false);
        any_lowering |= lowering[k];
        any_merging |= merging[k];
      }
      if(any_lowering)
      {
        const std::size_t handle = cuts_.size() + chosen.size();
        const std::size_t k = pick(path, lowering, handle);
        chosen.push_back(make_choice(nodes, path, k, handle, Handle_cut::genus_lowering, search, cycles));
        if(!nodes[path[k]].is_closed) touched_boundaries.insert(boundaries_of(path[k]).first);
        graph.split(path[k]);
        --genus_left;
      }
      else if(any_merging)
      {
        const std::size_t handle = cuts_.size() + chosen.size();
        const std::size_t k = pick(path, merging, handle);
        merging_candidates.push_back(make_choice(nodes, path, k, handle, Handle_cut::merging, search, cycles));
      }
    }
    // No genus-lowering contour left but genus left: one merging cut, then a rebuild.
    if(genus_left > 0)
      for(const Choice& c : merging_candidates)
      {
        if(graph.bridge[graph.incident[c.node][0]] || !is_eligible_open(c.node, false)) continue;
        chosen.push_back(c);
        break;
      }
    return chosen;
  }

  // Inserts and cuts the chosen contours, recording the cuts.
  void execute(const std::vector<Candidate_node>& nodes, const std::vector<Choice>& chosen, std::size_t round)
  {
    TriangleMesh& tm = *work_;
    Work_point_map vpm = get(CGAL::vertex_point, tm);
    std::vector<Surface_curve<TriangleMesh> > curves;
    for(const Choice& c : chosen) curves.push_back(c.curve);
    const std::vector<bool> along_edges =
      options_.along_edges ? replace_by_edge_walks(curves) : std::vector<bool>(curves.size(), false);
    Surgery_visitor visitor;
    visitor.self = this;
    internal::Surgery_options surgery_options;
    surgery_options.snap_tolerance = options_.snap_tolerance;
    surgery_options.move_tolerance = options_.along_edges ? 0. : options_.vertex_move_tolerance;
    surgery_options.move_deviation = options_.vertex_move_deviation;
    // Room for what the surgery adds per crossing (a vertex and an edge where an edge is split, an
    // edge and a face per split face, a vertex and an edge for the cut's second side), so that the
    // mesh's arrays grow once to that size instead of doubling (Surface_mesh keeps the capacity).
    std::size_t crossings = 0;
    for(const auto& curve : curves) crossings += curve.points.size() + 1;
    typedef boost::graph_traits<TriangleMesh> Traits;
    reserve(tm, static_cast<typename Traits::vertices_size_type>(num_vertices(tm) + 2 * crossings),
            static_cast<typename Traits::edges_size_type>(num_edges(tm) + 4 * crossings),
            static_cast<typename Traits::faces_size_type>(num_faces(tm) + 2 * crossings));
    const std::vector<std::vector<halfedge_descriptor> > chains =
      internal::insert_curves(tm, curves, vpm, surgery_options, visitor);
    std::vector<edge_descriptor> edges_to_cut;
    for(std::size_t c = 0; c < chosen.size(); ++c)
    {
      Handle_cut cut;
      cut.kind = chosen[c].kind;
      cut.meridian = cuts_.size();
      cut.is_closed = nodes[chosen[c].node].is_closed;
      cut.level = chosen[c].level;
      cut.round = round;
      cut.reeb_node = chosen[c].node;
      cut.path_position = chosen[c].position;
      cut.path_size = chosen[c].path_size;
      cut.choice = choice_for(cut.meridian);
      cut.number_of_edges = chains[c].size();
      cut.along_edges = along_edges[c];
      for(halfedge_descriptor h : chains[c])
      {
        cut.length += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(h, tm)), get(vpm, target(h, tm)))));
        visitor.cut_edges[(std::min)(h, opposite(h, tm))] = std::make_pair(cut.meridian, h);
        edges_to_cut.push_back(edge(h, tm));
      }
      cuts_.push_back(cut);
    }
    internal::cut_along_edges(tm, edges_to_cut, vpm, visitor);
  }

  // Replaces each curve by the walk along the edges beside it, below its level or else above it
  // (internal::edge_walk_beside), where that walk shares no vertex with the walks taken before it
  // and no curve left as it is crosses one of its edges or passes through one of its vertices.
  // Returns which curves were replaced. Cost: O(m log m) per pass for m curve points; a pass per
  // walk given back (rare).
  std::vector<bool> replace_by_edge_walks(std::vector<Surface_curve<TriangleMesh> >& curves) const
  {
    const TriangleMesh& tm = *work_;
    const std::size_t n = curves.size();
    std::vector<std::vector<vertex_descriptor> > walks(n);
    std::vector<bool> replaced(n, false);
    std::set<vertex_descriptor> used;
    for(std::size_t c = 0; c < n; ++c)
      for(bool below : {true, false})
      {
        std::vector<vertex_descriptor>& walk = walks[c];
        if(!internal::edge_walk_beside(curves[c], values_, below, tm, walk)) continue;
        if(std::any_of(walk.begin(), walk.end(), [&](vertex_descriptor v) { return used.count(v) != 0; })) continue;
        used.insert(walk.begin(), walk.end());
        replaced[c] = true;
        break;
      }
    // A curve left as it is must not cross a walk: give back the walks it meets, until none is met.
    for(bool changed = true; changed;)
    {
      changed = false;
      std::set<vertex_descriptor> walk_vertices;
      std::set<std::pair<vertex_descriptor, vertex_descriptor> > walk_edges;
      for(std::size_t c = 0; c < n; ++c)
        if(replaced[c])
          for(std::size_t i = 0; i < walks[c].size(); ++i)
          {
            const vertex_descriptor a = walks[c][i], b = walks[c][(i + 1) % walks[c].size()];
            walk_vertices.insert(a);
            walk_edges.insert(std::make_pair((std::min)(a, b), (std::max)(a, b)));
          }
      std::set<vertex_descriptor> met;
      for(std::size_t c = 0; c < n; ++c)
        if(!replaced[c])
          for(const Edge_point<TriangleMesh>& p : curves[c].points)
          {
            const vertex_descriptor a = source(p.halfedge, tm), b = target(p.halfedge, tm);
            if(p.t <= 0. || p.t >= 1.) { if(walk_vertices.count(p.t <= 0. ? a : b)) met.insert(p.t <= 0. ? a : b); }
            else if(walk_edges.count(std::make_pair((std::min)(a, b), (std::max)(a, b)))) met.insert(a);
          }
      for(std::size_t c = 0; c < n && !met.empty(); ++c)
        if(replaced[c] && std::any_of(walks[c].begin(), walks[c].end(), [&](vertex_descriptor v) { return met.count(v) != 0; }))
        {
          replaced[c] = false;
          changed = true;
        }
    }
    for(std::size_t c = 0; c < n; ++c)
      if(replaced[c]) curves[c] = internal::curve_of_edge_walk(walks[c], curves[c].is_closed, tm);
    return replaced;
  }

  template <class ReebGraph>
  static std::vector<std::pair<std::size_t, std::size_t> > arcs_of(const ReebGraph& reeb_graph)
  {
    std::vector<std::pair<std::size_t, std::size_t> > arcs;
    for(const auto& arc : reeb_graph.arcs()) arcs.emplace_back(arc.source, arc.target);
    return arcs;
  }

  template <class ReebGraph, class TranslateHalfedge>
  static std::vector<Candidate_node> nodes_of(const ReebGraph& reeb_graph, const TranslateHalfedge& translate)
  {
    std::vector<Candidate_node> nodes(reeb_graph.number_of_nodes());
    for(std::size_t i = 0; i < nodes.size(); ++i)
    {
      const auto& node = reeb_graph.node(i);
      nodes[i].has_contour = node.has_contour;
      nodes[i].level = node.level;
      nodes[i].length = node.length;
      nodes[i].is_closed = node.is_closed;
      if(node.has_contour)
      {
        nodes[i].curve.is_closed = node.contour.is_closed;
        for(const auto& p : node.contour.points)
          nodes[i].curve.points.push_back(Edge_point<TriangleMesh>{translate(p.halfedge), p.t});
      }
    }
    return nodes;
  }

  template <class TranslateHalfedge>
  void run(const Input_reeb_graph& input_reeb_graph, const TranslateHalfedge& translate)
  {
    long genus = input_topology_.genus;
    std::size_t round = 0;
    std::vector<Candidate_node> nodes = nodes_of(input_reeb_graph, translate);
    std::vector<std::pair<std::size_t, std::size_t> > arcs = arcs_of(input_reeb_graph);
    std::size_t loops = input_reeb_graph.number_of_loops();
    while(genus > 0)
    {
      if(round >= options_.maximum_rounds)
        throw No_handle_cut_error("Handle_cutter: no progress after " + std::to_string(round) +
                                  " rounds; genus " + std::to_string(genus) + " left");
      const std::vector<Choice> chosen = plan_round(nodes, arcs, genus);
      if(chosen.empty())
        throw No_handle_cut_error(
          "Handle_cutter: no iso-contour of f can lower the genus or merge two boundaries (genus " +
          std::to_string(genus) + " left, the Reeb graph has " + std::to_string(loops) +
          " loops); try another function (a geodesic, harmonic or Laplacian-eigenfunction field) or more levels");
      long lowering = 0;
      for(const Choice& c : chosen) lowering += c.kind == Handle_cut::genus_lowering ? 1 : 0;
      execute(nodes, chosen, round);
      const Mesh_topology topology = compute_mesh_topology(*work_);
      if(topology.components != input_topology_.components || topology.genus != genus - lowering)
        throw std::runtime_error("Handle_cutter: the cuts of round " + std::to_string(round) + " gave " +
                                 std::to_string(topology.components) + " components and genus " +
                                 std::to_string(topology.genus) + " instead of " +
                                 std::to_string(input_topology_.components) + " and " +
                                 std::to_string(genus - lowering) +
                                 " (the Reeb graph does not match the mesh topology)");
      genus = topology.genus;
      result_topology_ = topology;
      ++round;
      if(genus > 0)
      {
        // Rebuild R_G of f on the cut surface (f interpolated on the new vertices).
        TriangleMesh& tm = *work_;
        Work_reeb_graph rebuilt(tm, values_, options_.reeb_graph_options,
                                parameters::vertex_point_map(get(CGAL::vertex_point, tm)));
        ++rebuilds_;
        nodes = nodes_of(rebuilt, [](halfedge_descriptor h) { return h; });
        arcs = arcs_of(rebuilt);
        loops = rebuilt.number_of_loops();
      }
    }
    if(cuts_.empty()) result_topology_ = input_topology_;
    // The faces around the input vertices served the surgery's new vertices only.
    std::vector<std::size_t>().swap(vertex_faces_);
    std::vector<std::size_t>().swap(vertex_face_offsets_);
  }

  Handle_cutter_options options_;
  TriangleMesh own_;
  TriangleMesh* work_;
  Value_map values_;
  Location_map locations_;
  Label_map labels_;
  Partner_map partners_;
  std::vector<std::array<std::size_t, 3> > input_faces_;
  std::vector<std::size_t> vertex_face_offsets_, vertex_faces_; // input faces around each input vertex (surgery)
  std::vector<Handle_cut> cuts_;
  std::size_t rebuilds_ = 0;
  Mesh_topology input_topology_, result_topology_;
};

/// @}

// Class template argument deduction from the Reeb graph.
template <class TriangleMesh, class VertexScalarMap, class VertexPointMap>
Handle_cutter(const Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap, VertexPointMap>&)
  -> Handle_cutter<TriangleMesh, VertexScalarMap, VertexPointMap>;
template <class TriangleMesh, class VertexScalarMap, class VertexPointMap>
Handle_cutter(const Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap, VertexPointMap>&, const Handle_cutter_options&)
  -> Handle_cutter<TriangleMesh, VertexScalarMap, VertexPointMap>;
template <class TriangleMesh, class VertexScalarMap, class VertexPointMap>
Handle_cutter(TriangleMesh&, const Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap, VertexPointMap>&)
  -> Handle_cutter<TriangleMesh, VertexScalarMap, VertexPointMap>;
template <class TriangleMesh, class VertexScalarMap, class VertexPointMap>
Handle_cutter(TriangleMesh&, const Reeb_graph_2_manifold<TriangleMesh, VertexScalarMap, VertexPointMap>&,
              const Handle_cutter_options&)
  -> Handle_cutter<TriangleMesh, VertexScalarMap, VertexPointMap>;

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_HANDLE_CUTTER_H
