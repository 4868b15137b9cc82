// Tests of Polygonal_schema.h: the paper's words glue back to the right surfaces, malformed
// words are rejected, and the schema read from cut meshes (a torus cut along a meridian and a
// longitude, a cylinder cut along a generator) is the expected word.

#include <CGAL/Surface_mesh_cut_graph/Polygonal_schema.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <Surface_mesh_cut_graph_test/meshes.h>

// After the mesh types: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using SMCG::Boundary_label;
using SMCG::Glued_surface;
using SMCG::Polygonal_schema;
using namespace Surface_mesh_cut_graph_test;

namespace {

Glued_surface glue(const std::string& word) { return Polygonal_schema::from_string(word).glue(); }

// Eq. (1): γ1 β1 γ1⁻¹ β1⁻¹ ... Γ1 α1 Γ1⁻¹ ..., the handle loops written as closed meridians
// (γ_i -> g(2i-1), β_i -> g(2i)) and the link paths as G.
std::string canonical_word(int g, int b)
{
  std::string word;
  for(int i = 1; i <= g; ++i)
  {
    const std::string gamma = "g" + std::to_string(2 * i - 1), beta = "g" + std::to_string(2 * i);
    word += gamma + "+ " + beta + "+ " + gamma + "- " + beta + "- ";
  }
  for(int j = 1; j <= b; ++j)
    word += "G" + std::to_string(j) + "+ a" + std::to_string(j) + " G" + std::to_string(j) + "- ";
  return word;
}

// The name of boundary i (1-based) of M*: the first 2g boundaries are the two copies of the g
// meridians (boundary 2k-1 is γ_k^+, boundary 2k is γ_k^-), the others are input boundaries.
std::string boundary_name(int i, int g)
{
  if(i <= 2 * g)
    return "g" + std::to_string((i + 1) / 2) + (i % 2 == 1 ? "+" : "-");
  return "a" + std::to_string(i - 2 * g);
}

// Section 2.2 without bifurcations: γ1 Γ1 γ'2 Γ2 ... γ'_{b̄-1} Γ_{b̄-1} γ_b̄ Γ_{b̄-1}⁻¹ γ''_{b̄-1} ... γ''2 Γ1⁻¹.
std::string no_bifurcation_word(int g, int b)
{
  const int bbar = 2 * g + b;
  std::vector<std::string> sides;
  sides.push_back(boundary_name(1, g));
  for(int i = 2; i < bbar; ++i)
  {
    sides.push_back("G" + std::to_string(i - 1) + "+");
    sides.push_back(boundary_name(i, g));
  }
  sides.push_back("G" + std::to_string(bbar - 1) + "+");
  sides.push_back(boundary_name(bbar, g));
  sides.push_back("G" + std::to_string(bbar - 1) + "-");
  for(int i = bbar - 1; i >= 2; --i)
  {
    sides.push_back(boundary_name(i, g));
    sides.push_back("G" + std::to_string(i - 1) + "-");
  }
  std::string word;
  for(const std::string& s : sides) word += s + " ";
  return word;
}

// Through a source point on γ1: γ1 Γ1 γ2 Γ1⁻¹ Γ2 γ3 Γ2⁻¹ ... Γ_{b̄-1} γ_b̄ Γ_{b̄-1}⁻¹ (3b̄ - 2 sides).
std::string source_on_boundary_word(int g, int b)
{
  const int bbar = 2 * g + b;
  std::string word = boundary_name(1, g) + " ";
  for(int k = 1; k < bbar; ++k)
    word += "G" + std::to_string(k) + "+ " + boundary_name(k + 1, g) + " G" + std::to_string(k) + "- ";
  return word;
}

// Through an interior source point: Γ1 γ1 Γ1⁻¹ Γ2 γ2 Γ2⁻¹ ... (3b̄ sides).
std::string interior_source_word(int g, int b)
{
  const int bbar = 2 * g + b;
  std::string word;
  for(int k = 1; k <= bbar; ++k)
    word += "G" + std::to_string(k) + "+ " + boundary_name(k, g) + " G" + std::to_string(k) + "- ";
  return word;
}

void expect_surface(const Glued_surface& s, long genus, std::size_t boundaries, const std::string& what)
{
  EXPECT_TRUE(s.is_manifold) << what;
  EXPECT_TRUE(s.is_orientable) << what;
  EXPECT_EQ(s.genus, genus) << what;
  EXPECT_EQ(s.boundaries, boundaries) << what;
  EXPECT_EQ(s.euler_characteristic, 2 - 2 * genus - static_cast<long>(boundaries)) << what;
}

} // namespace

