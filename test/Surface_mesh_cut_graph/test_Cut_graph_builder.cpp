// Tests of Cut_graph_builder.h (section 2.2: link the boundaries of a genus-0 surface into one disk)
// and of the planar embedding it rests on (internal/Planar_embedding.h).

#include <Surface_mesh_cut_graph_test/cut_graph_checks.h>
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Cut_graph_builder.h>
#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Polygonal_schema.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <type_traits>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace Surface_mesh_cut_graph_test;

// ---------------------------------------------------------------------------------------------
// Planar embedding

template <class TM>
class Planar_embedding_typed : public ::testing::Test {};
template <class TM>
class Cut_graph_builder_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(Planar_embedding_typed, Mesh_types);
TYPED_TEST_SUITE(Cut_graph_builder_typed, Mesh_types);

TYPED_TEST(Planar_embedding_typed, BijectiveWithSeveralHolesForEveryWeight)
{
  typedef TypeParam TM;
  typedef SMCG::internal::Embedding_weights W;
  for(int boundaries : {1, 2, 4, 6})
  {
    const TM tm = convert<TM>(generate_surface(0, boundaries, 6));
    SMCG::internal::Indexed_triangle_mesh<TM> indexed;
    SMCG::internal::build_indexed_triangle_mesh(tm, get(CGAL::vertex_point, tm), indexed);
    ASSERT_EQ(indexed.border_loops.size(), std::size_t(boundaries));
    const std::size_t outer = SMCG::internal::longest_border_loop(indexed);
    for(W w : {W::mean_value, W::floater_shape_preserving, W::uniform, W::cotangent, W::symmetric_mean_value})
    {
      SCOPED_TRACE(std::string(SMCG::internal::embedding_weights_name(w)) + " b=" + std::to_string(boundaries));
      SMCG::internal::Planar_embedding_options options;
      options.weights = w;
      const SMCG::internal::Flat_planar_embedding e = SMCG::internal::compute_flat_planar_embedding(indexed, outer, options);
      EXPECT_EQ(e.report.flipped_triangles, 0u);
      EXPECT_EQ(e.report.degenerate_triangles, 0u);
      EXPECT_EQ(e.report.flipped_fan_triangles, 0u);
      EXPECT_EQ(e.report.number_of_boundaries, std::size_t(boundaries));
      if(w != W::cotangent) { EXPECT_FALSE(e.report.fell_back_to_mean_value); }
      if(w != W::floater_shape_preserving) { EXPECT_EQ(e.report.floater_rows_with_uniform_weights, 0u); }
      // The outer loop on the unit circle, everything else strictly inside.
      std::vector<char> on_outer(indexed.vertices.size(), 0);
      for(std::size_t i : indexed.border_loops[outer]) on_outer[i] = 1;
      double total_area = 0.;
      for(std::size_t i = 0; i < e.uv.size(); ++i)
      {
        const double r = std::hypot(e.uv[i][0], e.uv[i][1]);
        if(on_outer[i]) { EXPECT_NEAR(r, 1., 1e-12); }
        else { EXPECT_LT(r, 1.); }
      }
      for(const auto& t : indexed.triangles)
      {
        const auto &a = e.uv[t[0]], &b = e.uv[t[1]], &c = e.uv[t[2]];
        total_area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
      }
      // The disk minus the (star-shaped) holes: positive and below the disk's area.
      EXPECT_GT(total_area, 0.);
      EXPECT_LT(total_area, CGAL_PI);
    }
  }
}

