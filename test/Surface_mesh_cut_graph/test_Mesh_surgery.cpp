// Tests of internal/Mesh_surgery.h: inserting iso-contours of the height function into a mesh and
// cutting along them, on generated and real meshes, with Surface_mesh and Polyhedron_3.

#include <CGAL/Surface_mesh_cut_graph/internal/Mesh_surgery.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace SMCGI = CGAL::Surface_mesh_cut_graph::internal;
namespace PMP = CGAL::Polygon_mesh_processing;
using namespace Surface_mesh_cut_graph_test;

namespace {

// The components of the level set {p[axis] = level} of a coordinate function, as curves on edges.
// The level must differ from every vertex value (the tests choose it so).
template <class TM>
std::vector<SMCG::Surface_curve<TM> > extract_contours(const TM& tm, int axis, double level)
{
  typedef boost::graph_traits<TM> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  auto vpm = get(CGAL::vertex_point, tm);
  auto value = [&](typename GT::vertex_descriptor v) { return get(vpm, v)[axis] - level; };
  auto crosses = [&](halfedge_descriptor h) {
    return (value(source(h, tm)) < 0) != (value(target(h, tm)) < 0);
  };
  auto point_on = [&](halfedge_descriptor h) {
    const double a = value(source(h, tm)), b = value(target(h, tm));
    return SMCG::Edge_point<TM>{h, a / (a - b)};
  };
  // Inside a face, the other crossed halfedge.
  auto other_crossing = [&](halfedge_descriptor h) {
    for(halfedge_descriptor g : CGAL::halfedges_around_face(h, tm))
      if(g != h && crosses(g)) return g;
    return h;
  };
  // Keyed by the smaller halfedge: Polyhedron_3 edge descriptors do not order consistently.
  std::set<halfedge_descriptor> visited;
  auto key = [&](halfedge_descriptor h) { return std::min(h, opposite(h, tm)); };
  std::vector<SMCG::Surface_curve<TM> > curves;
  auto trace = [&](halfedge_descriptor start) { // start: face halfedge, or border halfedge of an open curve
    SMCG::Surface_curve<TM> curve;
    halfedge_descriptor h = start;
    if(CGAL::is_border(h, tm)) h = opposite(h, tm);
    while(true)
    {
      visited.insert(key(h));
      curve.points.push_back(point_on(h));
      halfedge_descriptor g = other_crossing(h);
      halfedge_descriptor across = opposite(g, tm);
      if(CGAL::is_border(across, tm)) { visited.insert(key(g)); curve.points.push_back(point_on(g)); break; }
      if(key(across) == key(start)) { curve.is_closed = true; break; }
      h = across;
    }
    curves.push_back(curve);
  };
  for(halfedge_descriptor h : halfedges(tm))
    if(CGAL::is_border(h, tm) && crosses(h) && !visited.count(key(h))) trace(h);
  for(halfedge_descriptor h : halfedges(tm))
    if(!CGAL::is_border(h, tm) && crosses(h) && !visited.count(key(h))) trace(h);
  return curves;
}

// A level near `fraction` of the range of the coordinate, different from every vertex value.
template <class TM>
double pick_level(const TM& tm, int axis, double fraction)
{
  auto vpm = get(CGAL::vertex_point, tm);
  double lo = 1e300, hi = -1e300;
  std::set<double> values;
  for(auto v : vertices(tm)) { const double x = get(vpm, v)[axis]; lo = std::min(lo, x); hi = std::max(hi, x); values.insert(x); }
  double level = lo + fraction * (hi - lo);
  auto it = values.lower_bound(level);
  if(it != values.end() && it != values.begin())
  {
    const double up = *it, down = *std::prev(it);
    level = 0.5 * (up + down) + 0.1234567 * (up - down) * 0.5;
  }
  return level;
}

template <class TM>
double minimum_face_angle(const TM& tm, typename boost::graph_traits<TM>::face_descriptor f)
{
  auto vpm = get(CGAL::vertex_point, tm);
  std::vector<std::array<double, 3> > p;
  for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    p.push_back(SMCGI::surgery_detail::to_array(get(vpm, target(h, tm))));
  return SMCGI::surgery_detail::minimum_angle(p[0], p[1], p[2]);
}

template <class TM>
double halfedge_length(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm)
{
  auto vpm = get(CGAL::vertex_point, tm);
  return std::sqrt(CGAL::squared_distance(get(vpm, source(h, tm)), get(vpm, target(h, tm))));
}

template <class TM>
struct Counting_visitor : SMCGI::Surgery_visitor_base<TM>
{
  typedef typename boost::graph_traits<TM>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TM>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TM>::face_descriptor face_descriptor;
  const TM* mesh = nullptr;
  std::size_t split_edges = 0, split_faces = 0, duplicated = 0;
  std::set<vertex_descriptor> new_vertices;
  std::map<face_descriptor, double> parent_angle; // the smallest angle of the input face a face lies in
  void after_split_edge(vertex_descriptor v, vertex_descriptor, vertex_descriptor, double t)
  {
    ++split_edges;
    new_vertices.insert(v);
    EXPECT_GT(t, 0.);
    EXPECT_LT(t, 1.);
  }
  void after_split_face(halfedge_descriptor h)
  {
    ++split_faces;
    if(mesh != nullptr) parent_angle[face(opposite(h, *mesh), *mesh)] = parent_angle.at(face(h, *mesh));
  }
  void after_vertex_duplicated(vertex_descriptor, vertex_descriptor) { ++duplicated; }
};

// Inserts the curves, cuts along them, and checks the invariants of the surgery.
template <class TM>
void insert_and_cut(TM& tm, const std::vector<SMCG::Surface_curve<TM> >& curves, const std::string& what)
{
  typedef boost::graph_traits<TM> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  SCOPED_TRACE(what);
  ASSERT_FALSE(curves.empty());
  const SMCG::Mesh_topology before = SMCG::compute_mesh_topology(tm);
  const double area_before = PMP::area(tm);
  double input_minimum_angle = 10.;
  for(face_descriptor f : faces(tm)) input_minimum_angle = std::min(input_minimum_angle, minimum_face_angle(tm, f));

  Counting_visitor<TM> visitor;
  visitor.mesh = &tm;
  for(face_descriptor f : faces(tm)) visitor.parent_angle[f] = minimum_face_angle(tm, f);
  SMCGI::Surgery_options options;
  auto chains = SMCGI::insert_curves(tm, curves, get(CGAL::vertex_point, tm), options, visitor);
  ASSERT_EQ(chains.size(), curves.size());
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(tm));
  EXPECT_TRUE(CGAL::is_triangle_mesh(tm));
  EXPECT_NEAR(PMP::area(tm), area_before, 1e-9 * area_before);
  const SMCG::Mesh_topology inserted = SMCG::compute_mesh_topology(tm);
  EXPECT_EQ(inserted.euler_characteristic, before.euler_characteristic);
  EXPECT_EQ(inserted.boundaries, before.boundaries);

