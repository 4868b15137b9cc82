// Tests of IO/write_cut_views.h, the files read back here: on the cut of eight.off and of a torus
// with two boundaries (compute_cut_graph(), seam_side_labels()), the labelled OBJ has the vertices of
// the cut, one group and material per meridian and link path, and every seam edge once in the
// polylines of its own curve; the .mtl has a material per group in the colour of its curve; the
// seam PLY has every vertex in its colour, every face, and every seam and boundary edge once in the
// colour of its side. The chaining of edges into polylines (internal::chain_edges) on a loop with a
// tail, and the curves' names.

#include <Surface_mesh_cut_graph_test/unfolded_mesh.h>

#include <CGAL/Surface_mesh_cut_graph/IO/write_cut_views.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolding_svg.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

typedef Surface_mesh::Vertex_index Vertex_index;

// The colour "#rrggbb" as three numbers 0..255.
std::array<int, 3> colour_components(const std::string& colour)
{
  EXPECT_EQ(colour.size(), 7u) << colour;
  return {{std::stoi(colour.substr(1, 2), nullptr, 16), std::stoi(colour.substr(3, 2), nullptr, 16),
           std::stoi(colour.substr(5, 2), nullptr, 16)}};
}

// The vertices at the ends of the seam edges, in the order of vertices(mesh).
std::vector<Vertex_index> seam_vertices(const Unfolded_mesh& unfolded)
{
  const Surface_mesh& mesh = unfolded.mesh();
  std::set<Vertex_index> ends;
  for(auto e : unfolded.result.cut_graph.seam_edges)
  {
    ends.insert(source(halfedge(e, mesh), mesh));
    ends.insert(target(halfedge(e, mesh), mesh));
  }
  std::vector<Vertex_index> ordered;
  for(auto v : vertices(mesh))
    if(ends.count(v)) ordered.push_back(v);
  return ordered;
}

// The name of the curve along edge `e` of the cut.
std::string curve_of(const Unfolded_mesh& unfolded, Surface_mesh::Edge_index e)
{
  return SMCG::IO::cut_curve_name(unfolded.side_labels[std::size_t(halfedge(e, unfolded.mesh()))]);
}

} // namespace

TEST(write_cut_views, CutEdgesChainIntoPolylines)
{
  // A square loop 0-1-2-3-0 and a path 4-5-6 hanging from vertex 0 (0 has degree 3).
  const std::vector<std::array<std::size_t, 2> > edges = {{{0, 1}}, {{2, 1}}, {{2, 3}}, {{3, 0}}, {{0, 4}}, {{4, 5}}, {{6, 5}}};
  const auto chains = SMCG::internal::chain_edges(edges);
  std::size_t used = 0;
  for(const auto& chain : chains) used += chain.size() - 1;
  EXPECT_EQ(used, edges.size()) << "each edge once";
  ASSERT_EQ(chains.size(), 2u);
  for(const auto& chain : chains)
    if(chain.size() == 5)
    {
      EXPECT_EQ(chain.front(), 0u);
      EXPECT_EQ(chain.back(), 0u) << "the loop is closed";
    }
    else
    {
      ASSERT_EQ(chain.size(), 4u);
      EXPECT_EQ(std::min(chain.front(), chain.back()), 0u);
      EXPECT_EQ(std::max(chain.front(), chain.back()), 6u);
    }
}

TEST(write_cut_views, CurveNamesCountFromOne)
{
  SMCG::Boundary_label label;
  label.kind = SMCG::Boundary_label::link_path;
  label.index = 11;
  EXPECT_EQ(SMCG::IO::cut_curve_name(label), "link_12");
  label.kind = SMCG::Boundary_label::meridian;
  label.index = 0;
  label.is_reversed = true;
  EXPECT_EQ(SMCG::IO::cut_curve_name(label), "meridian_1") << "both sides of a curve share its name";
  label.kind = SMCG::Boundary_label::input_boundary;
  label.index = 2;
  EXPECT_EQ(SMCG::IO::cut_curve_name(label), "boundary_3");
}