TYPED_TEST(Planar_embedding_typed, GenericEntryWritesAUvMap)
{
  typedef TypeParam TM;
  typedef Kernel::Point_2 Point_2;
  const TM tm = convert<TM>(generate_surface(0, 3, 5));
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), tm);
  const SMCG::internal::Planar_embedding_report report = SMCG::internal::compute_planar_embedding(
      tm, get(CGAL::vertex_point, tm), uv, boost::graph_traits<TM>::null_halfedge());
  EXPECT_EQ(report.flipped_triangles, 0u);
  EXPECT_EQ(report.number_of_boundaries, 3u);
  for(auto f : faces(tm))
  {
    auto h = halfedge(f, tm);
    EXPECT_EQ(CGAL::orientation(get(uv, source(h, tm)), get(uv, target(h, tm)), get(uv, target(next(h, tm), tm))),
              CGAL::LEFT_TURN);
  }
  // The caller's boundary on the circle.
  typename boost::graph_traits<TM>::halfedge_descriptor chosen = boost::graph_traits<TM>::null_halfedge();
  for(auto h : halfedges(tm))
    if(is_border(h, tm)) { chosen = h; break; }
  SMCG::internal::compute_planar_embedding(tm, get(CGAL::vertex_point, tm), uv, chosen);
  EXPECT_NEAR(std::hypot(get(uv, source(chosen, tm)).x(), get(uv, source(chosen, tm)).y()), 1., 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Builder on generated genus-0 surfaces with 0..6 boundaries

TYPED_TEST(Cut_graph_builder_typed, GeneratedGenusZeroEveryVariantAndSchedule)
{
  typedef TypeParam TM;
  for(int boundaries = 0; boundaries <= 6; ++boundaries)
  {
    const TM m_star = convert<TM>(generate_surface(0, boundaries, boundaries == 0 ? 3 : 6));
    ASSERT_EQ(SMCG::compute_mesh_topology(m_star).boundaries, std::size_t(boundaries));
    run_all_cases(m_star, "generate_surface(0, " + std::to_string(boundaries) + ")");
  }
}

TYPED_TEST(Cut_graph_builder_typed, OneBoundaryNeedsNoLink)
{
  typedef TypeParam TM;
  const TM m_star = convert<TM>(generate_surface(0, 1, 5));
  SMCG::Cut_graph_builder<TM> builder(m_star);
  SMCG::Cut_graph<TM> out;
  builder.build(SMCG::Cut_graph_builder_options<TM>(), out);
  EXPECT_EQ(out.statistics.link_paths, 0u);
  EXPECT_TRUE(SMCG::compute_mesh_topology(out.disk).is_disk());
  EXPECT_EQ(num_vertices(out.disk), num_vertices(m_star) + out.statistics.border_faces_split);
  EXPECT_TRUE(out.seam_edges.empty());
  EXPECT_EQ(out.statistics.number_of_embeddings, 0u); // nothing to link: no solve
}

TYPED_TEST(Cut_graph_builder_typed, EmbeddingWeightsAndCachedEmbedding)
{
  typedef TypeParam TM;
  const TM m_star = convert<TM>(generate_surface(0, 4, 6));
  SMCG::Cut_graph_builder<TM> builder(m_star);
  for(SMCG::Embedding_weights w : {SMCG::Embedding_weights::mean_value, SMCG::Embedding_weights::floater_shape_preserving,
                                   SMCG::Embedding_weights::uniform, SMCG::Embedding_weights::cotangent,
                                   SMCG::Embedding_weights::symmetric_mean_value})
  {
    SMCG::Cut_graph_builder_options<TM> options;
    options.weights = w;
    options.schedule = SMCG::Embedding_schedule::single;
    SMCG::Cut_graph<TM> out;
    builder.build(options, out);
    check_cut_graph(m_star, out, Case{options.variant, options.schedule, Source_kind::none},
                    std::string("weights ") + SMCG::internal::embedding_weights_name(w));
    EXPECT_LE(out.statistics.number_of_embeddings, 1u);
    // Same weights again: the embedding of M* is cached, no solve at all.
    SMCG::Cut_graph<TM> again;
    builder.build(options, again);
    EXPECT_EQ(again.statistics.number_of_embeddings, 0u);
    EXPECT_EQ(again.statistics.link_paths, out.statistics.link_paths);
    EXPECT_DOUBLE_EQ(again.statistics.link_path_length, out.statistics.link_path_length);
  }
}

TYPED_TEST(Cut_graph_builder_typed, InvalidOptionsThrow)
{
  typedef TypeParam TM;
  const TM m_star = convert<TM>(generate_surface(0, 3, 5));
  SMCG::Cut_graph_builder<TM> builder(m_star);
  SMCG::Cut_graph_builder_options<TM> options;
  options.variant = SMCG::Link_variant::source_point; // no source given
  SMCG::Cut_graph<TM> out;
  EXPECT_THROW(builder.build(options, out), std::invalid_argument);
  options.variant = SMCG::Link_variant::bifurcations;
  for(auto h : halfedges(m_star))
    if(!is_border(h, m_star) && !is_border(opposite(h, m_star), m_star)) { options.outer_boundary = h; break; }
  EXPECT_THROW(builder.build(options, out), std::invalid_argument);
}

// The caller's outer boundary is the one on the circle; link paths start there.
TYPED_TEST(Cut_graph_builder_typed, CallerChoosesTheOuterBoundary)
{
  typedef TypeParam TM;
  const TM m_star = convert<TM>(generate_surface(0, 5, 6));
  SMCG::Cut_graph_builder<TM> builder(m_star);
  std::vector<typename boost::graph_traits<TM>::halfedge_descriptor> one_per_loop;
  {
    SMCG::internal::Indexed_triangle_mesh<TM> indexed;
    SMCG::internal::build_indexed_triangle_mesh(m_star, get(CGAL::vertex_point, m_star), indexed);
    one_per_loop = indexed.border_loop_halfedges;
  }
  ASSERT_EQ(one_per_loop.size(), 5u);
  for(auto h : one_per_loop)
  {
    SMCG::Cut_graph_builder_options<TM> options;
    options.outer_boundary = h;
    options.variant = SMCG::Link_variant::no_bifurcations;
    SMCG::Cut_graph<TM> out;
    builder.build(options, out);
    check_cut_graph(m_star, out, Case{options.variant, options.schedule, Source_kind::none}, "caller's outer boundary");
  }
}

// ---------------------------------------------------------------------------------------------
// Real genus-0 meshes with several boundaries from CGAL's data set

TEST(Cut_graph_builder_data_set, CgalDataSetGenusZeroWithHoles)
{
  const std::vector<std::pair<std::string, std::size_t> > meshes = {
      {"mech-holes-shark.off", 4}, {"lion.off", 5}, {"holes.off", 7}, {"pig.off", 7}, {"head.off", 3}};
  for(const auto& entry : meshes)
  {
    Surface_mesh m_star;
    ASSERT_TRUE(read_mesh(cgal_data_path(entry.first), m_star)) << entry.first;
    const SMCG::Mesh_topology t = SMCG::compute_mesh_topology(m_star);
    ASSERT_EQ(t.genus, 0) << entry.first;
    ASSERT_EQ(t.components, 1u) << entry.first;
    ASSERT_EQ(t.boundaries, entry.second) << entry.first;
    run_all_cases(m_star, entry.first);
  }
}

// Link paths kept in the faces they cross (no flips over vertices) against geodesic link paths (the
// default): both give valid cuts on real meshes, and with one link to make (two boundaries, so the
// same pair of ends) the geodesic one is no longer.
TEST(Cut_graph_builder_data_set, GeodesicAndStripLinkPaths)
{
  const std::vector<std::string> names = {"mech-holes-shark.off", "lion.off", "head.off", "generated (0, 2)"};
  for(const std::string& name : names)
  {
    Surface_mesh m_star;
    if(name == names.back()) m_star = generate_surface(0, 2, 8);
    else ASSERT_TRUE(read_mesh(cgal_data_path(name), m_star)) << name;
    SMCG::Cut_graph_builder<Surface_mesh> builder(m_star);
    double length[2] = {0., 0.};
    std::size_t straightened[2] = {0, 0};
    for(int geodesic = 0; geodesic < 2; ++geodesic)
    {
      SMCG::Cut_graph_builder_options<Surface_mesh> options;
      options.geodesic_links = geodesic == 1;
      SMCG::Cut_graph<Surface_mesh> out;
      ASSERT_NO_THROW(builder.build(options, out)) << name;
      check_cut_graph(m_star, out, Case{options.variant, options.schedule, Source_kind::none},
                      name + (geodesic ? " geodesic" : " strip"));
      for(const auto& polyline : out.polylines)
        for(std::size_t k = 1; k < polyline.size(); ++k)
          length[geodesic] += std::sqrt(CGAL::squared_distance(polyline[k - 1], polyline[k]));
      straightened[geodesic] = out.statistics.straightened_links;
    }
    if(name != names.back()) EXPECT_GT(straightened[1], 0u) << name;
    if(name == names.back()) EXPECT_LE(length[1], length[0] * (1. + 1e-12)) << name;
  }
}

// The faces of a disk whose three corners lie on its border but that are not alone (one edge at
// least is interior): those an unfolding with a fixed border flattens.
std::size_t faces_with_three_corners_on_the_cut(const Surface_mesh& disk)
{
  std::size_t count = 0;
  for(auto f : faces(disk))
  {
    bool all_border = true, has_interior_edge = false;
    for(auto h : halfedges_around_face(halfedge(f, disk), disk))
    {
      all_border = all_border && bool(is_border(target(h, disk), disk));
      has_interior_edge = has_interior_edge || !is_border(opposite(h, disk), disk);
    }
    if(all_border && has_interior_edge) ++count;
  }
  return count;
}

// Faces with all three corners on the cut are split: after the build no face of the disk has three
// border corners (but a lone face), the surface is the same (area of the refined mesh), and without
// the option such faces are there on these meshes.
TEST(Cut_graph_builder_data_set, NoDiskFaceHasThreeCornersOnTheCut)
{
  const std::vector<std::string> names = {"mech-holes-shark.off", "lion.off", "head.off", "generated (0, 5)"};
  std::size_t splits = 0, left_without = 0;
  for(const std::string& name : names)
  {
    Surface_mesh m_star;
    if(name == names.back()) m_star = generate_surface(0, 5, 6);
    else ASSERT_TRUE(read_mesh(cgal_data_path(name), m_star)) << name;
    SMCG::Cut_graph_builder<Surface_mesh> builder(m_star);
    for(bool split : {true, false})
    {
      SMCG::Cut_graph_builder_options<Surface_mesh> options;
      options.split_border_faces = split;
      SMCG::Cut_graph<Surface_mesh> out;
      ASSERT_NO_THROW(builder.build(options, out)) << name;
      check_cut_graph(m_star, out, Case{options.variant, options.schedule, Source_kind::none}, name);
      const std::size_t squeezed = faces_with_three_corners_on_the_cut(out.disk);
      EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(out.refined_mesh), CGAL::Polygon_mesh_processing::area(m_star),
                  1e-9 * CGAL::Polygon_mesh_processing::area(m_star)) << name;
      if(split)
      {
        EXPECT_EQ(squeezed, 0u) << name;
        splits += out.statistics.border_faces_split;
      }
      else
      {
        EXPECT_EQ(out.statistics.border_faces_split, 0u) << name;
        left_without += squeezed;
      }
    }
  }
  EXPECT_GT(splits, 0u);
  EXPECT_GT(left_without, 0u);
}

