// Tests of compute_homology_basis.h: the loops a_i, b_i, h_j on generated meshes of genus 1..12 with
// 0..4 boundaries and on the data-set meshes of genus 1..20. The checks rebuild the refined surface
// from the triangles, and compute the intersection numbers of the loops from their edges alone (the
// side of each loop the other one comes from and goes to at every common vertex), not from the
// construction's labels. The greedy shortest system of loops of Erickson and Whittlesey (through
// one base point, along the input's edges, with the package's Dijkstra) is the reference of length.

#include <CGAL/Surface_mesh_cut_graph/compute_homology_basis.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Edge_graph.h>

#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/loop_systems.h>

#include <CGAL/Surface_mesh_cut_graph/unfold.h> // after the mesh types

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace PMP = CGAL::Polygon_mesh_processing;
using namespace Surface_mesh_cut_graph_test;

namespace {

typedef Surface_mesh::Vertex_index Vertex;
typedef Surface_mesh::Halfedge_index Halfedge;
typedef Surface_mesh::Property_map<Vertex, double> Height;

// Height along the longest side of the bounding box.
Height height(Surface_mesh& tm)
{
  Height f = tm.add_property_map<Vertex, double>("v:homology_height", 0.).first;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(Vertex v : vertices(tm))
    for(int i = 0; i < 3; ++i) { lo[i] = std::min(lo[i], tm.point(v)[i]); hi[i] = std::max(hi[i], tm.point(v)[i]); }
  int axis = 0;
  for(int i = 1; i < 3; ++i) if(hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
  for(Vertex v : vertices(tm)) f[v] = tm.point(v)[axis];
  return f;
}

// The refined surface of a basis as a Surface_mesh, vertex k being point k.
Surface_mesh refined_surface(const SMCG::Homology_basis& basis)
{
  std::vector<Point_3> points;
  for(const auto& p : basis.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : basis.triangles) polygons.push_back({t[0], t[1], t[2]});
  Surface_mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

// The neighbours of v in counter-clockwise order (faces oriented counter-clockwise): the neighbour
// after a is the third corner of the face of the halfedge v -> a.
std::vector<std::size_t> neighbours_counterclockwise(const Surface_mesh& m, Vertex v)
{
  std::vector<std::size_t> result;
  const Halfedge first = m.opposite(m.halfedge(v)); // source v
  Halfedge g = first;
  do
  {
    result.push_back(std::size_t(m.target(g)));
    g = m.opposite(m.prev(g));
  } while(g != first);
  return result;
}

// The algebraic intersection number x . y of two loops of vertices of `m` that share no edge: the
// sum over their common vertices of +1 where y comes from the right of x and leaves to its left, -1
// the other way round, 0 where it stays on one side. Nothing when they share an edge.
std::optional<int> intersection_number(const Surface_mesh& m, const std::vector<std::size_t>& x,
                                       const std::vector<std::size_t>& y)
{
  std::map<std::size_t, std::vector<std::size_t> > at; // vertex -> positions along y
  for(std::size_t k = 0; k < y.size(); ++k) at[y[k]].push_back(k);
  int sum = 0;
  for(std::size_t i = 0; i < x.size(); ++i)
  {
    auto it = at.find(x[i]);
    if(it == at.end()) continue;
    const std::size_t x_in = x[(i + x.size() - 1) % x.size()], x_out = x[(i + 1) % x.size()];
    const std::vector<std::size_t> ring = neighbours_counterclockwise(m, Vertex(Surface_mesh::size_type(x[i])));
    auto position = [&](std::size_t w) { return std::size_t(std::find(ring.begin(), ring.end(), w) - ring.begin()); };
    // Left of x: strictly counter-clockwise from where x leaves to where it came from.
    const std::size_t out = position(x_out), in = (position(x_in) + ring.size() - out) % ring.size();
    auto is_left = [&](std::size_t w) {
      const std::size_t r = (position(w) + ring.size() - out) % ring.size();
      return r > 0 && r < in;
    };
    for(std::size_t k : it->second)
    {
      const std::size_t y_in = y[(k + y.size() - 1) % y.size()], y_out = y[(k + 1) % y.size()];
      for(std::size_t w : {y_in, y_out})
        if(w == x_in || w == x_out) return std::nullopt;
      sum += int(is_left(y_out)) - int(is_left(y_in));
    }
  }
  return sum;
}

// The number of pieces of `m` cut along the edges of `loops`: faces joined across other edges.
std::size_t pieces_after_cutting(const Surface_mesh& m, const std::vector<const std::vector<std::size_t>*>& loops)
{
  std::set<Surface_mesh::Edge_index> cut;
  for(const auto* loop : loops)
    for(std::size_t k = 0; k < loop->size(); ++k)
      cut.insert(m.edge(halfedge_between(m, (*loop)[k], (*loop)[(k + 1) % loop->size()])));
  SMCG::internal::Disjoint_sets sets(m.number_of_faces());
  std::size_t pieces = m.number_of_faces();
  for(auto e : edges(m))
  {
    if(cut.count(e) || m.is_border(e)) continue;
    if(sets.unite(std::size_t(m.face(m.halfedge(e, 0))), std::size_t(m.face(m.halfedge(e, 1))))) --pieces;
  }
  return pieces;
}

// The corners of every face of `tm`, in the order of the barycentric coordinates of `Input_location`.
template <class TM>
std::vector<std::array<Point_3, 3> > face_corners(const TM& tm)
{
  std::vector<std::array<Point_3, 3> > corners;
  auto vpm = get(CGAL::vertex_point, tm);
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    corners.push_back({{get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm))}});
  }
  return corners;
}

