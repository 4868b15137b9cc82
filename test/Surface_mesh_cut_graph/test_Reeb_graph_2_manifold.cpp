// Tests of Reeb_graph_2_manifold.h and internal/Iso_contours.h: Proposition 1 (loops == genus on
// closed meshes, g <= loops <= 2g + b - 1 on bordered ones) on CGAL's data set and on generated
// meshes of genus 0..12 with 0..4 boundaries, for several scalar fields; the Euler bookkeeping of the
// strips; contours at their level; degenerate fields; Surface_mesh and Polyhedron_3.

#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Iso_contours.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <boost/graph/connected_components.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using namespace Surface_mesh_cut_graph_test;

namespace {

template <class TM>
using Scalar_map = decltype(get(CGAL::dynamic_vertex_property_t<double>(), std::declval<const TM&>()));

template <class TM>
using Reeb = SMCG::Reeb_graph_2_manifold<TM, Scalar_map<TM> >;

template <class TM>
Scalar_map<TM> new_map(const TM& tm)
{
  return get(CGAL::dynamic_vertex_property_t<double>(), tm);
}

// Height along a direction, written without scalar_functions.h so that the Reeb graph is tested on a
// field whose values are known.
template <class TM>
Scalar_map<TM> height(const TM& tm, double dx, double dy, double dz)
{
  Scalar_map<TM> f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto vpm = get(CGAL::vertex_point, tm);
  for(auto v : vertices(tm))
  {
    const auto& p = get(vpm, v);
    put(f, v, dx * p.x() + dy * p.y() + dz * p.z());
  }
  return f;
}

template <class TM>
double interpolate(const TM& tm, const Scalar_map<TM>& f, const SMCG::Edge_point<TM>& point)
{
  return (1. - point.t) * get(f, source(point.halfedge, tm)) + point.t * get(f, target(point.halfedge, tm));
}

template <class TM>
bool share_a_face(const TM& tm, typename boost::graph_traits<TM>::halfedge_descriptor a,
                  typename boost::graph_traits<TM>::halfedge_descriptor b)
{
  for(auto fa : {face(a, tm), face(opposite(a, tm), tm)})
    for(auto fb : {face(b, tm), face(opposite(b, tm), tm)})
      if(fa != boost::graph_traits<TM>::null_face() && fa == fb)
        return true;
  return false;
}

// Every invariant that does not depend on the genus: graph structure, strips, contours.
template <class TM>
void check_structure(const Reeb<TM>& rg, const TM& tm, const Scalar_map<TM>& f, bool expect_positive_length,
                     const std::string& what)
{
  SCOPED_TRACE(what);
  typedef typename Reeb<TM>::Node_kind Kind;
  const auto& graph = rg.graph();
  ASSERT_EQ(num_vertices(graph), rg.number_of_nodes());
  ASSERT_EQ(num_edges(graph), rg.number_of_arcs());
  auto edge_index = get(boost::edge_index, graph);
  for(auto e : CGAL::make_range(boost::edges(graph)))
  {
    const auto& arc = rg.arc(get(edge_index, e));
    const std::size_t s = boost::source(e, graph), t = boost::target(e, graph);
    EXPECT_TRUE((s == arc.source && t == arc.target) || (s == arc.target && t == arc.source));
  }
  std::vector<std::size_t> degree(rg.number_of_nodes(), 0);
  for(std::size_t a = 0; a < rg.number_of_arcs(); ++a)
  {
    ++degree[rg.arc(a).source];
    ++degree[rg.arc(a).target];
    EXPECT_LT(rg.arc(a).strip, rg.number_of_strips());
  }
  const std::vector<double>& levels = rg.levels();
  EXPECT_TRUE(std::is_sorted(levels.begin(), levels.end()));
  for(std::size_t n = 0; n < rg.number_of_nodes(); ++n)
  {
    const auto& node = rg.node(n);
    EXPECT_EQ(node.degree, degree[n]);
    EXPECT_EQ(node.kind, degree[n] <= 1 ? Kind::terminal : degree[n] == 2 ? Kind::internal : Kind::branching);
    if(!node.has_contour)
    {
      EXPECT_NE(node.strip, Reeb<TM>::none);
      EXPECT_EQ(rg.strip(node.strip).node, n);
      continue;
    }
    EXPECT_EQ(degree[n], 2u) << "a contour node has a strip below and one above";
    ASSERT_LT(node.level_index, levels.size());
    EXPECT_EQ(node.level, levels[node.level_index]);
    EXPECT_EQ(node.is_closed, node.contour.is_closed);
    ASSERT_GE(node.contour.points.size(), node.is_closed ? 3u : 2u);
    if(node.is_closed && expect_positive_length)
      EXPECT_GT(node.length, 0.) << "closed contour of node " << n;
    const double scale = std::max(1., std::abs(node.level));
    for(std::size_t i = 0; i < node.contour.points.size(); ++i)
    {
      const auto& p = node.contour.points[i];
      EXPECT_GT(p.t, 0.);
      EXPECT_LE(p.t, 1.);
      // Tie rule: the halfedge goes from a vertex below to a vertex above.
      EXPECT_LT(get(f, source(p.halfedge, tm)), node.level);
      EXPECT_GE(get(f, target(p.halfedge, tm)), node.level);
      EXPECT_NEAR(interpolate(tm, f, p), node.level, 1e-9 * scale);
      const bool last = i + 1 == node.contour.points.size();
      if(!last || node.is_closed)
        EXPECT_TRUE(share_a_face(tm, p.halfedge, node.contour.points[last ? 0 : i + 1].halfedge));
    }
    if(!node.is_closed)
    {
      EXPECT_TRUE(is_border_edge(node.contour.points.front().halfedge, tm));
      EXPECT_TRUE(is_border_edge(node.contour.points.back().halfedge, tm));
    }
  }

  // Euler bookkeeping: the strips glued along the contours give back the mesh (a closed contour has
  // Euler characteristic 0, an open one 1).
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(tm);
  long chi = 0;
  std::size_t piece_count = 0;
  std::set<typename boost::graph_traits<TM>::face_descriptor> covered;
  for(std::size_t s = 0; s < rg.number_of_strips(); ++s)
  {
    const auto& strip = rg.strip(s);
    chi += strip.euler_characteristic;
    piece_count += strip.faces.size();
    covered.insert(strip.faces.begin(), strip.faces.end());
    EXPECT_EQ(2 - strip.euler_characteristic - long(strip.number_of_boundary_cycles), 2 * strip.genus);
    EXPECT_EQ(strip.node == Reeb<TM>::none, strip.contours.size() == 2);
  }
  for(std::size_t n = 0; n < rg.number_of_nodes(); ++n)
    if(rg.node(n).has_contour && !rg.node(n).is_closed)
      --chi;
  EXPECT_EQ(chi, topology.euler_characteristic);
  EXPECT_EQ(covered.size(), topology.faces);
  EXPECT_GE(piece_count, topology.faces);

  // Bridges by brute force on small graphs: an arc is a bridge iff removing it adds a component.
  if(rg.number_of_arcs() <= 200)
  {
    auto components_without = [&](std::size_t skipped) {
      SMCG::internal::Disjoint_sets sets(rg.number_of_nodes());
      std::size_t count = rg.number_of_nodes();
      for(std::size_t a = 0; a < rg.number_of_arcs(); ++a)
        if(a != skipped && sets.unite(rg.arc(a).source, rg.arc(a).target))
          --count;
      return count;
    };
    const std::size_t components = components_without(std::size_t(-1));
    EXPECT_EQ(components, rg.number_of_components());
    const std::vector<std::size_t>& cycle = rg.cycle_arcs();
    for(std::size_t a = 0; a < rg.number_of_arcs(); ++a)
    {
      const bool on_cycle = std::binary_search(cycle.begin(), cycle.end(), a);
      EXPECT_EQ(on_cycle, components_without(a) == components) << "arc " << a;
      EXPECT_EQ(on_cycle, !rg.is_bridge(a));
    }
  }
}

// Proposition 1.
template <class TM>
void check_loops(const Reeb<TM>& rg, const TM& tm, const std::string& what)
{
  SCOPED_TRACE(what);
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(tm);
  EXPECT_EQ(rg.number_of_unresolved_strips(), 0u);
  for(std::size_t s = 0; s < rg.number_of_strips(); ++s)
    EXPECT_EQ(rg.strip(s).genus, 0) << "strip " << s;
  EXPECT_EQ(rg.number_of_components(), topology.components);
  // Per component: exactly g_i loops if closed, g_i <= loops_i <= 2 g_i + b_i - 1 otherwise.
  std::size_t lower = 0, upper = 0;
  for(std::size_t c = 0; c < topology.components; ++c)
  {
    const std::size_t g = std::size_t(topology.genus_per_component[c]), b = topology.boundaries_per_component[c];
    lower += g;
    upper += b == 0 ? g : 2 * g + b - 1;
  }
  if(topology.boundaries == 0)
    EXPECT_EQ(rg.number_of_loops(), lower);
  else
  {
    EXPECT_GE(rg.number_of_loops(), lower);
    EXPECT_LE(rg.number_of_loops(), upper);
  }
  // The candidate handle arcs: at least one per loop, none on a tree.
  EXPECT_EQ(rg.cycle_arcs().empty(), rg.number_of_loops() == 0);
}

template <class TM>
void check_all(const TM& tm, const Scalar_map<TM>& f, const SMCG::Reeb_graph_options& options,
               const std::string& what, bool expect_positive_length = true)
{
  Reeb<TM> rg(tm, f, options);
  check_structure(rg, tm, f, expect_positive_length, what);
  check_loops(rg, tm, what);
}

// Reads a mesh of the data set as the pipeline would: as a polygon mesh, or else as a polygon soup
// that is oriented consistently; faces are then triangulated. False if neither works.
template <class TM>
bool read_triangle_mesh(const std::string& path, TM& mesh, std::string& how)
{
  how.clear();
  bool read = false;
  try { read = read_mesh(path, mesh); } catch(const std::exception&) { read = false; }
  if(!read)
  {
    std::vector<Point_3> points;
    std::vector<std::vector<std::size_t> > polygons;
    try
    {
      if(!CGAL::IO::read_polygon_soup(path, points, polygons) || polygons.empty())
        return false;
    }
    catch(const std::exception&) { return false; }
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons);
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
      return false;
    clear(mesh);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    how = "read as an oriented polygon soup";
  }
  if(!CGAL::is_triangle_mesh(mesh))
  {
    if(!CGAL::Polygon_mesh_processing::triangulate_faces(mesh) || !CGAL::is_triangle_mesh(mesh))
      return false;
    how += how.empty() ? "triangulated" : ", triangulated";
  }
  return true;
}

