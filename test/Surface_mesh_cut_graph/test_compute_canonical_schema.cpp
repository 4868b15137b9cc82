// Tests of compute_canonical_schema.h: the disk cut along the loops through one base point is read
// back from its own border halfedges, each edge labelled by the curve it lies on, and compared with
// a_1 b_1 a_1^-1 b_1^-1 ... c_1 h_1 c_1^-1 ... up to rotation; the refined surface is the input, the
// loops meet only at the base point; on generated and data-set meshes and on Polyhedron_3, against
// the greedy shortest system of loops through the same base point; the disk unfolds one-to-one;
// bad input is refused.

#include <CGAL/Surface_mesh_cut_graph/compute_canonical_schema.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/loop_systems.h>

#include <CGAL/Surface_mesh_cut_graph/unfold.h> // after the mesh types

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using namespace Surface_mesh_cut_graph_test;

namespace {

// A mesh from points and triangles by index.
Surface_mesh mesh_of(const std::vector<std::array<double, 3> >& points, const std::vector<std::size_t>& point_of,
                     const std::vector<std::array<std::size_t, 3> >& triangles)
{
  std::vector<Point_3> corners;
  for(std::size_t p : point_of) corners.emplace_back(points[p][0], points[p][1], points[p][2]);
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
  Surface_mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(corners, polygons, mesh);
  return mesh;
}

// The refined surface of a schema, vertex k being point k.
Surface_mesh refined_surface_of(const SMCG::Canonical_schema& schema)
{
  std::vector<std::size_t> identity(schema.points.size());
  for(std::size_t k = 0; k < identity.size(); ++k) identity[k] = k;
  return mesh_of(schema.points, identity, schema.triangles);
}

// The word a_1 b_1 a_1^-1 b_1^-1 ... c_1 h_1 c_1^-1 ... as (name, forward) pairs.
std::vector<std::pair<std::string, bool> > canonical_word(std::size_t g, std::size_t b)
{
  std::vector<std::pair<std::string, bool> > word;
  for(std::size_t i = 1; i <= g; ++i)
    for(const char* side : {"a+", "b+", "a-", "b-"}) word.push_back({side[0] + ("_" + std::to_string(i)), side[1] == '+'});
  for(std::size_t j = 1; j <= b; ++j)
    for(const char* side : {"c+", "h+", "c-"}) word.push_back({side[0] + ("_" + std::to_string(j)), side[1] == '+'});
  return word;
}

// Checks a canonical schema of `tm` from its refined surface, curves and disk alone: the refined
// surface is the input; 2g loops and b paths meet only at the base point; the disk is one disk of
// the refined triangles; its boundary, walked with the disk on its left and labelled by the curve
// each edge lies on and the direction, is the canonical word up to rotation (4g + 3b sides).
void check_canonical_schema(const Surface_mesh& tm, const SMCG::Canonical_schema& schema, const std::string& what)
{
  SCOPED_TRACE(what);
  const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(tm);
  const std::size_t g = std::size_t(input.genus), b = input.boundaries;
  const Surface_mesh refined = refined_surface_of(schema);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(refined));
  const SMCG::Mesh_topology t = SMCG::compute_mesh_topology(refined);
  EXPECT_EQ(t.genus, input.genus);
  EXPECT_EQ(t.boundaries, input.boundaries);
  const double area = CGAL::Polygon_mesh_processing::area(tm);
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(refined), area, 1e-9 * area);

  // The curves, and which curve each edge lies on, with its direction.
  ASSERT_EQ(schema.curves.size(), 2 * g + 2 * b);
  std::map<std::pair<std::size_t, std::size_t>, std::pair<std::string, bool> > edge_label;
  std::map<std::size_t, std::string> vertex_owner;
  for(std::size_t k = 0; k < schema.curves.size(); ++k)
  {
    const SMCG::Schema_curve& curve = schema.curves[k];
    const std::string expected = (k < 2 * g ? std::string(k % 2 == 0 ? "a_" : "b_") + std::to_string(k / 2 + 1)
                                            : std::string((k - 2 * g) % 2 == 0 ? "c_" : "h_") + std::to_string((k - 2 * g) / 2 + 1));
    EXPECT_EQ(curve.name(), expected);
    const std::vector<std::size_t>& v = curve.vertices;
    ASSERT_GE(v.size(), curve.is_closed() ? 3u : 2u) << curve.name();
    if(curve.kind != SMCG::Schema_curve::h) EXPECT_EQ(v.front(), schema.base_point) << curve.name();
    for(std::size_t i = 0; i + (curve.is_closed() ? 0 : 1) < v.size(); ++i)
    {
      const Surface_mesh::Halfedge_index h = halfedge_between(refined, v[i], v[(i + 1) % v.size()]);
      ASSERT_NE(h, Surface_mesh::null_halfedge()) << curve.name() << " is not an edge path at " << i;
      EXPECT_EQ(refined.is_border(refined.edge(h)), curve.kind == SMCG::Schema_curve::h) << curve.name();
      EXPECT_TRUE(edge_label.emplace(std::make_pair(v[i], v[(i + 1) % v.size()]), std::make_pair(curve.name(), true)).second)
        << curve.name() << " runs along an edge of another curve";
      edge_label[{v[(i + 1) % v.size()], v[i]}] = {curve.name(), false};
    }
    for(std::size_t i = 0; i < v.size(); ++i)
    {
      if(v[i] == schema.base_point || (curve.kind == SMCG::Schema_curve::c && i + 1 == v.size())) continue;
      const auto owner = vertex_owner.emplace(v[i], curve.name());
      EXPECT_TRUE(owner.second) << curve.name() << " meets " << owner.first->second << " away from the base point";
    }
    if(curve.kind == SMCG::Schema_curve::c) // ends on h_j
      EXPECT_TRUE(refined.is_border(Surface_mesh::Vertex_index(Surface_mesh::size_type(v.back())))) << curve.name();
  }

  // One disk, of the refined triangles.
  const Surface_mesh disk = mesh_of(schema.points, schema.disk_points, schema.disk_triangles);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(disk));
  const SMCG::Mesh_topology d = SMCG::compute_mesh_topology(disk);
  EXPECT_TRUE(d.is_disk()) << "Euler characteristic " << d.euler_characteristic << ", " << d.boundaries << " boundaries";
  ASSERT_EQ(schema.disk_triangles.size(), schema.triangles.size());
  for(std::size_t k = 0; k < schema.triangles.size(); ++k)
    for(int c = 0; c < 3; ++c) EXPECT_EQ(schema.disk_points[schema.disk_triangles[k][c]], schema.triangles[k][c]);

  // The boundary word: the border cycle of the disk runs with the disk on its right, so read it backwards.
  Surface_mesh::Halfedge_index start;
  for(Surface_mesh::Halfedge_index h : halfedges(disk))
    if(disk.is_border(h)) { start = h; break; }
  std::vector<std::pair<std::string, bool> > sides;
  std::vector<std::pair<std::size_t, std::size_t> > walk;
  Surface_mesh::Halfedge_index h = start;
  do
  {
    walk.push_back({schema.disk_points[std::size_t(disk.target(h))], schema.disk_points[std::size_t(disk.source(h))]});
    h = disk.next(h);
  } while(h != start);
  std::reverse(walk.begin(), walk.end());
  for(const auto& e : walk)
  {
    const auto it = edge_label.find(e);
    ASSERT_NE(it, edge_label.end()) << "a border edge of the disk lies on no curve";
    if(sides.empty() || sides.back() != it->second) sides.push_back(it->second);
  }
  while(sides.size() > 1 && sides.front() == sides.back()) sides.pop_back();
  const std::vector<std::pair<std::string, bool> > expected = canonical_word(g, b);
  ASSERT_EQ(sides.size(), 4 * g + 3 * b) << schema.word_string();
  EXPECT_EQ(schema.word.size(), 4 * g + 3 * b);
  EXPECT_EQ(schema.redundant_sides(), 0u);
  bool is_rotation = false;
  for(std::size_t r = 0; r < sides.size() && !is_rotation; ++r)
  {
    std::vector<std::pair<std::string, bool> > rotated(sides.begin() + std::ptrdiff_t(r), sides.end());
    rotated.insert(rotated.end(), sides.begin(), sides.begin() + std::ptrdiff_t(r));
    is_rotation = rotated == expected;
  }
  EXPECT_TRUE(is_rotation) << "the disk reads " << schema.word_string();
  std::cout << "    " << what << ": " << schema.word_string() << " (" << schema.refinement_rounds << " refinement rounds, "
            << schema.points.size() << " points)\n";
}

} // namespace