// The faces of `m` a curve of loop points runs through: for two consecutive points, the faces that
// hold both (around a vertex point, all its faces; around an edge point, the faces of its edge).
std::set<Surface_mesh::Face_index> faces_along(const Surface_mesh& m, const std::vector<SMCG::Loop_point>& points)
{
  auto around = [&](const SMCG::Loop_point& p) {
    std::set<Surface_mesh::Face_index> result;
    if(p.t <= 0. || p.t >= 1.)
    {
      for(auto f : CGAL::faces_around_target(m.halfedge(Vertex(Surface_mesh::size_type(p.t <= 0. ? p.source : p.target))), m))
        if(f != Surface_mesh::null_face()) result.insert(f);
    }
    else
    {
      const Halfedge h = halfedge_between(m, p.source, p.target);
      for(Halfedge g : {h, m.opposite(h)})
        if(!m.is_border(g)) result.insert(m.face(g));
    }
    return result;
  };
  std::set<Surface_mesh::Face_index> faces;
  for(std::size_t k = 0; k < points.size(); ++k)
  {
    const auto here = around(points[k]), next = around(points[(k + 1) % points.size()]);
    std::size_t common = 0;
    for(auto f : here)
      if(next.count(f)) { faces.insert(f); ++common; }
    EXPECT_GT(common, 0u) << "points " << k << " and " << k + 1 << " of a curve share no face";
  }
  return faces;
}