  std::size_t closed = 0, open = 0;
  std::vector<double> lengths;
  std::vector<halfedge_descriptor> cut_halfedges;
  for(std::size_t c = 0; c < chains.size(); ++c)
  {
    const auto& chain = chains[c];
    ASSERT_FALSE(chain.empty());
    double length = 0.;
    for(std::size_t i = 0; i < chain.size(); ++i)
    {
      length += halfedge_length(chain[i], tm);
      if(i + 1 < chain.size()) { EXPECT_EQ(target(chain[i], tm), source(chain[i + 1], tm)); }
      cut_halfedges.push_back(chain[i]);
    }
    if(curves[c].is_closed) { ++closed; EXPECT_EQ(target(chain.back(), tm), source(chain.front(), tm)); }
    else
    {
      ++open;
      EXPECT_TRUE(CGAL::is_border(source(chain.front(), tm), tm));
      EXPECT_TRUE(CGAL::is_border(target(chain.back(), tm), tm));
    }
    lengths.push_back(length);
  }
  // The new triangles along the curves are not slivers.
  double new_minimum_angle = 10.;
  std::set<face_descriptor> near;
  for(halfedge_descriptor h : cut_halfedges)
  {
    if(!CGAL::is_border(h, tm)) near.insert(face(h, tm));
    if(!CGAL::is_border(opposite(h, tm), tm)) near.insert(face(opposite(h, tm), tm));
  }
  // No degenerate triangle, and few thin ones (smallest angle under snap_tolerance / 4 times that of
  // the input face they lie in): thin triangles remain only where snapping was refused
  // (it would have made curves touch) or where a crossing lies just beyond the tolerance.
  std::size_t thin = 0;
  for(face_descriptor f : near)
  {
    const double a = minimum_face_angle(tm, f);
    new_minimum_angle = std::min(new_minimum_angle, a);
    if(a < 0.25 * options.snap_tolerance * visitor.parent_angle.at(f)) ++thin;
  }
  EXPECT_GT(new_minimum_angle, std::min(0.3 * input_minimum_angle, 0.002))
    << "input minimum angle " << input_minimum_angle;
  EXPECT_LE(thin, std::max<std::size_t>(2, near.size() / 50)) << thin << " thin among " << near.size();

