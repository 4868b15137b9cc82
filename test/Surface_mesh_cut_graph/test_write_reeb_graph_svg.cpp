// Tests of IO/write_reeb_graph_svg.h on the Reeb graphs of the height on eight.off and on a generated
// torus with two boundaries, the SVG read back by an XML parser of the tests': a well-formed
// document with a tick per level, a line per arc (blue on a loop, grey for a bridge) from the centre
// of its source node to the centre of its target, a mark per node by its kind, f growing upwards
// (the lowest node at the bottom margin, the highest at the top one), and the legend below, escaped.

#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/xml_elements.h>

#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_reeb_graph_svg.h>

#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <string>
#include <vector>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

void check_reeb_graph_svg(const Surface_mesh& mesh, const std::string& what)
{
  SCOPED_TRACE(what);
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  SMCG::height_function(mesh, f);
  typedef SMCG::Reeb_graph_2_manifold<Surface_mesh, decltype(f)> Reeb_graph;
  const Reeb_graph graph(mesh, f);
  ASSERT_GT(graph.number_of_loops(), 0u);
  const std::vector<std::string> legend = {what + ": the Reeb graph of the height", "a < b & c > d"};
  const double size = 600.;
  std::ostringstream out;
  out.precision(12);
  SMCG::IO::write_reeb_graph_svg(out, graph, legend, size);
  std::vector<Xml_element> elements;
  ASSERT_NO_THROW(elements = parse_xml_elements(out.str()));
  ASSERT_EQ(elements.front().name, "svg");
  EXPECT_DOUBLE_EQ(elements.front().number("width"), size);
  EXPECT_DOUBLE_EQ(elements.front().number("height"), size + 20. * legend.size());

  std::vector<Xml_element> level_lines, level_texts, arcs, nodes, legend_lines;
  for(const Xml_element& e : elements)
  {
    if(e.enclosing_id == "levels") (e.name == "line" ? level_lines : level_texts).push_back(e);
    else if(e.enclosing_id == "arcs") arcs.push_back(e);
    else if(e.enclosing_id == "nodes") nodes.push_back(e);
    else if(e.enclosing_id == "legend") legend_lines.push_back(e);
  }
  EXPECT_EQ(level_lines.size(), graph.levels().size());
  EXPECT_EQ(level_texts.size(), graph.levels().size());

  // The nodes, in order, by kind; their centres.
  ASSERT_EQ(nodes.size(), graph.number_of_nodes());
  std::vector<std::array<double, 2> > centre(nodes.size());
  std::size_t lowest = 0, highest = 0;
  for(std::size_t i = 0; i < nodes.size(); ++i)
  {
    const auto kind = graph.node(i).kind;
    if(kind == Reeb_graph::Node_kind::branching)
    {
      ASSERT_EQ(nodes[i].name, "rect") << "node " << i;
      centre[i] = {{nodes[i].number("x") + nodes[i].number("width") / 2, nodes[i].number("y") + nodes[i].number("height") / 2}};
    }
    else
    {
      ASSERT_EQ(nodes[i].name, "circle") << "node " << i;
      EXPECT_EQ(nodes[i].attributes.at("fill"), kind == Reeb_graph::Node_kind::terminal ? "black" : "white") << "node " << i;
      centre[i] = {{nodes[i].number("cx"), nodes[i].number("cy")}};
    }
    for(double c : centre[i])
    {
      EXPECT_GE(c, 0.);
      EXPECT_LE(c, size);
    }
    if(graph.node(i).level < graph.node(lowest).level) lowest = i;
    if(graph.node(i).level > graph.node(highest).level) highest = i;
  }
  for(std::size_t i = 0; i < nodes.size(); ++i)
    for(std::size_t j = 0; j < nodes.size(); ++j)
      if(graph.node(i).level < graph.node(j).level)
        EXPECT_GE(centre[i][1], centre[j][1]) << "node " << i << " is drawn above node " << j << ", of larger f";
  EXPECT_NEAR(centre[lowest][1], size - 40., 1e-6);
  EXPECT_NEAR(centre[highest][1], 40., 1e-6);

  // The arcs join the centres of their nodes, blue on a loop of the graph, grey for a bridge.
  ASSERT_EQ(arcs.size(), graph.number_of_arcs());
  std::size_t on_loops = 0;
  for(std::size_t a = 0; a < arcs.size(); ++a)
  {
    ASSERT_EQ(arcs[a].name, "line");
    const auto& arc = graph.arc(a);
    EXPECT_NEAR(arcs[a].number("x1"), centre[arc.source][0], 1e-6);
    EXPECT_NEAR(arcs[a].number("y1"), centre[arc.source][1], 1e-6);
    EXPECT_NEAR(arcs[a].number("x2"), centre[arc.target][0], 1e-6);
    EXPECT_NEAR(arcs[a].number("y2"), centre[arc.target][1], 1e-6);
    EXPECT_EQ(arcs[a].attributes.at("stroke"), graph.is_bridge(a) ? "#909090" : "#1f4fbf") << "arc " << a;
    on_loops += graph.is_bridge(a) ? 0 : 1;
  }
  EXPECT_EQ(on_loops, graph.cycle_arcs().size());

  ASSERT_EQ(legend_lines.size(), legend.size());
  for(std::size_t i = 0; i < legend.size(); ++i)
  {
    EXPECT_EQ(legend_lines[i].text, legend[i]);
    EXPECT_GT(legend_lines[i].number("y"), centre[lowest][1]) << "the legend is below the graph";
  }
}

} // namespace

TEST(write_reeb_graph_svg, ClosedSurfaceDrawsEveryNodeAndArc)
{
  Surface_mesh eight;
  ASSERT_TRUE(read_mesh(cgal_data_path("eight.off"), eight));
  check_reeb_graph_svg(eight, "eight.off");
}

TEST(write_reeb_graph_svg, BorderedSurfaceDrawsEveryNodeAndArc)
{
  check_reeb_graph_svg(generate_surface(1, 2, 4), "generated g 1 b 2");
}
