// Invariants of a cut-graph builder output, shared by the tests of every linker: the disk, the
// refined surface, the labels, the polygonal schema and its gluing.

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_CUT_GRAPH_CHECKS_H
#define SURFACE_MESH_CUT_GRAPH_TEST_CUT_GRAPH_CHECKS_H

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Cut_graph_builder.h>
#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Polygonal_schema.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Surface_mesh_cut_graph_test {

namespace SMCG = CGAL::Surface_mesh_cut_graph;

enum class Source_kind { none, on_boundary, interior };

struct Case
{
  SMCG::Link_variant variant;
  SMCG::Embedding_schedule schedule;
  Source_kind source;
  SMCG::Linker linker = SMCG::Linker::planar;
};

inline std::string case_name(const Case& c)
{
  std::string name = std::string(SMCG::linker_name(c.linker)) + "/" + SMCG::link_variant_name(c.variant) + "/" + SMCG::embedding_schedule_name(c.schedule);
  if(c.source == Source_kind::on_boundary) name += "/s-on-boundary";
  if(c.source == Source_kind::interior) name += "/s-interior";
  return name;
}

// Every variant and schedule of one linker (the schedule does not matter to the Dijkstra linkers).
inline std::vector<Case> all_cases(SMCG::Linker linker = SMCG::Linker::planar)
{
  std::vector<Case> cases;
  for(SMCG::Embedding_schedule schedule : {SMCG::Embedding_schedule::paper, SMCG::Embedding_schedule::single})
  {
    cases.push_back(Case{SMCG::Link_variant::bifurcations, schedule, Source_kind::none});
    cases.push_back(Case{SMCG::Link_variant::no_bifurcations, schedule, Source_kind::none});
    cases.push_back(Case{SMCG::Link_variant::source_point, schedule, Source_kind::on_boundary});
    cases.push_back(Case{SMCG::Link_variant::source_point, schedule, Source_kind::interior});
    if(linker != SMCG::Linker::planar) break;
  }
  for(Case& c : cases) c.linker = linker;
  return cases;
}

template <class TM>
double area(const TM& tm)
{
  return CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm));
}

// A source vertex of the requested kind: on a boundary, or interior and far from the boundary
// (the interior vertex farthest, in edge hops, from every border vertex).
template <class TM>
typename boost::graph_traits<TM>::vertex_descriptor pick_source(const TM& tm, Source_kind kind)
{
  typedef typename boost::graph_traits<TM>::vertex_descriptor vertex_descriptor;
  if(kind == Source_kind::none) return boost::graph_traits<TM>::null_vertex();
  std::vector<vertex_descriptor> all(vertices(tm).begin(), vertices(tm).end());
  if(kind == Source_kind::on_boundary)
  {
    for(vertex_descriptor v : all)
      if(is_border(v, tm)) return v;
    return all.front(); // closed mesh: any vertex
  }
  for(std::size_t k = all.size() / 2; k < all.size(); ++k)
    if(!is_border(all[k], tm)) return all[k];
  for(vertex_descriptor v : all)
    if(!is_border(v, tm)) return v;
  return all.front();
}

template <class TM>
std::size_t expected_link_paths(std::size_t boundaries, const Case& c)
{
  if(boundaries == 0) return 1;
  if(c.variant == SMCG::Link_variant::source_point && c.source == Source_kind::interior) return boundaries;
  return boundaries - 1;
}