// Edges between coplanar faces are flipped where that raises the smallest angle: the surface, its
// vertices and the cut stay the same (area, vertex count, cut length), the cut is still valid, no
// face has three corners on the cut, and the smallest angles and the count of faces under 5 degrees
// are no worse than without the flips (and better somewhere).
TEST(Cut_graph_builder_data_set, FlatFlipsRaiseTheSmallestAngleWithoutMovingTheSurface)
{
  const std::vector<std::string> names = {"mech-holes-shark.off", "lion.off", "head.off", "generated (0, 5)"};
  auto face_angles = [](const Surface_mesh& tm, double& smallest, std::size_t& under_5) {
    smallest = 180.;
    under_5 = 0;
    for(auto f : faces(tm))
    {
      double face_smallest = 180.;
      for(auto h : halfedges_around_face(halfedge(f, tm), tm))
      {
        const auto p = tm.point(source(h, tm)), q = tm.point(target(h, tm)), r = tm.point(target(next(h, tm), tm));
        const auto u = p - q, v = r - q;
        const double angle = std::atan2(std::sqrt(CGAL::cross_product(u, v).squared_length()), u * v) * 180. / CGAL_PI;
        face_smallest = (std::min)(face_smallest, angle);
      }
      smallest = (std::min)(smallest, face_smallest);
      if(face_smallest < 5.) ++under_5;
    }
  };
  std::size_t flips = 0, fewer_slivers = 0;
  for(const std::string& name : names)
  {
    Surface_mesh m_star;
    if(name == names.back()) m_star = generate_surface(0, 5, 6);
    else ASSERT_TRUE(read_mesh(cgal_data_path(name), m_star)) << name;
    SMCG::Cut_graph_builder<Surface_mesh> builder(m_star);
    double smallest[2] = {0., 0.}, cut_length[2] = {0., 0.};
    std::size_t under_5[2] = {0, 0}, vertices[2] = {0, 0};
    for(int flip = 0; flip < 2; ++flip)
    {
      SMCG::Cut_graph_builder_options<Surface_mesh> options;
      options.flip_flat_edges = flip == 1;
      options.vertex_move_tolerance = 0.; // the flips alone
      SMCG::Cut_graph<Surface_mesh> out;
      ASSERT_NO_THROW(builder.build(options, out)) << name;
      check_cut_graph(m_star, out, Case{options.variant, options.schedule, Source_kind::none},
                      name + (flip ? " flips" : " no flips"));
      EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(out.refined_mesh), CGAL::Polygon_mesh_processing::area(m_star),
                  1e-9 * CGAL::Polygon_mesh_processing::area(m_star)) << name;
      EXPECT_EQ(faces_with_three_corners_on_the_cut(out.disk), 0u) << name;
      face_angles(out.refined_mesh, smallest[flip], under_5[flip]);
      cut_length[flip] = out.statistics.cut_length;
      vertices[flip] = num_vertices(out.refined_mesh);
      if(flip) flips += out.statistics.flat_edges_flipped;
      else EXPECT_EQ(out.statistics.flat_edges_flipped, 0u) << name;
    }
    EXPECT_EQ(vertices[1], vertices[0]) << name;
    EXPECT_NEAR(cut_length[1], cut_length[0], 1e-9 * cut_length[0]) << name;
    EXPECT_GE(smallest[1], smallest[0] - 1e-9) << name;
    EXPECT_LE(under_5[1], under_5[0]) << name;
    if(under_5[1] < under_5[0]) ++fewer_slivers;
  }
  EXPECT_GT(flips, 0u);
  EXPECT_GT(fewer_slivers, 0u);
}