const double directions[][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6, -0.3, 0.74}};

} // namespace

// --------------------------------------------------------------------------------------------------
// Generated meshes: genus 0..12, boundaries 0..4, height along four directions, several level counts.

TEST(Reeb_graph_2_manifold, GeneratedMeshesHeight)
{
  for(int g = 0; g <= 12; ++g)
    for(int b = 0; b <= 4; ++b)
    {
      const Surface_mesh mesh = generate_surface(g, b, 4);
      const auto topology = SMCG::compute_mesh_topology(mesh);
      ASSERT_EQ(topology.genus, g);
      ASSERT_EQ(topology.boundaries, std::size_t(b));
      for(const auto& d : directions)
        for(std::size_t levels : {std::size_t(0), std::size_t(3), std::size_t(16)})
        {
          SMCG::Reeb_graph_options options;
          options.number_of_levels = levels;
          check_all(mesh, height(mesh, d[0], d[1], d[2]), options,
                    "g=" + std::to_string(g) + " b=" + std::to_string(b) + " d=(" + std::to_string(d[0]) + "," +
                      std::to_string(d[1]) + "," + std::to_string(d[2]) + ") levels=" + std::to_string(levels));
        }
    }
}

TEST(Reeb_graph_2_manifold, RefinementFindsHiddenHandles)
{
  // Height along the long axis with 2 levels: most handles lie inside one strip, and are found by
  // the Euler formula and refinement.
  const Surface_mesh mesh = generate_surface(5, 0, 4);
  SMCG::Reeb_graph_options options;
  options.number_of_levels = 2;
  options.refine = false;
  Reeb<Surface_mesh> coarse(mesh, height(mesh, 1, 0, 0), options);
  std::size_t hidden = 0;
  for(std::size_t s = 0; s < coarse.number_of_strips(); ++s)
    hidden += std::size_t(coarse.strip(s).genus);
  EXPECT_EQ(coarse.number_of_loops() + hidden, 5u) << "every handle is a loop or hidden in a strip";
  EXPECT_GT(hidden, 0u);
  EXPECT_GT(coarse.number_of_unresolved_strips(), 0u);

  options.refine = true;
  Reeb<Surface_mesh> refined(mesh, height(mesh, 1, 0, 0), options);
  EXPECT_GT(refined.number_of_refinements(), 0u);
  EXPECT_GT(refined.levels().size(), 2u);
  EXPECT_EQ(refined.number_of_loops(), 5u);
  EXPECT_EQ(refined.number_of_unresolved_strips(), 0u);
}