// Every invariant of a builder output that can fail.
template <class TM, class Point>
void check_cut_graph(const TM& m_star, const SMCG::Cut_graph<TM, Point>& out, const Case& c, const std::string& what)
{
  SCOPED_TRACE(what + " " + case_name(c));
  const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(m_star);
  const SMCG::Mesh_topology disk = SMCG::compute_mesh_topology(out.disk);
  EXPECT_EQ(disk.components, 1u);
  EXPECT_EQ(disk.boundaries, 1u);
  EXPECT_EQ(disk.euler_characteristic, 1);
  EXPECT_TRUE(disk.is_disk());
  const double a = area(m_star);
  EXPECT_NEAR(area(out.disk), a, 1e-9 * a);

  // The refined mesh is M* again (no meridian gluing given): same topology and area.
  const SMCG::Mesh_topology refined = SMCG::compute_mesh_topology(out.refined_mesh);
  EXPECT_EQ(refined.components, 1u);
  EXPECT_EQ(refined.genus, 0);
  EXPECT_EQ(refined.boundaries, input.boundaries);
  EXPECT_EQ(refined.euler_characteristic, input.euler_characteristic);
  EXPECT_NEAR(area(out.refined_mesh), a, 1e-9 * a);
  EXPECT_EQ(num_faces(out.refined_mesh), num_faces(out.disk));

  const SMCG::Cut_graph_statistics& s = out.statistics;
  EXPECT_EQ(s.input_boundaries, input.boundaries);
  EXPECT_EQ(s.link_paths, expected_link_paths<TM>(input.boundaries, c));
  if(c.variant != SMCG::Link_variant::bifurcations) { EXPECT_EQ(s.bifurcations, 0u); }
  EXPECT_EQ(s.flipped_triangles, 0u);
  EXPECT_EQ(s.flipped_fan_triangles, 0u);
  if(s.link_paths > 0) { EXPECT_GT(s.link_path_length, 0.); }
  // Without meridian gluing, γ is exactly the link paths.
  EXPECT_NEAR(s.cut_length, s.link_path_length, 1e-9 * (1. + s.link_path_length));
  // (Through a source point the link paths are a tree of the dual graph, all inserted at once: no solve.)
  if(c.linker == SMCG::Linker::planar && c.schedule == SMCG::Embedding_schedule::paper && input.boundaries > 0 &&
     c.variant != SMCG::Link_variant::source_point)
  {
    EXPECT_GE(s.number_of_embeddings + 1, s.link_paths); // one solve per link (the first may be cached)
  }

  // Labels: every border halfedge is on the disk boundary; the link path sides pair up.
  EXPECT_EQ(out.disk_boundary.size(), std::size_t(std::count_if(halfedges(out.disk).begin(), halfedges(out.disk).end(),
                                                                 [&](auto h) { return is_border(h, out.disk); })));
  std::map<std::pair<std::size_t, bool>, std::size_t> link_sides;
  std::set<std::size_t> input_indices;
  std::size_t link_halfedges = 0;
  for(auto h : out.disk_boundary)
  {
    const SMCG::Boundary_label label = get(out.labels, h);
    if(label.kind == SMCG::Boundary_label::link_path)
    {
      ++link_sides[std::make_pair(label.index, label.is_reversed)];
      ++link_halfedges;
    }
    else
      input_indices.insert(label.index);
  }
  for(std::size_t k = 0; k < s.link_paths; ++k)
  {
    EXPECT_GT(link_sides[std::make_pair(k, false)], 0u) << "link path " << k;
    EXPECT_EQ(link_sides[std::make_pair(k, false)], link_sides[std::make_pair(k, true)]) << "link path " << k;
  }
  EXPECT_EQ(link_sides.size(), 2 * s.link_paths);
  EXPECT_EQ(input_indices.size(), input.boundaries);
  EXPECT_EQ(out.seam_edges.size() * 2, link_halfedges);
  EXPECT_EQ(out.polylines.empty(), s.link_paths == 0);

  // The polygonal schema read on the disk (section 2.2): its side count, and its gluing gives back
  // a genus-0 surface with the input boundaries.
  const SMCG::Polygonal_schema schema = SMCG::compute_polygonal_schema(out.disk, out.labels);
  const std::size_t b = input.boundaries;
  if(b == 0)
  {
    EXPECT_EQ(schema.number_of_sides(), 2u) << schema.to_string(); // γ₁γ₁⁻¹
  }
  else if(c.variant == SMCG::Link_variant::source_point && c.source == Source_kind::interior)
  {
    EXPECT_EQ(schema.number_of_sides(), 3 * b) << schema.to_string();
  }
  else if(b == 1)
  {
    EXPECT_EQ(schema.number_of_sides(), 1u) << schema.to_string();
  }
  else if(c.variant == SMCG::Link_variant::source_point)
  {
    EXPECT_EQ(schema.number_of_sides(), 3 * b - 2) << schema.to_string();
  }
  else if(c.variant == SMCG::Link_variant::no_bifurcations)
  {
    EXPECT_EQ(schema.number_of_sides(), 4 * b - 4) << schema.to_string();
  }
  const SMCG::Glued_surface glued = schema.glue();
  EXPECT_TRUE(glued.is_manifold) << schema.to_string();
  EXPECT_TRUE(glued.is_orientable) << schema.to_string();
  EXPECT_EQ(glued.genus, 0) << schema.to_string();
  EXPECT_EQ(glued.boundaries, b) << schema.to_string();

  // The seam map marks exactly the seam edges.
  auto seam = get(CGAL::dynamic_edge_property_t<bool>(), out.refined_mesh);
  out.mark_seam_edges(seam);
  std::size_t marked = 0;
  for(auto e : edges(out.refined_mesh))
    if(get(seam, e)) ++marked;
  EXPECT_EQ(marked, out.seam_edges.size());
}