TEST(Cut_graph_builder_data_set, PolyhedronOnARealMesh)
{
  Polyhedron m_star;
  ASSERT_TRUE(read_mesh(cgal_data_path("mech-holes-shark.off"), m_star));
  run_all_cases(m_star, "mech-holes-shark.off (Polyhedron_3)");
}

// ---------------------------------------------------------------------------------------------
// Chained with the handle cutter: genus g -> M* (genus 0, b̄ boundaries) -> disk, with the
// meridian gluing, so that the refined mesh is the input surface again.


TYPED_TEST(Cut_graph_builder_typed, ChainedWithTheHandleCutter)
{
  typedef TypeParam TM;
  for(int genus = 1; genus <= 3; ++genus)
    for(int boundaries : {0, 2})
    {
      const TM input = convert<TM>(generate_surface(genus, boundaries, 4));
      check_chain(input, genus, boundaries,
                  "generate_surface(" + std::to_string(genus) + ", " + std::to_string(boundaries) + ")");
    }
}

// ---------------------------------------------------------------------------------------------
// Regressions.

// knot.off / knot1.off (genus 1, closed): M* is a long tube whose two boundaries (the meridian's
// sides) lie at its two ends. Its Tutte embedding shrinks exponentially along the tube, so the
// inner hole and its neighbourhood collapse numerically to one point (hundreds of flipped and
// degenerate triangles): the closest-pair segment cannot be traced. The builder used to throw
// "leaves the surface even on a fresh embedding"; it now lays that link path along a shortest
// interior edge path, counted in `edge_path_fallbacks`.
template <class TM>
void check_chain_with_collapsed_embedding(const TM& input, int genus, const std::vector<Case>& cases,
                                          const std::string& what)
{
  const Genus_zero_stage<TM> stage(input);
  const auto& cutter = stage.cutter;
  const TM& m_star = stage.m_star;
  const SMCG::Mesh_topology& star = stage.star;
  ASSERT_EQ(star.genus, 0) << what;
  const auto labels = stage.labelled.first;
  const auto gluing = stage.labelled.second;
  SMCG::Cut_graph_builder<TM> builder(m_star, labels);
  builder.set_vertex_gluing(gluing);
  for(const Case& c : cases)
  {
    SCOPED_TRACE(what + " " + case_name(c));
    SMCG::Cut_graph_builder_options<TM> options;
    options.variant = c.variant;
    options.schedule = c.schedule;
    options.source_point = pick_source(m_star, c.source);
    SMCG::Cut_graph<TM> out;
    ASSERT_NO_THROW(builder.build(options, out));
    EXPECT_TRUE(SMCG::compute_mesh_topology(out.disk).is_disk());
    EXPECT_EQ(out.statistics.link_paths, expected_link_paths<TM>(star.boundaries, c));
    EXPECT_LE(out.statistics.edge_path_fallbacks, out.statistics.link_paths);
    const SMCG::Mesh_topology refined = SMCG::compute_mesh_topology(out.refined_mesh);
    EXPECT_EQ(refined.genus, genus);
    EXPECT_EQ(refined.boundaries, 0u);
    const double a = area(input);
    EXPECT_NEAR(area(out.disk), a, 1e-9 * a);
    const SMCG::Glued_surface glued = SMCG::compute_polygonal_schema(out.disk, out.labels).glue();
    EXPECT_TRUE(glued.is_manifold);
    EXPECT_EQ(glued.genus, genus);
    EXPECT_EQ(glued.boundaries, 0u);
  }
}