TEST(write_cut_views, LabelledCutObjHasEachSeamEdgeOnceInItsCurve)
{
  Unfolded_mesh& eight = unfolded_eight();
  const Surface_mesh& mesh = eight.mesh();
  std::ostringstream out;
  out.precision(17);
  SMCG::IO::write_labelled_cut_obj(out, mesh, eight.side_label_map(), "eight_cut.mtl");
  std::istringstream in(out.str());
  std::string line, group, material_library;
  std::vector<Point_3> positions;
  std::vector<std::string> groups;
  std::map<std::string, std::vector<std::vector<std::size_t> > > polylines; // of each group, 0-based
  while(std::getline(in, line))
  {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if(tag == "v") { double x, y, z; words >> x >> y >> z; positions.emplace_back(x, y, z); }
    else if(tag == "mtllib") words >> material_library;
    else if(tag == "g") { words >> group; groups.push_back(group); }
    else if(tag == "usemtl") { std::string material; words >> material; EXPECT_EQ(material, group); }
    else if(tag == "l")
    {
      ASSERT_FALSE(group.empty()) << "a polyline before the first group";
      std::vector<std::size_t> polyline;
      for(std::size_t k; words >> k;)
      {
        ASSERT_GE(k, 1u);
        ASSERT_LE(k, positions.size());
        polyline.push_back(k - 1);
      }
      EXPECT_GE(polyline.size(), 2u);
      polylines[group].push_back(polyline);
    }
    else EXPECT_TRUE(tag.empty() || tag[0] == '#') << "unexpected line " << line;
  }
  EXPECT_EQ(material_library, "eight_cut.mtl");

  // The vertices are those of the cut, in the mesh's order.
  const std::vector<Vertex_index> cut_vertices = seam_vertices(eight);
  ASSERT_EQ(positions.size(), cut_vertices.size());
  for(std::size_t i = 0; i < positions.size(); ++i) EXPECT_EQ(positions[i], mesh.point(cut_vertices[i]));

  // One group per curve, each seam edge once, in the group of its curve.
  std::set<std::string> curves;
  for(auto e : eight.result.cut_graph.seam_edges) curves.insert(curve_of(eight, e));
  EXPECT_EQ(std::set<std::string>(groups.begin(), groups.end()), curves);
  EXPECT_EQ(groups.size(), curves.size()) << "a curve in two groups";
  std::map<Surface_mesh::Edge_index, std::size_t> times;
  for(const auto& entry : polylines)
    for(const auto& polyline : entry.second)
      for(std::size_t k = 0; k + 1 < polyline.size(); ++k)
      {
        const auto e = CGAL::edge(cut_vertices[polyline[k]], cut_vertices[polyline[k + 1]], mesh);
        ASSERT_TRUE(e.second) << "a polyline segment that is no edge";
        EXPECT_TRUE(eight.is_seam(e.first));
        EXPECT_EQ(curve_of(eight, e.first), entry.first);
        ++times[e.first];
      }
  EXPECT_EQ(times.size(), eight.result.cut_graph.seam_edges.size());
  for(const auto& edge : times) EXPECT_EQ(edge.second, 1u) << "a seam edge written twice";

  // The materials: one per group, in the colour of its curve.
  std::ostringstream materials;
  SMCG::IO::write_cut_materials(materials, mesh, eight.side_label_map());
  std::istringstream material_lines(materials.str());
  std::map<std::string, std::array<double, 3> > colour_of;
  std::string material;
  while(std::getline(material_lines, line))
  {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if(tag == "newmtl") words >> material;
    else if(tag == "Kd") words >> colour_of[material][0] >> colour_of[material][1] >> colour_of[material][2];
  }
  EXPECT_EQ(colour_of.size(), curves.size());
  for(auto e : eight.result.cut_graph.seam_edges)
  {
    const SMCG::Boundary_label label = eight.side_labels[std::size_t(halfedge(e, mesh))];
    const std::array<int, 3> expected = colour_components(SMCG::IO::boundary_label_colour(label));
    ASSERT_TRUE(colour_of.count(curve_of(eight, e))) << curve_of(eight, e) << " has no material";
    for(int k = 0; k < 3; ++k) EXPECT_NEAR(colour_of[curve_of(eight, e)][k], expected[k] / 255., 1e-6);
  }
}

