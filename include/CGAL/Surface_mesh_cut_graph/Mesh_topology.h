// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_MESH_TOPOLOGY_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_MESH_TOPOLOGY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphTopology
/// @{

/// The combinatorial topology of a surface mesh: counts, Euler characteristic, boundaries,
/// connected components and genus. For a connected orientable surface,
/// `genus = (2 - euler_characteristic - boundaries) / 2`; for several components the formula is
/// applied per component and `genus` is the sum.
struct Mesh_topology
{
  /// Number of vertices.
  std::size_t vertices = 0;
  /// Number of edges.
  std::size_t edges = 0;
  /// Number of faces.
  std::size_t faces = 0;
  /// V - E + F.
  long euler_characteristic = 0;
  /// Number of boundary cycles.
  std::size_t boundaries = 0;
  /// Number of connected components (by edges; isolated vertices count as components).
  std::size_t components = 0;
  /// Sum of the genus of the components.
  long genus = 0;
  /// Genus of each component, components numbered in the order of their first vertex in `vertices(graph)`.
  std::vector<long> genus_per_component;
  /// Boundary cycles of each component, in the same order.
  std::vector<std::size_t> boundaries_per_component;
  /// Euler characteristic of each component, in the same order.
  std::vector<long> euler_characteristic_per_component;

  /// No boundary.
  bool is_closed() const { return boundaries == 0; }
  /// A single topological disk: connected, one boundary, Euler characteristic 1.
  bool is_disk() const { return components == 1 && boundaries == 1 && euler_characteristic == 1; }
};

namespace internal {

// Union-find over indices, used for the components of vertices.
class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t i)
  {
    while(parent_[i] != i) { parent_[i] = parent_[parent_[i]]; i = parent_[i]; }
    return i;
  }
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a == b) return false;
    parent_[b] = a;
    return true;
  }
private:
  std::vector<std::size_t> parent_;
};

} // namespace internal

/// Computes the topology of `graph`. Isolated vertices count as components of their own.
/// Cost: O(V + E + F).
/// \tparam FaceGraph a model of `FaceGraph` (e.g. `CGAL::Surface_mesh`, `CGAL::Polyhedron_3`).
template <class FaceGraph>
Mesh_topology compute_mesh_topology(const FaceGraph& graph)
{
  typedef boost::graph_traits<FaceGraph> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  Mesh_topology result;
  result.vertices = static_cast<std::size_t>(num_vertices(graph));
  result.edges = static_cast<std::size_t>(num_edges(graph));
  result.faces = static_cast<std::size_t>(num_faces(graph));

  auto vertex_index = CGAL::get_initialized_vertex_index_map(graph);
  internal::Disjoint_sets sets(result.vertices);
  for(auto e : edges(graph))
    sets.unite(get(vertex_index, source(e, graph)), get(vertex_index, target(e, graph)));

  std::vector<std::size_t> component_of_root(result.vertices, std::size_t(-1));
  auto component_of = [&](vertex_descriptor v) {
    std::size_t root = sets.find(get(vertex_index, v));
    if(component_of_root[root] == std::size_t(-1))
      component_of_root[root] = result.components++;
    return component_of_root[root];
  };
  std::vector<std::size_t> component_of_vertex(result.vertices);
  for(vertex_descriptor v : vertices(graph))
    component_of_vertex[get(vertex_index, v)] = component_of(v);

  std::vector<long> chi(result.components, 0);
  std::vector<std::size_t> boundaries(result.components, 0);
  for(vertex_descriptor v : vertices(graph))
    ++chi[component_of_vertex[get(vertex_index, v)]];
  for(auto e : edges(graph))
    --chi[component_of_vertex[get(vertex_index, source(e, graph))]];
  for(auto f : faces(graph))
    ++chi[component_of_vertex[get(vertex_index, target(halfedge(f, graph), graph))]];

  // Boundary cycles: follow next() along border halfedges, marking each once.
  auto visited = get(CGAL::dynamic_halfedge_property_t<bool>(), graph);
  for(halfedge_descriptor h : halfedges(graph))
    put(visited, h, false);
  for(halfedge_descriptor h : halfedges(graph))
  {
    if(!is_border(h, graph) || get(visited, h))
      continue;
    ++boundaries[component_of_vertex[get(vertex_index, target(h, graph))]];
    halfedge_descriptor current = h;
    do
    {
      put(visited, current, true);
      current = next(current, graph);
    } while(current != h);
  }

  for(std::size_t c = 0; c < result.components; ++c)
  {
    const long g = (2 - chi[c] - static_cast<long>(boundaries[c])) / 2;
    result.euler_characteristic += chi[c];
    result.boundaries += boundaries[c];
    result.genus += g;
    result.genus_per_component.push_back(g);
    result.boundaries_per_component.push_back(boundaries[c]);
    result.euler_characteristic_per_component.push_back(chi[c]);
  }
  return result;
}

namespace internal {

// The indices of two vertices joined by more than one edge, the first such pair found; (0, 0) when
// there is none. Cost: O(V + E) plus a sort of each vertex's neighbours.
template <class FaceGraph>
std::pair<std::size_t, std::size_t> vertices_joined_twice(const FaceGraph& graph)
{
  auto vertex_index = CGAL::get_initialized_vertex_index_map(graph);
  std::vector<std::size_t> neighbours;
  for(auto v : vertices(graph))
  {
    if(halfedge(v, graph) == boost::graph_traits<FaceGraph>::null_halfedge()) continue;
    neighbours.clear();
    for(auto h : CGAL::halfedges_around_target(v, graph))
      neighbours.push_back(get(vertex_index, source(h, graph)));
    std::sort(neighbours.begin(), neighbours.end());
    const auto twice = std::adjacent_find(neighbours.begin(), neighbours.end());
    if(twice != neighbours.end())
      return std::make_pair(std::size_t(get(vertex_index, v)), *twice);
  }
  return std::make_pair(std::size_t(0), std::size_t(0));
}

} // namespace internal

