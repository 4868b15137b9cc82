// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_REEB_GRAPH_SVG_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_REEB_GRAPH_SVG_H

/// \file write_reeb_graph_svg.h
/// An SVG picture of a Reeb graph: each node at its level of f (f grows upwards), drawn by its type,
/// the arcs on a loop of the graph apart from the bridges.

#include <CGAL/Surface_mesh_cut_graph/IO/internal/Buffered_text_writer.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace IO {

/// \addtogroup PkgSurfaceMeshCutGraphIO
/// @{

/// Writes the Reeb graph `graph` (a `Reeb_graph_2_manifold`) as an SVG picture of `size` pixels: node i
/// at height f(i) (`node(i).level`: the level of its contour, or the value of f in a critical region)
/// and across at the coordinate of its centroid along the axis (x, y or z) least correlated with f,
/// as a white disk for an internal node (degree 2), a black disk for a terminal node (a minimum or a
/// maximum), a red square for a branching node (saddles); arcs on a loop in blue, bridges in grey;
/// tick marks of the levels on the left, and the lines of `legend` below. Cost: O(N + A).
template <class ReebGraph>
void write_reeb_graph_svg(std::ostream& out, const ReebGraph& graph, const std::vector<std::string>& legend,
                          double size = 800.)
{
  const std::size_t n = graph.number_of_nodes();
  std::vector<double> f(n), across[3];
  for(std::size_t i = 0; i < n; ++i)
  {
    const auto& node = graph.node(i);
    f[i] = node.level;
    for(int k = 0; k < 3; ++k) across[k].push_back(CGAL::to_double(node.centroid[k]));
  }
  // The axis least correlated with f spreads the nodes of one level apart.
  auto mean = [](const std::vector<double>& v) { double s = 0; for(double x : v) s += x; return v.empty() ? 0. : s / v.size(); };
  int axis = 0;
  double best = std::numeric_limits<double>::infinity();
  for(int k = 0; k < 3; ++k)
  {
    const double mf = mean(f), ma = mean(across[k]);
    double sff = 0, saa = 0, sfa = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      sff += (f[i] - mf) * (f[i] - mf); saa += (across[k][i] - ma) * (across[k][i] - ma);
      sfa += (f[i] - mf) * (across[k][i] - ma);
    }
    const double correlation = saa > 0 && sff > 0 ? std::abs(sfa) / std::sqrt(saa * sff) : (saa > 0 ? 0. : 2.);
    if(correlation < best) { best = correlation; axis = k; }
  }
  const std::vector<double>& x = across[axis];
  auto range = [](const std::vector<double>& v, double& low, double& high) {
    low = v.empty() ? 0. : *std::min_element(v.begin(), v.end());
    high = v.empty() ? 1. : *std::max_element(v.begin(), v.end());
    if(!(high > low)) { low -= 0.5; high += 0.5; }
  };
  double f_low, f_high, x_low, x_high;
  range(f, f_low, f_high);
  range(x, x_low, x_high);
  const double margin = 40., left = 90.;
  auto px = [&](double value) { return left + (value - x_low) / (x_high - x_low) * (size - left - margin); };
  auto py = [&](double value) { return size - margin - (value - f_low) / (f_high - f_low) * (size - 2 * margin); };
  const double line_height = 20.;
  const double height = size + line_height * double(legend.size());

  internal::Buffered_text_writer writer(out);
  writer << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size
         << "\" height=\"" << height << "\" viewBox=\"0 0 " << size << ' ' << height << "\">\n"
         << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
         << "<g id=\"levels\" stroke=\"#d0d0d0\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"11\">\n";
  for(double level : graph.levels())
    writer << "<line x1=\"" << left - 10 << "\" y1=\"" << py(level) << "\" x2=\"" << size - margin << "\" y2=\""
           << py(level) << "\"/>\n<text stroke=\"none\" fill=\"#606060\" text-anchor=\"end\" x=\"" << left - 14
           << "\" y=\"" << py(level) + 4 << "\">" << level << "</text>\n";
  writer << "</g>\n<g id=\"arcs\" stroke-width=\"2\">\n";
  for(std::size_t a = 0; a < graph.number_of_arcs(); ++a)
  {
    const auto& arc = graph.arc(a);
    writer << "<line stroke=\"" << (graph.is_bridge(a) ? "#909090" : "#1f4fbf") << "\" x1=\"" << px(x[arc.source])
           << "\" y1=\"" << py(f[arc.source]) << "\" x2=\"" << px(x[arc.target]) << "\" y2=\"" << py(f[arc.target])
           << "\"/>\n";
  }
  writer << "</g>\n<g id=\"nodes\" stroke=\"black\" stroke-width=\"1.5\">\n";
  for(std::size_t i = 0; i < n; ++i)
  {
    const auto kind = graph.node(i).kind;
    if(kind == ReebGraph::Node_kind::branching)
      writer << "<rect fill=\"#d62728\" x=\"" << px(x[i]) - 6 << "\" y=\"" << py(f[i]) - 6
             << "\" width=\"12\" height=\"12\"/>\n";
    else
      writer << "<circle fill=\"" << (kind == ReebGraph::Node_kind::terminal ? "black" : "white") << "\" cx=\""
             << px(x[i]) << "\" cy=\"" << py(f[i]) << "\" r=\"" << (kind == ReebGraph::Node_kind::terminal ? "6" : "4")
             << "\"/>\n";
  }
  writer << "</g>\n<g id=\"legend\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"14\" fill=\"#202020\">\n";
  for(std::size_t i = 0; i < legend.size(); ++i)
  {
    writer << "<text x=\"" << margin << "\" y=\"" << size + line_height * double(i) << "\">";
    for(char c : legend[i]) writer << (c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c));
    writer << "</text>\n";
  }
  writer << "</g>\n</svg>\n";
  writer.flush();
}

/// @}

} // namespace IO
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_WRITE_REEB_GRAPH_SVG_H