  // The faces on the far side of each curve edge, to find the second side after the cut;
  // cut_along_edges keeps the face of halfedge(e): orient each chain halfedge that way.
  std::vector<std::vector<face_descriptor> > far_faces(chains.size());
  for(std::size_t c = 0; c < chains.size(); ++c)
    for(halfedge_descriptor& h : chains[c])
    {
      h = halfedge(edge(h, tm), tm);
      far_faces[c].push_back(face(opposite(h, tm), tm));
    }

  std::vector<typename GT::edge_descriptor> edges_to_cut;
  for(halfedge_descriptor h : cut_halfedges) edges_to_cut.push_back(edge(h, tm));
  SMCGI::cut_along_edges(tm, edges_to_cut, get(CGAL::vertex_point, tm), visitor);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(tm));
  EXPECT_TRUE(CGAL::is_triangle_mesh(tm));
  EXPECT_NEAR(PMP::area(tm), area_before, 1e-9 * area_before);
  const SMCG::Mesh_topology after = SMCG::compute_mesh_topology(tm);
  EXPECT_EQ(after.euler_characteristic, before.euler_characteristic + long(open));
  if(open == 0) { EXPECT_EQ(after.boundaries, before.boundaries + 2 * closed); }

  // Both sides of every curve have its length; each side of a closed curve is a whole border cycle.
  auto vpm = get(CGAL::vertex_point, tm);
  for(std::size_t c = 0; c < chains.size(); ++c)
  {
    double first_side = 0., second_side = 0.;
    for(std::size_t i = 0; i < chains[c].size(); ++i)
    {
      const halfedge_descriptor h = chains[c][i];
      EXPECT_TRUE(CGAL::is_border(opposite(h, tm), tm));
      first_side += halfedge_length(h, tm);
      // In the far face, the halfedge now on the border with the same end points.
      bool found = false;
      for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(far_faces[c][i], tm), tm))
        if(CGAL::is_border(opposite(g, tm), tm) &&
           get(vpm, source(g, tm)) == get(vpm, target(h, tm)) &&
           get(vpm, target(g, tm)) == get(vpm, source(h, tm)))
        { second_side += halfedge_length(g, tm); found = true; break; }
      EXPECT_TRUE(found);
    }
    EXPECT_NEAR(first_side, lengths[c], 1e-12 * lengths[c]);
    EXPECT_NEAR(second_side, lengths[c], 1e-12 * lengths[c]);
    if(curves[c].is_closed)
    {
      std::size_t cycle = 0;
      for(halfedge_descriptor b : CGAL::halfedges_around_face(opposite(chains[c][0], tm), tm)) { (void)b; ++cycle; }
      EXPECT_EQ(cycle, chains[c].size());
    }
  }
}

template <class TM>
class Mesh_surgery_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(Mesh_surgery_typed, Mesh_types);

// One meridian of a generated torus: closed, non-separating.
TYPED_TEST(Mesh_surgery_typed, ClosedMeridianOfGeneratedTorus)
{
  TypeParam tm = convert<TypeParam>(generate_surface(1, 0, 6));
  auto curves = extract_contours(tm, 0, pick_level(tm, 0, 0.5));
  ASSERT_EQ(curves.size(), 2u);
  for(const auto& c : curves) ASSERT_TRUE(c.is_closed);
  curves.resize(1);
  insert_and_cut(tm, curves, "torus meridian");
  const SMCG::Mesh_topology t = SMCG::compute_mesh_topology(tm);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.boundaries, 2u);
}

