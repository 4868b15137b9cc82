// Tests of IO/seam_side_labels.h on cuts made by compute_cut_graph() (eight.off, closed of genus 2,
// and a generated torus with two boundaries): each border halfedge of the disk gives its label to one
// halfedge of the refined surface and no other halfedge is labelled; the two halfedges of every seam
// edge carry the two sides of one curve, the halfedges along the input's boundaries the boundary's
// label; the curves are the cut's meridians and link paths. A disk without refined counterparts is
// refused.

#include <Surface_mesh_cut_graph_test/unfolded_mesh.h>

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/IO/seam_side_labels.h>

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

typedef std::tuple<int, std::size_t, bool> Label_key; // kind, index, is_reversed

Label_key key_of(const SMCG::Boundary_label& label) { return Label_key(int(label.kind), label.index, label.is_reversed); }

void check_side_labels(const Unfolded_mesh& unfolded, std::size_t boundaries, const std::string& what)
{
  SCOPED_TRACE(what);
  const Surface_mesh& mesh = unfolded.mesh();
  const auto& cut_graph = unfolded.result.cut_graph;
  auto label = [&](Surface_mesh::Halfedge_index h) { return unfolded.side_labels[std::size_t(h)]; };

  // The labels of the refined surface are those of the disk's border, each once.
  std::map<Label_key, std::size_t> on_disk, on_refined;
  for(auto b : cut_graph.disk_boundary) ++on_disk[key_of(get(cut_graph.labels, b))];
  std::size_t labelled = 0;
  for(auto h : halfedges(mesh))
    if(label(h).is_set())
    {
      ++labelled;
      ++on_refined[key_of(label(h))];
      EXPECT_FALSE(is_border(h, mesh)) << "a border halfedge is labelled";
    }
  EXPECT_EQ(labelled, cut_graph.disk_boundary.size());
  EXPECT_EQ(on_refined, on_disk);

  // Seam edges carry both sides of one curve, input boundaries their own label, nothing else is labelled.
  std::size_t seam_halfedges = 0, boundary_halfedges = 0;
  for(auto e : edges(mesh))
  {
    const auto h = halfedge(e, mesh), g = opposite(h, mesh);
    if(unfolded.is_seam(e))
    {
      seam_halfedges += 2;
      ASSERT_TRUE(label(h).is_set() && label(g).is_set()) << "a seam edge without its two sides";
      EXPECT_NE(label(h).kind, SMCG::Boundary_label::input_boundary);
      EXPECT_EQ(label(h).kind, label(g).kind);
      EXPECT_EQ(label(h).index, label(g).index);
      EXPECT_NE(label(h).is_reversed, label(g).is_reversed) << label(h).name() << " on both sides";
    }
    else if(is_border(e, mesh))
    {
      ++boundary_halfedges;
      const auto inner = is_border(h, mesh) ? g : h;
      ASSERT_TRUE(label(inner).is_set()) << "an input boundary edge without its label";
      EXPECT_EQ(label(inner).kind, SMCG::Boundary_label::input_boundary);
      EXPECT_FALSE(label(inner).is_reversed);
      EXPECT_LT(label(inner).index, boundaries);
    }
    else
      EXPECT_FALSE(label(h).is_set() || label(g).is_set()) << "an edge off the cut is labelled";
  }
  EXPECT_EQ(labelled, seam_halfedges + boundary_halfedges);

  // The curves: the meridians of the handle cuts and the link paths, each with both sides.
  std::set<std::size_t> meridians, links, expected_meridians, input_boundaries;
  for(const auto& entry : on_refined)
  {
    const auto kind = SMCG::Boundary_label::Kind(std::get<0>(entry.first));
    const std::size_t index = std::get<1>(entry.first);
    if(kind == SMCG::Boundary_label::meridian) meridians.insert(index);
    else if(kind == SMCG::Boundary_label::link_path) links.insert(index);
    else input_boundaries.insert(index);
    if(kind != SMCG::Boundary_label::input_boundary)
      EXPECT_EQ(on_refined.count(Label_key(int(kind), index, !std::get<2>(entry.first))), 1u) << "a curve with one side";
  }
  for(const auto& cut : unfolded.result.handle_cuts) expected_meridians.insert(cut.meridian);
  EXPECT_EQ(meridians, expected_meridians);
  EXPECT_EQ(links.size(), unfolded.result.cut_graph.statistics.link_paths);
  EXPECT_EQ(input_boundaries.size(), boundaries);
}

} // namespace

TEST(seam_side_labels, ClosedSurfaceHasBothSidesOfEveryCurve)
{
  const Unfolded_mesh& eight = unfolded_eight();
  EXPECT_EQ(eight.result.handle_cuts.size(), 2u);
  check_side_labels(eight, 0, "eight.off");
}

TEST(seam_side_labels, InputBoundariesKeepTheirLabels)
{
  check_side_labels(unfolded_bordered_torus(), 2, "generated g 1 b 2");
}

TEST(seam_side_labels, DiskWithoutRefinedCounterpartsIsRefused)
{
  Unfolded_mesh torus(generate_surface(1, 0, 4));
  auto& cut_graph = torus.result.cut_graph;
  const auto faces_of = cut_graph.disk_to_refined_faces;
  cut_graph.disk_to_refined_faces.clear();
  EXPECT_THROW(SMCG::IO::seam_side_labels(cut_graph, torus.side_label_map()), std::invalid_argument);
  cut_graph.disk_to_refined_faces = faces_of;
  cut_graph.disk_to_refined_vertices.clear();
  EXPECT_THROW(SMCG::IO::seam_side_labels(cut_graph, torus.side_label_map()), std::invalid_argument);
}