template <class TM>
void run_all_cases(const TM& m_star, const std::string& what, SMCG::Linker linker = SMCG::Linker::planar)
{
  SMCG::Cut_graph_builder<TM> builder(m_star);
  for(const Case& c : all_cases(linker))
  {
    SMCG::Cut_graph_builder_options<TM> options;
    options.linker = c.linker;
    options.variant = c.variant;
    options.schedule = c.schedule;
    options.source_point = pick_source(m_star, c.source);
    SMCG::Cut_graph<TM> out;
    ASSERT_NO_THROW(builder.build(options, out)) << what << " " << case_name(c);
    check_cut_graph(m_star, out, c, what);
  }
}

// The labels of M*'s border halfedges and the gluing of its vertices: the two copies of a meridian
// vertex are one point of the input, glued through the cutter's partner halfedges (union-find).
template <class Cutter>
auto labels_and_gluing(const Cutter& cutter)
{
  typedef typename std::decay<decltype(cutter.mesh())>::type TM;
  typedef boost::graph_traits<TM> GT;
  const TM& m_star = cutter.mesh();
  auto labels = get(CGAL::dynamic_halfedge_property_t<SMCG::Boundary_label>(), m_star);
  for(auto h : halfedges(m_star))
    put(labels, h, is_border(h, m_star) ? cutter.label(h) : SMCG::Boundary_label());
  auto vim = CGAL::get_initialized_vertex_index_map(m_star);
  std::vector<std::size_t> parent(num_vertices(m_star));
  for(std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::size_t i) { while(parent[i] != i) i = parent[i] = parent[parent[i]]; return i; };
  for(auto h : halfedges(m_star))
  {
    if(!is_border(h, m_star)) continue;
    const auto p = cutter.partner(h);
    if(p == GT::null_halfedge()) continue;
    parent[find(get(vim, target(h, m_star)))] = find(get(vim, source(p, m_star)));
    parent[find(get(vim, source(h, m_star)))] = find(get(vim, target(p, m_star)));
  }
  auto gluing = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m_star);
  for(auto v : vertices(m_star)) put(gluing, v, find(get(vim, v)));
  return std::make_pair(labels, gluing);
}

// The input cut open along its meridians (height field, Reeb graph, handle cuts): M*, which the
// builder's tests link. The members are built in order and refer to each other.
template <class TM>
struct Genus_zero_stage
{
  typedef typename boost::property_map<TM, CGAL::dynamic_vertex_property_t<double> >::const_type Field;
  Field f;
  SMCG::Reeb_graph_2_manifold<TM, Field> reeb_graph;
  SMCG::Handle_cutter<TM, Field> cutter;