// Every contour of several levels at once, two of them close together so that edges carry
// points of several curves and the snapping rules meet each other.
TYPED_TEST(Mesh_surgery_typed, SeveralLevelsAtOnceOnGeneratedGenus3)
{
  TypeParam tm = convert<TypeParam>(generate_surface(3, 0, 5));
  std::vector<SMCG::Surface_curve<TypeParam> > curves;
  for(double fraction : {0.2, 0.24, 0.5, 0.77})
    for(const auto& c : extract_contours(tm, 0, pick_level(tm, 0, fraction))) curves.push_back(c);
  insert_and_cut(tm, curves, "genus 3, four levels");
  EXPECT_EQ(SMCG::compute_mesh_topology(tm).genus, 0);
}

// Open contours ending on the boundary of a generated mesh with holes.
TYPED_TEST(Mesh_surgery_typed, OpenContoursOnBorderedMesh)
{
  TypeParam tm = convert<TypeParam>(generate_surface(2, 3, 8));
  auto all = extract_contours(tm, 0, pick_level(tm, 0, 0.1));
  std::vector<SMCG::Surface_curve<TypeParam> > open;
  for(const auto& c : all) if(!c.is_closed) open.push_back(c);
  ASSERT_FALSE(open.empty());
  insert_and_cut(tm, open, "open contours");
}

// Real meshes of CGAL's data set: closed (eight: genus 2) and with boundaries (elephant-with-holes).
TYPED_TEST(Mesh_surgery_typed, RealMeshes)
{
  for(const std::string name : {"eight.off", "elephant-with-holes.off", "knot1.off", "couplingdown.off"})
  {
    TypeParam tm;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), tm)) << name;
    for(int axis = 0; axis < 3; ++axis)
    {
      TypeParam copy;
      CGAL::copy_face_graph(tm, copy); // curves must refer to the mesh they are inserted into
      auto curves = extract_contours(copy, axis, pick_level(copy, axis, 0.45));
      ASSERT_FALSE(curves.empty());
      insert_and_cut(copy, curves, name + " axis " + std::to_string(axis));
    }
  }
}

// Snapping: a contour through a level just above the vertex values of a generated grid, so every
// crossing is near a vertex; the curve must stay simple and the triangles fat.
TYPED_TEST(Mesh_surgery_typed, SnappingNearVertices)
{
  TypeParam tm = convert<TypeParam>(generate_surface(1, 0, 4));
  auto vpm = get(CGAL::vertex_point, tm);
  std::vector<double> xs;
  for(auto v : vertices(tm)) xs.push_back(get(vpm, v)[0]);
  std::sort(xs.begin(), xs.end());
  const double level = xs[xs.size() / 2] + 1e-4;
  auto curves = extract_contours(tm, 0, level);
  ASSERT_FALSE(curves.empty());
  insert_and_cut(tm, curves, "near vertices");
}

// Cutting along a tree of edges with a branching: one new boundary, Euler characteristic - 1.
// Moving vertices onto the curve (Surgery_options::move_tolerance): contours of a coordinate
// function on real meshes, inserted with snaps only and with moves. With moves, no more of the
// inserted vertices leave the level set than with snaps, nor by more in sum (a moved vertex sits at
// its crossing, a snapped one off the curve), no more faces along the curves have an angle under 5 degrees, every moved vertex is one
// the visitor was told about and lies where it said, and the mesh stays a valid triangle mesh of
// the same topology and area (only vertices of flat parts move). Real meshes with flat parts.
template <class TM>
struct Moving_visitor : SMCGI::Surgery_visitor_base<TM>
{
  typedef typename boost::graph_traits<TM>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TM>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::property_traits<typename boost::property_map<TM, CGAL::vertex_point_t>::type>::value_type Point;
  const TM* mesh = nullptr;
  std::map<vertex_descriptor, Point> moved;
  void before_vertex_move(vertex_descriptor v, halfedge_descriptor e, double t)
  {
    auto vpm = get(CGAL::vertex_point, *mesh);
    EXPECT_TRUE(source(e, *mesh) == v || target(e, *mesh) == v);
    EXPECT_FALSE(CGAL::is_border(v, *mesh));
    moved[v] = CGAL::barycenter(get(vpm, source(e, *mesh)), 1. - t, get(vpm, target(e, *mesh)), t);
  }
};

