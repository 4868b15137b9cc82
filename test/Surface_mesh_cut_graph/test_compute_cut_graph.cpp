// Tests of compute_cut_graph.h, the whole pipeline, on every mesh of CGAL's data set that the
// topology check accepts and on generated meshes of genus 0..12 with 0..6 boundaries, for each join
// variant: one disk, no flipped triangle in the unfolding, the refined surface keeps the input's
// genus, boundaries and area, and the polygonal schema has the sides section 2.2 predicts and glues
// back to the input's topology; with the cut along the input's edges only and with both schedules.
// The facades write the refined mesh, its seam and a UV map that a CGAL::Seam_mesh reads; every
// unfolding method maps a pipeline disk.

// The mesh types first: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/unfolding_checks.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

const SMCG::Link_variant all_variants[] = {SMCG::Link_variant::bifurcations, SMCG::Link_variant::no_bifurcations,
                                           SMCG::Link_variant::source_point};

// A vertex far from every boundary, for the source-point variant.
template <class TriangleMesh>
std::size_t interior_vertex(const TriangleMesh& tm)
{
  std::size_t index = 0;
  for(auto v : vertices(tm))
  {
    bool on_border = false;
    for(auto h : CGAL::halfedges_around_target(v, tm))
      on_border = on_border || is_border_edge(h, tm);
    if(!on_border)
      return index;
    ++index;
  }
  return 0;
}

// The invariants of one member that do not hold, as messages (empty: all hold).
struct Check
{
  std::vector<std::string> problems;
  template <class A, class B>
  void equal(const A& actual, const B& expected, const std::string& what)
  {
    if(!(actual == expected))
    {
      std::ostringstream out;
      out << what << ": " << actual << " instead of " << expected;
      problems.push_back(out.str());
    }
  }
  void holds(bool condition, const std::string& what)
  {
    if(!condition) problems.push_back(what);
  }
};