// Generated closed and bordered surfaces of genus 1 to 3.
TEST(compute_canonical_schema, GeneratedMeshes)
{
  for(const std::array<int, 2>& surface : std::vector<std::array<int, 2> >{{1, 0}, {1, 2}, {1, 4}, {2, 0}, {2, 1}, {2, 4}, {3, 0}})
  {
    const Surface_mesh tm = generate_surface(surface[0], surface[1], 4);
    check_canonical_schema(tm, SMCG::compute_canonical_schema(tm),
                           "generated g " + std::to_string(surface[0]) + " b " + std::to_string(surface[1]));
  }
  const Surface_mesh disk = generate_surface(0, 1, 4);
  check_canonical_schema(disk, SMCG::compute_canonical_schema(disk), "generated g 0 b 1");
}

// On Polyhedron_3.
TEST(compute_canonical_schema, Polyhedron)
{
  const Surface_mesh tm = generate_surface(2, 1, 4);
  check_canonical_schema(tm, SMCG::compute_canonical_schema(convert<Polyhedron>(tm)), "Polyhedron_3, g 2 b 1");
}

// Data-set meshes of genus 1 and 2, and generated closed ones: a row each against the greedy
// shortest system through the same base point, | mesh | genus | vertices | refined points | length
// of a_i, b_i | of the greedy system | ratio | turning per diagonal of both |.
TEST(compute_canonical_schema, DataSetMeshes)
{
  std::vector<std::pair<std::string, Surface_mesh> > inputs;
  for(const char* name : {"eight.off", "knot1.off", "rotor.off"})
  {
    Surface_mesh tm;
    if(read_mesh(cgal_data_path(name), tm)) inputs.push_back({name, tm});
  }
  for(int genus : {1, 2})
    inputs.push_back({"generated g " + std::to_string(genus), generate_surface(genus, 0, 4)});
  for(const auto& input : inputs)
  {
    const SMCG::Canonical_schema schema = SMCG::compute_canonical_schema(input.second);
    check_canonical_schema(input.second, schema, input.first);
    const System_measures greedy = greedy_system(input.second, schema.input_base_point, schema.diagonal);
    EXPECT_EQ(greedy.loops, 2 * schema.genus);
    System_measures ours;
    for(const SMCG::Schema_curve& curve : schema.curves)
    {
      ours.length += curve.length;
      ours.turning += curve.total_turning;
    }
    EXPECT_NEAR(ours.length, schema.total_length(SMCG::Schema_curve::a) + schema.total_length(SMCG::Schema_curve::b), 1e-9 * ours.length);
    std::cout << "  | " << input.first << " | " << schema.genus << " | " << input.second.number_of_vertices() << " | "
              << schema.points.size() << " | " << ours.length << " | " << greedy.length << " | " << ours.length / greedy.length
              << " | " << ours.turning_per_diagonal(schema.diagonal) << " | " << greedy.turning_per_diagonal(schema.diagonal) << " |\n";
  }
}