TYPED_TEST(Mesh_surgery_typed, MovingVerticesOntoTheCurveKeepsItsShape)
{
  std::size_t total_moves = 0, off_level[2] = {0, 0}, under_5[2] = {0, 0};
  double deviation[2] = {0., 0.}; // summed distance of the inserted vertices to the level
  for(const std::string name : {"rotor.off", "pinion.off", "fandisk.off"})
  {
    TypeParam tm;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), tm)) << name;
    const SMCG::Mesh_topology before = SMCG::compute_mesh_topology(tm);
    const double area_before = PMP::area(tm);
    for(int axis = 0; axis < 3; ++axis)
    {
      for(int move = 0; move < 2; ++move)
      {
        SCOPED_TRACE(name + " axis " + std::to_string(axis) + (move ? " moves" : " snaps"));
        TypeParam copy;
        CGAL::copy_face_graph(tm, copy);
        const double level = pick_level(copy, axis, 0.45);
        auto curves = extract_contours(copy, axis, level);
        ASSERT_FALSE(curves.empty());
        SMCGI::Surgery_options options;
        options.move_tolerance = move ? 0.15 : 0.;
        Moving_visitor<TypeParam> visitor;
        visitor.mesh = &copy;
        auto chains = SMCGI::insert_curves(copy, curves, get(CGAL::vertex_point, copy), options, visitor);
        EXPECT_TRUE(CGAL::is_valid_polygon_mesh(copy));
        EXPECT_TRUE(CGAL::is_triangle_mesh(copy));
        const SMCG::Mesh_topology after = SMCG::compute_mesh_topology(copy);
        EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
        EXPECT_EQ(after.boundaries, before.boundaries);
        EXPECT_NEAR(PMP::area(copy), area_before, 1e-9 * area_before);
        if(!move) { EXPECT_TRUE(visitor.moved.empty()); }
        auto vpm = get(CGAL::vertex_point, copy);
        for(const auto& entry : visitor.moved)
          EXPECT_LT(CGAL::squared_distance(get(vpm, entry.first), entry.second), 1e-20 * area_before);
        total_moves += visitor.moved.size();
        std::set<typename boost::graph_traits<TypeParam>::face_descriptor> near;
        for(const auto& chain : chains)
          for(auto h : chain)
          {
            if(std::abs(get(vpm, target(h, copy))[axis] - level) > 1e-9 * std::sqrt(area_before)) ++off_level[move];
            deviation[move] += std::abs(get(vpm, target(h, copy))[axis] - level);
            if(!CGAL::is_border(h, copy)) near.insert(face(h, copy));
            if(!CGAL::is_border(opposite(h, copy), copy)) near.insert(face(opposite(h, copy), copy));
          }
        for(auto f : near) under_5[move] += minimum_face_angle(copy, f) < 5. * CGAL_PI / 180. ? 1 : 0;
      }
    }
  }
  EXPECT_GT(total_moves, 0u);
  EXPECT_LE(off_level[1], off_level[0]);
  EXPECT_LE(deviation[1], deviation[0]);
  EXPECT_LE(under_5[1], under_5[0]);
}

