// Tests of Handle_cutter.h: the g handle cuts along meridian iso-contours (section 2.1), on every
// mesh of CGAL's data set of genus >= 1 that the topology check accepts and on generated meshes of
// genus 1..12 with 0..4 boundaries, with Surface_mesh and Polyhedron_3.

#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace PMP = CGAL::Polygon_mesh_processing;
using namespace Surface_mesh_cut_graph_test;

namespace {

template <class TM>
using Height_map = typename boost::property_map<TM, CGAL::dynamic_vertex_property_t<double> >::const_type;

// Height along the longest side of the bounding box (the tests do not depend on scalar_functions.h).
template <class TM>
Height_map<TM> height(const TM& tm)
{
  Height_map<TM> f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto vpm = get(CGAL::vertex_point, tm);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(auto v : vertices(tm))
    for(int i = 0; i < 3; ++i) { lo[i] = std::min(lo[i], get(vpm, v)[i]); hi[i] = std::max(hi[i], get(vpm, v)[i]); }
  int axis = 0;
  for(int i = 1; i < 3; ++i) if(hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
  for(auto v : vertices(tm)) put(f, v, get(vpm, v)[axis]);
  return f;
}

// Checks the result of a handle cutter: M* connected, genus 0, boundary count matching the cuts,
// area preserved, both sides of every cut of the same length, every border halfedge labelled.
template <class TM, class Cutter>
void check_cutter(const Cutter& cutter, const SMCG::Mesh_topology& input, double input_area, const std::string& what)
{
  SCOPED_TRACE(what);
  const TM& m = cutter.mesh();
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  const SMCG::Mesh_topology t = SMCG::compute_mesh_topology(m);
  EXPECT_EQ(t.components, input.components); // each component stays connected
  for(long g : t.genus_per_component) EXPECT_EQ(g, 0);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.boundaries, cutter.expected_number_of_boundaries());
  std::size_t closed_lowering = 0, open_lowering = 0, merging = 0;
  for(const auto& cut : cutter.cuts())
  {
    if(cut.kind == SMCG::Handle_cut::merging) ++merging;
    else if(cut.is_closed) ++closed_lowering;
    else ++open_lowering;
  }
  EXPECT_EQ(long(closed_lowering + open_lowering), input.genus);
  EXPECT_EQ(t.boundaries, input.boundaries + 2 * closed_lowering + open_lowering - merging);
  if(open_lowering == 0 && merging == 0) { EXPECT_EQ(t.boundaries, 2 * std::size_t(input.genus) + input.boundaries); }
  const double area = PMP::area(m);
  EXPECT_NEAR(area, input_area, 1e-9 * input_area);

  // Both sides of every cut have the length of the cut; every border halfedge is labelled.
  auto vpm = get(CGAL::vertex_point, m);
  std::vector<std::array<double, 2> > sides(cutter.number_of_cuts(), {{0., 0.}});
  std::size_t unlabelled = 0, bad_partners = 0;
  for(auto h : halfedges(m))
  {
    if(!CGAL::is_border(h, m)) continue;
    const SMCG::Boundary_label label = cutter.label(h);
    if(!label.is_set()) { ++unlabelled; continue; }
    if(label.kind != SMCG::Boundary_label::meridian) continue;
    ASSERT_LT(label.index, sides.size());
    sides[label.index][label.is_reversed ? 1 : 0] +=
      std::sqrt(CGAL::squared_distance(get(vpm, source(h, m)), get(vpm, target(h, m))));
    const auto p = cutter.partner(h);
    if(p == boost::graph_traits<TM>::null_halfedge() || !CGAL::is_border(p, m) || cutter.label(p).index != label.index ||
       cutter.label(p).is_reversed == label.is_reversed)
      ++bad_partners;
  }
  EXPECT_EQ(unlabelled, 0u);
  EXPECT_EQ(bad_partners, 0u);
  for(std::size_t i = 0; i < sides.size(); ++i)
  {
    EXPECT_NEAR(sides[i][0], cutter.cuts()[i].length, 1e-9 * cutter.cuts()[i].length) << "cut " << i;
    EXPECT_NEAR(sides[i][1], cutter.cuts()[i].length, 1e-9 * cutter.cuts()[i].length) << "cut " << i;
  }
}

// Input locations: every vertex of M* maps back to a point of the input within rounding.
template <class TM, class Cutter>
void check_input_locations(const Cutter& cutter, const TM& input)
{
  std::vector<typename boost::graph_traits<TM>::vertex_descriptor> by_index(vertices(input).begin(), vertices(input).end());
  auto ivpm = get(CGAL::vertex_point, input);
  auto vpm = get(CGAL::vertex_point, cutter.mesh());
  double worst = 0.;
  for(auto v : vertices(cutter.mesh()))
  {
    const SMCG::Input_location loc = cutter.input_location(v);
    const auto& corners = cutter.input_face_vertices(loc.face);
    double p[3] = {0., 0., 0.}, sum = 0.;
    for(int c = 0; c < 3; ++c)
    {
      const auto q = get(ivpm, by_index[corners[c]]);
      for(int i = 0; i < 3; ++i) p[i] += loc.barycentric[c] * q[i];
      sum += loc.barycentric[c];
      EXPECT_GE(loc.barycentric[c], -1e-12);
    }
    EXPECT_NEAR(sum, 1., 1e-9);
    const auto r = get(vpm, v);
    worst = std::max(worst, std::sqrt((p[0] - r[0]) * (p[0] - r[0]) + (p[1] - r[1]) * (p[1] - r[1]) + (p[2] - r[2]) * (p[2] - r[2])));
  }
  EXPECT_LT(worst, 1e-9);
}

template <class TM>
void cut_and_check(const TM& tm, const std::string& what, SMCG::Handle_cutter_options options = SMCG::Handle_cutter_options(),
                   bool print = false)
{
  const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(tm);
  const double area = PMP::area(tm);
  auto f = height(tm);
  SMCG::Reeb_graph_2_manifold<TM, Height_map<TM> > reeb(tm, f);
  SMCG::Handle_cutter<TM, Height_map<TM> > cutter(reeb, options);
  check_cutter<TM>(cutter, input, area, what);
  check_input_locations(cutter, tm);
  if(print)
  {
    std::size_t merging = 0, open = 0;
    for(const auto& c : cutter.cuts()) { merging += c.kind == SMCG::Handle_cut::merging; open += !c.is_closed; }
    std::cout << "  " << what << ": V " << input.vertices << " g " << input.genus << " b " << input.boundaries
              << " -> cuts " << cutter.number_of_cuts() << " (open " << open << ", merging " << merging
              << ", rebuilds " << cutter.number_of_rebuilds() << "), M* b " << cutter.result_topology().boundaries
              << " g " << cutter.result_topology().genus << "\n";
  }
}

// The contour nodes of the path of degree-2 contour nodes through contour node `start`, from one end.
template <class ReebGraph>
std::vector<std::size_t> contour_path(const ReebGraph& reeb, std::size_t start)
{
  auto is_inner = [&](std::size_t n) { return reeb.node(n).has_contour && reeb.node(n).degree == 2; };
  auto neighbours = [&](std::size_t n) {
    std::vector<std::size_t> result;
    for(const auto& arc : reeb.arcs())
      if(arc.source == n) result.push_back(arc.target);
      else if(arc.target == n) result.push_back(arc.source);
    return result;
  };
  std::vector<std::size_t> sides[2];
  const std::vector<std::size_t> first = neighbours(start);
  for(std::size_t s = 0; s < first.size() && s < 2; ++s)
  {
    std::size_t previous = start, current = first[s];
    while(current != start && is_inner(current))
    {
      sides[s].push_back(current);
      const std::vector<std::size_t> next = neighbours(current);
      const std::size_t following = next[0] == previous ? next[1] : next[0];
      previous = current;
      current = following;
    }
  }
  std::vector<std::size_t> path(sides[0].rbegin(), sides[0].rend());
  path.push_back(start);
  path.insert(path.end(), sides[1].begin(), sides[1].end());
  return path;
}

template <class TM>
class Handle_cutter_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(Handle_cutter_typed, Mesh_types);

// Generated meshes, genus 1..12 with 0..4 boundaries (all of them on Surface_mesh, a selection on
// Polyhedron_3 to keep the run time moderate).
TYPED_TEST(Handle_cutter_typed, GeneratedMeshes)
{
  const bool all = std::is_same<TypeParam, Surface_mesh>::value;
  for(int genus = 1; genus <= 12; ++genus)
    for(int boundaries = 0; boundaries <= 4; ++boundaries)
    {
      if(!all && (genus % 4 != 1 || boundaries % 2 != 0)) continue;
      const TypeParam tm = convert<TypeParam>(generate_surface(genus, boundaries, 4));
      cut_and_check(tm, "generated g " + std::to_string(genus) + " b " + std::to_string(boundaries),
                    SMCG::Handle_cutter_options(), all && boundaries > 0);
    }
}

// The three choices of meridian give valid results, and they are reported.
TYPED_TEST(Handle_cutter_typed, MeridianChoices)
{
  const TypeParam tm = convert<TypeParam>(generate_surface(3, 1, 5));
  for(SMCG::Meridian_choice choice : {SMCG::Meridian_choice::shortest, SMCG::Meridian_choice::sliced_shortest,
                                      SMCG::Meridian_choice::middle, SMCG::Meridian_choice::index})
  {
    SMCG::Handle_cutter_options options;
    options.meridian = choice;
    options.meridian_index = 1;
    cut_and_check(tm, "choice " + SMCG::to_string(choice), options);
    auto f = height(tm);
    SMCG::Reeb_graph_2_manifold<TypeParam, Height_map<TypeParam> > reeb(tm, f);
    SMCG::Handle_cutter<TypeParam, Height_map<TypeParam> > cutter(reeb, options);
    ASSERT_FALSE(cutter.cuts().empty());
    for(const auto& cut : cutter.cuts())
    {
      EXPECT_EQ(cut.choice, choice);
      if(cut.round != 0) continue; // a rebuilt Reeb graph: its nodes are not `reeb`'s
      // The path of contour nodes through the cut's node, in the order of either end.
      const std::vector<std::size_t> path = contour_path(reeb, cut.reeb_node);
      ASSERT_EQ(path.size(), cut.path_size);
      ASSERT_LT(cut.path_position, path.size());
      const bool forward = path[cut.path_position] == cut.reeb_node;
      EXPECT_TRUE(forward || path[path.size() - 1 - cut.path_position] == cut.reeb_node);
      double shortest = std::numeric_limits<double>::infinity();
      for(std::size_t n : path) shortest = std::min(shortest, reeb.node(n).length);
      const double inserted = cut.length, sliced = reeb.node(cut.reeb_node).length;
      switch(choice)
      {
        case SMCG::Meridian_choice::sliced_shortest: // the shortest node, inserted (snapping moves it a little)
          EXPECT_EQ(cut.level, reeb.node(cut.reeb_node).level);
          EXPECT_EQ(sliced, shortest);
          EXPECT_NEAR(inserted, sliced, 0.05 * sliced);
          break;
        case SMCG::Meridian_choice::shortest: // never longer than the shortest node
          EXPECT_EQ(sliced, shortest);
          EXPECT_LE(inserted, 1.05 * shortest);
          break;
        case SMCG::Meridian_choice::middle:
          EXPECT_EQ(cut.path_position, path.size() / 2);
          break;
        default:
          EXPECT_EQ(cut.path_position, std::min<std::size_t>(1, path.size() - 1));
      }
    }
  }
}

// A torus about the z axis (radius `R`, tube radius `r` times `thinning(a)` at the angle a around
// the axis), `u` steps around the axis and `v` around the tube, rotated by a fraction of a step so
// that no vertex lies on the plane x = 0. `reversed`: the same mesh with its vertices and faces
// stored in the opposite order.
template <class Thinning>
Surface_mesh torus(double R, double r, int u, int v, const Thinning& thinning, bool reversed = false)
{
  Surface_mesh tm;
  const double pi = std::acos(-1.);
  std::vector<Point_3> points;
  for(int i = 0; i < u; ++i)
    for(int j = 0; j < v; ++j)
    {
      const double a = 2. * pi * (i + 0.37) / u, b = 2. * pi * j / v, t = r * thinning(a);
      points.push_back(Point_3((R + t * std::cos(b)) * std::cos(a), (R + t * std::cos(b)) * std::sin(a), t * std::sin(b)));
    }
  std::vector<Surface_mesh::Vertex_index> index(points.size());
  for(std::size_t k = 0; k < points.size(); ++k)
  {
    const std::size_t n = reversed ? points.size() - 1 - k : k;
    index[n] = tm.add_vertex(points[n]);
  }
  std::vector<std::array<Surface_mesh::Vertex_index, 3> > faces;
  for(int i = 0; i < u; ++i)
    for(int j = 0; j < v; ++j)
    {
      const auto p = index[i * v + j], q = index[((i + 1) % u) * v + j];
      const auto p1 = index[i * v + (j + 1) % v], q1 = index[((i + 1) % u) * v + (j + 1) % v];
      faces.push_back({{p, q, q1}});
      faces.push_back({{p, q1, p1}});
    }
  if(reversed) std::reverse(faces.begin(), faces.end());
  for(const auto& f : faces) tm.add_face(f[0], f[1], f[2]);
  return tm;
}

inline Surface_mesh torus(double R, double r, int u, int v)
{
  return torus(R, r, u, v, [](double) { return 1.; });
}

// Which arc of a handle is cut is a matter of geometry, not of the order of the mesh's elements:
// with f = x on a torus whose tube is thinner where y > 0, the two arcs of the handle's loop are the
// halves y > 0 and y < 0 of the tube, and the meridian is on the thin one, whichever order the
// vertices and faces come in.
TEST(Handle_cutter, ThinArcIsCutWhateverTheVertexOrder)
{
  const double R = 1., r = 0.3;
  for(bool reversed : {false, true})
    for(double sign : {1., -1.})
    {
      SCOPED_TRACE(std::string(reversed ? "reversed" : "in order") + (sign > 0 ? ", thin where y > 0" : ", thin where y < 0"));
      const Surface_mesh tm = torus(R, r, 96, 24, [sign](double a) { return 1. - 0.3 * sign * std::sin(a); }, reversed);
      Height_map<Surface_mesh> f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
      for(auto w : vertices(tm)) put(f, w, tm.point(w).x());
      SMCG::Reeb_graph_2_manifold<Surface_mesh, Height_map<Surface_mesh> > reeb(tm, f, SMCG::Reeb_graph_options());
      SMCG::Handle_cutter<Surface_mesh, Height_map<Surface_mesh> > cutter(reeb, SMCG::Handle_cutter_options());
      ASSERT_EQ(cutter.cuts().size(), 1u);
      const Surface_mesh& m_star = cutter.mesh();
      double y = 0.;
      std::size_t n = 0;
      for(auto w : vertices(m_star))
        if(is_border(w, m_star)) { y += m_star.point(w).y(); ++n; }
      ASSERT_GT(n, 0u);
      EXPECT_GT(sign * y / double(n), 0.5 * R) << "the meridian is on the thick arc";
    }
}

// The level search of the shortest rule: with f = x on a torus about z, every contour of the arc
// through y > 0 is a plane section of the tube, and the shortest one is the tube's circle in the
// plane x = 0 (a polygon of v sides of radius r), which no sliced level meets. With levels at
// x = ±0.26 and ±0.78 the handle's path holds two contours, and the search runs between them; with
// levels at -1, -0.5 and 1 it holds one, and the search runs up to the saddles at x = ±0.7.
class Handle_cutter_meridian : public ::testing::TestWithParam<std::vector<double> > {};
INSTANTIATE_TEST_SUITE_P(Levels, Handle_cutter_meridian,
                         ::testing::Values(std::vector<double>{-0.78, -0.26, 0.26, 0.78},
                                           std::vector<double>{-1., -0.5, 1.}));

TEST_P(Handle_cutter_meridian, LevelSearchFindsTheShortestContour)
{
  const double R = 1., r = 0.3, pi = std::acos(-1.);
  const int u = 96, v = 32;
  const Surface_mesh tm = torus(R, r, u, v);
  Height_map<Surface_mesh> f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  for(auto w : vertices(tm)) put(f, w, tm.point(w).x());
  SMCG::Reeb_graph_options reeb_options;
  reeb_options.levels = GetParam();
  SMCG::Reeb_graph_2_manifold<Surface_mesh, Height_map<Surface_mesh> > reeb(tm, f, reeb_options);
  const double polygon = 2. * v * r * std::sin(pi / v);
  double searched_length = 0., sliced_length = 0.;
  for(bool search : {true, false})
  {
    SMCG::Handle_cutter_options options;
    options.meridian = search ? SMCG::Meridian_choice::shortest : SMCG::Meridian_choice::sliced_shortest;
    SMCG::Handle_cutter<Surface_mesh, Height_map<Surface_mesh> > cutter(reeb, options);
    ASSERT_EQ(cutter.cuts().size(), 1u);
    const SMCG::Handle_cut& cut = cutter.cuts().front();
    (search ? searched_length : sliced_length) = cut.length;
    EXPECT_EQ(cutter.result_topology().genus, 0);
    EXPECT_EQ(cutter.result_topology().boundaries, 2u);
    if(search)
    {
      EXPECT_NEAR(cut.level, 0., 0.02 * (R + r));
      EXPECT_NEAR(cut.length, polygon, 0.02 * polygon);
    }
    else
      EXPECT_GT(std::fabs(cut.level), 0.1); // a sliced level
  }
  EXPECT_LT(searched_length, 0.995 * sliced_length);
}

// In place: the caller's mesh becomes M*.
TYPED_TEST(Handle_cutter_typed, InPlace)
{
  TypeParam tm = convert<TypeParam>(generate_surface(2, 2, 4));
  const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(tm);
  const double area = PMP::area(tm);
  auto f = height(tm);
  SMCG::Reeb_graph_2_manifold<TypeParam, Height_map<TypeParam> > reeb(tm, f);
  SMCG::Handle_cutter<TypeParam, Height_map<TypeParam> > cutter(tm, reeb);
  EXPECT_EQ(&cutter.mesh(), &tm);
  check_cutter<TypeParam>(cutter, input, area, "in place");
  EXPECT_EQ(SMCG::compute_mesh_topology(tm).genus, 0);
}

// A Reeb graph that misses the handle (one level, no refinement): a clear error, not a wrong cut.
TYPED_TEST(Handle_cutter_typed, NoUsableContourIsAnError)
{
  const TypeParam tm = convert<TypeParam>(generate_surface(1, 0, 4));
  auto f = height(tm);
  double lo = 1e300;
  for(auto v : vertices(tm)) lo = std::min(lo, get(f, v));
  SMCG::Reeb_graph_options reeb_options;
  reeb_options.levels = {lo + 0.2};
  reeb_options.refine = false;
  SMCG::Reeb_graph_2_manifold<TypeParam, Height_map<TypeParam> > reeb(tm, f, reeb_options);
  ASSERT_EQ(reeb.number_of_loops(), 0u);
  typedef SMCG::Handle_cutter<TypeParam, Height_map<TypeParam> > Cutter;
  EXPECT_THROW(Cutter cutter(reeb), SMCG::No_handle_cut_error);
}

// Every mesh of CGAL's data set of genus >= 1 that the topology check accepts.
TEST(Handle_cutter_data_set, EveryMeshOfGenusAtLeastOne)
{
  std::set<std::string> done;
  std::map<std::string, std::string> reasons;
  for(const std::string& name : cgal_mesh_names())
  {
    Surface_mesh tm;
    if(!read_mesh(cgal_data_path(name), tm)) { reasons[name] = "unreadable"; continue; }
    // As the cut_graph program reads meshes: pinched vertices are split (one copy per fan), and
    // several components are allowed (each is cut on its own).
    PMP::duplicate_non_manifold_vertices(tm);
    const auto problems = SMCG::check_mesh(tm, false, 1);
    if(!problems.empty()) { reasons[name] = problems.front().message; continue; }
    if(SMCG::compute_mesh_topology(tm).genus < 1) { reasons[name] = "genus 0"; continue; }
    // Print why each mesh was left out, so the selection can be reviewed in the test log.
    cut_and_check(tm, name, SMCG::Handle_cutter_options(), true);
    done.insert(name);
  }
  for(const auto& r : reasons) std::cout << "  left out " << r.first << ": " << r.second << "\n";
  // boeing.off is named by the issue but has 122 components all of genus 0: it is cut (no cut to
  // make) in the test below.
  for(const char* required : {"couplingdown.off", "turbine.off", "cheese.off", "polygon_mesh.off",
                              "elephant-with-holes.off"})
    EXPECT_TRUE(done.count(required)) << required << " was not cut: " << reasons[required];
}

// Cut along edges (Handle_cutter_options::along_edges): every invariant of the contour cuts holds,
// and where every cut runs along edges, M* has the input's faces (nothing refined) and one more
// vertex per vertex of a closed cut. Generated surfaces must all be cut along edges; of the data
// set, the meshes are counted.
std::size_t cut_along_edges_and_check(const Surface_mesh& tm, const std::string& what)
{
  SMCG::Handle_cutter_options options;
  options.along_edges = true;
  const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(tm);
  auto f = height(tm);
  SMCG::Reeb_graph_2_manifold<Surface_mesh, Height_map<Surface_mesh> > reeb(tm, f);
  SMCG::Handle_cutter<Surface_mesh, Height_map<Surface_mesh> > cutter(reeb, options);
  check_cutter<Surface_mesh>(cutter, input, PMP::area(tm), what);
  check_input_locations(cutter, tm);
  std::size_t along = 0;
  for(const auto& cut : cutter.cuts()) along += cut.along_edges ? 1 : 0;
  if(along == cutter.number_of_cuts())
    EXPECT_EQ(num_faces(cutter.mesh()), num_faces(tm)) << what;
  else
    std::cout << "  " << what << ": " << along << " of " << cutter.number_of_cuts() << " handle cuts along edges\n";
  return along == cutter.number_of_cuts() ? 1 : 0;
}

TEST(Handle_cutter, AlongEdgesLeavesTheFacesOfGeneratedSurfaces)
{
  for(int genus = 1; genus <= 6; ++genus)
    for(int boundaries = 0; boundaries <= 4; ++boundaries)
    {
      const std::string what = "generated g " + std::to_string(genus) + " b " + std::to_string(boundaries);
      EXPECT_EQ(cut_along_edges_and_check(generate_surface(genus, boundaries, 4), what), 1u) << what;
    }
}

TEST(Handle_cutter_data_set, AlongEdgesOnEveryMeshOfGenusAtLeastOne)
{
  std::size_t meshes = 0, along = 0;
  for(const std::string& name : cgal_mesh_names())
  {
    Surface_mesh tm;
    if(!read_mesh(cgal_data_path(name), tm)) continue;
    PMP::duplicate_non_manifold_vertices(tm);
    if(!SMCG::check_mesh(tm, false, 1).empty() || SMCG::compute_mesh_topology(tm).genus < 1) continue;
    ++meshes;
    along += cut_along_edges_and_check(tm, name);
  }
  std::cout << "  " << along << " of " << meshes << " meshes cut along edges only\n";
  EXPECT_GE(4 * along, 3 * meshes); // at least three quarters
}

// The faces of M* with a corner on a meridian: their smallest angle (degrees) and how many have
// one under 5 degrees; and the fewest edges on one side of an open meridian.
struct Meridian_faces { double smallest_angle = 180.; std::size_t under_5 = 0, fewest_open_side_edges = 0; };

template <class Cutter>
Meridian_faces meridian_faces(const Cutter& cutter)
{
  const Surface_mesh& m = cutter.mesh();
  auto vpm = get(CGAL::vertex_point, m);
  std::set<Surface_mesh::Vertex_index> on_meridian;
  std::map<std::pair<std::size_t, bool>, std::size_t> side_edges;
  for(auto h : halfedges(m))
    if(CGAL::is_border(h, m) && cutter.label(h).kind == SMCG::Boundary_label::meridian)
    {
      on_meridian.insert(source(h, m));
      on_meridian.insert(target(h, m));
      ++side_edges[{cutter.label(h).index, cutter.label(h).is_reversed}];
    }
  Meridian_faces result;
  result.fewest_open_side_edges = std::numeric_limits<std::size_t>::max();
  for(const auto& entry : side_edges)
    if(!cutter.cuts()[entry.first.first].is_closed)
      result.fewest_open_side_edges = (std::min)(result.fewest_open_side_edges, entry.second);
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    const auto a = source(h, m), b = target(h, m), c = target(next(h, m), m);
    if(!on_meridian.count(a) && !on_meridian.count(b) && !on_meridian.count(c)) continue;
    const Point_3 p[3] = {get(vpm, a), get(vpm, b), get(vpm, c)};
    double smallest = 180.;
    for(int k = 0; k < 3; ++k)
      smallest = (std::min)(smallest, CGAL::approximate_angle(p[(k + 1) % 3], p[k], p[(k + 2) % 3]));
    result.smallest_angle = (std::min)(result.smallest_angle, smallest);
    result.under_5 += smallest < 5. ? 1 : 0;
  }
  return result;
}