TEST(Cut_graph_builder_regression, KnotTubesCollapseInTheEmbedding)
{
  const std::vector<Case> cases = {
      Case{SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::single, Source_kind::none},
      Case{SMCG::Link_variant::no_bifurcations, SMCG::Embedding_schedule::paper, Source_kind::none},
      Case{SMCG::Link_variant::source_point, SMCG::Embedding_schedule::single, Source_kind::interior}};
  for(const std::string name : {"knot.off", "knot1.off"})
  {
    Surface_mesh input;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), input)) << name;
    ASSERT_EQ(SMCG::compute_mesh_topology(input).genus, 1) << name;
    check_chain_with_collapsed_embedding(input, 1, cases, name);
  }
}

TEST(Cut_graph_builder_regression, GenusNinePlateWithAnInteriorSource)
{
  const std::vector<Case> cases = {
      Case{SMCG::Link_variant::source_point, SMCG::Embedding_schedule::single, Source_kind::interior}};
  check_chain_with_collapsed_embedding(generate_surface(9, 0, 4), 9, cases, "generate_surface(9, 0, 4)");
}

// The genus-9 plate (generate_surface(9, 0, 4), 2800 vertices): its M* is a long strip of bars
// with 18 boundaries, and the longest one lies near an end. The single schedule used to embed M*
// from it: the barycentric embedding shrinks about tenfold per unit of length along the bars, the
// holes at the far end collapsed (38 flipped triangles with mean-value weights, 162 with the
// symmetric ones), a segment there could not be traced and the builder re-embedded
// (`reembeddings == 1`, two factorizations). The same happened on the genus-10 plate at 100k and
// 1M vertices. The single schedule now puts a central boundary on the circle: one flip-free
// embedding serves every link, as the closest-pair argument says.
TEST(Cut_graph_builder_regression, GenusNinePlateNeedsOneEmbeddingWithTheSingleSchedule)
{
  typedef Surface_mesh TM;
  const TM input = generate_surface(9, 0, 4);
  const Genus_zero_stage<TM> stage(input);
  const TM& m_star = stage.m_star;
  ASSERT_EQ(stage.star.genus, 0);
  ASSERT_EQ(stage.star.boundaries, 18u);
  const Case c{SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::single, Source_kind::none};
  for(SMCG::Embedding_weights w : {SMCG::Embedding_weights::mean_value, SMCG::Embedding_weights::symmetric_mean_value})
  {
    const std::string what = std::string("generate_surface(9, 0, 4) ") + SMCG::internal::embedding_weights_name(w);
    SCOPED_TRACE(what);
    SMCG::Cut_graph_builder_options<TM> options;
    options.variant = c.variant;
    options.schedule = c.schedule;
    options.weights = w;
    // Every boundary its own label: the invariants of `check_cut_graph` (the refined mesh is M*).
    {
      SMCG::Cut_graph_builder<TM> builder(m_star);
      SMCG::Cut_graph<TM> out;
      ASSERT_NO_THROW(builder.build(options, out));
      check_cut_graph(m_star, out, c, what);
      EXPECT_EQ(out.statistics.reembeddings, 0u);
      EXPECT_EQ(out.statistics.number_of_embeddings, 1u);
      EXPECT_EQ(out.statistics.edge_path_fallbacks, 0u);
    }
    // With the cutter's labels and gluing: the schema glues back to the genus-9 input.
    {
      SMCG::Cut_graph_builder<TM> builder(m_star, stage.labelled.first);
      builder.set_vertex_gluing(stage.labelled.second);
      SMCG::Cut_graph<TM> out;
      ASSERT_NO_THROW(builder.build(options, out));
      EXPECT_EQ(out.statistics.reembeddings, 0u);
      EXPECT_EQ(out.statistics.number_of_embeddings, 1u);
      EXPECT_EQ(out.statistics.flipped_triangles, 0u);
      EXPECT_TRUE(SMCG::compute_mesh_topology(out.disk).is_disk());
      const SMCG::Mesh_topology refined = SMCG::compute_mesh_topology(out.refined_mesh);
      EXPECT_EQ(refined.genus, 9);
      EXPECT_EQ(refined.boundaries, 0u);
      const double a = area(input);
      EXPECT_NEAR(area(out.refined_mesh), a, 1e-9 * a);
      const SMCG::Polygonal_schema schema = SMCG::compute_polygonal_schema(out.disk, out.labels);
      const SMCG::Glued_surface glued = schema.glue();
      EXPECT_TRUE(glued.is_manifold) << schema.to_string();
      EXPECT_TRUE(glued.is_orientable) << schema.to_string();
      EXPECT_EQ(glued.genus, 9) << schema.to_string();
      EXPECT_EQ(glued.boundaries, 0u) << schema.to_string();
    }
  }
}