// Moves on curved parts (Surgery_options::move_deviation): contours of a coordinate function on
// curved real meshes, inserted with flat moves only and with moves that may bend the surface by 5%
// of the shortest edge at the vertex. Each moved vertex's old position lies within that bound of the new
// surface (an AABB tree of the result, independent of the surgery's own estimate), the mesh keeps
// its topology and nearly its area, no more faces along the curves have an angle under 5 degrees,
// and some vertex moves where the flat rule moves none.
TYPED_TEST(Mesh_surgery_typed, CurvedMovesStayWithinTheirDeviation)
{
  typedef boost::graph_traits<TypeParam> GT;
  typedef CGAL::Simple_cartesian<double> K;
  typedef std::vector<K::Triangle_3> Triangles;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, typename Triangles::iterator> > > Tree;
  const double deviation = 0.05;
  std::size_t moves[2] = {0, 0}, under_5[2] = {0, 0};
  for(const std::string name : {"elephant.off", "knot1.off"})
  {
    TypeParam tm;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), tm)) << name;
    const SMCG::Mesh_topology before = SMCG::compute_mesh_topology(tm);
    const double area_before = PMP::area(tm);
    for(int axis = 0; axis < 3; ++axis)
      for(int curved = 0; curved < 2; ++curved)
      {
        SCOPED_TRACE(name + " axis " + std::to_string(axis) + (curved ? " curved moves" : " flat moves"));
        TypeParam copy;
        CGAL::copy_face_graph(tm, copy);
        // Shortest edge at each vertex, before any move.
        auto vpm = get(CGAL::vertex_point, copy);
        std::map<typename GT::vertex_descriptor, double> star_size;
        for(auto h : halfedges(copy))
        {
          const double length = std::sqrt(CGAL::squared_distance(get(vpm, source(h, copy)), get(vpm, target(h, copy))));
          auto inserted = star_size.insert(std::make_pair(target(h, copy), length));
          if(!inserted.second) inserted.first->second = std::min(inserted.first->second, length);
        }
        std::map<typename GT::vertex_descriptor, typename Moving_visitor<TypeParam>::Point> old_position;
        for(auto v : vertices(copy)) old_position[v] = get(vpm, v);
        const double level = pick_level(copy, axis, 0.45);
        auto curves = extract_contours(copy, axis, level);
        ASSERT_FALSE(curves.empty());
        SMCGI::Surgery_options options;
        options.move_tolerance = 0.15;
        options.move_deviation = curved ? deviation : 0.;
        Moving_visitor<TypeParam> visitor;
        visitor.mesh = &copy;
        auto chains = SMCGI::insert_curves(copy, curves, vpm, options, visitor);
        EXPECT_TRUE(CGAL::is_valid_polygon_mesh(copy));
        EXPECT_TRUE(CGAL::is_triangle_mesh(copy));
        const SMCG::Mesh_topology after = SMCG::compute_mesh_topology(copy);
        EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
        EXPECT_EQ(after.boundaries, before.boundaries);
        EXPECT_NEAR(PMP::area(copy), area_before, 1e-3 * area_before);
        Triangles triangles;
        for(auto f : faces(copy))
        {
          auto h = halfedge(f, copy);
          auto p = [&](typename GT::halfedge_descriptor g) {
            const auto q = get(vpm, target(g, copy));
            return K::Point_3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
          };
          triangles.emplace_back(p(h), p(next(h, copy)), p(next(next(h, copy), copy)));
        }
        Tree tree(triangles.begin(), triangles.end());
        for(const auto& entry : visitor.moved)
        {
          const auto q = old_position[entry.first];
          const K::Point_3 old_point(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
          EXPECT_LE(std::sqrt(tree.squared_distance(old_point)), (curved ? deviation : 1e-9) * star_size[entry.first] * 1.0001);
        }
        moves[curved] += visitor.moved.size();
        std::set<typename GT::face_descriptor> near;
        for(const auto& chain : chains)
          for(auto h : chain)
          {
            if(!CGAL::is_border(h, copy)) near.insert(face(h, copy));
            if(!CGAL::is_border(opposite(h, copy), copy)) near.insert(face(opposite(h, copy), copy));
          }
        for(auto f : near) under_5[curved] += minimum_face_angle(copy, f) < 5. * CGAL_PI / 180. ? 1 : 0;
      }
  }
  EXPECT_GT(moves[1], moves[0]);
  EXPECT_LE(under_5[1], under_5[0]);
}

TYPED_TEST(Mesh_surgery_typed, CutAlongTree)
{
  typedef boost::graph_traits<TypeParam> GT;
  TypeParam tm = convert<TypeParam>(generate_surface(2, 0, 4));
  const SMCG::Mesh_topology before = SMCG::compute_mesh_topology(tm);
  // A tree: a vertex, three of its edges, and one more edge at the end of the first.
  typename GT::vertex_descriptor v = *std::next(vertices(tm).begin(), 17);
  std::vector<typename GT::edge_descriptor> tree;
  std::vector<typename GT::halfedge_descriptor> out;
  for(auto h : CGAL::halfedges_around_source(v, tm)) out.push_back(h);
  ASSERT_GE(out.size(), 5u);
  tree.push_back(edge(out[0], tm));
  tree.push_back(edge(out[2], tm));
  tree.push_back(edge(out[4 % out.size()], tm));
  // Continue from target(out[0]) away from v.
  auto w = target(out[0], tm);
  for(auto h : CGAL::halfedges_around_source(w, tm))
  {
    auto u = target(h, tm);
    bool adjacent_to_v = CGAL::halfedge(u, v, tm).second || u == v;
    if(!adjacent_to_v) { tree.push_back(edge(h, tm)); break; }
  }
  ASSERT_EQ(tree.size(), 4u);
  Counting_visitor<TypeParam> visitor;
  SMCGI::cut_along_edges(tm, tree, get(CGAL::vertex_point, tm), visitor);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(tm));
  const SMCG::Mesh_topology after = SMCG::compute_mesh_topology(tm);
  EXPECT_EQ(after.euler_characteristic, before.euler_characteristic - 1);
  EXPECT_EQ(after.boundaries, before.boundaries + 1);
  EXPECT_EQ(after.genus, before.genus);
  EXPECT_EQ(visitor.duplicated, 3u); // degrees 3, 2, 1, 1, 1: (3-1) + (2-1)
}

