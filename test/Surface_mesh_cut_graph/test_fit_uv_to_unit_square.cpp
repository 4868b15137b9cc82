// Tests of IO/fit_uv_to_unit_square.h: on a flat strip whose UVs are known and on the unfolding of
// eight.off (compute_cut_graph()), the fitted corners are the input ones moved by one scale and one
// translation, with the long side of the box onto [0, 1] and the short side centred, no triangle
// flipped; the map may be written in place; border halfedges are neither read nor written; a map
// with every corner at one point goes to the centre.

#include <Surface_mesh_cut_graph_test/unfolded_mesh.h>
#include <Surface_mesh_cut_graph_test/grid_meshes.h>

#include <CGAL/Surface_mesh_cut_graph/IO/fit_uv_to_unit_square.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

typedef Kernel::Point_2 Point_2;

// The box of the corner UVs of the faces: {min u, min v, max u, max v}.
template <class UvMap>
std::array<double, 4> corner_box(const Surface_mesh& mesh, UvMap uv)
{
  std::array<double, 4> box = {{1e300, 1e300, -1e300, -1e300}};
  for(auto f : faces(mesh))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
    {
      const Point_2 p = get(uv, h);
      box[0] = std::min(box[0], p.x()); box[1] = std::min(box[1], p.y());
      box[2] = std::max(box[2], p.x()); box[3] = std::max(box[3], p.y());
    }
  return box;
}

} // namespace

TEST(fit_uv_to_unit_square, KeepsRatiosAndCentresTheShortSide)
{
  Surface_mesh strip = generate_strip(8, 2);
  auto uv = planar_uv(strip);
  auto fitted = strip.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:fitted").first;
  const double scale = SMCG::IO::fit_uv_to_unit_square(strip, uv, fitted);
  EXPECT_DOUBLE_EQ(scale, 0.25); // the box is 4 x 1 in UV
  for(auto f : faces(strip))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, strip), strip))
    {
      EXPECT_NEAR(fitted[h].x(), (uv[h].x() + 3) * scale, 1e-12);
      EXPECT_NEAR(fitted[h].y(), (uv[h].y() + 1) * scale + 0.375, 1e-12); // the height 0.25 centred in [0, 1]
    }
  const std::array<double, 4> box = corner_box(strip, fitted);
  EXPECT_NEAR(box[0], 0., 1e-12);
  EXPECT_NEAR(box[2], 1., 1e-12);
  EXPECT_NEAR(box[1], 0.375, 1e-12);
  EXPECT_NEAR(box[3], 0.625, 1e-12);
}

TEST(fit_uv_to_unit_square, RealUnfoldingIsMovedByOneScaleWithoutFlips)
{
  const Unfolded_mesh& eight = unfolded_eight();
  const Surface_mesh& mesh = eight.mesh();
  const std::array<double, 4> raw = corner_box(mesh, eight.raw_uv);
  const std::array<double, 4> box = corner_box(mesh, eight.uv);
  const double extent = std::max(raw[2] - raw[0], raw[3] - raw[1]);
  ASSERT_GT(extent, 0.);
  const bool is_u_longer = raw[2] - raw[0] >= raw[3] - raw[1];
  // The long side spans [0, 1], the short one is centred, both keep their ratio.
  EXPECT_NEAR(box[is_u_longer ? 0 : 1], 0., 1e-12);
  EXPECT_NEAR(box[is_u_longer ? 2 : 3], 1., 1e-12);
  EXPECT_NEAR(box[is_u_longer ? 1 : 0] + box[is_u_longer ? 3 : 2], 1., 1e-12);
  EXPECT_NEAR((box[2] - box[0]) / (box[3] - box[1]), (raw[2] - raw[0]) / (raw[3] - raw[1]), 1e-9);
  // Every corner moves by the same scale and translation, so areas scale by its square and keep their sign.
  const double scale = 1. / extent;
  const Point_2 origin = Point_2(raw[0], raw[1]), fitted_origin = Point_2(box[0], box[1]);
  std::size_t flipped = 0, corners = 0;
  for(auto f : faces(mesh))
  {
    const auto h = halfedge(f, mesh);
    std::array<Point_2, 3> before, after;
    int k = 0;
    for(auto c : CGAL::halfedges_around_face(h, mesh))
    {
      before[k] = get(eight.raw_uv, c);
      after[k] = get(eight.uv, c);
      EXPECT_NEAR(after[k].x() - fitted_origin.x(), (before[k].x() - origin.x()) * scale, 1e-12);
      EXPECT_NEAR(after[k].y() - fitted_origin.y(), (before[k].y() - origin.y()) * scale, 1e-12);
      ++k;
      ++corners;
    }
    const double area_before = CGAL::area(before[0], before[1], before[2]);
    const double area_after = CGAL::area(after[0], after[1], after[2]);
    EXPECT_NEAR(area_after, area_before * scale * scale, 1e-12);
    flipped += (area_before > 0) != (area_after > 0) ? 1 : 0;
  }
  EXPECT_EQ(corners, 3 * num_faces(mesh));
  EXPECT_EQ(flipped, 0u);
}

TEST(fit_uv_to_unit_square, InPlaceGivesWhatAnotherMapGets)
{
  const Unfolded_mesh& eight = unfolded_eight();
  const Surface_mesh& mesh = eight.mesh();
  auto in_place = get(CGAL::dynamic_halfedge_property_t<Point_2>(), mesh);
  for(auto h : halfedges(mesh)) put(in_place, h, get(eight.raw_uv, h));
  const double scale = SMCG::IO::fit_uv_to_unit_square(mesh, in_place, in_place);
  const std::array<double, 4> raw = corner_box(mesh, eight.raw_uv);
  EXPECT_DOUBLE_EQ(scale, 1. / std::max(raw[2] - raw[0], raw[3] - raw[1]));
  for(auto f : faces(mesh))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) EXPECT_EQ(get(in_place, h), get(eight.uv, h));
}

TEST(fit_uv_to_unit_square, BorderHalfedgesAreNeitherReadNorWritten)
{
  Surface_mesh strip = generate_strip(6, 3);
  auto uv = planar_uv(strip);
  const Point_2 untouched(-7, -7);
  auto fitted = strip.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:fitted", untouched).first;
  std::size_t border = 0;
  for(auto h : halfedges(strip))
    if(is_border(h, strip))
    {
      uv[h] = Point_2(1e6, -1e6); // would widen the box if it were read
      ++border;
    }
  ASSERT_GT(border, 0u);
  EXPECT_DOUBLE_EQ(SMCG::IO::fit_uv_to_unit_square(strip, uv, fitted), 1. / 3); // the box is 3 x 1.5
  for(auto h : halfedges(strip))
    if(is_border(h, strip))
      EXPECT_EQ(fitted[h], untouched);
    else
    {
      EXPECT_GE(fitted[h].x(), 0.);
      EXPECT_LE(fitted[h].x(), 1.);
      EXPECT_GE(fitted[h].y(), 0.25);
      EXPECT_LE(fitted[h].y(), 0.75);
    }
}

TEST(fit_uv_to_unit_square, CornersAtOnePointGoToTheCentre)
{
  Surface_mesh strip = generate_strip(2, 2);
  auto uv = strip.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv", Point_2(3, -4)).first;
  EXPECT_EQ(SMCG::IO::fit_uv_to_unit_square(strip, uv, uv), 1.);
  for(auto f : faces(strip))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, strip), strip)) EXPECT_EQ(uv[h], Point_2(0.5, 0.5));
}