TEST(Reeb_graph_2_manifold, TorusWithOneLevel)
{
  // A genus-1 plate standing along x, one level through the hole: two contours (one on each side of
  // the hole), the strip below and the strip above each join them: a loop of two parallel arcs.
  const Surface_mesh mesh = generate_surface(1, 0, 6);
  auto f = height(mesh, 1, 0, 0);
  SMCG::Reeb_graph_options options;
  options.levels = {1.5}; // the plate spans x in [0, 3]; the hole is the middle cell
  options.refine = false;
  Reeb<Surface_mesh> rg(mesh, f, options);
  check_structure(rg, mesh, f, true, "torus");
  ASSERT_EQ(rg.number_of_nodes(), 2u);
  ASSERT_EQ(rg.number_of_arcs(), 2u);
  EXPECT_EQ(rg.number_of_loops(), 1u);
  EXPECT_EQ(rg.cycle_arcs().size(), 2u);
  for(std::size_t n = 0; n < 2; ++n)
  {
    EXPECT_TRUE(rg.node(n).is_closed);
    EXPECT_EQ(rg.node(n).kind, Reeb<Surface_mesh>::Node_kind::internal);
    // Each contour goes around one side of the plate: a loop of length about 2 * (1 + 1).
    EXPECT_GT(rg.node(n).length, 2.);
    EXPECT_LT(rg.node(n).length, 5.);
  }
  EXPECT_NE(rg.arc(0).strip, rg.arc(1).strip);
}