TEST(Polygonal_schema, TorusAndSphere)
{
  expect_surface(glue("g1+ G1+ g1- G1-"), 1, 0, "torus");
  expect_surface(glue("g1 g2 g1^-1 g2^-1"), 1, 0, "torus in the paper's notation");
  expect_surface(glue("G1+ G1-"), 0, 0, "sphere");
  expect_surface(glue("g1+* g1-*"), 0, 0, "sphere cut along an open meridian");
  expect_surface(glue("a1"), 0, 1, "disk");
  expect_surface(glue("a1 G1+ a2 G1-"), 0, 2, "cylinder");
  EXPECT_EQ(Polygonal_schema::from_string("G1+ G1-").number_of_redundant_edges(), 0);
  EXPECT_EQ(Polygonal_schema::from_string("g1+ G1+ g1- G1-").number_of_redundant_edges(), 0);
}

TEST(Polygonal_schema, CanonicalSchemaOfEquationOne)
{
  for(int g = 0; g <= 5; ++g)
    for(int b = 0; b <= 4; ++b)
    {
      if(g == 0 && b == 0) continue;
      const Polygonal_schema schema = Polygonal_schema::from_string(canonical_word(g, b));
      const std::string what = "eq. (1), g = " + std::to_string(g) + ", b = " + std::to_string(b);
      expect_surface(schema.glue(), g, b, what);
      EXPECT_EQ(schema.number_of_sides(), static_cast<std::size_t>(4 * g + 3 * b)) << what;
      EXPECT_EQ(schema.number_of_redundant_edges(), 0) << what;
    }
}

TEST(Polygonal_schema, NoBifurcationWordHas4bMinus4Sides)
{
  for(int g = 0; g <= 4; ++g)
    for(int b = 0; b <= 4; ++b)
    {
      const int bbar = 2 * g + b;
      if(bbar < 2) continue;
      const std::string word = no_bifurcation_word(g, b);
      const Polygonal_schema schema = Polygonal_schema::from_string(word);
      const std::string what = word + " (g = " + std::to_string(g) + ", b = " + std::to_string(b) + ")";
      EXPECT_EQ(schema.number_of_sides(), static_cast<std::size_t>(4 * bbar - 4)) << what;
      expect_surface(schema.glue(), g, b, what);
      // Section 2.2: 4g + b - 4 redundant edges when g >= 1 (sides - (4g + 3b) in general).
      EXPECT_EQ(schema.number_of_redundant_edges(),
                (g == 0 && b == 0) ? 4L * bbar - 6 : 4L * bbar - 4 - (4L * g + 3L * b)) << what;
      if(g >= 1) EXPECT_EQ(schema.number_of_redundant_edges(), 4L * g + b - 4) << what;
      // Read as a word of M* (every boundary free), it glues to genus 0 with b̄ boundaries.
      Polygonal_schema free_schema = schema;
      for(auto& side : free_schema.sides)
        if(side.label.kind == Boundary_label::meridian)
        {
          side.label.index = 1000 + 2 * side.label.index + (side.label.is_reversed ? 1 : 0);
          side.label.kind = Boundary_label::input_boundary;
          side.label.is_reversed = false;
        }
      expect_surface(free_schema.glue(), 0, static_cast<std::size_t>(bbar), what + " as a word of M*");
    }
}

