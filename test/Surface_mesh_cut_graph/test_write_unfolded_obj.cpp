// IO/write_unfolded_obj.h: the buffered writers give byte for byte what std::ostream gives (the
// format other programs read) at the stream's precision below 17, and at 17 the same text with each
// number in its shortest form that reads back to the same double; for a mesh with a seam (several vt
// per vertex), for meshes larger than the writer's buffer, and for the polylines.

#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/reference_io.h>

#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_obj.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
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

} // namespace

TEST(write_unfolded_obj, same_bytes_as_the_stream_writer_at_every_precision)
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

TEST(write_unfolded_obj, polylines_and_special_values_as_streams_write_them)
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