template <class TriangleMesh, class FunctionMap>
Check check_member(const TriangleMesh& tm, SMCG::Cut_graph_family<TriangleMesh, FunctionMap>& family,
                   SMCG::Link_variant variant, SMCG::Embedding_schedule schedule, std::string& summary_line,
                   bool edges_only = false)
{
  Check check;
  SMCG::Cut_graph_options options;
  options.edges_only = edges_only;
  options.join = variant;
  options.schedule = schedule;
  options.source_vertex = interior_vertex(tm);
  SMCG::Cut_graph_result<TriangleMesh> result;
  try
  {
    family.compute(options, result);
  }
  catch(const std::exception& e)
  {
    check.problems.push_back(std::string("exception: ") + e.what());
    return check;
  }

  const SMCG::Mesh_topology& input = result.input_topology;
  check.equal(result.genus0_topology.genus, 0L, "genus of M*");
  check.equal(result.genus0_topology.components, std::size_t(1), "components of M*");
  check.holds(result.disk_topology.is_disk(), "the cut mesh is a disk (chi " +
              std::to_string(result.disk_topology.euler_characteristic) + ", b " +
              std::to_string(result.disk_topology.boundaries) + ")");

  // The refined surface is the input surface.
  const SMCG::Mesh_topology refined = SMCG::compute_mesh_topology(result.cut_graph.refined_mesh);
  check.equal(refined.genus, input.genus, "genus of the refined surface");
  check.equal(refined.boundaries, input.boundaries, "boundaries of the refined surface");
  check.equal(refined.components, std::size_t(1), "components of the refined surface");
  const double area = PMP::area(tm), refined_area = PMP::area(result.cut_graph.refined_mesh);
  check.holds(std::abs(refined_area - area) <= 1e-6 * area, "area of the refined surface");
  // Along edges only: where every handle was cut beside its contour and no link had to leave the
  // edges (copies of a source point short of edges), nothing is refined.
  bool along_edges = edges_only && result.cut_graph.statistics.edge_path_fallbacks == 0;
  for(const SMCG::Handle_cut& cut : result.handle_cuts) along_edges = along_edges && cut.along_edges;
  if(along_edges)
  {
    check.equal(refined.vertices, input.vertices, "vertices of the refined surface along edges only");
    check.equal(refined.faces, input.faces, "faces of the refined surface along edges only");
  }

  // The unfolding: one disk, nothing flipped.
  check.holds(result.unfolding.status == SMCG::Unfolding_status::ok, "unfolding: " + result.unfolding.message);
  check.holds(result.unfolding.topology.is_disk(), "the faces over the UVs form one disk");
  check.equal(result.unfolding.distortion.flipped_triangles, std::size_t(0), "flipped triangles");

  // The polygonal schema glues back to the input's topology.
  const std::string word = " (" + result.schema.to_string() + ")";
  check.holds(result.glued_schema.is_orientable, "glued schema orientable" + word);
  check.holds(result.glued_schema.is_manifold, "glued schema is a manifold" + word);
  check.equal(result.glued_schema.euler_characteristic, input.euler_characteristic,
              "Euler characteristic of the glued schema" + word);
  check.equal(result.glued_schema.genus, input.genus, "genus of the glued schema" + word);
  check.equal(result.glued_schema.boundaries, input.boundaries, "boundaries of the glued schema" + word);

  // Section 2.2's counts, when every boundary of M* is a single side (closed meridians only).
  bool all_closed = true;
  for(const SMCG::Handle_cut& cut : result.handle_cuts)
    all_closed = all_closed && cut.is_closed && cut.kind == SMCG::Handle_cut::genus_lowering;
  const std::size_t b_bar = result.genus0_topology.boundaries;
  const std::size_t sides = result.schema.number_of_sides();
  const std::size_t links = result.cut_graph.statistics.link_paths;
  if(all_closed && b_bar >= 2)
  {
    if(variant == SMCG::Link_variant::no_bifurcations)
      check.equal(sides, 4 * b_bar - 4, "sides without bifurcations (4b-4)" + word);
    // Through s: 3b̄ sides when s is interior to M* (joined to each of the b̄ boundaries),
    // 3b̄ - 2 when it lies on one of them (b̄ - 1 link paths).
    if(variant == SMCG::Link_variant::source_point)
    {
      check.holds(links == b_bar || links + 1 == b_bar, "link paths through s: " + std::to_string(links));
      check.equal(sides, links == b_bar ? 3 * b_bar : 3 * b_bar - 2, "sides through a source point" + word);
    }
    else
      check.equal(links, b_bar - 1, "link paths");
  }
  if(variant == SMCG::Link_variant::no_bifurcations)
    check.equal(result.cut_graph.statistics.bifurcations, std::size_t(0), "bifurcations");
  if(b_bar == 0)
    check.equal(sides, std::size_t(2), "sides of a cut sphere" + word);

  std::ostringstream summary;
  summary << "g " << input.genus << " b " << input.boundaries << " V " << input.vertices << " "
          << SMCG::link_variant_name(variant) << ": |cut| " << result.cut_graph.statistics.cut_length << ", L2 "
          << result.unfolding.distortion.l2_stretch << ", sides " << sides << ", " << result.timings.total << " ms"
          << (edges_only ? along_edges ? ", along edges" : ", not all along edges" : "");
  summary_line = summary.str();
  return check;
}

template <class TriangleMesh>
void check_all_variants(const TriangleMesh& tm, const std::string& name,
                        SMCG::Embedding_schedule schedule = SMCG::Embedding_schedule::single, bool edges_only = false)
{
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  SMCG::compute_scalar_function(tm, "height", f);
  SMCG::Cut_graph_family<TriangleMesh, decltype(f)> family(tm, f);
  EXPECT_GE(family.reeb_graph().number_of_loops(), std::size_t(family.input_topology().genus)) << name;
  for(SMCG::Link_variant variant : all_variants)
  {
    const std::string key = name + " " + SMCG::link_variant_name(variant);
    std::string summary;
    const Check check = check_member(tm, family, variant, schedule, summary, edges_only);
    if(check.problems.empty())
      std::cout << name << " " << summary << "\n";
    for(const std::string& problem : check.problems)
      ADD_FAILURE() << key << ": " << problem;
  }
}

} // namespace