TEST(Reeb_graph_2_manifold, SphereIsAPath)
{
  // Genus 0, closed: a tree; the strips below the first and above the last level hold the minimum
  // and the maximum as terminal strip nodes.
  const Surface_mesh mesh = generate_surface(0, 0, 5);
  auto f = height(mesh, 0.3, 0.2, 1);
  Reeb<Surface_mesh> rg(mesh, f);
  check_structure(rg, mesh, f, true, "sphere");
  check_loops(rg, mesh, "sphere");
  std::size_t terminal = 0;
  for(std::size_t n = 0; n < rg.number_of_nodes(); ++n)
    if(rg.node(n).kind == Reeb<Surface_mesh>::Node_kind::terminal)
    {
      ++terminal;
      EXPECT_FALSE(rg.node(n).has_contour);
    }
  EXPECT_GE(terminal, 2u);
  EXPECT_EQ(rg.levels().size(), 16u);
  EXPECT_TRUE(rg.cycle_arcs().empty());
}

// --------------------------------------------------------------------------------------------------
// The fields of scalar_functions.h on generated meshes and a few real ones.

TEST(Reeb_graph_2_manifold, ScalarFunctionsGenerated)
{
  const std::vector<std::string> specifications = {"height", "geodesic", "integral-geodesic:8", "harmonic",
                                                   "eigen:2", "eigen:4", "curvature-geodesic:gaussian,0.5"};
  for(int g : {1, 2, 3, 5, 8})
    for(int b : {0, 2})
    {
      const Surface_mesh mesh = generate_surface(g, b, 4);
      for(const std::string& specification : specifications)
      {
        const std::string what = specification + " g=" + std::to_string(g) + " b=" + std::to_string(b);
        Scalar_map<Surface_mesh> f = new_map(mesh);
        try
        {
          SMCG::compute_scalar_function(mesh, specification, f);
        }
        catch(const std::exception& e)
        {
          ADD_FAILURE() << what << ": " << e.what();
          continue;
        }
        check_all(mesh, f, SMCG::Reeb_graph_options(), what);
      }
    }
}