// The curves drawn: on edges of the refined surface, each consecutive pair on a face, starting at
// the loop's first vertex; a straightened b_i no longer than its path, off the meridians' edges and
// vertices, and no two b_i through a common face.
void check_curves(const Surface_mesh& refined, const SMCG::Homology_basis& basis, std::size_t g)
{
  std::set<std::pair<std::size_t, std::size_t> > meridian_edges;
  std::set<std::size_t> meridian_vertices;
  for(std::size_t i = 0; i < g; ++i)
  {
    const std::vector<std::size_t>& a = basis.loops[2 * i].vertices;
    for(std::size_t k = 0; k < a.size(); ++k)
    {
      meridian_edges.insert(std::minmax(a[k], a[(k + 1) % a.size()]));
      meridian_vertices.insert(a[k]);
    }
  }
  std::vector<std::set<Surface_mesh::Face_index> > dual_faces;
  std::size_t straightened = 0;
  for(const SMCG::Homology_loop& loop : basis.loops)
  {
    ASSERT_GE(loop.points.size(), 2u) << loop.name();
    for(const SMCG::Loop_point& p : loop.points)
    {
      ASSERT_NE(halfedge_between(refined, p.source, p.target), Surface_mesh::null_halfedge()) << loop.name();
      ASSERT_TRUE(p.t >= 0. && p.t <= 1.) << loop.name();
    }
    const SMCG::Loop_point& first = loop.points.front();
    EXPECT_EQ(first.t <= 0. ? first.source : first.target, loop.vertices.front()) << loop.name();
    const std::set<Surface_mesh::Face_index> faces = faces_along(refined, loop.points);
    if(loop.kind != SMCG::Homology_loop::dual) continue;
    dual_faces.push_back(faces);
    if(!loop.is_straightened) continue;
    ++straightened;
    SMCG::Homology_loop path = loop;
    run_along_vertices(path);
    SMCG::internal::measure_loop(basis.points, basis.diagonal, path);
    EXPECT_LE(loop.length, path.length * (1. + 1e-9)) << loop.name();
    for(std::size_t k = 1; k < loop.points.size(); ++k)
    {
      const SMCG::Loop_point& p = loop.points[k];
      if(p.t <= 0. || p.t >= 1.)
        EXPECT_FALSE(meridian_vertices.count(p.t <= 0. ? p.source : p.target)) << loop.name() << " touches a meridian";
      else
        EXPECT_FALSE(meridian_edges.count(std::minmax(p.source, p.target))) << loop.name() << " crosses a meridian's edge";
    }
  }
  for(std::size_t i = 0; i < dual_faces.size(); ++i)
    for(std::size_t j = i + 1; j < dual_faces.size(); ++j)
      for(auto f : dual_faces[i]) EXPECT_FALSE(dual_faces[j].count(f)) << "b_" << i + 1 << " and b_" << j + 1 << " share a face";
  if(g > 0) std::cout << "    " << straightened << " of " << g << " dual loops straightened\n";
}

