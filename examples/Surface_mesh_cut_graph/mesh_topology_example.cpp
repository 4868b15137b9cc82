// Prints the topology of a mesh (default: CGAL's genus-2 eight.off) and whether the cut-graph
// pipeline can take it.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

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

  try
  {
    const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
    std::cout << filename << ": V = " << topology.vertices << ", E = " << topology.edges
              << ", F = " << topology.faces << ", chi = " << topology.euler_characteristic
              << ", boundaries = " << topology.boundaries << ", components = " << topology.components
              << ", genus = " << topology.genus << "\n";
    for(const SMCG::Mesh_problem& problem : SMCG::check_mesh(mesh))
      std::cout << "  not suitable for the pipeline: " << problem.message << "\n";
  }
  catch(const std::exception& e)
  {
    std::cerr << filename << ": error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