TEST(Reeb_graph_2_manifold, ScalarFunctionsRealMeshes)
{
  const std::vector<std::string> names = {"double-torus-example.off", "3torus.off", "elephant.off", "knot1.off",
                                          "mushroom.off"};
  const std::vector<std::string> specifications = {"height", "geodesic", "harmonic", "eigen:2", "eigen:3",
                                                   "integral-geodesic:8"};
  for(const std::string& name : names)
  {
    Surface_mesh mesh;
    std::string how;
    ASSERT_TRUE(read_triangle_mesh(cgal_data_path(name), mesh, how)) << name;
    ASSERT_TRUE(SMCG::check_mesh(mesh).empty()) << name << ": " << SMCG::check_mesh(mesh).front().message;
    for(const std::string& specification : specifications)
    {
      Scalar_map<Surface_mesh> f = new_map(mesh);
      try
      {
        SMCG::compute_scalar_function(mesh, specification, f);
      }
      catch(const std::exception& e)
      {
        ADD_FAILURE() << name << " " << specification << ": " << e.what();
        continue;
      }
      check_all(mesh, f, SMCG::Reeb_graph_options(), name + " " + specification);
    }
  }
}

// --------------------------------------------------------------------------------------------------
// Every mesh of CGAL's data set.

TEST(Reeb_graph_2_manifold, CgalDataSet)
{
  std::size_t tested = 0, closed = 0, skipped = 0, several = 0;
  std::vector<std::string> unreadable;
  for(const std::string& name : cgal_mesh_names())
  {
    Surface_mesh mesh;
    std::string how;
    if(!read_triangle_mesh(cgal_data_path(name), mesh, how))
    {
      unreadable.push_back(name);
      continue;
    }
    if(!how.empty())
      std::cout << "[ note     ] " << name << ": " << how << "\n";
    // Several components are fine for the Reeb graph (one part of the graph per component).
    // Zero-area faces do not matter to the topology; pinched vertices must be refused by the class.
    auto problems = SMCG::check_mesh(mesh, false, 100);
    problems.erase(std::remove_if(problems.begin(), problems.end(),
                                  [](const SMCG::Mesh_problem& p) { return p.kind == SMCG::Mesh_problem::degenerate_face; }),
                   problems.end());
    if(!problems.empty())
    {
      if(problems.front().kind == SMCG::Mesh_problem::non_manifold_vertex)
      {
        EXPECT_THROW((Reeb<Surface_mesh>(mesh, height(mesh, 0, 0, 1))), std::invalid_argument) << name;
        std::cout << "[ refused  ] " << name << ": " << problems.front().message << "\n";
      }
      else
        std::cout << "[ skipped  ] " << name << ": " << problems.front().message << "\n";
      ++skipped;
      continue;
    }
    const auto topology = SMCG::compute_mesh_topology(mesh);
    ++tested;
    if(topology.is_closed())
      ++closed;
    if(topology.components > 1)
      ++several;
    for(const auto& d : {directions[2], directions[3]})
    {
      auto f = height(mesh, d[0], d[1], d[2]);
      const auto t0 = std::chrono::steady_clock::now();
      Reeb<Surface_mesh> rg(mesh, f);
      const auto t1 = std::chrono::steady_clock::now();
      const std::string what = name + " d=(" + std::to_string(d[0]) + "," + std::to_string(d[1]) + "," +
                               std::to_string(d[2]) + ")";
      check_structure(rg, mesh, f, false, what);
      check_loops(rg, mesh, what);
      const auto t2 = std::chrono::steady_clock::now();
      std::cout << "[ mesh     ] " << what << " V=" << topology.vertices << " g=" << topology.genus
                << " b=" << topology.boundaries << " loops=" << rg.number_of_loops()
                << " levels=" << rg.levels().size() << " refinements=" << rg.number_of_refinements()
                << " build " << std::chrono::duration<double, std::milli>(t1 - t0).count() << " ms, check "
                << std::chrono::duration<double, std::milli>(t2 - t1).count() << " ms\n";
    }
  }
 std::cout << "[ data set ] " << tested << " meshes tested (" << closed << " closed, " << several
            << " with several components), " << skipped << " skipped or refused (not 2-manifolds), " << unreadable.size() << " not readable as a polygon mesh";
  for(const std::string& name : unreadable)
    std::cout << " " << name;
  std::cout << "\n";
  EXPECT_GT(tested, 100u);
  EXPECT_GT(closed, 70u);
  // A file that cannot be read at all fails the test, unless it is one of the known polygon soups
  // that no halfedge mesh can hold (each listed with the reason).
  const std::map<std::string, std::string> known = {
    {"b9.ply", "a point set: the PLY file has 0 faces"}};
  for(const std::string& name : unreadable)
    EXPECT_TRUE(known.count(name) > 0) << name << " cannot be read as a triangle mesh";
}