/// What the pipeline cannot take, with the index of the element concerned.
struct Mesh_problem
{
  /// What is wrong (one value per check of `check_mesh()`).
  enum Kind { empty_mesh, non_triangle_face, non_manifold_vertex, degenerate_face,
              non_finite_coordinate, several_components, invalid_connectivity, multiple_edge };
  /// What is wrong.
  Kind kind;
  /// The index of the vertex or face concerned (as `CGAL::get_initialized_vertex_index_map()` /
  /// `get_initialized_face_index_map()` give it); 0 when not applicable.
  std::size_t index = 0; // vertex or face index; 0 when not applicable
  /// A sentence that names the problem and the element, for the user.
  std::string message;
};

/// Lists what makes `graph` unsuitable for the cut-graph pipeline: an empty mesh, invalid
/// connectivity, non-triangle faces, non-manifold (pinched) vertices, two edges between the same two
/// vertices (`multiple_edge`, indexed by the first vertex), degenerate faces (zero area),
/// non-finite coordinates, and (if `require_connected`) several connected components.
/// Non-manifold edges cannot be represented by a halfedge data structure: they are reported by the
/// file reader (`cut_graph` reads a polygon soup first). At most `maximum_problems` are listed.
/// Cost: O(V + E + F), plus a sort of each vertex's neighbours.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
std::vector<Mesh_problem> check_mesh(const FaceGraph& graph,
                                     bool require_connected = true,
                                     std::size_t maximum_problems = 10,
                                     const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<FaceGraph, NamedParameters>::const_type Vpm;
  Vpm vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                             get_const_property_map(vertex_point, graph));

  std::vector<Mesh_problem> problems;
  auto add = [&](Mesh_problem::Kind kind, std::size_t index, const std::string& message) {
    if(problems.size() < maximum_problems)
      problems.push_back(Mesh_problem{kind, index, message});
  };

  if(faces(graph).empty())
  {
    add(Mesh_problem::empty_mesh, 0, "the mesh has no faces");
    return problems;
  }
  if(!CGAL::is_valid_polygon_mesh(graph))
  {
    add(Mesh_problem::invalid_connectivity, 0, "the halfedge connectivity is not valid");
    return problems;
  }

  auto vertex_index = CGAL::get_initialized_vertex_index_map(graph);
  auto face_index = CGAL::get_initialized_face_index_map(graph);
  bool has_non_finite_coordinates = false;
  // A vertex is pinched when the halfedges around it (one umbrella, from halfedge(v)) are fewer than
  // the halfedges that point to it, or when two border halfedges point to it (a bow tie, whose
  // umbrellas are linked through the border). PMP::is_non_manifold_vertex costs O(V) per call in 5.5.
  std::vector<std::size_t> incoming(num_vertices(graph), 0), incoming_border(num_vertices(graph), 0);
  for(auto h : halfedges(graph))
  {
    ++incoming[get(vertex_index, target(h, graph))];
    if(is_border(h, graph))
      ++incoming_border[get(vertex_index, target(h, graph))];
  }
  for(auto v : vertices(graph))
  {
    const auto& p = get(vpm, v);
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
    {
      has_non_finite_coordinates = true;
      add(Mesh_problem::non_finite_coordinate, get(vertex_index, v),
          "vertex " + std::to_string(get(vertex_index, v)) + " has a non-finite coordinate");
    }
    if(halfedge(v, graph) == boost::graph_traits<FaceGraph>::null_halfedge())
      continue;
    if(CGAL::halfedges_around_target(v, graph).size() != incoming[get(vertex_index, v)] ||
       incoming_border[get(vertex_index, v)] > 1)
      add(Mesh_problem::non_manifold_vertex, get(vertex_index, v),
          "vertex " + std::to_string(get(vertex_index, v)) + " is non-manifold (pinched)");
  }
  const auto twice = internal::vertices_joined_twice(graph);
  if(twice.first != twice.second)
    add(Mesh_problem::multiple_edge, twice.first, "vertices " + std::to_string(twice.first) + " and " +
        std::to_string(twice.second) + " are joined by two edges");
  for(auto f : faces(graph))
  {
    const std::size_t fi = get(face_index, f);
    if(!CGAL::is_triangle(halfedge(f, graph), graph))
    {
      add(Mesh_problem::non_triangle_face, fi, "face " + std::to_string(fi) + " is not a triangle (" +
          std::to_string(CGAL::halfedges_around_face(halfedge(f, graph), graph).size()) + " sides)");
      continue;
    }
    // Geometric predicates cannot take non-finite coordinates.
    if(!has_non_finite_coordinates &&
       CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, graph,
         parameters::vertex_point_map(vpm)))
      add(Mesh_problem::degenerate_face, fi, "face " + std::to_string(fi) + " is degenerate (zero area)");
  }
  if(require_connected)
  {
    const Mesh_topology topology = compute_mesh_topology(graph);
    if(topology.components > 1)
      add(Mesh_problem::several_components, 0, "the mesh has " + std::to_string(topology.components) +
          " connected components; the cut-graph needs a connected surface");
  }
  return problems;
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_MESH_TOPOLOGY_H
