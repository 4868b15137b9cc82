// Tests of IO/write_unfolded_obj.h: the buffered writers give byte for byte what std::ostream gives
// (the format other programs read) at the stream's precision below 17, and at 17 the same text with
// each number in its shortest form that reads back to the same double; for a mesh with a seam
// (several vt per vertex), for meshes larger than the writer's buffer, and for the polylines. The
// file of a torus unfolded by unfold() read back: over v the torus, over vt one disk with no flipped
// triangle, four vt where the two seams cross; the polylines file read back; an unwritable
// destination is an error.

// The mesh types come first: CGAL::Seam_mesh calls CGAL::num_edges(tm) etc. with qualified
// names, which only see the overloads declared before it.
#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/grid_meshes.h>
#include <Surface_mesh_cut_graph_test/reference_io.h>

#include <CGAL/Surface_mesh_cut_graph/unfold.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_obj.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;
namespace SMCG_IO = CGAL::Surface_mesh_cut_graph::IO;

namespace {

typedef Kernel::Point_2 Point_2;
typedef Surface_mesh::Property_map<Surface_mesh::Halfedge_index, Point_2> Uv_map;

// Corner UVs: the vertex's x and y, except on faces of positive z where u is shifted by 1, so that
// vertices around the z = 0 line get two or three vt; some values need all 17 digits.
Uv_map seamed_uv(Surface_mesh& mesh)
{
  Uv_map uv = mesh.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
  for(auto f : faces(mesh))
  {
    const bool upper = mesh.point(target(halfedge(f, mesh), mesh)).z() > 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
    {
      const auto& p = mesh.point(target(h, mesh));
      uv[h] = Point_2(p.x() / 3 + (upper ? 1 : 0), -p.y() * 1e-7);
    }
  }
  return uv;
}

// The same text but for numbers, which read back to the same doubles and are no longer in `text`
// than in `reference` (tokens split at blanks and '/').
void expect_same_text_and_values(const std::string& text, const std::string& reference)
{
  auto tokens = [](const std::string& s) {
    std::vector<std::string> result(1);
    for(char c : s)
      if(c == ' ' || c == '\n' || c == '/') { result.push_back(std::string(1, c)); result.emplace_back(); }
      else result.back() += c;
    return result;
  };
  const std::vector<std::string> a = tokens(text), b = tokens(reference);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    if(a[i] == b[i]) continue;
    ++differing;
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double x = std::strtod(a[i].c_str(), &end_a), y = std::strtod(b[i].c_str(), &end_b);
    ASSERT_TRUE(*end_a == '\0' && *end_b == '\0') << a[i] << " against " << b[i];
    EXPECT_EQ(x, y) << a[i] << " against " << b[i];
    EXPECT_LE(a[i].size(), b[i].size());
  }
  EXPECT_GT(differing, std::size_t(0)); // some numbers need fewer than 17 digits
}

// An OBJ file read back: positions, texture coordinates, faces as (v, vt) index lists (0-based).
struct Obj_file
{
  std::vector<Point_3> positions;
  std::vector<Point_3> texture; // (u, v, 0)
  std::vector<std::vector<std::size_t> > faces_v, faces_vt;
  std::vector<std::vector<std::size_t> > lines;
};

Obj_file read_obj(const std::string& path)
{
  Obj_file obj;
  std::ifstream in(path);
  if(!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if(tag == "v") { double x, y, z; s >> x >> y >> z; obj.positions.emplace_back(x, y, z); }
    else if(tag == "vt") { double u, v; s >> u >> v; obj.texture.emplace_back(u, v, 0.); }
    else if(tag == "f")
    {
      std::vector<std::size_t> fv, ft;
      std::string corner;
      while(s >> corner)
      {
        const std::size_t slash = corner.find('/');
        fv.push_back(std::stoul(corner.substr(0, slash)) - 1);
        ft.push_back(std::stoul(corner.substr(slash + 1)) - 1);
      }
      obj.faces_v.push_back(fv);
      obj.faces_vt.push_back(ft);
    }
    else if(tag == "l")
    {
      std::vector<std::size_t> l;
      std::size_t k;
      while(s >> k) l.push_back(k - 1);
      obj.lines.push_back(l);
    }
  }
  return obj;
}

SMCG::Mesh_topology topology_of_soup(const std::vector<Point_3>& points,
                                     const std::vector<std::vector<std::size_t> >& faces)
{
  Surface_mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, mesh);
  return SMCG::compute_mesh_topology(mesh);
}


} // namespace

TEST(write_unfolded_obj, SameBytesAsTheStreamWriterAtEveryPrecision)
{
  for(int resolution : {4, 12})
  {
    Surface_mesh mesh = generate_surface(2, 1, resolution);
    const Uv_map uv = seamed_uv(mesh);
    for(int precision : {6, 12, 17})
    {
      SCOPED_TRACE(precision);
      std::ostringstream buffered, streams;
      buffered.precision(precision);
      streams.precision(precision);
      SMCG_IO::write_unfolded_obj(buffered, mesh, uv);
      write_unfolded_obj_with_streams(streams, mesh, uv);
      EXPECT_GT(buffered.str().size(), resolution > 10 ? std::size_t(1 << 16) : std::size_t(0));
      if(precision < 17)
        EXPECT_EQ(buffered.str(), streams.str());
      else
        expect_same_text_and_values(buffered.str(), streams.str());
    }
  }
}

