// Computes a homology basis of a mesh (default: CGAL's genus-2 eight.off) from the height
// function: the loops a_i, b_i of each handle and the boundary loops h_j, with their lengths and the
// intersection matrix of a_1, b_1, ..., a_g, b_g.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_mesh_cut_graph/compute_homology_basis.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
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

  auto height = mesh.add_property_map<vertex_descriptor, double>("v:height", 0.).first;
  try
  {
    SMCG::height_function(mesh, height);
    const SMCG::Homology_basis basis = SMCG::compute_homology_basis(mesh, height);
    std::cout << filename << ": genus " << basis.genus << ", " << basis.loops.size() << " loops\n";
    for(const SMCG::Homology_loop& loop : basis.loops)
      std::cout << "  " << loop.name() << ": length " << loop.length << ", turning per diagonal "
                << loop.turning_per_diagonal << (loop.is_straightened ? " (straightened)" : "") << "\n";
    const std::vector<std::vector<int> > matrix = SMCG::intersection_matrix(basis);
    bool symplectic = true;
    std::cout << "  intersection matrix of a_1, b_1, ...:\n";
    for(std::size_t i = 0; i < matrix.size(); ++i)
    {
      std::cout << "   ";
      for(std::size_t j = 0; j < matrix.size(); ++j)
      {
        std::cout << " " << matrix[i][j];
        if(matrix[i][j] != (i / 2 != j / 2 || i == j ? 0 : (i % 2 == 0 ? 1 : -1))) symplectic = false;
      }
      std::cout << "\n";
    }
    return symplectic ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch(const std::exception& e) // a mesh whose handles the field cannot cut, quads, ...
  {
    std::cerr << filename << ": error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