TEST(Polygonal_schema, SourcePointWords)
{
  for(int g = 0; g <= 4; ++g)
    for(int b = 0; b <= 4; ++b)
    {
      const int bbar = 2 * g + b;
      if(bbar < 1) continue;
      const std::string on_boundary = source_on_boundary_word(g, b);
      const Polygonal_schema schema = Polygonal_schema::from_string(on_boundary);
      EXPECT_EQ(schema.number_of_sides(), static_cast<std::size_t>(3 * bbar - 2)) << on_boundary;
      if(bbar >= 2) expect_surface(schema.glue(), g, b, on_boundary);

      const std::string interior = interior_source_word(g, b);
      const Polygonal_schema schema2 = Polygonal_schema::from_string(interior);
      EXPECT_EQ(schema2.number_of_sides(), static_cast<std::size_t>(3 * bbar)) << interior;
      expect_surface(schema2.glue(), g, b, interior);
      // Section 2.2: 2g redundant edges through an interior source point.
      EXPECT_EQ(schema2.number_of_redundant_edges(), 2L * g) << interior;
    }
}

TEST(Polygonal_schema, SplitCopiesAndBifurcations)
{
  // Genus 1, link G1 joins g1+ to g1-, a link G2 bifurcates from G1+ and reaches input boundary a1:
  // G1+ is split in two pieces, ranked along the link.
  expect_surface(glue("g1+ G1+#0 G2+ a1 G2- G1+#1 g1- G1-"), 1, 1, "bifurcation on a link path");
  // Swapping the ranks of the two pieces glues the link path the wrong way along itself.
  const Glued_surface swapped = glue("g1+ G1+#1 G2+ a1 G2- G1+#0 g1- G1-");
  EXPECT_FALSE(swapped.is_manifold && swapped.genus == 1 && swapped.boundaries == 1);
  // A meridian copy reached by three link paths, split into three pieces.
  expect_surface(glue("g1+ G1+ a1 G1- g1+ G2+ a2 G2- g1+ G3+ g1- G3-"), 1, 2, "three pieces");
}

// Shifts the cyclic ranks of every split copy of a closed meridian by the bits of `mask` (bit c
// shifts the c-th such copy by one): a closed curve's ranks only fix a cyclic order, so the glued
// surface must not change.
Polygonal_schema shift_closed_ranks(Polygonal_schema schema, unsigned mask)
{
  std::map<std::tuple<std::size_t, bool>, std::size_t> pieces;
  for(const SMCG::Polygonal_schema_side& side : schema.sides)
    if(side.label.kind == Boundary_label::meridian && side.is_on_closed_curve)
      ++pieces[std::make_tuple(side.label.index, side.label.is_reversed)];
  unsigned bit = 0;
  for(const auto& copy : pieces)
  {
    if(copy.second < 2) continue;
    if((mask >> bit++) & 1u)
      for(SMCG::Polygonal_schema_side& side : schema.sides)
        if(side.label.kind == Boundary_label::meridian &&
           std::make_tuple(side.label.index, side.label.is_reversed) == copy.first)
          side.piece = (side.piece + 1) % copy.second;
  }
  return schema;
}