// Open curves that share an end vertex (the link paths through a source point): rejected by
// default, inserted side by side with `open_curves_may_share_ends`, each from v across the edge
// opposite v in one of its faces to the far corner beyond; cut open, they are one slit through v.
TYPED_TEST(Mesh_surgery_typed, OpenCurvesMayShareAnEnd)
{
  typedef boost::graph_traits<TypeParam> GT;
  TypeParam tm = convert<TypeParam>(generate_surface(2, 0, 4));
  const SMCG::Mesh_topology before = SMCG::compute_mesh_topology(tm);
  typename GT::vertex_descriptor v = GT::null_vertex();
  for(auto u : vertices(tm))
    if(degree(u, tm) >= 6) { v = u; break; }
  ASSERT_NE(v, GT::null_vertex());
  std::vector<typename GT::halfedge_descriptor> corners; // target v, one per face
  for(auto h : CGAL::halfedges_around_target(v, tm)) corners.push_back(h);
  std::vector<SMCG::Surface_curve<TypeParam> > curves;
  std::set<typename GT::vertex_descriptor> ends;
  for(std::size_t k : {std::size_t(0), std::size_t(3)})
  {
    const auto h = corners[k];
    const auto across = next(next(h, tm), tm); // the edge opposite v
    SMCG::Surface_curve<TypeParam> curve;
    curve.points.push_back(SMCG::Edge_point<TypeParam>{h, 1.});
    curve.points.push_back(SMCG::Edge_point<TypeParam>{across, 0.5});
    const auto beyond = next(opposite(across, tm), tm); // to the far corner of the face beyond
    curve.points.push_back(SMCG::Edge_point<TypeParam>{beyond, 1.});
    ends.insert(target(beyond, tm));
    curves.push_back(curve);
  }
  ASSERT_EQ(ends.size(), 2u);
  Counting_visitor<TypeParam> visitor;
  SMCGI::Surgery_options options;
  EXPECT_THROW(SMCGI::insert_curves(tm, curves, get(CGAL::vertex_point, tm), options, visitor), std::invalid_argument);
  options.open_curves_may_share_ends = true;
  const auto chains = SMCGI::insert_curves(tm, curves, get(CGAL::vertex_point, tm), options, visitor);
  ASSERT_EQ(chains.size(), 2u);
  std::vector<typename GT::edge_descriptor> slit;
  for(const auto& chain : chains)
  {
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(source(chain.front(), tm), v);
    for(auto h : chain) slit.push_back(edge(h, tm));
  }
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(tm));
  SMCGI::cut_along_edges(tm, slit, get(CGAL::vertex_point, tm), visitor);
  const SMCG::Mesh_topology after = SMCG::compute_mesh_topology(tm);
  EXPECT_EQ(after.euler_characteristic, before.euler_characteristic - 1);
  EXPECT_EQ(after.boundaries, before.boundaries + 1);
  EXPECT_EQ(after.genus, before.genus);
}

// Bad input is reported, not silently accepted.
TYPED_TEST(Mesh_surgery_typed, TouchingCurvesAreRejected)
{
  TypeParam tm = convert<TypeParam>(generate_surface(1, 0, 4));
  auto curves = extract_contours(tm, 0, pick_level(tm, 0, 0.5));
  ASSERT_GE(curves.size(), 1u);
  curves.push_back(curves[0]); // the same curve twice
  Counting_visitor<TypeParam> visitor;
  EXPECT_THROW(SMCGI::insert_curves(tm, curves, get(CGAL::vertex_point, tm), SMCGI::Surgery_options(), visitor),
               std::invalid_argument);
}

} // namespace