// --------------------------------------------------------------------------------------------------
// Typed tests: Surface_mesh and Polyhedron_3.

template <class TM>
class Reeb_graph_2_manifold_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(Reeb_graph_2_manifold_typed, Mesh_types);

TYPED_TEST(Reeb_graph_2_manifold_typed, GenusAndBoundaries)
{
  typedef TypeParam TM;
  for(int g = 0; g <= 6; g += 2)
    for(int b : {0, 1, 3})
    {
      const TM mesh = convert<TM>(generate_surface(g, b, 4));
      for(const auto& d : directions)
        check_all(mesh, height(mesh, d[0], d[1], d[2]), SMCG::Reeb_graph_options(),
                  "g=" + std::to_string(g) + " b=" + std::to_string(b));
    }
}

TYPED_TEST(Reeb_graph_2_manifold_typed, SameGraphOnBothModels)
{
  typedef TypeParam TM;
  const Surface_mesh reference = generate_surface(3, 2, 4);
  const TM mesh = convert<TM>(reference);
  Reeb<Surface_mesh> a(reference, height(reference, 0, 1, 0));
  Reeb<TM> b(mesh, height(mesh, 0, 1, 0));
  EXPECT_EQ(a.number_of_nodes(), b.number_of_nodes());
  EXPECT_EQ(a.number_of_arcs(), b.number_of_arcs());
  EXPECT_EQ(a.number_of_loops(), b.number_of_loops());
  EXPECT_EQ(a.levels(), b.levels());
}

TYPED_TEST(Reeb_graph_2_manifold_typed, RealMesh)
{
  typedef TypeParam TM;
  TM mesh;
  std::string how;
  ASSERT_TRUE(read_triangle_mesh(cgal_data_path("double-torus-example.off"), mesh, how));
  ASSERT_EQ(SMCG::compute_mesh_topology(mesh).genus, 2);
  for(const auto& d : directions)
    check_all(mesh, height(mesh, d[0], d[1], d[2]), SMCG::Reeb_graph_options(), "double torus");
}