template <class TriangleMesh>
class compute_cut_graph_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(compute_cut_graph_typed, Mesh_types);

TYPED_TEST(compute_cut_graph_typed, GeneratedMeshesOfGenus0To3With0To3Boundaries)
{
  for(int genus = 0; genus <= 3; ++genus)
    for(int boundaries = 0; boundaries <= 3; ++boundaries)
    {
      const TypeParam mesh = convert<TypeParam>(generate_surface(genus, boundaries, 4));
      check_all_variants(mesh, "generated g" + std::to_string(genus) + " b" + std::to_string(boundaries));
    }
}

TEST(compute_cut_graph, GeneratedMeshesOfGenusUpTo12WithUpTo6Boundaries)
{
  for(int genus : {4, 6, 9, 12})
    for(int boundaries : {0, 2, 4, 6})
      check_all_variants(generate_surface(genus, boundaries, 4),
                         "generated g" + std::to_string(genus) + " b" + std::to_string(boundaries));
  for(int boundaries : {4, 5, 6})
    check_all_variants(generate_surface(0, boundaries, 4), "generated g0 b" + std::to_string(boundaries));
}

// The whole cut along input edges (Cut_graph_options::edges_only, the Dijkstra linker): every check
// of the other members, and the refined surface is the input where the handles are cut along edges.
TEST(compute_cut_graph, EdgesOnlyGivesADiskOnTheInputMesh)
{
  for(int genus = 0; genus <= 4; ++genus)
    for(int boundaries : {0, 1, 3})
      check_all_variants(generate_surface(genus, boundaries, 4),
                         "generated g" + std::to_string(genus) + " b" + std::to_string(boundaries) + " edges only",
                         SMCG::Embedding_schedule::single, true);
  for(const char* name : {"eight.off", "knot1.off", "rotor.off", "pinion.off", "couplingdown.off", "femur.off",
                          "elephant-with-holes.off", "joint.off", "helmet.off"})
  {
    Surface_mesh mesh;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), mesh)) << name;
    check_all_variants(mesh, std::string(name) + " edges only", SMCG::Embedding_schedule::single, true);
  }
}

TEST(compute_cut_graph, BothSchedulesGiveADisk)
{
  const Surface_mesh mesh = generate_surface(3, 2, 5);
  check_all_variants(mesh, "generated g3 b2 (paper schedule)", SMCG::Embedding_schedule::paper);
}

TEST(compute_cut_graph, EveryAcceptedMeshOfTheDataSet)
{
  // Rejected meshes (their checks are tested by test_cut_graph_info) and meshes over 60k vertices (for
  // the suite's time) are skipped, each said with its reason.
  std::size_t checked = 0, skipped = 0;
  for(const std::string& name : cgal_mesh_names())
  {
    Surface_mesh mesh;
    std::string reason;
    if(!read_mesh(cgal_data_path(name), mesh))
      reason = "cannot be read as a polygon mesh";
    else if(!SMCG::check_mesh(mesh).empty())
      reason = "rejected: " + SMCG::check_mesh(mesh).front().message;
    else if(num_vertices(mesh) > 60000)
      reason = std::to_string(num_vertices(mesh)) + " vertices, over the 60000 of this test";
    if(!reason.empty())
    {
      std::cout << "SKIPPED " << name << ": " << reason << "\n";
      ++skipped;
      continue;
    }
    ++checked;
    check_all_variants(mesh, name);
  }
  std::cout << checked << " meshes checked, " << skipped << " skipped\n";
  EXPECT_GT(checked, 90u);
}