TEST(Polygonal_schema, ClosedLinkPathsDoNotPinchTheMeridians)
{
  // Read from the disk of the generated genus-6 plate (height field, bifurcation and
  // no-bifurcation joins): G1 (g2- to g2+) and G3 (g1- to g1+) close into longitudes. Their ends
  // are copies of one point of a meridian; identifying them on top of the meridian gluing pinched
  // two points of g1 and g2 (genus 7, not a manifold) unless the ranks happened to align.
  const std::string genus_6 =
    "g1+#0 G4+ g6-#0 G5+ g6+#0 G6+ g5-#0 G7+ g5+#0 G8+ g4-#0 G9+ g4+#0 G10+ g3-#0 G11+ g3+ G11- "
    "g3-#1 G10- g4+#1 G9- g4-#1 G8- g5+#1 G7- g5-#1 G6- g6+#1 G5- g6-#1 G4- g1+#1 G3-* g1-#0 G2- "
    "g2+#0 G1-* g2- G1+* g2+#1 G2+ g1-#1 G3+*";
  const Polygonal_schema schema = Polygonal_schema::from_string(genus_6);
  EXPECT_EQ(schema.to_string(), genus_6);
  expect_surface(schema.glue(), 6, 0, genus_6);
  // The same word with its handles 3..6 (the subtree hanging from g1+) removed.
  const std::string genus_2 = "g1+ G3-* g1-#0 G2- g2+#0 G1-* g2- G1+* g2+#1 G2+ g1-#1 G3+*";
  expect_surface(glue(genus_2), 2, 0, genus_2);
  // The '*' of a link path changes nothing on a valid cut.
  std::string unmarked = genus_6;
  unmarked.erase(std::remove(unmarked.begin(), unmarked.end(), '*'), unmarked.end());
  expect_surface(glue(unmarked), 6, 0, unmarked);
  // Every cyclic re-ranking of the closed meridians' copies glues to the same surface.
  for(unsigned mask = 0; mask < (1u << 10); ++mask)
  {
    const Polygonal_schema shifted = shift_closed_ranks(schema, mask);
    expect_surface(shifted.glue(), 6, 0, shifted.to_string());
  }
  for(unsigned mask = 0; mask < (1u << 3); ++mask)
  {
    const Polygonal_schema shifted = shift_closed_ranks(Polygonal_schema::from_string(genus_2), mask);
    expect_surface(shifted.glue(), 2, 0, shifted.to_string());
  }
}

TEST(Polygonal_schema, MalformedWords)
{
  EXPECT_THROW(glue("g1+ G1+ g1- "), std::invalid_argument);          // G1 unpaired
  EXPECT_THROW(glue("a1 G2+"), std::invalid_argument);                // G2 unpaired
  EXPECT_THROW(glue("G1+ a1 G1+ a2 G1+"), std::invalid_argument);     // copies cannot be told apart
  EXPECT_THROW(glue("G1+#0 G1+#0 G1- G1-"), std::invalid_argument);   // ranks not 0..k-1
  EXPECT_THROW(glue("g1+ g1-* G1+ G1-"), std::invalid_argument);      // closed and open at once
  EXPECT_THROW(Polygonal_schema::from_string("x1"), std::invalid_argument);
  EXPECT_THROW(Polygonal_schema::from_string("g0+"), std::invalid_argument);
  EXPECT_THROW(Polygonal_schema::from_string("a1+"), std::invalid_argument);
  EXPECT_THROW(glue(""), std::invalid_argument);

  // The same orientation twice: the projective plane and the Klein bottle.
  const Glued_surface projective_plane = glue("G1+ G1+");
  EXPECT_FALSE(projective_plane.is_orientable);
  EXPECT_TRUE(projective_plane.is_manifold);
  EXPECT_EQ(projective_plane.euler_characteristic, 1);
  EXPECT_EQ(projective_plane.genus, 1); // one cross-cap
  const Glued_surface klein_bottle = glue("g1+ G1+ g1- G1+");
  EXPECT_FALSE(klein_bottle.is_orientable);
  EXPECT_EQ(klein_bottle.euler_characteristic, 0);
  EXPECT_EQ(klein_bottle.genus, 2);

  // Two whole copies of a closed meridian side by side pinch the polygon's corner.
  EXPECT_FALSE(glue("g1+ g1-").is_manifold);
}

TEST(Polygonal_schema, PrintingAndCanonicalRotation)
{
  Polygonal_schema a = Polygonal_schema::from_string("G1+ g1- G1- a1 g1+");
  Polygonal_schema b = Polygonal_schema::from_string("a1 g1+ G1+ g1- G1-");
  a.rotate_to_canonical_start();
  b.rotate_to_canonical_start();
  EXPECT_EQ(a.to_string(), "a1 g1+ G1+ g1- G1-");
  EXPECT_EQ(a.to_string(), b.to_string());
  const std::string split = "g1+ G1+#0 G2+ a1 G2- G1+#1 g1- G1- g3+*";
  EXPECT_EQ(Polygonal_schema::from_string(split).to_string(), split);
  EXPECT_EQ(Polygonal_schema::from_string(Polygonal_schema::from_string(split).to_string()).to_string(), split);
}