  const TM& m_star;
  SMCG::Mesh_topology star;
  typedef decltype(labels_and_gluing(std::declval<const SMCG::Handle_cutter<TM, Field>&>())) Labelled;
  Labelled labelled; // M*'s border labels and the gluing of its vertices

  explicit Genus_zero_stage(const TM& input)
    : f(height_field(input)), reeb_graph(input, f), cutter(reeb_graph), m_star(cutter.mesh()),
      star(SMCG::compute_mesh_topology(m_star)), labelled(labels_and_gluing(cutter))
  {}

  static Field height_field(const TM& input)
  {
    Field f = get(CGAL::dynamic_vertex_property_t<double>(), input);
    SMCG::height_function(input, f);
    return f;
  }
};

template <class TM>
void check_chain(const TM& input, int genus, int boundaries, const std::string& what,
                 SMCG::Linker linker = SMCG::Linker::planar)
{
  typedef boost::graph_traits<TM> GT;
  const Genus_zero_stage<TM> stage(input);
  const auto& cutter = stage.cutter;
  const TM& m_star = stage.m_star;
  const SMCG::Mesh_topology& star = stage.star;
  ASSERT_EQ(star.genus, 0) << what;
  ASSERT_EQ(star.boundaries, cutter.expected_number_of_boundaries()) << what;
  const auto labels = stage.labelled.first;
  const auto gluing = stage.labelled.second;

  SMCG::Cut_graph_builder<TM> builder(m_star, labels);
  builder.set_vertex_gluing(gluing);
  for(const Case& c : all_cases(linker))
  {
    SCOPED_TRACE(what + " " + case_name(c));
    SMCG::Cut_graph_builder_options<TM> options;
    options.linker = c.linker;
    options.variant = c.variant;
    options.schedule = c.schedule;
    options.source_point = pick_source(m_star, c.source);
    SMCG::Cut_graph<TM> out;
    ASSERT_NO_THROW(builder.build(options, out));
    EXPECT_TRUE(SMCG::compute_mesh_topology(out.disk).is_disk());
    EXPECT_EQ(out.statistics.link_paths, expected_link_paths<TM>(star.boundaries, c));
    if(c.variant != SMCG::Link_variant::bifurcations) { EXPECT_EQ(out.statistics.bifurcations, 0u); }
    EXPECT_EQ(out.statistics.flipped_triangles, 0u);
    // The refined mesh is the input surface: same genus, boundaries and area; γ includes the meridians.
    const SMCG::Mesh_topology refined = SMCG::compute_mesh_topology(out.refined_mesh);
    EXPECT_EQ(refined.components, 1u);
    EXPECT_EQ(refined.genus, genus);
    EXPECT_EQ(refined.boundaries, std::size_t(boundaries));
    const double a = area(input);
    EXPECT_NEAR(area(out.refined_mesh), a, 1e-9 * a);
    EXPECT_NEAR(area(out.disk), a, 1e-9 * a);
    EXPECT_GT(out.statistics.cut_length, out.statistics.link_path_length);
    const SMCG::Polygonal_schema schema = SMCG::compute_polygonal_schema(out.disk, out.labels);
    const SMCG::Glued_surface glued = schema.glue();
    EXPECT_TRUE(glued.is_manifold) << schema.to_string();
    EXPECT_EQ(glued.genus, genus) << schema.to_string();
    EXPECT_EQ(glued.boundaries, std::size_t(boundaries)) << schema.to_string();
    if(c.variant == SMCG::Link_variant::no_bifurcations && star.boundaries >= 2 &&
       std::size_t(2 * genus + boundaries) == star.boundaries) // every meridian closed: one side per boundary of M*
      EXPECT_EQ(schema.number_of_sides(), 4 * star.boundaries - 4) << schema.to_string();
  }
}

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_CUT_GRAPH_CHECKS_H