TEST(compute_cut_graph, FacadeWritesTheRefinedMeshAndItsSeam)
{
  const Surface_mesh mesh = generate_surface(2, 1, 5);
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  SMCG::compute_scalar_function(mesh, "height", f);
  Surface_mesh refined;
  auto seam = refined.add_property_map<Surface_mesh::Edge_index, bool>("e:seam", false).first;
  const auto result = SMCG::compute_cut_graph(mesh, f, refined, seam);
  std::size_t seam_edges = 0;
  for(auto e : refined.edges())
    seam_edges += seam[e] ? 1 : 0;
  EXPECT_EQ(seam_edges, result.cut_graph.seam_edges.size());
  EXPECT_GT(seam_edges, 0u);
  EXPECT_EQ(SMCG::compute_mesh_topology(refined).genus, 2);
  EXPECT_NEAR(PMP::area(refined), PMP::area(mesh), 1e-9 * PMP::area(mesh));
}

TEST(compute_cut_graph, FacadeWritesAUvMapThatASeamMeshReads)
{
  // Genus 2 with a boundary: the seam mesh's vertices on the input's boundary are border halfedges.
  typedef Surface_mesh::Halfedge_index Halfedge_index;
  typedef Surface_mesh::Property_map<Surface_mesh::Edge_index, bool> Seam_edge_map;
  typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, bool> Seam_vertex_map;
  typedef CGAL::Seam_mesh<Surface_mesh, Seam_edge_map, Seam_vertex_map> Seam_mesh;
  typedef SMCG::Cut_graph_result<Surface_mesh>::Point_2 Point_2;
  const Surface_mesh mesh = generate_surface(2, 1, 5);
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  SMCG::compute_scalar_function(mesh, "height", f);
  Surface_mesh refined;
  Seam_edge_map seam = refined.add_property_map<Surface_mesh::Edge_index, bool>("e:seam", false).first;
  auto uv = refined.add_property_map<Halfedge_index, Point_2>("h:uv", Point_2(-7, -7)).first;
  const auto result = SMCG::compute_cut_graph(mesh, f, refined, seam, uv);
  ASSERT_TRUE(result.unfolding.ok()) << result.unfolding.message;
  Seam_vertex_map seam_vertex = refined.add_property_map<Surface_mesh::Vertex_index, bool>("v:seam", false).first;
  for(auto e : refined.edges())
    if(seam[e]) seam_vertex[refined.vertex(e, 0)] = seam_vertex[refined.vertex(e, 1)] = true;
  Seam_mesh seam_mesh(refined, seam, seam_vertex);
  // Every corner of the seam mesh reads, through its vertex, the UV the map gives the corner's
  // halfedge; every triangle turns left; the seam mesh is one disk of the unfolding's area.
  double uv_area = 0.;
  std::size_t flipped = 0;
  for(auto face : faces(seam_mesh))
  {
    std::vector<Point_2> corners;
    for(auto h : CGAL::halfedges_around_face(halfedge(face, seam_mesh), seam_mesh))
    {
      const Point_2 by_vertex = get(uv, Halfedge_index(target(h, seam_mesh)));
      const Point_2 by_corner = get(uv, Halfedge_index(h));
      EXPECT_EQ(by_vertex, by_corner);
      corners.push_back(by_vertex);
    }
    ASSERT_EQ(corners.size(), 3u);
    const double area = CGAL::area(corners[0], corners[1], corners[2]);
    flipped += area > 0. ? 0 : 1;
    uv_area += area;
  }
  EXPECT_EQ(flipped, 0u);
  const Surface_mesh& disk = result.cut_graph.refined_mesh;
  auto corner_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), disk);
  result.copy_uv(corner_uv);
  double result_area = 0.;
  for(auto face : faces(disk))
  {
    const Halfedge_index h = halfedge(face, disk);
    result_area += CGAL::area(get(corner_uv, h), get(corner_uv, next(h, disk)), get(corner_uv, prev(h, disk)));
  }
  EXPECT_NEAR(uv_area, result_area, 1e-9 * result_area);
  std::vector<boost::graph_traits<Seam_mesh>::halfedge_descriptor> border_cycles;
  PMP::extract_boundary_cycles(seam_mesh, std::back_inserter(border_cycles));
  EXPECT_EQ(border_cycles.size(), 1u);
  // Euler characteristic 1, from the elements the faces reach (the seam mesh's counts are not all
  // those of its iterated ranges).
  std::set<boost::graph_traits<Seam_mesh>::vertex_descriptor> disk_vertices;
  std::size_t disk_faces = 0, border = 0;
  for(auto face : faces(seam_mesh))
  {
    ++disk_faces;
    for(auto h : CGAL::halfedges_around_face(halfedge(face, seam_mesh), seam_mesh))
      disk_vertices.insert(target(h, seam_mesh));
  }
  ASSERT_FALSE(border_cycles.empty());
  for(auto h : CGAL::halfedges_around_face(border_cycles.front(), seam_mesh))
  {
    EXPECT_TRUE(is_border(h, seam_mesh));
    ++border;
  }
  // Each edge has two halfedges: three per face, and the border's.
  EXPECT_EQ(long(disk_vertices.size()) - long(3 * disk_faces + border) / 2 + long(disk_faces), 1);
}