// Through a source point on a meridian (section 2.2, "with a given source point"): M* holds two
// copies of s, one on each side of the meridian. The links used to start from both copies (the
// second one once its side was linked), which split that side: eight.off had 11 sides instead of
// 3b̄ - 2 = 10. Every link must start at s or at a copy the link cuts made of it.
template <class TM>
void check_source_on_a_meridian(const TM& input, int genus, const std::string& what)
{
  typedef boost::graph_traits<TM> GT;
  const Genus_zero_stage<TM> stage(input);
  const auto& cutter = stage.cutter;
  const TM& m_star = stage.m_star;
  const SMCG::Mesh_topology& star = stage.star;
  ASSERT_EQ(star.genus, 0) << what;
  ASSERT_EQ(star.boundaries, std::size_t(2 * genus)) << what << ": every meridian closed";
  const auto labels = stage.labelled.first;
  const auto gluing = stage.labelled.second;
  std::map<std::size_t, std::size_t> class_size;
  for(auto v : vertices(m_star)) ++class_size[get(gluing, v)];
  // s: a meridian vertex, so that its partner copy is a vertex of M* too.
  typename GT::vertex_descriptor s = GT::null_vertex();
  for(auto v : vertices(m_star))
    if(is_border(v, m_star) && class_size[get(gluing, v)] >= 2) { s = v; break; }
  ASSERT_NE(s, GT::null_vertex()) << what;

  SMCG::Cut_graph_builder<TM> builder(m_star, labels);
  builder.set_vertex_gluing(gluing);
  const std::size_t b = star.boundaries;
  for(SMCG::Embedding_schedule schedule : {SMCG::Embedding_schedule::single, SMCG::Embedding_schedule::paper})
  {
    SCOPED_TRACE(what + " " + SMCG::embedding_schedule_name(schedule));
    SMCG::Cut_graph_builder_options<TM> options;
    options.variant = SMCG::Link_variant::source_point;
    options.schedule = schedule;
    options.source_point = s;
    SMCG::Cut_graph<TM> out;
    ASSERT_NO_THROW(builder.build(options, out));
    EXPECT_TRUE(SMCG::compute_mesh_topology(out.disk).is_disk());
    EXPECT_EQ(out.statistics.link_paths, b - 1);
    EXPECT_EQ(out.statistics.bifurcations, 0u);
    const SMCG::Mesh_topology refined = SMCG::compute_mesh_topology(out.refined_mesh);
    EXPECT_EQ(refined.genus, genus);
    EXPECT_EQ(refined.boundaries, 0u);
    const SMCG::Polygonal_schema schema = SMCG::compute_polygonal_schema(out.disk, out.labels);
    EXPECT_EQ(schema.number_of_sides(), 3 * b - 2) << schema.to_string();
    const SMCG::Glued_surface glued = schema.glue();
    EXPECT_TRUE(glued.is_manifold) << schema.to_string();
    EXPECT_TRUE(glued.is_orientable) << schema.to_string();
    EXPECT_EQ(glued.genus, genus) << schema.to_string();
    EXPECT_EQ(glued.boundaries, 0u) << schema.to_string();
  }
}

