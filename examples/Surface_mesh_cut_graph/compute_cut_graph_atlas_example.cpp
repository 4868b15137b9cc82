// Cuts every connected component of a mesh (default: CGAL's genus-2 eight.off; try CGAL's
// blobby_3cc.off) open into a disk, unfolds it, and packs the charts into the unit square; prints
// each chart and writes the atlas as OBJ (v, vt, f v/vt) when a second file name is given.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph_atlas.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_obj.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/eight.off");
  Surface_mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh))
  {
    std::cerr << filename << ": cannot read the mesh\n";
    return EXIT_FAILURE;
  }

  // The height along each component's own principal axis.
  auto height = [](const Surface_mesh& component, auto f, const std::vector<std::size_t>& /* input vertices */) {
    SMCG::height_function(component, f);
  };
  SMCG::Cut_graph_atlas<Surface_mesh> atlas;
  try
  {
    SMCG::compute_cut_graph_atlas(mesh, height, atlas);
    if(argc > 2)
    {
      auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), atlas.refined_mesh);
      atlas.copy_uv(uv);
      SMCG::IO::write_unfolded_obj(argv[2], atlas.refined_mesh, uv);
    }
  }
  catch(const std::exception& e) // a mesh the pipeline cannot take: quads, degenerate faces, ...
  {
    std::cerr << filename << ": error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }

  std::cout << filename << ": " << atlas.charts.size() << " charts\n";
  bool all_disks = true;
  for(const auto& chart : atlas.charts)
  {
    const SMCG::Cut_graph_result<Surface_mesh>& result = chart->result;
    std::cout << "  genus " << result.input_topology.genus << ", " << result.input_topology.boundaries
              << " boundaries: cut length " << result.cut_graph.statistics.cut_length << ", schema "
              << result.schema.to_string() << ", L2 stretch " << result.unfolding.distortion.l2_stretch
              << ", packed at scale " << chart->scale << "\n";
    all_disks = all_disks && result.disk_topology.is_disk();
  }
  return all_disks ? EXIT_SUCCESS : EXIT_FAILURE;
}