TEST(compute_cut_graph, EveryUnfoldingMethodOnAPipelineDisk)
{
  // A folded map is never returned as a success: with Fold_policy::fail it is refused with a message,
  // with the default policy it is replaced by mean-value and the result says so. The flips are
  // counted here from the corner UVs, not taken from the distortion.
  const SMCG::Parameterization_method methods[] = {
    SMCG::Parameterization_method::mean_value, SMCG::Parameterization_method::symmetric_mean_value,
    SMCG::Parameterization_method::tutte_barycentric, SMCG::Parameterization_method::discrete_conformal,
    SMCG::Parameterization_method::discrete_authalic, SMCG::Parameterization_method::lscm,
    SMCG::Parameterization_method::arap};
  for(const std::string path : {std::string(SMCG_DEFAULT_MESH), cgal_data_path("eight.off")})
  {
    Surface_mesh mesh;
    ASSERT_TRUE(read_mesh(path, mesh)) << path;
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
    SMCG::compute_scalar_function(mesh, "height", f);
    SMCG::Cut_graph_family<Surface_mesh, decltype(f)> family(mesh, f);
    for(SMCG::Parameterization_method method : methods)
      for(SMCG::Fold_policy policy : {SMCG::Fold_policy::fail, SMCG::Fold_policy::fall_back_to_mean_value})
      {
        const std::string name = SMCG::parameterization_method_name(method);
        SCOPED_TRACE(path + " " + name + (policy == SMCG::Fold_policy::fail ? " (fail)" : " (fall back)"));
        SMCG::Cut_graph_options options;
        options.unfolding.method = method;
        options.unfolding.on_fold = policy;
        SMCG::Cut_graph_result<Surface_mesh> result;
        family.compute(options, result);
        const SMCG::Unfolding_result& unfolding = result.unfolding;
        EXPECT_EQ(unfolding.requested_method, method);
        if(!unfolding.ok())
        {
          EXPECT_EQ(policy, SMCG::Fold_policy::fail) << unfolding.message;
          EXPECT_EQ(unfolding.status, SMCG::Unfolding_status::not_one_to_one);
          EXPECT_NE(unfolding.message.find(name + " unfolding folds"), std::string::npos) << unfolding.message;
          std::cout << path << " " << name << ": refused: " << unfolding.message << "\n";
          continue;
        }
        EXPECT_EQ(count_flipped_uv_triangles<Kernel::Point_2>(result), 0u);
        EXPECT_EQ(unfolding.has_fallen_back(), unfolding.method != method);
        if(unfolding.has_fallen_back())
        {
          EXPECT_EQ(unfolding.method, SMCG::Parameterization_method::mean_value);
          EXPECT_NE(unfolding.fallback_reason.find(name + " unfolding folds"), std::string::npos);
        }
        std::cout << path << " " << name << ": L2 stretch " << unfolding.distortion.l2_stretch
                  << (unfolding.has_fallen_back() ? " (" + unfolding.fallback_reason + ")" : std::string()) << "\n";
      }
  }
}