TEST(write_cut_views, SeamPlyHasEveryVertexFaceAndCutEdgeInItsColour)
{
  for(Unfolded_mesh* unfolded : {&unfolded_eight(), &unfolded_bordered_torus()})
  {
    const Surface_mesh& mesh = unfolded->mesh();
    auto colour = [](Vertex_index v) {
      const std::size_t i = std::size_t(v);
      return std::array<unsigned char, 3>{{(unsigned char)(i % 256), (unsigned char)((7 * i) % 256), (unsigned char)(255 - i % 256)}};
    };
    std::ostringstream out;
    out.precision(17);
    SMCG::IO::write_seam_ply(out, mesh, colour, unfolded->side_label_map());
    std::istringstream in(out.str());
    std::string line;
    std::map<std::string, std::size_t> count;
    while(std::getline(in, line) && line != "end_header")
    {
      std::istringstream words(line);
      std::string keyword, name;
      std::size_t number = 0;
      if(words >> keyword >> name >> number && keyword == "element") count[name] = number;
    }
    ASSERT_EQ(count["vertex"], num_vertices(mesh));
    ASSERT_EQ(count["face"], num_faces(mesh));
    std::vector<Vertex_index> vertex_of;
    for(auto v : vertices(mesh))
    {
      double x, y, z;
      int r, g, b;
      ASSERT_TRUE(in >> x >> y >> z >> r >> g >> b);
      EXPECT_EQ(Point_3(x, y, z), mesh.point(v));
      const auto c = colour(v);
      EXPECT_EQ((std::array<int, 3>{{r, g, b}}), (std::array<int, 3>{{c[0], c[1], c[2]}}));
      vertex_of.push_back(v);
    }
    for(auto f : faces(mesh))
    {
      std::size_t n;
      ASSERT_TRUE(in >> n);
      ASSERT_EQ(n, 3u);
      for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      {
        std::size_t k;
        in >> k;
        ASSERT_LT(k, vertex_of.size());
        EXPECT_EQ(vertex_of[k], v);
      }
    }
    // The edges: every seam edge and every boundary edge once, in the colour of the side along it.
    std::size_t expected_edges = unfolded->result.cut_graph.seam_edges.size();
    for(auto e : edges(mesh)) expected_edges += is_border(e, mesh) ? 1 : 0;
    ASSERT_EQ(count["edge"], expected_edges);
    std::set<Surface_mesh::Edge_index> seen;
    for(std::size_t i = 0; i < count["edge"]; ++i)
    {
      std::size_t a, b;
      int r, g, bl;
      ASSERT_TRUE(in >> a >> b >> r >> g >> bl);
      ASSERT_LT(std::max(a, b), vertex_of.size());
      const auto h = CGAL::halfedge(vertex_of[a], vertex_of[b], mesh);
      ASSERT_TRUE(h.second) << "an edge of the PLY that is no edge of the mesh";
      EXPECT_TRUE(unfolded->is_seam(edge(h.first, mesh)) || is_border(edge(h.first, mesh), mesh));
      EXPECT_TRUE(seen.insert(edge(h.first, mesh)).second) << "an edge written twice";
      const SMCG::Boundary_label side = unfolded->side_labels[std::size_t(is_border(h.first, mesh) ? opposite(h.first, mesh) : h.first)];
      EXPECT_EQ((std::array<int, 3>{{r, g, bl}}), colour_components(SMCG::IO::boundary_label_colour(side)));
    }
    std::string rest;
    EXPECT_FALSE(in >> rest) << "text after the last edge";
  }
}
