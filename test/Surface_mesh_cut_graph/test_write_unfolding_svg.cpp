// Tests of IO/write_unfolding_svg.h: on a flat strip whose UVs are its x and y, the picture draws
// every face, or past the limit merges them into cells but still draws each flipped face; the names
// and colours of the schema's sides and the legend. On a cylinder unfolded by unfold(), a
// well-formed document with a polygon per face, both sides of the seam and the two boundaries in
// their colours; a writer that fails half-way leaves the previous file as it was and no temporary
// file.

// The mesh types come first: CGAL::Seam_mesh calls CGAL::num_edges(tm) etc. with qualified
// names, which only see the overloads declared before it.
#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/grid_meshes.h>
#include <Surface_mesh_cut_graph_test/xml_elements.h>

#include <CGAL/Surface_mesh_cut_graph/unfold.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolding_svg.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

typedef Kernel::Point_2 Point_2;
typedef Surface_mesh::Property_map<Surface_mesh::Halfedge_index, Point_2> Uv_map;

std::size_t count(const std::string& text, const std::string& word)
{
  std::size_t n = 0;
  for(std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

} // namespace

TEST(write_unfolding_svg, FacesAreDrawnOrMergedAndFlipsAlwaysShow)
{
  Surface_mesh strip = generate_strip(20, 10);
  Uv_map uv = planar_uv(strip);
  const auto flipped_face = *faces(strip).begin(); // two corners swapped: that face flips
  const auto h = halfedge(flipped_face, strip);
  const Point_2 corner = uv[h];
  uv[h] = uv[next(h, strip)];
  uv[next(h, strip)] = corner;
  auto no_fill = [](Surface_mesh::Face_index) { return std::string(); };
  auto style = [&](Surface_mesh::Halfedge_index g) {
    SMCG::IO::Svg_side_style s;
    if(is_border(opposite(g, strip), strip)) { s.colour = "#1f4fbf"; s.name = "\u03b1\u2081"; s.is_input_boundary = true; }
    return s;
  };
  SMCG::IO::Svg_options options;
  options.legend = {"genus 0, 1 boundary", "a < b & c"};
  std::ostringstream all;
  SMCG::IO::write_unfolding_svg(all, strip, uv, style, no_fill, options);
  EXPECT_EQ(count(all.str(), "<polygon"), num_faces(strip));
  EXPECT_EQ(count(all.str(), "fill=\"" + options.flipped_face_fill + "\""), 1u);
  EXPECT_EQ(count(all.str(), "<text fill=\"#1f4fbf\""), 1u) << "one name per side";
  EXPECT_NE(all.str().find("a &lt; b &amp; c"), std::string::npos) << "the legend is escaped";

  options.max_drawn_faces = 100;
  options.merged_cells = 16;
  std::ostringstream merged;
  SMCG::IO::write_unfolding_svg(merged, strip, uv, style, no_fill, options);
  EXPECT_EQ(count(merged.str(), "<polygon"), 1u) << "only the flipped face";
  const std::size_t cells = count(merged.str(), "<rect fill=");
  EXPECT_GT(cells, 16u);
  EXPECT_LE(cells, 16u * 16u);
  EXPECT_LT(merged.str().size(), all.str().size());
}

TEST(write_unfolding_svg, SidesHaveTheirSymbolsAndGluedSidesShareAColour)
{
  SMCG::Boundary_label label;
  label.kind = SMCG::Boundary_label::meridian;
  label.index = 0;
  label.is_reversed = true;
  EXPECT_EQ(SMCG::IO::boundary_label_symbol(label), "\u03b3\u2081\u207b\u00b9");
  label.kind = SMCG::Boundary_label::link_path;
  label.index = 11;
  label.is_reversed = false;
  EXPECT_EQ(SMCG::IO::boundary_label_symbol(label), "\u0393\u2081\u2082");
  EXPECT_EQ(SMCG::IO::boundary_label_symbol(SMCG::Boundary_label()), "");
  SMCG::Boundary_label reversed = label;
  reversed.is_reversed = true;
  EXPECT_EQ(SMCG::IO::schema_side_style(label).colour, SMCG::IO::schema_side_style(reversed).colour)
    << "a side and its glued partner share a colour";
}

TEST(write_unfolding_svg, UnfoldedCylinderShowsEveryFaceAndWritesAtomically)
{
  const int n = 24, m = 8;
  const Grid<Surface_mesh> grid = make_cylinder<Surface_mesh>(n, m);
  auto seam = seam_along_grid_lines(grid, false); // a generator
  auto uv = corner_uv_map(grid.mesh);
  ASSERT_TRUE(SMCG::unfold(grid.mesh, seam, uv).ok());

  const std::string path = output_path("unfolded_cylinder.svg");
  SMCG::IO::write_unfolding_svg(path, grid.mesh, uv);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string svg = text.str();
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  std::vector<Xml_element> elements;
  ASSERT_NO_THROW(elements = parse_xml_elements(svg));
  EXPECT_EQ(elements.front().name, "svg");
  EXPECT_EQ(elements_named(elements, "polygon").size(), num_faces(grid.mesh));
  std::size_t polygons = 0, red = 0, blue = 0;
  for(std::size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1)) ++polygons;
  for(std::size_t at = svg.find("#d62728"); at != std::string::npos; at = svg.find("#d62728", at + 1)) ++red;
  for(std::size_t at = svg.find("#1f4fbf"); at != std::string::npos; at = svg.find("#1f4fbf", at + 1)) ++blue;
  EXPECT_EQ(polygons, num_faces(grid.mesh));
  EXPECT_EQ(red, static_cast<std::size_t>(2 * m));   // both sides of the generator
  EXPECT_EQ(blue, static_cast<std::size_t>(2 * n));  // the two boundary circles

  // A writer that fails half-way leaves the previous file untouched and no temporary file.
  auto failing = [](typename boost::graph_traits<Surface_mesh>::halfedge_descriptor) -> std::string {
    throw std::runtime_error("colour failure");
  };
  EXPECT_THROW(SMCG::IO::write_unfolding_svg(path, grid.mesh, uv, failing, SMCG::IO::Svg_options()),
               std::runtime_error);
  std::ifstream again(path);
  std::stringstream text2;
  text2 << again.rdbuf();
  EXPECT_EQ(text2.str(), svg);
  for(const auto& entry : std::filesystem::directory_iterator(SMCG_TEST_OUTPUT_DIR))
    EXPECT_EQ(entry.path().filename().string().find(".unfolded_cylinder.svg.tmp"), std::string::npos);
}