TEST(write_unfolded_obj, PolylinesAndSpecialValuesAsStreamsWriteThem)
{
  const std::vector<std::vector<Point_3> > polylines = {
    {Point_3(0, -0.0, 1e300), Point_3(1.0 / 3, 2e-310, -7), Point_3(123456789.125, 0.1, 0.2)},
    {Point_3(5, 5, 5)}, // one point: no l line
    {Point_3(-1, 0, 0), Point_3(0, 0, 0)}};
  std::ostringstream buffered, streams;
  buffered.precision(17);
  streams.precision(17);
  SMCG_IO::write_polylines_obj(buffered, polylines);
  streams << "# cut-graph: one l line per polyline\n";
  for(const auto& polyline : polylines)
    for(const Point_3& p : polyline)
      streams << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  streams << "l 1 2 3\nl 5 6\n";
  expect_same_text_and_values(buffered.str(), streams.str());
}

template <class TriangleMesh>
class write_unfolded_obj_typed : public ::testing::Test {};
typedef ::testing::Types<Surface_mesh, Polyhedron> Mesh_types;
TYPED_TEST_SUITE(write_unfolded_obj_typed, Mesh_types);

TYPED_TEST(write_unfolded_obj_typed, UnfoldedTorusReadsBackAsTheSurfaceAndTheDisk)
{
  const int n = 24, m = 12;
  const Grid<TypeParam> grid = make_torus<TypeParam>(n, m);
  auto seam = seam_along_grid_lines(grid, true); // a meridian and a longitude
  auto uv = corner_uv_map(grid.mesh);
  const SMCG::Unfolding_result r = SMCG::unfold(grid.mesh, seam, uv);
  ASSERT_TRUE(r.ok()) << r.message;

  const std::string path = output_path(std::string("unfolded_torus_") + typeid(TypeParam).name() + ".obj");
  SMCG_IO::write_unfolded_obj(path, grid.mesh, uv);
  const Obj_file obj = read_obj(path);
  EXPECT_EQ(obj.positions.size(), static_cast<std::size_t>(n * m));
  EXPECT_EQ(obj.texture.size(), r.topology.vertices);
  ASSERT_EQ(obj.faces_v.size(), num_faces(grid.mesh));
  // Over v: the torus. Over vt: one disk.
  const SMCG::Mesh_topology surface = topology_of_soup(obj.positions, obj.faces_v);
  EXPECT_EQ(surface.genus, 1);
  EXPECT_EQ(surface.boundaries, 0u);
  EXPECT_EQ(surface.components, 1u);
  const SMCG::Mesh_topology disk = topology_of_soup(obj.texture, obj.faces_vt);
  EXPECT_TRUE(disk.is_disk()) << "chi " << disk.euler_characteristic << ", " << disk.boundaries << " boundaries";
  // The vt of the file are the UVs of the unfolding, with no flipped face.
  for(const auto& f : obj.faces_vt)
  {
    const Point_3 &a = obj.texture[f[0]], &b = obj.texture[f[1]], &c = obj.texture[f[2]];
    EXPECT_GT((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()), 0.);
  }
  // Seam vertices have several vt: the crossing of the two seams has four.
  std::map<std::size_t, std::set<std::size_t> > vt_of_v;
  for(std::size_t k = 0; k < obj.faces_v.size(); ++k)
    for(std::size_t c = 0; c < 3; ++c) vt_of_v[obj.faces_v[k][c]].insert(obj.faces_vt[k][c]);
  std::size_t most = 0;
  for(const auto& v : vt_of_v) most = std::max(most, v.second.size());
  EXPECT_EQ(most, 4u);
}

TEST(write_unfolded_obj, PolylinesFileReadsBackAsItsPoints)
{
  std::vector<std::vector<Point_3> > polylines = {
    {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0)},
    {Point_3(0, 0, 1), Point_3(0, 1, 1), Point_3(1, 1, 1), Point_3(0, 0, 1)}};
  const std::string path = output_path("cut_polylines.obj");
  SMCG_IO::write_polylines_obj(path, polylines);
  const Obj_file obj = read_obj(path);
  ASSERT_EQ(obj.positions.size(), 7u);
  ASSERT_EQ(obj.lines.size(), 2u);
  EXPECT_EQ(obj.lines[0], (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(obj.lines[1], (std::vector<std::size_t>{3, 4, 5, 6}));
  EXPECT_EQ(obj.positions[5], Point_3(1, 1, 1));
}

TEST(write_unfolded_obj, UnwritableDestinationThrows)
{
  const Grid<Surface_mesh> grid = make_flat_patch<Surface_mesh>(4);
  auto uv = corner_uv_map(grid.mesh);
  ASSERT_TRUE(SMCG::unfold(grid.mesh, no_seam(grid.mesh), uv).ok());
  EXPECT_THROW(SMCG_IO::write_unfolded_obj(std::string(SMCG_TEST_OUTPUT_DIR) + "/no/such/dir/x.obj", grid.mesh, uv),
               std::runtime_error);
  EXPECT_THROW(SMCG_IO::write_polylines_obj(std::string(SMCG_TEST_OUTPUT_DIR) + "/no/such/dir/x.obj",
                                            std::vector<std::vector<Point_3> >()),
               std::runtime_error);
}
