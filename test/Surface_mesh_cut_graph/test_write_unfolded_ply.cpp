// Tests of IO/write_unfolded_ply.h, the PLY read back here: a vertex per (vertex, UV) pair, so that
// vertices on a seam are written once per side and the others once; the per-vertex UVs (s, t) agree
// with the per-corner ones (texcoord); the texture is named in the header. On a flat strip with a
// seam made by hand and on the unfolding of eight.off (compute_cut_graph(), UVs fitted into
// [0, 1]^2): the faces over the split vertices are one disk with no flipped UV triangle, and welded
// by position they are the input's closed genus-2 surface.

#include <Surface_mesh_cut_graph_test/unfolded_mesh.h>
#include <Surface_mesh_cut_graph_test/grid_meshes.h>

#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_ply.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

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

typedef Kernel::Point_2 Point_2;

// An ASCII PLY of write_unfolded_ply() read back: the header's counts and comments, the vertices
// (x y z s t) and the faces (three indices and six texture coordinates).
struct Unfolded_ply
{
  std::size_t declared_vertices = 0, declared_faces = 0;
  std::vector<std::string> comments;
  std::vector<Point_3> positions;
  std::vector<std::array<double, 2> > st;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<std::array<double, 6> > texcoords;
};

Unfolded_ply read_unfolded_ply(const std::string& text)
{
  Unfolded_ply ply;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ply");
  while(std::getline(in, line) && line != "end_header")
  {
    std::istringstream words(line);
    std::string keyword, name;
    std::size_t number = 0;
    words >> keyword;
    if(keyword == "comment") ply.comments.push_back(line.substr(8));
    else if(keyword == "element" && words >> name >> number) (name == "vertex" ? ply.declared_vertices : ply.declared_faces) = number;
  }
  EXPECT_EQ(line, "end_header");
  for(std::size_t i = 0; i < ply.declared_vertices; ++i)
  {
    double x, y, z, s, t;
    EXPECT_TRUE(in >> x >> y >> z >> s >> t) << "vertex " << i;
    ply.positions.emplace_back(x, y, z);
    ply.st.push_back({{s, t}});
  }
  for(std::size_t f = 0; f < ply.declared_faces; ++f)
  {
    std::size_t n = 0, m = 0;
    std::array<std::size_t, 3> corners{};
    std::array<double, 6> texcoord{};
    EXPECT_TRUE(in >> n >> corners[0] >> corners[1] >> corners[2] >> m) << "face " << f;
    EXPECT_EQ(n, 3u);
    EXPECT_EQ(m, 6u);
    for(double& c : texcoord) in >> c;
    for(std::size_t c : corners) EXPECT_LT(c, ply.declared_vertices);
    ply.triangles.push_back(corners);
    ply.texcoords.push_back(texcoord);
  }
  std::string rest;
  EXPECT_FALSE(in >> rest) << "text after the last face: " << rest;
  return ply;
}

// Each face's per-corner texture coordinates are the (s, t) of its vertices.
void expect_corners_agree_with_vertices(const Unfolded_ply& ply)
{
  for(std::size_t f = 0; f < ply.triangles.size(); ++f)
    for(std::size_t k = 0; k < 3; ++k)
    {
      EXPECT_EQ(ply.texcoords[f][2 * k], ply.st[ply.triangles[f][k]][0]) << "face " << f;
      EXPECT_EQ(ply.texcoords[f][2 * k + 1], ply.st[ply.triangles[f][k]][1]) << "face " << f;
    }
}

} // namespace

