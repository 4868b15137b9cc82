// Tests of Cut_graph_family.h, the whole pipeline, on degenerate geometry generated here: ties in f
// (plateaus of a quantised height), contours through vertices and along edges (explicit levels
// equal to f at rings of vertices), meridians that touch a boundary (levels through the vertices of
// holes on the handle), holes that are one triangle, very thin handles, and near-coplanar folds (a
// torus squashed flat, a strip folded onto itself). For each, with the planar and the Dijkstra
// linker: one disk, the refined surface keeps the input's genus, boundaries and area, the schema
// glues back to the input's Euler characteristic, and no UV triangle is flipped or degenerate
// (counted here from the corner UVs).

// The mesh types first: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/unfolding_checks.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <functional>
#include <set>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

typedef Surface_mesh::Vertex_index Vertex_index;
typedef Surface_mesh::Face_index Face_index;
typedef decltype(get(CGAL::dynamic_vertex_property_t<double>(), std::declval<const Surface_mesh&>())) Field_map;

// A torus around the z axis, `around` x `across` vertices on the grid of its angles, of radii R and
// r, its tube's height scaled by `squash` (below 1: flattened into two near-coplanar sheets that fold
// at the rims). Vertex (i, j) has index i * across + j; ring i is the vertices at angle 2 pi i / around.
Surface_mesh generate_torus(int around, int across, double R, double r, double squash = 1.)
{
  Surface_mesh mesh;
  for(int i = 0; i < around; ++i)
    for(int j = 0; j < across; ++j)
    {
      const double a = 2 * CGAL_PI * i / around, b = 2 * CGAL_PI * j / across;
      mesh.add_vertex(Point_3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a),
                              squash * r * std::sin(b)));
    }
  auto vertex = [&](int i, int j) { return Vertex_index(((i % around) * across + j % across)); };
  for(int i = 0; i < around; ++i)
    for(int j = 0; j < across; ++j)
    {
      mesh.add_face(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      mesh.add_face(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
  return mesh;
}

// Removes the faces for which `remove` holds, and the vertices left without a face.
Surface_mesh without_faces(Surface_mesh mesh, const std::function<bool(Face_index)>& remove)
{
  std::vector<Face_index> doomed;
  for(Face_index f : mesh.faces())
    if(remove(f)) doomed.push_back(f);
  for(Face_index f : doomed) CGAL::Euler::remove_face(mesh.halfedge(f), mesh);
  mesh.collect_garbage();
  return mesh;
}

// A flat strip `length` x `width` folded twice onto itself (a Z): the middle third runs back at a
// height `gap` above the first, the last third forward again at 2 `gap`. A disk of nearly coplanar
// triangles folded by 180 degrees, whose unfolding is the flat strip.
Surface_mesh generate_folded_strip(int length, int width, double gap)
{
  Surface_mesh mesh = generate_strip(length, width);
  const double third = length / 3.;
  for(Vertex_index v : mesh.vertices())
  {
    const Point_3 p = mesh.point(v);
    const double s = p.x();
    // Arc length s along the Z, folded at s = third and s = 2 third with a half-circle of diameter gap.
    if(s <= third) continue;
    if(s <= 2 * third) mesh.point(v) = Point_3(2 * third - s, p.y(), gap);
    else mesh.point(v) = Point_3(s - 2 * third, p.y(), 2 * gap);
  }
  return mesh;
}

Field_map height_field(const Surface_mesh& mesh)
{
  Field_map f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  SMCG::compute_scalar_function(mesh, "height", f);
  return f;
}

// Every invariant of the members computed on `mesh` with field `f` and Reeb options `reeb`; returns
// the levels of the handle cuts.
std::vector<double> check_pipeline(const Surface_mesh& mesh, const Field_map& f, const std::string& what,
                                   const SMCG::Reeb_graph_options& reeb = SMCG::Reeb_graph_options())
{
  std::vector<double> cut_levels;
  SMCG::Cut_graph_family<Surface_mesh, Field_map> family(mesh, f, reeb);
  const SMCG::Mesh_topology& input = family.input_topology();
  EXPECT_GE(family.reeb_graph().number_of_loops(), std::size_t(input.genus)) << what;
  const double area = PMP::area(mesh);
  for(SMCG::Linker linker : {SMCG::Linker::planar, SMCG::Linker::dijkstra})
  {
    SCOPED_TRACE(what + (linker == SMCG::Linker::planar ? " (planar linker)" : " (Dijkstra linker)"));
    SMCG::Cut_graph_options options;
    options.linker = linker;
    SMCG::Cut_graph_result<Surface_mesh> result;
    try { family.compute(options, result); }
    catch(const std::exception& e) { ADD_FAILURE() << e.what(); continue; }
    for(const SMCG::Handle_cut& cut : result.handle_cuts) cut_levels.push_back(cut.level);
    EXPECT_TRUE(result.disk_topology.is_disk()) << "chi " << result.disk_topology.euler_characteristic << ", b "
                                                << result.disk_topology.boundaries;
    const Surface_mesh& refined = result.cut_graph.refined_mesh;
    const SMCG::Mesh_topology refined_topology = SMCG::compute_mesh_topology(refined);
    EXPECT_EQ(refined_topology.genus, input.genus);
    EXPECT_EQ(refined_topology.boundaries, input.boundaries);
    EXPECT_NEAR(PMP::area(refined), area, 1e-6 * area);
    EXPECT_EQ(result.glued_schema.euler_characteristic, input.euler_characteristic) << result.schema.to_string();
    EXPECT_TRUE(result.glued_schema.is_manifold && result.glued_schema.is_orientable) << result.schema.to_string();
    EXPECT_TRUE(result.unfolding.ok()) << result.unfolding.message;
    EXPECT_EQ(count_flipped_uv_triangles<Kernel::Point_2>(result), 0u);
  }
  return cut_levels;
}

// Whether one of `levels` is one of `wanted`.
bool has_one_of(const std::vector<double>& levels, const std::vector<double>& wanted)
{
  for(double level : levels)
    if(std::find(wanted.begin(), wanted.end(), level) != wanted.end()) return true;
  return false;
}

} // namespace

TEST(Degenerate_geometry, TiesInFPlateausOfAQuantisedHeight)
{
  for(int genus : {1, 2})
  {
    const Surface_mesh mesh = generate_surface(genus, 1, 5);
    Field_map f = height_field(mesh);
    double low = 1e300, high = -1e300;
    for(Vertex_index v : mesh.vertices()) { low = std::min(low, get(f, v)); high = std::max(high, get(f, v)); }
    // Six values only: every vertex ties with many others, whole regions are flat.
    std::set<double> values;
    for(Vertex_index v : mesh.vertices())
    {
      put(f, v, std::floor(6. * (get(f, v) - low) / (high - low) - 1e-9) / 6.);
      values.insert(get(f, v));
    }
    ASSERT_LE(values.size(), 7u);
    check_pipeline(mesh, f, "genus " + std::to_string(genus) + ", f quantised to 6 values");
  }
}

TEST(Degenerate_geometry, ContoursThroughVerticesAndAlongEdges)
{
  // f = z on a torus lying around the z axis: each ring of constant angle across the tube is a circle
  // of vertices at one height, so a level equal to f there passes through all its vertices and along
  // all its edges; the bottom and top rings are circles of minima and maxima (f is not Morse).
  const int across = 12;
  const Surface_mesh mesh = generate_torus(24, across, 2., 0.7);
  Field_map f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  for(Vertex_index v : mesh.vertices()) put(f, v, mesh.point(v).z());
  SMCG::Reeb_graph_options reeb;
  for(int j : {0, 1, 2, 5, 7})
    reeb.levels.push_back(get(f, Vertex_index(j)));
  // The meridian is cut along a ring of vertices and edges.
  EXPECT_TRUE(has_one_of(check_pipeline(mesh, f, "torus, f = z, levels at the heights of rings", reeb), reeb.levels));
  check_pipeline(mesh, f, "torus, f = z, default levels");
}

TEST(Degenerate_geometry, MeridiansThatTouchABoundary)
{
  // Holes punched in the tube of a torus at several angles: the levels pass through the holes'
  // boundary vertices, so the meridian contours the handle cutter can choose meet the boundaries.
  const int around = 24, across = 12;
  const Surface_mesh closed = generate_torus(around, across, 2., 0.7);
  const Surface_mesh mesh = without_faces(closed, [&](Face_index face) {
    const int quad = static_cast<int>(face.idx()) / 2, i = quad / across, j = quad % across;
    return (i == 2 || i == 9 || i == 17) && j == 0;
  });
  Field_map f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  for(Vertex_index v : mesh.vertices()) put(f, v, mesh.point(v).x() + 1e-3 * mesh.point(v).y());
  SMCG::Reeb_graph_options reeb;
  for(Vertex_index v : mesh.vertices())
    if(mesh.is_border(v)) reeb.levels.push_back(get(f, v));
  ASSERT_EQ(SMCG::compute_mesh_topology(mesh).boundaries, 3u);
  EXPECT_TRUE(has_one_of(check_pipeline(mesh, f, "torus with 3 holes, levels through their boundary vertices", reeb),
                         reeb.levels));
  check_pipeline(mesh, height_field(mesh), "torus with 3 holes, default levels");
}

TEST(Degenerate_geometry, HolesThatAreOneTriangle)
{
  for(int genus : {0, 2})
  {
    // Every 37th face removed: single-triangle holes that share no vertex.
    const Surface_mesh closed = generate_surface(genus, 0, 4);
    std::set<Vertex_index> used;
    const Surface_mesh mesh = without_faces(closed, [&](Face_index face) {
      if(face.idx() % 37 != 0) return false;
      for(Vertex_index v : CGAL::vertices_around_face(closed.halfedge(face), closed))
        if(used.count(v)) return false;
      for(Vertex_index v : CGAL::vertices_around_face(closed.halfedge(face), closed)) used.insert(v);
      return true;
    });
    const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
    ASSERT_GT(topology.boundaries, 3u);
    ASSERT_EQ(topology.genus, genus);
    std::size_t border_halfedges = 0;
    for(auto h : mesh.halfedges()) border_halfedges += mesh.is_border(h) ? 1 : 0;
    ASSERT_EQ(border_halfedges, 3 * topology.boundaries);
    check_pipeline(mesh, height_field(mesh), "genus " + std::to_string(genus) + " with " +
                                               std::to_string(topology.boundaries) + " one-triangle holes");
  }
}

TEST(Degenerate_geometry, VeryThinHandles)
{
  // Tubes of radius 1/100 and 1/1000 of the torus' radius; on the thinnest, a triangle's sides
  // differ by a factor of about 150.
  for(double r : {1e-2, 1e-3})
  {
    const Surface_mesh mesh = generate_torus(48, 8, 1., r);
    check_pipeline(mesh, height_field(mesh), "torus of tube radius " + std::to_string(r));
  }
}

TEST(Degenerate_geometry, NearCoplanarFolds)
{
  // A torus squashed to a flat ring 10^-4 (then 10^-6) of its width thick: two near-coplanar sheets
  // joined by folds of almost 180 degrees at the inner and outer rims.
  for(double squash : {1e-4, 1e-6})
  {
    const Surface_mesh mesh = generate_torus(32, 12, 2., 0.7, squash);
    check_pipeline(mesh, height_field(mesh), "torus squashed by " + std::to_string(squash));
  }
  // A strip folded twice onto itself, the layers 10^-5 apart: a disk; its unfolding lies flat.
  const Surface_mesh strip = generate_folded_strip(12, 3, 1e-5);
  ASSERT_TRUE(SMCG::compute_mesh_topology(strip).is_disk());
  check_pipeline(strip, height_field(strip), "strip folded onto itself");
}
