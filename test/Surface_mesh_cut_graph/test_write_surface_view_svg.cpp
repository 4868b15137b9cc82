// Tests of IO/write_surface_view_svg.h on the cut of eight.off and of a torus with two boundaries
// (compute_cut_graph(), seam_side_labels()), the SVG read back by an XML parser of the tests': a
// well-formed document as wide as the views side by side; in each view every face as a polygon and
// every seam and boundary edge once as a line in the colour of its side, all inside the view's square.

#include <Surface_mesh_cut_graph_test/unfolded_mesh.h>
#include <Surface_mesh_cut_graph_test/xml_elements.h>

#include <CGAL/Surface_mesh_cut_graph/IO/write_surface_view_svg.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolding_svg.h>

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

// The colours of the cut's lines in one view: for each colour, how many edges have it.
std::map<std::string, std::size_t> expected_line_colours(const Unfolded_mesh& unfolded)
{
  std::map<std::string, std::size_t> colours;
  for(const SMCG::Boundary_label& label : unfolded.side_labels)
    if(label.is_set() && !label.is_reversed) ++colours[SMCG::IO::boundary_label_colour(label)];
  return colours;
}

void check_views(Unfolded_mesh& unfolded, int views, double size, const std::string& what)
{
  SCOPED_TRACE(what + ", " + std::to_string(views) + " views");
  const Surface_mesh& mesh = unfolded.mesh();
  std::ostringstream out;
  SMCG::IO::write_surface_view_svg(out, mesh, unfolded.side_label_map(), views, size);
  std::vector<Xml_element> elements;
  ASSERT_NO_THROW(elements = parse_xml_elements(out.str()));
  ASSERT_EQ(elements.front().name, "svg");
  EXPECT_DOUBLE_EQ(elements.front().number("width"), size * views);
  EXPECT_DOUBLE_EQ(elements.front().number("height"), size);

  std::size_t groups = 0;
  for(const Xml_element& e : elements) groups += e.name == "g" ? 1 : 0;
  EXPECT_EQ(groups, std::size_t(views));
  const std::map<std::string, std::size_t> expected = expected_line_colours(unfolded);
  std::size_t cut_edges = 0;
  for(const auto& colour : expected) cut_edges += colour.second;
  EXPECT_EQ(cut_edges, unfolded.result.cut_graph.seam_edges.size() + [&] {
              std::size_t border = 0;
              for(auto e : edges(mesh)) border += is_border(e, mesh) ? 1 : 0;
              return border;
            }());
  for(int view = 0; view < views; ++view)
  {
    const std::string id = "view_" + std::to_string(view);
    const double left = size * view;
    std::size_t polygons = 0;
    std::map<std::string, std::size_t> colours;
    auto inside = [&](double x, double y) { return x >= left && x <= left + size && y >= 0 && y <= size; };
    for(const Xml_element& e : elements)
    {
      if(e.enclosing_id != id) continue;
      if(e.name == "polygon")
      {
        ++polygons;
        std::istringstream points(e.attributes.at("points"));
        std::size_t corners = 0;
        for(std::string corner; points >> corner; ++corners)
        {
          const std::size_t comma = corner.find(',');
          ASSERT_NE(comma, std::string::npos) << corner;
          EXPECT_TRUE(inside(std::stod(corner.substr(0, comma)), std::stod(corner.substr(comma + 1))))
            << "a corner outside its view: " << corner;
        }
        EXPECT_EQ(corners, 3u);
      }
      else if(e.name == "line")
      {
        ++colours[e.attributes.at("stroke")];
        EXPECT_TRUE(inside(e.number("x1"), e.number("y1")) && inside(e.number("x2"), e.number("y2")))
          << "a cut edge outside its view";
      }
      else
        ADD_FAILURE() << "unexpected <" << e.name << "> in " << id;
    }
    EXPECT_EQ(polygons, num_faces(mesh)) << id;
    EXPECT_EQ(colours, expected) << id;
  }
}

} // namespace

TEST(write_surface_view_svg, EveryViewDrawsEveryFaceAndCutEdge)
{
  check_views(unfolded_eight(), 3, 400., "eight.off");
}

TEST(write_surface_view_svg, BoundariesAreDrawnInTheirColours)
{
  check_views(unfolded_bordered_torus(), 1, 300., "generated g 1 b 2");
  check_views(unfolded_bordered_torus(), 4, 200., "generated g 1 b 2");
}