// ---------------------------------------------------------------------------------------------
// Schemas read from cut meshes.

namespace {

// An (n x m) grid of quads split into triangles, cut open into a disk; vertex (i, j) sits at
// position(i, j) where the caller makes the cut copies coincide (i mod n, j mod m).
template <class TriangleMesh, class Position>
TriangleMesh make_grid_disk(int n, int m, Position position)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > triangles;
  for(int j = 0; j <= m; ++j)
    for(int i = 0; i <= n; ++i)
      points.push_back(position(i, j));
  auto id = [&](int i, int j) { return static_cast<std::size_t>(j * (n + 1) + i); };
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i)
    {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  TriangleMesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return mesh;
}

// Labels the border of a grid disk: the bottom row (j = 0, walked with i increasing), the right
// column, the top row (walked with i decreasing) and the left column.
template <class TriangleMesh>
typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<Boundary_label> >::const_type
label_grid_border(const TriangleMesh& mesh, int n, int m, Boundary_label bottom, Boundary_label right,
                  Boundary_label top, Boundary_label left)
{
  auto labels = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), mesh);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex_of;
  for(auto v : vertices(mesh)) vertex_of.push_back(v);
  std::map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, std::pair<int, int> > grid;
  for(std::size_t k = 0; k < vertex_of.size(); ++k)
    grid[vertex_of[k]] = std::make_pair(static_cast<int>(k) % (n + 1), static_cast<int>(k) / (n + 1));
  for(auto h : halfedges(mesh))
  {
    if(!is_border(h, mesh)) continue;
    const auto s = grid[source(h, mesh)], t = grid[target(h, mesh)];
    Boundary_label label = left;
    if(s.second == 0 && t.second == 0) label = bottom;
    else if(s.first == n && t.first == n) label = right;
    else if(s.second == m && t.second == m) label = top;
    put(labels, h, label);
  }
  return labels;
}

Boundary_label label(Boundary_label::Kind kind, std::size_t index, bool reversed)
{
  Boundary_label l;
  l.kind = kind;
  l.index = index;
  l.is_reversed = reversed;
  return l;
}

} // namespace

template <class TriangleMesh>
class Polygonal_schema_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(Polygonal_schema_typed, Mesh_types);

TYPED_TEST(Polygonal_schema_typed, TorusCutAlongMeridianAndLongitude)
{
  const int n = 24, m = 12;
  const double R = 3., r = 1., pi = std::acos(-1.);
  auto torus = [&](int i, int j) {
    const double u = 2 * pi * (i % n) / n, v = 2 * pi * (j % m) / m;
    return Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  };
  const TypeParam disk = make_grid_disk<TypeParam>(n, m, torus);
  ASSERT_TRUE(SMCG::compute_mesh_topology(disk).is_disk());
  // The faces are counter-clockwise in (i, j), so the border halfedges run clockwise: along the
  // bottom row with i decreasing, up the left column, along the top with i increasing, down the
  // right column. The labels say + on the bottom row and the right column: the word is
  // g1+ G1- g1- G1+ (the longitude G1 is a closed curve labelled as a link path: it prints with '*').
  const auto labels = label_grid_border(disk, n, m,
    label(Boundary_label::meridian, 0, false), label(Boundary_label::link_path, 0, false),
    label(Boundary_label::meridian, 0, true), label(Boundary_label::link_path, 0, true));
  std::vector<typename boost::graph_traits<TypeParam>::halfedge_descriptor> first_halfedges;
  const Polygonal_schema schema = SMCG::compute_polygonal_schema(disk, labels, &first_halfedges);
  EXPECT_EQ(schema.number_of_sides(), 4u);
  ASSERT_EQ(first_halfedges.size(), 4u);
  EXPECT_EQ(schema.sides[0].number_of_edges, static_cast<std::size_t>(n));
  EXPECT_EQ(schema.to_string(), "g1+ G1-* g1- G1+*");
  const Glued_surface surface = schema.glue();
  expect_surface(surface, 1, 0, "cut torus");
  EXPECT_EQ(schema.number_of_redundant_edges(), 0);
}