// The canonical disk unfolds like every cut: the refined surface opened along a_i, b_i, c_j with a
// Seam_mesh is one disk, mapped one-to-one by the package's unfolding.
TEST(compute_canonical_schema, Unfolding)
{
  std::vector<std::pair<std::string, Surface_mesh> > inputs;
  inputs.push_back({"generated g 2 b 1", generate_surface(2, 1, 4)});
  Surface_mesh eight;
  if(read_mesh(cgal_data_path("eight.off"), eight)) inputs.push_back({"eight.off", eight});
  for(const auto& input : inputs)
  {
    SCOPED_TRACE(input.first);
    const SMCG::Canonical_schema schema = SMCG::compute_canonical_schema(input.second);
    Surface_mesh refined = refined_surface_of(schema);
    auto seam = get(CGAL::dynamic_edge_property_t<bool>(), refined);
    for(auto e : edges(refined)) put(seam, e, false);
    std::size_t seam_edges = 0;
    for(const SMCG::Schema_curve& curve : schema.curves)
      for(std::size_t i = 0; curve.kind != SMCG::Schema_curve::h && i + (curve.is_closed() ? 0 : 1) < curve.vertices.size(); ++i, ++seam_edges)
        put(seam, refined.edge(halfedge_between(refined, curve.vertices[i], curve.vertices[(i + 1) % curve.vertices.size()])), true);
    auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), refined);
    const SMCG::Unfolding_result r = SMCG::unfold(refined, seam, uv);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.topology.euler_characteristic, 1);
    EXPECT_EQ(r.topology.boundaries, 1u);
    EXPECT_EQ(r.distortion.flipped_triangles, 0u);
    std::cout << "    " << input.first << ": " << seam_edges << " seam edges, L2 stretch " << r.distortion.l2_stretch
              << (r.has_fallen_back() ? " (mean-value fallback)" : "") << "\n";
  }
}

// Bad input: a base point on the border, several components.
TEST(compute_canonical_schema, BadInput)
{
  const Surface_mesh tm = generate_surface(1, 1, 4);
  SMCG::Canonical_schema_options options;
  for(Surface_mesh::Vertex_index v : vertices(tm))
    if(CGAL::is_border(v, tm)) { options.base_point = std::size_t(v); break; }
  EXPECT_THROW(SMCG::compute_canonical_schema(tm, options), std::invalid_argument);
  Surface_mesh two = generate_surface(1, 0, 2);
  CGAL::copy_face_graph(generate_surface(1, 0, 2), two);
  EXPECT_THROW(SMCG::compute_canonical_schema(two), std::invalid_argument);
  Surface_mesh sphere;
  if(read_mesh(cgal_data_path("handle.off"), sphere)) EXPECT_THROW(SMCG::compute_canonical_schema(sphere), std::invalid_argument);
}