// A run of crossings near a vertex that the meridian passes through anyway snaps whole (up to
// `vertex_move_tolerance`), so no kink and no sliver is left beside it: never a thinner face along
// the meridians than with snaps within `snap_tolerance` only, fewer thin faces overall, and a
// meridian between two boundaries (b9_mesh) keeps a vertex inside each side.
TEST(Handle_cutter_data_set, PinnedSnapsLeaveNoSliversBesideTheMeridians)
{
  std::size_t under_5[2] = {0, 0};
  bool some_open = false;
  for(const std::string name : {"eight.off", "elephant.off", "knot1.off", "b9_mesh.off"})
  {
    SCOPED_TRACE(name);
    Surface_mesh tm;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), tm));
    const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(tm);
    auto f = height(tm);
    SMCG::Reeb_graph_2_manifold<Surface_mesh, Height_map<Surface_mesh> > reeb(tm, f);
    Meridian_faces measured[2];
    for(int pinned = 0; pinned < 2; ++pinned)
    {
      SMCG::Handle_cutter_options options;
      options.vertex_move_tolerance = pinned ? SMCG::default_move_tolerance : 0.;
      SMCG::Handle_cutter<Surface_mesh, Height_map<Surface_mesh> > cutter(reeb, options);
      check_cutter<Surface_mesh>(cutter, input, PMP::area(tm), name + (pinned ? " pinned" : " snaps only"));
      measured[pinned] = meridian_faces(cutter);
      under_5[pinned] += measured[pinned].under_5;
      if(measured[pinned].fewest_open_side_edges != std::numeric_limits<std::size_t>::max())
      {
        some_open = true;
        EXPECT_GE(measured[pinned].fewest_open_side_edges, 2u);
      }
    }
    std::cout << "  " << name << ": smallest angle at the meridians " << measured[0].smallest_angle << " -> "
              << measured[1].smallest_angle << " degrees, faces under 5 degrees " << measured[0].under_5 << " -> "
              << measured[1].under_5 << "\n";
    EXPECT_GE(measured[1].smallest_angle, measured[0].smallest_angle - 1e-9);
  }
  EXPECT_TRUE(some_open);
  EXPECT_LT(under_5[1], under_5[0]);
}

// A genus-0 mesh of many components (boeing.off): nothing to cut, M* is the input.
TEST(Handle_cutter_data_set, GenusZeroManyComponents)
{
  Surface_mesh tm;
  ASSERT_TRUE(read_mesh(cgal_data_path("boeing.off"), tm));
  const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(tm);
  ASSERT_GT(input.components, 1u);
  ASSERT_EQ(input.genus, 0);
  auto f = height(tm);
  SMCG::Reeb_graph_2_manifold<Surface_mesh, Height_map<Surface_mesh> > reeb(tm, f);
  SMCG::Handle_cutter<Surface_mesh, Height_map<Surface_mesh> > cutter(reeb);
  EXPECT_EQ(cutter.number_of_cuts(), 0u);
  check_cutter<Surface_mesh>(cutter, input, PMP::area(tm), "boeing.off");
}

// A few real meshes on Polyhedron_3 too.
TEST(Handle_cutter_data_set, PolyhedronRealMeshes)
{
  for(const std::string name : {"elephant-with-holes.off", "couplingdown.off"})
  {
    Polyhedron tm;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), tm)) << name;
    cut_and_check(tm, name + " (Polyhedron_3)");
  }
}

} // namespace