TEST(write_unfolded_ply, SeamVerticesAreSplitAndAgreeWithTheCorners)
{
  Surface_mesh strip = generate_strip(4, 2);
  auto uv = planar_uv(strip);
  // A seam along x = 2: faces right of it get u shifted, so its 3 vertices get two UVs each.
  for(auto f : faces(strip))
  {
    double x = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, strip), strip)) x += strip.point(v).x() / 3;
    if(x > 2)
      for(auto h : CGAL::halfedges_around_face(halfedge(f, strip), strip)) uv[h] = Point_2(uv[h].x() + 5, uv[h].y());
  }
  std::ostringstream out;
  SMCG::IO::write_unfolded_ply(out, strip, uv, "checker.png");
  const Unfolded_ply ply = read_unfolded_ply(out.str());
  EXPECT_EQ(ply.declared_vertices, num_vertices(strip) + 3);
  EXPECT_EQ(ply.declared_faces, num_faces(strip));
  EXPECT_EQ(std::count(ply.comments.begin(), ply.comments.end(), "TextureFile checker.png"), 1);
  expect_corners_agree_with_vertices(ply);
  std::map<std::pair<double, double>, std::size_t> copies; // of each position in the plane z = 0
  for(const Point_3& p : ply.positions) ++copies[{p.x(), p.y()}];
  for(const auto& position : copies) EXPECT_EQ(position.second, position.first.first == 2 ? 2u : 1u);

  std::ostringstream without_texture;
  SMCG::IO::write_unfolded_ply(without_texture, strip, uv);
  for(const std::string& comment : read_unfolded_ply(without_texture.str()).comments)
    EXPECT_EQ(comment.find("TextureFile"), std::string::npos);
}

TEST(write_unfolded_ply, RealUnfoldingReadsBackAsTheSurfaceAndTheDisk)
{
  const Unfolded_mesh& eight = unfolded_eight();
  const Surface_mesh& mesh = eight.mesh();
  std::ostringstream out;
  out.precision(17);
  SMCG::IO::write_unfolded_ply(out, mesh, eight.uv, "eight.png");
  const Unfolded_ply ply = read_unfolded_ply(out.str());
  ASSERT_EQ(ply.declared_faces, num_faces(mesh));
  expect_corners_agree_with_vertices(ply);

  // One vertex per (vertex, UV) pair of the corners: seam vertices once per side, the others once.
  std::map<Surface_mesh::Vertex_index, std::set<std::pair<double, double> > > uvs_of;
  for(auto f : faces(mesh))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
      uvs_of[target(h, mesh)].insert({get(eight.uv, h).x(), get(eight.uv, h).y()});
  std::set<Surface_mesh::Vertex_index> on_seam;
  for(auto e : eight.result.cut_graph.seam_edges)
  {
    on_seam.insert(source(halfedge(e, mesh), mesh));
    on_seam.insert(target(halfedge(e, mesh), mesh));
  }
  ASSERT_FALSE(on_seam.empty());
  std::size_t pairs = 0;
  for(auto v : vertices(mesh))
  {
    pairs += uvs_of[v].size();
    if(on_seam.count(v)) EXPECT_GE(uvs_of[v].size(), 2u) << "a seam vertex has one UV";
    else EXPECT_EQ(uvs_of[v].size(), 1u) << "a vertex off the seam has several UVs";
  }
  EXPECT_EQ(ply.declared_vertices, pairs);
  EXPECT_GT(ply.declared_vertices, num_vertices(mesh));

  // The texture coordinates lie in [0, 1]^2 and turn counterclockwise.
  for(const auto& st : ply.st)
    for(double c : st)
    {
      EXPECT_GE(c, 0.);
      EXPECT_LE(c, 1.);
    }
  std::size_t flipped = 0;
  for(const auto& t : ply.triangles)
    flipped += CGAL::area(Point_2(ply.st[t[0]][0], ply.st[t[0]][1]), Point_2(ply.st[t[1]][0], ply.st[t[1]][1]),
                          Point_2(ply.st[t[2]][0], ply.st[t[2]][1])) > 0 ? 0 : 1;
  EXPECT_EQ(flipped, 0u);

  // Over the split vertices: one disk. Welded by position: the input's surface.
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : ply.triangles) polygons.push_back({t[0], t[1], t[2]});
  Surface_mesh disk;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(ply.positions, polygons, disk);
  EXPECT_TRUE(SMCG::compute_mesh_topology(disk).is_disk());
  std::vector<Point_3> welded_points = ply.positions;
  std::vector<std::vector<std::size_t> > welded_polygons = polygons;
  CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup(welded_points, welded_polygons);
  EXPECT_EQ(welded_points.size(), num_vertices(mesh));
  Surface_mesh surface;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(welded_points, welded_polygons, surface);
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(surface);
  EXPECT_EQ(topology.genus, 2);
  EXPECT_EQ(topology.boundaries, 0u);
  EXPECT_EQ(topology.components, 1u);
  EXPECT_EQ(std::count(ply.comments.begin(), ply.comments.end(), "TextureFile eight.png"), 1);
}
