// Tests of the hybrid linkers (internal/Dijkstra_linker.h): link paths along the edges of M* by
// Dijkstra's algorithm, with the stretch term (Linker::dijkstra) and without any planar
// parameterization (Linker::dijkstra_without_parameterization). Every output invariant of the
// planar linker must hold, and the disk must have the faces of M* (no refinement) unless a link
// had to leave a start through a face.

#include <Surface_mesh_cut_graph_test/cut_graph_checks.h>
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Cut_graph_builder.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace Surface_mesh_cut_graph_test;

namespace {

const SMCG::Linker dijkstra_linkers[] = {SMCG::Linker::dijkstra, SMCG::Linker::dijkstra_without_parameterization};

template <class TM>
void check_unrefined(const TM& m_star, SMCG::Linker linker, double lambda, const std::string& what)
{
  SCOPED_TRACE(what + " " + SMCG::linker_name(linker) + " lambda " + std::to_string(lambda));
  SMCG::Cut_graph_builder<TM> builder(m_star);
  SMCG::Cut_graph_builder_options<TM> options;
  options.linker = linker;
  options.dijkstra_lambda = lambda;
  SMCG::Cut_graph<TM> out;
  ASSERT_NO_THROW(builder.build(options, out));
  Case c{SMCG::Link_variant::bifurcations, SMCG::Embedding_schedule::paper, Source_kind::none, linker};
  check_cut_graph(m_star, out, c, what);
  if(out.statistics.edge_path_fallbacks == 0)
  {
    EXPECT_EQ(num_faces(out.disk), num_faces(m_star));
    EXPECT_EQ(num_vertices(out.refined_mesh), num_vertices(m_star));
  }
  bool has_interior_vertex = false;
  for(auto v : vertices(m_star)) has_interior_vertex = has_interior_vertex || !is_border(v, m_star);
  const bool embeds = linker == SMCG::Linker::dijkstra && lambda < 1. && has_interior_vertex;
  EXPECT_EQ(out.statistics.number_of_embeddings, embeds && out.statistics.input_boundaries > 1 ? 1u : 0u);
}

} // namespace

template <class TM>
class Dijkstra_linker_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(Dijkstra_linker_typed, Mesh_types);

TYPED_TEST(Dijkstra_linker_typed, GeneratedGenusZeroEveryVariant)
{
  typedef TypeParam TM;
  for(SMCG::Linker linker : dijkstra_linkers)
    for(int boundaries = 0; boundaries <= 6; ++boundaries)
    {
      const TM m_star = convert<TM>(generate_surface(0, boundaries, boundaries == 0 ? 3 : 6));
      run_all_cases(m_star, "generate_surface(0, " + std::to_string(boundaries) + ")", linker);
    }
}

TYPED_TEST(Dijkstra_linker_typed, CutsAlongTheEdgesOfMStar)
{
  typedef TypeParam TM;
  const TM m_star = convert<TM>(generate_surface(0, 5, 6));
  for(double lambda : {0., 0.5, 1.}) check_unrefined(m_star, SMCG::Linker::dijkstra, lambda, "generate_surface(0, 5)");
  check_unrefined(m_star, SMCG::Linker::dijkstra_without_parameterization, 1., "generate_surface(0, 5)");
}

// With λ = 1 the hybrid linker weighs edges by length alone, from the same (longest) boundary, so
// it must make the same cut as the variant without parameterization, and solve nothing; with
// λ = 0 it follows the stretch, solves one embedding, and its cut is no shorter.
TYPED_TEST(Dijkstra_linker_typed, LengthOnlyIsTheVariantWithoutParameterization)
{
  typedef TypeParam TM;
  const TM m_star = convert<TM>(generate_surface(0, 4, 6));
  SMCG::Cut_graph_builder<TM> builder(m_star);
  SMCG::Cut_graph_builder_options<TM> options;
  options.linker = SMCG::Linker::dijkstra_without_parameterization;
  SMCG::Cut_graph<TM> without;
  builder.build(options, without);
  options.linker = SMCG::Linker::dijkstra;
  options.dijkstra_lambda = 1.;
  SMCG::Cut_graph<TM> length_only;
  builder.build(options, length_only);
  EXPECT_NEAR(length_only.statistics.link_path_length, without.statistics.link_path_length,
              1e-12 * without.statistics.link_path_length);
  EXPECT_EQ(num_vertices(length_only.disk), num_vertices(without.disk));
  EXPECT_EQ(without.statistics.number_of_embeddings, 0u);
  EXPECT_EQ(length_only.statistics.number_of_embeddings, 0u);
}

TYPED_TEST(Dijkstra_linker_typed, ChainedWithTheHandleCutter)
{
  typedef TypeParam TM;
  for(SMCG::Linker linker : dijkstra_linkers)
    for(int genus = 1; genus <= 3; ++genus)
      for(int boundaries : {0, 2})
        check_chain(convert<TM>(generate_surface(genus, boundaries, 4)), genus, boundaries,
                    "generate_surface(" + std::to_string(genus) + ", " + std::to_string(boundaries) + ")", linker);
}

TEST(Dijkstra_linker_data_set, CgalDataSetGenusZeroWithHoles)
{
  for(const char* name : {"mech-holes-shark.off", "lion.off", "holes.off", "pig.off", "head.off"})
  {
    Surface_mesh m_star;
    ASSERT_TRUE(read_mesh(cgal_data_path(name), m_star)) << name;
    for(SMCG::Linker linker : dijkstra_linkers) run_all_cases(m_star, name, linker);
    check_unrefined(m_star, SMCG::Linker::dijkstra, 0.5, name);
  }
}

// A band of one row of triangles between two boundaries has no interior vertex to embed: the
// stretch term is dropped and the link runs along one edge (data-set components such as those of
// ALSTOM_TEST4 and b9_mesh are like this).
TEST(Dijkstra_linker_regression, BandWithoutInteriorVertex)
{
  Surface_mesh band;
  const int n = 8;
  std::vector<Surface_mesh::Vertex_index> bottom, top;
  for(int i = 0; i < n; ++i)
  {
    const double a = 2. * 3.141592653589793 * i / n;
    bottom.push_back(band.add_vertex(Kernel::Point_3(std::cos(a), std::sin(a), 0.)));
    top.push_back(band.add_vertex(Kernel::Point_3(std::cos(a), std::sin(a), 1.)));
  }
  for(int i = 0; i < n; ++i)
  {
    const int j = (i + 1) % n;
    band.add_face(bottom[i], bottom[j], top[i]);
    band.add_face(top[i], bottom[j], top[j]);
  }
  ASSERT_EQ(SMCG::compute_mesh_topology(band).boundaries, 2u);
  SMCG::Cut_graph_builder<Surface_mesh> builder(band);
  for(SMCG::Linker linker : dijkstra_linkers)
  {
    for(const Case& c : all_cases(linker))
    {
      if(c.source == Source_kind::interior) continue; // the band has no interior vertex
      SMCG::Cut_graph_builder_options<Surface_mesh> options;
      options.linker = c.linker;
      options.variant = c.variant;
      options.source_point = pick_source(band, c.source);
      SMCG::Cut_graph<Surface_mesh> out;
      ASSERT_NO_THROW(builder.build(options, out)) << case_name(c);
      check_cut_graph(band, out, c, "one-row band");
    }
    check_unrefined(band, linker, 0.5, "one-row band");
  }
}