// Checks a basis of `tm` against what a basis must be, from the refined surface and the loops only;
// `corners` are those of the faces of the mesh the basis was computed on (`tm` by default).
void check_basis(const Surface_mesh& tm, const SMCG::Homology_basis& basis, const std::string& what,
                 std::vector<std::array<Point_3, 3> > corners = {})
{
  if(corners.empty()) corners = face_corners(tm);
  SCOPED_TRACE(what);
  const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(tm);
  const std::size_t g = std::size_t(input.genus);

  // The refined surface is the input: same topology and area, every point on its input face.
  const Surface_mesh refined = refined_surface(basis);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(refined));
  ASSERT_EQ(refined.number_of_vertices(), basis.points.size());
  const SMCG::Mesh_topology t = SMCG::compute_mesh_topology(refined);
  EXPECT_EQ(t.genus, input.genus);
  EXPECT_EQ(t.boundaries, input.boundaries);
  EXPECT_EQ(t.components, input.components);
  EXPECT_NEAR(PMP::area(refined), PMP::area(tm), 1e-9 * PMP::area(tm));
  double worst = 0.;
  for(std::size_t k = 0; k < basis.points.size(); ++k)
  {
    const SMCG::Input_location& location = basis.locations[k];
    ASSERT_LT(location.face, corners.size());
    double p[3] = {0., 0., 0.};
    for(int c = 0; c < 3; ++c)
      for(int i = 0; i < 3; ++i) p[i] += location.barycentric[c] * corners[location.face][c][i];
    for(int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(p[i] - basis.points[k][i]));
  }
  EXPECT_LT(worst, 1e-9 * basis.diagonal);

  // 2g + b loops, in order, each a closed edge path of the refined surface.
  ASSERT_EQ(basis.loops.size(), 2 * g + input.boundaries);
  std::vector<const std::vector<std::size_t>*> a, b;
  for(std::size_t k = 0; k < basis.loops.size(); ++k)
  {
    const SMCG::Homology_loop& loop = basis.loops[k];
    const SMCG::Homology_loop::Kind kind =
      k < 2 * g ? (k % 2 == 0 ? SMCG::Homology_loop::meridian : SMCG::Homology_loop::dual) : SMCG::Homology_loop::boundary;
    EXPECT_EQ(loop.kind, kind) << loop.name();
    EXPECT_EQ(loop.index, k < 2 * g ? k / 2 : k - 2 * g) << loop.name();
    ASSERT_GE(loop.vertices.size(), 3u) << loop.name();
    for(std::size_t i = 0; i < loop.vertices.size(); ++i)
      ASSERT_NE(halfedge_between(refined, loop.vertices[i], loop.vertices[(i + 1) % loop.vertices.size()]),
                Surface_mesh::null_halfedge()) << loop.name() << " is not an edge path at its vertex " << i;
    EXPECT_GT(loop.length, 0.) << loop.name();
    if(k < 2 * g) (k % 2 == 0 ? a : b).push_back(&loop.vertices);
  }

  // The loops h_j run once along every border edge of the refined surface.
  std::set<Surface_mesh::Edge_index> border_edges;
  for(std::size_t k = 2 * g; k < basis.loops.size(); ++k)
  {
    const std::vector<std::size_t>& h = basis.loops[k].vertices;
    for(std::size_t i = 0; i < h.size(); ++i)
    {
      const Surface_mesh::Edge_index e = refined.edge(halfedge_between(refined, h[i], h[(i + 1) % h.size()]));
      EXPECT_TRUE(refined.is_border(e)) << basis.loops[k].name();
      EXPECT_TRUE(border_edges.insert(e).second) << basis.loops[k].name() << " runs along an edge twice";
    }
  }
  std::size_t number_of_border_edges = 0;
  for(auto e : edges(refined)) number_of_border_edges += refined.is_border(e) ? 1 : 0;
  EXPECT_EQ(border_edges.size(), number_of_border_edges);

  // The intersection matrix of a_1, b_1, ..., a_g, b_g is the symplectic identity.
  std::vector<const std::vector<std::size_t>*> ab;
  for(std::size_t i = 0; i < g; ++i) { ab.push_back(a[i]); ab.push_back(b[i]); }
  const std::vector<std::vector<int> > reported = SMCG::intersection_matrix(basis);
  ASSERT_EQ(reported.size(), ab.size());
  for(std::size_t i = 0; i < ab.size(); ++i)
    for(std::size_t j = 0; j < ab.size(); ++j)
    {
      if(i == j) continue;
      EXPECT_EQ(reported[i][j], (i / 2 == j / 2) ? (i % 2 == 0 ? 1 : -1) : 0) << "intersection_matrix " << i << " " << j;
      const std::optional<int> number = intersection_number(refined, *ab[i], *ab[j]);
      ASSERT_TRUE(number.has_value()) << basis.loops[i].name() << " and " << basis.loops[j].name() << " share an edge";
      const int expected = (i / 2 == j / 2) ? (i % 2 == 0 ? 1 : -1) : 0;
      EXPECT_EQ(*number, expected) << basis.loops[i].name() << " . " << basis.loops[j].name();
    }

  // The meridians together do not separate the surface, nor do all 2g loops when they stay off the
  // boundary (a loop that touches the boundary twice cuts a piece off along it).
  EXPECT_EQ(pieces_after_cutting(refined, a), input.components);
  bool touches_boundary = false;
  for(const auto* loop : b)
    for(std::size_t v : *loop) touches_boundary = touches_boundary || refined.is_border(Vertex(Surface_mesh::size_type(v)));
  if(!touches_boundary) EXPECT_EQ(pieces_after_cutting(refined, ab), input.components);
  check_curves(refined, basis, g);
}

SMCG::Homology_basis basis_of(Surface_mesh& tm)
{
  return SMCG::compute_homology_basis(tm, height(tm));
}

} // namespace

// Generated meshes, genus 1..12 with 0..4 boundaries.
TEST(compute_homology_basis, GeneratedMeshes)
{
  for(int genus = 1; genus <= 12; ++genus)
    for(int boundaries = 0; boundaries <= 4; ++boundaries)
    {
      Surface_mesh tm = generate_surface(genus, boundaries, 4);
      const std::string what = "generated g " + std::to_string(genus) + " b " + std::to_string(boundaries);
      check_basis(tm, basis_of(tm), what);
    }
}