TEST(Cut_graph_builder_regression, EightThroughASourceOnAMeridian)
{
  Surface_mesh input;
  ASSERT_TRUE(read_mesh(cgal_data_path("eight.off"), input));
  ASSERT_EQ(SMCG::compute_mesh_topology(input).genus, 2);
  check_source_on_a_meridian(input, 2, "eight.off");
}

// Higher genus through a source point on a meridian: 24 boundaries of M*, 23 link paths from s.
TEST(Cut_graph_builder_regression, GenusTwelveThroughASourceOnAMeridian)
{
  check_source_on_a_meridian(generate_surface(12, 0, 4), 12, "generate_surface(12, 0, 4)");
}

// The growth guard: a disk that outgrows the limit stops the builder with a runtime_error that
// names the problem (here a limit of M*'s own size, which the first link path's copies exceed),
// and the same build passes under the default limit.
TEST(Cut_graph_builder_regression, GrowthGuardGivesAClearError)
{
  const Surface_mesh m_star = generate_surface(0, 6, 4);
  SMCG::Cut_graph_builder<Surface_mesh> builder(m_star);
  for(SMCG::Link_variant variant : {SMCG::Link_variant::source_point, SMCG::Link_variant::bifurcations})
  {
    SCOPED_TRACE(SMCG::link_variant_name(variant));
    SMCG::Cut_graph_builder_options<Surface_mesh> options;
    options.variant = variant;
    options.source_point = pick_source(m_star, Source_kind::interior);
    SMCG::Cut_graph<Surface_mesh> out;
    ASSERT_NO_THROW(builder.build(options, out));
    EXPECT_TRUE(SMCG::compute_mesh_topology(out.disk).is_disk());
    options.maximum_growth = 1.;
    options.growth_allowance = 0;
    try
    {
      builder.build(options, out);
      ADD_FAILURE() << "no error past the growth limit";
    }
    catch(const std::runtime_error& e)
    {
      const std::string message = e.what();
      // (Through a source point the size is known before the surgery: "would grow to".)
      EXPECT_NE(message.find(variant == SMCG::Link_variant::source_point ? "the disk would grow to" : "the disk grew to"),
                std::string::npos) << message;
      EXPECT_NE(message.find("link paths"), std::string::npos) << message;
      EXPECT_NE(message.find("cross"), std::string::npos) << message;
      EXPECT_NE(message.find(std::to_string(num_vertices(m_star)) + " vertices"), std::string::npos) << message;
    }
  }
}