TYPED_TEST(Polygonal_schema_typed, CylinderAndSplitBoundary)
{
  // A cylinder (two input boundaries) cut along a generator: a1 G1+ a2 G1-.
  const int n = 16, m = 5;
  const double pi = std::acos(-1.);
  auto cylinder = [&](int i, int j) {
    const double u = 2 * pi * (i % n) / n;
    return Point_3(std::cos(u), std::sin(u), 0.5 * j);
  };
  const TypeParam disk = make_grid_disk<TypeParam>(n, m, cylinder);
  const auto labels = label_grid_border(disk, n, m,
    label(Boundary_label::input_boundary, 0, false), label(Boundary_label::link_path, 0, false),
    label(Boundary_label::input_boundary, 1, false), label(Boundary_label::link_path, 0, true));
  const Polygonal_schema schema = SMCG::compute_polygonal_schema(disk, labels);
  EXPECT_EQ(schema.to_string(), "a1 G1- a2 G1+");
  expect_surface(schema.glue(), 0, 2, "cut cylinder");

  // The same disk with the generator seen as two link paths that meet at mid-height.
  auto labels2 = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), disk);
  for(auto h : halfedges(disk))
  {
    if(!is_border(h, disk)) continue;
    Boundary_label l = get(labels, h);
    const auto& p = get(CGAL::vertex_point, disk, source(h, disk));
    const auto& q = get(CGAL::vertex_point, disk, target(h, disk));
    if(l.kind == Boundary_label::link_path && p.z() + q.z() > 0.5 * m)
      l.index = 1;
    put(labels2, h, l);
  }
  const Polygonal_schema schema2 = SMCG::compute_polygonal_schema(disk, labels2);
  // An unlabelled border halfedge is an error that names its vertices.
  auto unlabelled = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), disk);
  for(auto h : halfedges(disk)) put(unlabelled, h, Boundary_label());
  EXPECT_THROW(SMCG::compute_polygonal_schema(disk, unlabelled), std::invalid_argument);
  EXPECT_EQ(schema2.number_of_sides(), 6u);
  expect_surface(schema2.glue(), 0, 2, "cut cylinder, two link paths");
}