// On Polyhedron_3 (its halfedges in another order, so the cuts may differ).
TEST(compute_homology_basis, Polyhedron)
{
  for(int boundaries : {0, 2})
  {
    Surface_mesh tm = generate_surface(3, boundaries, 4);
    const Polyhedron polyhedron = convert<Polyhedron>(tm);
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), polyhedron);
    const Height h = height(tm);
    auto v = vertices(tm).begin();
    for(auto w : vertices(polyhedron)) put(f, w, h[*v++]);
    const SMCG::Homology_basis basis = SMCG::compute_homology_basis(polyhedron, f);
    check_basis(tm, basis, "Polyhedron_3, genus 3, boundaries " + std::to_string(boundaries), face_corners(polyhedron));
  }
}

// A genus-0 mesh has no loop a_i or b_i, only its boundaries.
TEST(compute_homology_basis, GenusZero)
{
  Surface_mesh tm = generate_surface(0, 3, 4);
  const SMCG::Homology_basis basis = basis_of(tm);
  check_basis(tm, basis, "generated g 0 b 3");
  EXPECT_EQ(basis.genus, 0u);
}

// Every data-set mesh of genus 1..20 (up to 60000 vertices) that the topology check accepts; the
// closed ones against the greedy shortest system: a table row each, | mesh | genus | vertices |
// length of the basis | length of the greedy system | ratio | turning per diagonal of both |.
TEST(compute_homology_basis, DataSetMeshes)
{
  std::set<std::string> done;
  std::map<std::string, std::string> reasons;
  for(const std::string& name : cgal_mesh_names())
  {
    Surface_mesh tm;
    if(!read_mesh(cgal_data_path(name), tm)) continue;
    PMP::duplicate_non_manifold_vertices(tm);
    if(!SMCG::check_mesh(tm, false, 1).empty()) continue;
    const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(tm);
    if(topology.genus < 1 || topology.genus > 20 || tm.number_of_vertices() > 60000) continue;
    try
    {
      const SMCG::Homology_basis basis = basis_of(tm);
      check_basis(tm, basis, name);
      done.insert(name + " (g " + std::to_string(topology.genus) + ", b " + std::to_string(topology.boundaries) + ")");
      if(topology.boundaries > 0 || topology.components > 1) continue;
      System_measures greedy;
      greedy.length = std::numeric_limits<double>::infinity();
      const std::size_t n = tm.number_of_vertices();
      for(std::size_t root : std::vector<std::size_t>{0, n / 3, (2 * n) / 3})
      {
        const System_measures system = greedy_system(tm, root, basis.diagonal);
        EXPECT_EQ(system.loops, 2 * std::size_t(topology.genus)) << name;
        if(system.length < greedy.length) greedy = system;
      }
      System_measures ours;
      for(const SMCG::Homology_loop& loop : basis.loops)
      {
        ours.length += loop.length;
        ours.turning += loop.total_turning;
      }
      std::cout << "  | " << name << " | " << topology.genus << " | " << tm.number_of_vertices() << " | " << ours.length
                << " | " << greedy.length << " | " << ours.length / greedy.length << " | "
                << ours.turning_per_diagonal(basis.diagonal) << " | " << greedy.turning_per_diagonal(basis.diagonal) << " |\n";
    }
    catch(const std::exception& e)
    {
      reasons[name] = e.what();
    }
  }
  std::cout << "  computed " << done.size() << " meshes:";
  for(const std::string& name : done) std::cout << " " << name;
  std::cout << "\n";
  for(const auto& r : reasons) std::cout << "  not computed " << r.first << ": " << r.second << "\n";
  for(const char* required : {"eight.off", "knot1.off", "rotor.off", "pinion.off", "turbine.off", "couplingdown.off",
                              "elephant-with-holes.off", "b9_mesh.off"})
    EXPECT_FALSE(reasons.count(required) || std::none_of(done.begin(), done.end(), [&](const std::string& d) {
      return d.compare(0, std::string(required).size() + 1, std::string(required) + " ") == 0;
    })) << required << ": " << reasons[required];
}
