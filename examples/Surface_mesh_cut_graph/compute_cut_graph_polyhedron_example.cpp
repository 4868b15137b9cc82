// The Polyhedron_3 twin of compute_cut_graph_example.cpp: the same pipeline on another FaceGraph
// model, here a family of two cut-graphs (shortest and middle meridians) sharing one Reeb graph.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/eight.off");
  Polyhedron mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh))
  {
    std::cerr << filename << ": cannot read the mesh\n";
    return EXIT_FAILURE;
  }

  try
  {
    auto height = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
    SMCG::height_function(mesh, height);
    SMCG::Cut_graph_family<Polyhedron, decltype(height)> family(mesh, height);
    for(SMCG::Meridian_choice choice : {SMCG::Meridian_choice::shortest, SMCG::Meridian_choice::middle})
    {
      SMCG::Cut_graph_options options;
      options.meridian = choice;
      SMCG::Cut_graph_result<Polyhedron> result;
      family.compute(options, result);
      std::cout << SMCG::to_string(choice) << " meridians: cut length " << result.cut_graph.statistics.cut_length
                << ", L2 stretch " << result.unfolding.distortion.l2_stretch << ", schema "
                << result.schema.number_of_sides() << " sides\n";
      if(!result.disk_topology.is_disk())
        return EXIT_FAILURE;
    }
  }
  catch(const std::exception& e) // a mesh the pipeline cannot take: quads, several components, ...
  {
    std::cerr << filename << ": error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