// --------------------------------------------------------------------------------------------------
// Degenerate fields.

TEST(Reeb_graph_2_manifold, QuantisedHeight)
{
  // Many equal values: height rounded to a grid finer than the holes, levels on the grid values
  // themselves (contours then touch vertices: t == 1) and default ones.
  for(int g : {1, 3, 7})
    for(int b : {0, 2})
    {
      const Surface_mesh mesh = generate_surface(g, b, 6);
      for(const auto& d : directions)
      {
        auto f = height(mesh, d[0], d[1], d[2]);
        for(auto v : vertices(mesh))
          put(f, v, std::round(get(f, v) * 8.) / 8.);
        const std::string what = "quantised g=" + std::to_string(g) + " b=" + std::to_string(b);
        check_all(mesh, f, SMCG::Reeb_graph_options(), what + " default levels");
        SMCG::Reeb_graph_options on_values;
        for(int k = -40; k <= 200; ++k)
          on_values.levels.push_back(k / 8.);
        check_all(mesh, f, on_values, what + " levels on the values", false);
      }
    }
}

TEST(Reeb_graph_2_manifold, ConstantOnABoundary)
{
  // f = 0 on the border loops (all of them at once), the distance along the edge graph elsewhere:
  // every border vertex has the same value, the minimum.
  for(int g : {1, 2, 4})
    for(int b : {1, 3})
    {
      const Surface_mesh mesh = generate_surface(g, b, 4);
      Scalar_map<Surface_mesh> f = new_map(mesh);
      std::vector<double> distance(num_vertices(mesh), std::numeric_limits<double>::infinity());
      std::vector<Surface_mesh::Vertex_index> queue;
      for(auto v : vertices(mesh))
        if(is_border(v, mesh))
        {
          distance[v.idx()] = 0;
          queue.push_back(v);
        }
      for(std::size_t i = 0; i < queue.size(); ++i) // breadth-first: hop counts
        for(auto w : vertices_around_target(halfedge(queue[i], mesh), mesh))
          if(distance[w.idx()] == std::numeric_limits<double>::infinity())
          {
            distance[w.idx()] = distance[queue[i].idx()] + 1;
            queue.push_back(w);
          }
      // Hop counts alone would make plateaus; a small height term keeps the interior generic while
      // every border vertex stays exactly at 0.
      for(auto v : vertices(mesh))
      {
        const Point_3& p = mesh.point(v);
        put(f, v, distance[v.idx()] == 0 ? 0. : distance[v.idx()] + 0.01 * (p.x() + 0.3 * p.y() + 0.1 * p.z()) + 0.05);
      }
      const std::string what = "border constant g=" + std::to_string(g) + " b=" + std::to_string(b);
      check_all(mesh, f, SMCG::Reeb_graph_options(), what);
      SMCG::Reeb_graph_options at_border;
      at_border.levels = {0., 1., 2.}; // a level equal to the boundary value
      check_all(mesh, f, at_border, what + " level on the border", false);

      // Constant on one boundary only, height elsewhere.
      auto h = height(mesh, 1, 0.1, 0.2);
      for(auto hb : halfedges(mesh))
        if(is_border(hb, mesh))
        {
          for(auto hh : halfedges_around_face(hb, mesh))
            put(h, target(hh, mesh), 0.5);
          break;
        }
      check_all(mesh, h, SMCG::Reeb_graph_options(), what + " one boundary at 0.5");
    }
}