// A plate of `n` x `n` unit cells with a hole at every cell of odd row and column (holes two cells
// apart, away from the rim), reached from below through a channel one cell wide and `length`
// cells long: every vertex of the channel lies on the outer boundary.
inline Surface_mesh plate_behind_a_channel(int n, int length)
{
  Surface_mesh mesh;
  std::map<std::pair<int, int>, Surface_mesh::Vertex_index> index;
  auto vertex = [&](int i, int j) {
    auto it = index.find(std::make_pair(i, j));
    if(it != index.end()) return it->second;
    const auto v = mesh.add_vertex(Surface_mesh::Point(i, j, 0.1 * std::sin(0.7 * i + 0.3 * j)));
    index.emplace(std::make_pair(i, j), v);
    return v;
  };
  auto add_cell = [&](int i, int j) {
    mesh.add_face(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
    mesh.add_face(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
  };
  const int channel = n / 2;
  for(int j = 0; j < length; ++j) add_cell(channel, j);
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      if(!(i % 2 == 1 && j % 2 == 1 && i <= n - 2 && j <= n - 2)) add_cell(i, length + j);
  return mesh;
}

// Through a source point at the mouth of a channel without interior vertices (the cheese.off case
// in small): every link path must cross the channel's faces. Paths laid one after the other would
// each cross every edge the earlier ones left across the channel; the tree of paths side by side
// crosses each face of M* once per path through it.
TYPED_TEST(Cut_graph_builder_typed, SourceInAStripWithoutInteriorVertices)
{
  typedef TypeParam TM;
  typedef boost::graph_traits<TM> GT;
  const int n = 12, length = 6;
  const TM m_star = convert<TM>(plate_behind_a_channel(n, length));
  const SMCG::Mesh_topology star = SMCG::compute_mesh_topology(m_star);
  ASSERT_EQ(star.genus, 0);
  ASSERT_EQ(star.boundaries, std::size_t(1 + ((n - 1) / 2) * ((n - 1) / 2)));
  // s: the lower left corner of the channel, whose neighbours are all on the boundary.
  typename GT::vertex_descriptor s = GT::null_vertex();
  const auto vpm = get(CGAL::vertex_point, m_star);
  for(auto v : vertices(m_star))
    if(get(vpm, v).y() == 0. && get(vpm, v).x() == double(n / 2)) s = v;
  ASSERT_NE(s, GT::null_vertex());
  for(auto h : CGAL::halfedges_around_target(s, m_star)) ASSERT_TRUE(is_border(source(h, m_star), m_star));
  SMCG::Cut_graph_builder<TM> builder(m_star);
  for(SMCG::Embedding_schedule schedule : {SMCG::Embedding_schedule::single, SMCG::Embedding_schedule::paper})
  {
    const Case c{SMCG::Link_variant::source_point, schedule, Source_kind::on_boundary};
    SMCG::Cut_graph_builder_options<TM> options;
    options.variant = c.variant;
    options.schedule = c.schedule;
    options.source_point = s;
    SMCG::Cut_graph<TM> out;
    ASSERT_NO_THROW(builder.build(options, out)) << case_name(c);
    check_cut_graph(m_star, out, c, "plate behind a channel");
    EXPECT_EQ(out.statistics.edge_path_fallbacks, 0u);
    // Each path crosses at most two faces per cell on its way (up the channel, then across the
    // plate), and each crossing costs two disk vertices.
    const std::size_t paths = star.boundaries - 1;
    EXPECT_LE(num_vertices(out.disk), num_vertices(m_star) + 2 * paths * (2 * (length + 2 * n) + 2)) << case_name(c);
  }
}

// Closed genus-0 meshes with 4 vertices: the farthest vertex is a neighbour, so the slit used to
// be one edge, and the disk a digon (two border edges), which the seam-mesh unfolding rejects.
TYPED_TEST(Cut_graph_builder_typed, TetrahedronSlitHasTwoEdges)
{
  typedef TypeParam TM;
  for(const std::string name : {"tetrahedron.off", "reference_tetrahedron.off"})
  {
    TM m_star;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), m_star)) << name;
    ASSERT_EQ(num_vertices(m_star), 4u) << name;
    SMCG::Cut_graph_builder<TM> builder(m_star);
    for(const Case& c : all_cases())
    {
      SMCG::Cut_graph_builder_options<TM> options;
      options.variant = c.variant;
      options.schedule = c.schedule;
      options.source_point = pick_source(m_star, c.source);
      SMCG::Cut_graph<TM> out;
      ASSERT_NO_THROW(builder.build(options, out)) << name << " " << case_name(c);
      EXPECT_EQ(out.seam_edges.size(), 2u) << name;
      EXPECT_EQ(out.disk_boundary.size(), 4u) << name;
      EXPECT_EQ(num_vertices(out.disk), 5u + out.statistics.border_faces_split) << name;
      check_cut_graph(m_star, out, c, name);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// A result that is copied or moved reads its own meshes: the original is destroyed first.

TYPED_TEST(Cut_graph_builder_typed, CopiesAndMovesReadTheirOwnMeshes)
{
  typedef TypeParam TM;
  typedef SMCG::Cut_graph<TM> Cut_graph;
  const TM m_star = convert<TM>(generate_surface(0, 4, 6));
  SMCG::Cut_graph_builder<TM> builder(m_star);
  const SMCG::Cut_graph_builder_options<TM> options;
  const Case c{options.variant, options.schedule, Source_kind::none};
  std::unique_ptr<Cut_graph> original(new Cut_graph());
  builder.build(options, *original);
  const std::size_t sides = SMCG::compute_polygonal_schema(original->disk, original->labels).number_of_sides();

  Cut_graph copy(*original);
  Cut_graph assigned;
  builder.build(options, assigned); // assigned over a built value, whose label map must be released first
  assigned = *original;
  Cut_graph moved(std::move(*original));
  EXPECT_TRUE(CGAL::is_empty(original->disk));
  builder.build(options, *original); // a moved-from value can be built into again
  check_cut_graph(m_star, *original, c, "built into after a move");
  original.reset();
  Cut_graph move_assigned;
  builder.build(options, move_assigned);
  move_assigned = Cut_graph(copy);
  for(const Cut_graph* out : {&copy, &assigned, &moved, &move_assigned})
  {
    check_cut_graph(m_star, *out, c, "a copy or a move");
    const SMCG::Polygonal_schema schema = SMCG::compute_polygonal_schema(out->disk, out->labels);
    EXPECT_EQ(schema.number_of_sides(), sides);
    EXPECT_TRUE(schema.glue().is_manifold);
    for(const auto& vv : out->disk_to_refined_vertices)
      ASSERT_EQ(get(CGAL::vertex_point, out->disk, vv.first), get(CGAL::vertex_point, out->refined_mesh, vv.second));
  }
}