TYPED_TEST(Polygonal_schema_typed, RejectsMeshesThatAreNotDisks)
{
  const int n = 8, m = 4;
  const double pi = std::acos(-1.);
  // An uncut cylinder: two boundary cycles.
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > triangles;
  for(int j = 0; j <= m; ++j)
    for(int i = 0; i < n; ++i)
      points.push_back(Point_3(std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), j));
  auto id = [&](int i, int j) { return static_cast<std::size_t>(j * n + (i % n)); };
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i)
    {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  TypeParam cylinder;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, cylinder);
  auto labels = get(CGAL::dynamic_halfedge_property_t<Boundary_label>(), cylinder);
  for(auto h : halfedges(cylinder)) put(labels, h, label(Boundary_label::input_boundary, 0, false));
  EXPECT_THROW(SMCG::compute_polygonal_schema(cylinder, labels), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The word read from the disk of the whole pipeline glues to the surface the mesh itself gives
// when the disk's border is glued through the disk-to-refined vertex correspondence.

namespace {

template <class TriangleMesh>
void expect_word_glues_like_the_mesh(const TriangleMesh& tm, const std::string& name)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  SMCG::compute_scalar_function(tm, "height", f);
  SMCG::Cut_graph_family<TriangleMesh, decltype(f)> family(tm, f);
  const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(tm);
  for(SMCG::Link_variant variant : {SMCG::Link_variant::bifurcations, SMCG::Link_variant::no_bifurcations})
  {
    SMCG::Cut_graph_options options;
    options.join = variant;
    SMCG::Cut_graph_result<TriangleMesh> result;
    family.compute(options, result);
    const std::string what = name + " " + SMCG::link_variant_name(variant) + ": " + result.schema.to_string();
    const TriangleMesh& disk = result.cut_graph.disk;
    ASSERT_TRUE(SMCG::compute_mesh_topology(disk).is_disk()) << what;
    std::map<vertex_descriptor, vertex_descriptor> refined_of(result.cut_graph.disk_to_refined_vertices.begin(),
                                                               result.cut_graph.disk_to_refined_vertices.end());
    // The disk's border glued by the correspondence: one face, the distinct refined vertices and
    // edges of the border, the input-boundary edges (seen once) as the free edges.
    std::set<vertex_descriptor> glued_vertices;
    std::map<std::pair<vertex_descriptor, vertex_descriptor>, std::size_t> glued_edges;
    for(halfedge_descriptor h : halfedges(disk))
    {
      if(!is_border(h, disk)) continue;
      const vertex_descriptor a = refined_of.at(source(h, disk)), b = refined_of.at(target(h, disk));
      glued_vertices.insert(a);
      glued_vertices.insert(b);
      ++glued_edges[std::minmax(a, b)];
    }
    std::size_t free_edges = 0;
    for(const auto& e : glued_edges)
    {
      EXPECT_LE(e.second, 2u) << what;
      free_edges += e.second == 1 ? 1 : 0;
    }
    const long mesh_chi = static_cast<long>(glued_vertices.size()) - static_cast<long>(glued_edges.size()) + 1;
    EXPECT_EQ(mesh_chi, input.euler_characteristic) << what;
    EXPECT_EQ(free_edges > 0, input.boundaries > 0) << what; // the input boundaries stay free
    // A side's '*' says whether its ends are one point of the mesh.
    std::vector<halfedge_descriptor> first_halfedges;
    const Polygonal_schema schema = SMCG::compute_polygonal_schema(disk, result.cut_graph.labels, &first_halfedges);
    EXPECT_EQ(schema.to_string(), result.schema.to_string());
    for(std::size_t i = 0; i < schema.sides.size(); ++i)
    {
      if(schema.sides[i].label.kind != Boundary_label::link_path) continue;
      halfedge_descriptor last = first_halfedges[i];
      for(std::size_t e = 1; e < schema.sides[i].number_of_edges; ++e) last = next(last, disk);
      const bool closed_in_mesh = refined_of.at(source(first_halfedges[i], disk)) == refined_of.at(target(last, disk));
      EXPECT_EQ(schema.sides[i].is_on_closed_curve, closed_in_mesh) << what << " side " << i;
    }
    // The combinatorial gluing agrees with the mesh.
    const Glued_surface glued = schema.glue();
    EXPECT_TRUE(glued.is_manifold) << what;
    EXPECT_TRUE(glued.is_orientable) << what;
    EXPECT_EQ(glued.euler_characteristic, mesh_chi) << what;
    EXPECT_EQ(glued.genus, input.genus) << what;
    EXPECT_EQ(glued.boundaries, input.boundaries) << what;
  }
}

} // namespace

TEST(Polygonal_schema_of_pipeline, GeneratedPlatesGlueLikeTheMesh)
{
  // Genus 6 closed was the failing case (closed link paths G1 and G3 pinched the meridians).
  for(int genus : {1, 3, 6, 9})
    for(int boundaries : {0, 2})
      expect_word_glues_like_the_mesh(generate_surface(genus, boundaries, 4),
                                      "generated g" + std::to_string(genus) + " b" + std::to_string(boundaries));
  expect_word_glues_like_the_mesh(convert<Polyhedron>(generate_surface(6, 0, 4)), "generated g6 b0 (Polyhedron)");
}