TEST(Reeb_graph_2_manifold, ConstantFunctionIsAPlateau)
{
  // No level can split a constant field: one strip per component, its genus reported as unresolved.
  const Surface_mesh mesh = generate_surface(2, 0, 4);
  Scalar_map<Surface_mesh> f = new_map(mesh);
  for(auto v : vertices(mesh))
    put(f, v, 1.);
  Reeb<Surface_mesh> rg(mesh, f);
  EXPECT_TRUE(rg.levels().empty());
  ASSERT_EQ(rg.number_of_strips(), 1u);
  EXPECT_EQ(rg.strip(0).genus, 2);
  EXPECT_EQ(rg.number_of_unresolved_strips(), 1u);
  EXPECT_EQ(rg.number_of_nodes(), 1u);
  EXPECT_EQ(rg.number_of_loops(), 0u);
  check_structure(rg, mesh, f, true, "constant");

  // Levels far outside the range of f change nothing either.
  SMCG::Reeb_graph_options outside;
  outside.levels = {-10., 10.};
  Reeb<Surface_mesh> rg2(mesh, height(mesh, 1, 0, 0), outside);
  EXPECT_EQ(rg2.number_of_loops(), 2u);
}

TEST(Reeb_graph_2_manifold, SeveralComponents)
{
  Surface_mesh mesh = generate_surface(2, 0, 4);
  Surface_mesh other = generate_surface(3, 1, 4);
  for(auto v : vertices(other))
    other.point(v) = other.point(v) + Kernel::Vector_3(0, 10, 0);
  CGAL::copy_face_graph(other, mesh);
  for(const auto& d : directions)
  {
    auto f = height(mesh, d[0], d[1], d[2]);
    Reeb<Surface_mesh> rg(mesh, f);
    check_structure(rg, mesh, f, true, "two components");
    EXPECT_EQ(rg.number_of_components(), 2u);
    EXPECT_GE(rg.number_of_loops(), 5u);
    EXPECT_LE(rg.number_of_loops(), 2u + (2u * 3u + 1u - 1u)); // closed genus 2 + bordered genus 3
  }
}

TEST(Reeb_graph_2_manifold, BadInput)
{
  Surface_mesh quads;
  ASSERT_TRUE(read_mesh(cgal_data_path("cube_quad.off"), quads));
  auto f = height(quads, 0, 0, 1);
  EXPECT_THROW((Reeb<Surface_mesh>(quads, f)), std::invalid_argument);

  Surface_mesh mesh = generate_surface(1, 0, 4);
  auto g = height(mesh, 0, 0, 1);
  put(g, *std::next(vertices(mesh).begin(), 7), std::numeric_limits<double>::quiet_NaN());
  try
  {
    Reeb<Surface_mesh> rg(mesh, g);
    ADD_FAILURE() << "no exception for a NaN value";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("vertex 7"), std::string::npos) << e.what();
  }
  SMCG::Reeb_graph_options options;
  options.levels = {0.5, std::numeric_limits<double>::infinity()};
  EXPECT_THROW((Reeb<Surface_mesh>(mesh, height(mesh, 0, 0, 1), options)), std::invalid_argument);
}

// --------------------------------------------------------------------------------------------------
// internal/Iso_contours.h on its own.

TEST(Iso_contours, AgreeWithTheReebGraph)
{
  const Surface_mesh mesh = generate_surface(4, 2, 4);
  auto f = height(mesh, 1, 0.2, 0.1);
  SMCG::Reeb_graph_options options;
  options.refine = false;
  Reeb<Surface_mesh> rg(mesh, f, options);
  for(std::size_t j = 0; j < rg.levels().size(); ++j)
  {
    const auto contours = SMCG::internal::iso_contours(mesh, f, rg.levels()[j]);
    std::multiset<long> lengths_a, lengths_b;
    for(const auto& c : contours)
    {
      lengths_a.insert(std::lround(c.length * 1e6));
      for(const auto& p : c.curve.points)
        EXPECT_NEAR(interpolate(mesh, f, p), rg.levels()[j], 1e-9);
    }
    for(std::size_t n = 0; n < rg.number_of_nodes(); ++n)
      if(rg.node(n).has_contour && rg.node(n).level_index == j)
        lengths_b.insert(std::lround(rg.node(n).length * 1e6));
    EXPECT_EQ(lengths_a, lengths_b) << "level " << j;
  }
  // Level below everything: nothing.
  EXPECT_TRUE(SMCG::internal::iso_contours(mesh, f, -100.).empty());
}
