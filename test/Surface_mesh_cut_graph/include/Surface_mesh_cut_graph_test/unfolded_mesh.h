// A mesh cut and unfolded by the public pipeline, for the tests of the writers and views of IO/:
// compute_cut_graph() with the height along the principal axis, the corner UVs of the refined
// surface as the unfolding gives them and fitted into [0, 1]^2 (fit_uv_to_unit_square()), and the
// schema side of each of its halfedges (seam_side_labels()), as the cut_graph program prepares them
// for its outputs.

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_UNFOLDED_MESH_H
#define SURFACE_MESH_CUT_GRAPH_TEST_UNFOLDED_MESH_H

// The mesh types first: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/IO/fit_uv_to_unit_square.h>
#include <CGAL/Surface_mesh_cut_graph/IO/seam_side_labels.h>

#include <boost/property_map/property_map.hpp>

#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace Surface_mesh_cut_graph_test {

/// `input` cut along its cut-graph and unfolded. Not copyable: the maps refer to `result`'s meshes.
struct Unfolded_mesh
{
  typedef CGAL::Surface_mesh_cut_graph::Cut_graph_result<Surface_mesh> Result;
  typedef Result::Point_2 Point_2;
  typedef Surface_mesh::Halfedge_index Halfedge_index;
  typedef decltype(get(CGAL::dynamic_halfedge_property_t<Point_2>(), std::declval<const Surface_mesh&>())) Uv_map;
  typedef boost::iterator_property_map<std::vector<CGAL::Surface_mesh_cut_graph::Boundary_label>::iterator,
                                       boost::property_map<Surface_mesh, boost::halfedge_index_t>::const_type>
      Side_label_map;

  Surface_mesh input;
  /// The surface that compute_cut_graph() writes for the caller, and its seam.
  Surface_mesh refined;
  Surface_mesh::Property_map<Surface_mesh::Edge_index, bool> seam;
  Result result;
  /// On `mesh()`: the corner UVs of the unfolding, and the same fitted into [0, 1]^2.
  Uv_map raw_uv, uv;
  std::vector<CGAL::Surface_mesh_cut_graph::Boundary_label> side_labels; // by halfedge index of `mesh()`

  explicit Unfolded_mesh(const Surface_mesh& tm)
    : input(tm), seam(refined.add_property_map<Surface_mesh::Edge_index, bool>("e:seam", false).first),
      result(cut(input, refined, seam)), raw_uv(get(CGAL::dynamic_halfedge_property_t<Point_2>(), mesh())),
      uv(get(CGAL::dynamic_halfedge_property_t<Point_2>(), mesh())), side_labels(mesh().number_of_halfedges())
  {
    namespace SMCG = CGAL::Surface_mesh_cut_graph;
    if(!result.unfolding.ok()) throw std::runtime_error("the unfolding failed: " + result.unfolding.message);
    result.copy_uv(raw_uv);
    SMCG::IO::fit_uv_to_unit_square(mesh(), raw_uv, uv);
    SMCG::IO::seam_side_labels(result.cut_graph, side_label_map());
  }
  Unfolded_mesh(const Unfolded_mesh&) = delete;
  Unfolded_mesh& operator=(const Unfolded_mesh&) = delete;

  /// The refined surface that the UVs and the side labels belong to.
  const Surface_mesh& mesh() const { return result.cut_graph.refined_mesh; }

  Side_label_map side_label_map()
  {
    return Side_label_map(side_labels.begin(), get(boost::halfedge_index, mesh()));
  }

  /// Whether `e` is an edge of the cut-graph.
  bool is_seam(Surface_mesh::Edge_index e) const
  {
    if(seam_edges_.empty()) seam_edges_.insert(result.cut_graph.seam_edges.begin(), result.cut_graph.seam_edges.end());
    return seam_edges_.count(e) > 0;
  }

private:
  static Result cut(const Surface_mesh& input, Surface_mesh& refined,
                    Surface_mesh::Property_map<Surface_mesh::Edge_index, bool> seam)
  {
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), input);
    CGAL::Surface_mesh_cut_graph::height_function(input, f);
    return CGAL::Surface_mesh_cut_graph::compute_cut_graph(input, f, refined, seam);
  }

  mutable std::set<Surface_mesh::Edge_index> seam_edges_;
};

/// eight.off of CGAL's data set (genus 2, closed), unfolded once per process.
inline Unfolded_mesh& unfolded_eight()
{
  static Unfolded_mesh eight([] {
    Surface_mesh mesh;
    if(!read_mesh(cgal_data_path("eight.off"), mesh)) throw std::runtime_error("cannot read eight.off");
    return mesh;
  }());
  return eight;
}

/// A generated surface of genus 1 with two boundaries, unfolded once per process.
inline Unfolded_mesh& unfolded_bordered_torus()
{
  static Unfolded_mesh torus(generate_surface(1, 2, 4));
  return torus;
}

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_UNFOLDED_MESH_H
