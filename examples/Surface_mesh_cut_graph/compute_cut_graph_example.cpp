// Cuts a mesh (default: the bundled genus-2 surface) open into a disk along a cut-graph built from
// the height function, and prints the cut, its polygonal schema and the distortion of the unfolding.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Surface_mesh>::edge_descriptor edge_descriptor;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : SMCG_DEFAULT_MESH;
  Surface_mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh))
  {
    std::cerr << filename << ": cannot read the mesh\n";
    return EXIT_FAILURE;
  }

  auto height = mesh.add_property_map<vertex_descriptor, double>("v:height", 0.).first;
  Surface_mesh refined; // the input refined along the cut-graph
  auto seam = refined.add_property_map<edge_descriptor, bool>("e:seam", false).first;
  try
  {
    SMCG::height_function(mesh, height);
    const SMCG::Cut_graph_result<Surface_mesh> result = SMCG::compute_cut_graph(mesh, height, refined, seam);
    std::cout << filename << ": genus " << result.input_topology.genus << ", "
              << result.input_topology.boundaries << " boundaries\n"
              << "  " << result.handle_cuts.size() << " meridians, "
              << result.cut_graph.statistics.link_paths << " link paths, cut length "
              << result.cut_graph.statistics.cut_length << "\n"
              << "  polygonal schema: " << result.schema.to_string() << "\n"
              << "  unfolding: L2 stretch " << result.unfolding.distortion.l2_stretch << ", "
              << result.unfolding.distortion.flipped_triangles << " flipped triangles\n";
    return result.disk_topology.is_disk() ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch(const std::exception& e) // a mesh the pipeline cannot take: quads, several components, ...
  {
    std::cerr << filename << ": error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
