// A working disk over a genus-0 mesh for the tests of the linkers taken one by one: each boundary
// labelled as input boundary α_k, loop k given by one of its border halfedges.

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_WORKING_DISK_H
#define SURFACE_MESH_CUT_GRAPH_TEST_WORKING_DISK_H

#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Polygonal_schema.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Working_disk.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>

#include <memory>
#include <vector>

namespace Surface_mesh_cut_graph_test {

namespace SMCG = CGAL::Surface_mesh_cut_graph;

/// Owns the mesh, its label map and the working disk over them.
struct Labelled_disk
{
  typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor halfedge_descriptor;
  typedef boost::property_map<Surface_mesh, CGAL::dynamic_halfedge_property_t<SMCG::Boundary_label> >::type Label_map;
  typedef SMCG::internal::Working_disk<Surface_mesh, Label_map> Disk;

  Surface_mesh mesh;
  Label_map labels;
  std::unique_ptr<Disk> disk;

  /// Loop 0 (the first border halfedge found) is the base.
  explicit Labelled_disk(const Surface_mesh& input)
    : mesh(input), labels(get(CGAL::dynamic_halfedge_property_t<SMCG::Boundary_label>(), mesh))
  {
    disk.reset(new Disk(mesh, labels));
    std::vector<halfedge_descriptor> loops;
    auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), mesh);
    for(halfedge_descriptor h : halfedges(mesh)) put(seen, h, false);
    for(halfedge_descriptor h : halfedges(mesh))
    {
      if(!is_border(h, mesh) || get(seen, h)) continue;
      SMCG::Boundary_label label;
      label.index = loops.size();
      for(halfedge_descriptor b : CGAL::halfedges_around_face(h, mesh)) { put(seen, b, true); disk->set_label(b, label); }
      loops.push_back(h);
    }
    disk->set_loops(loops, loops.empty() ? Disk::npos : 0);
  }

  SMCG::Mesh_topology topology() const { return SMCG::compute_mesh_topology(mesh); }
  SMCG::Polygonal_schema schema() const { return SMCG::compute_polygonal_schema(mesh, labels); }
};

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_WORKING_DISK_H
