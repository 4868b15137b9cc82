// Cuts a mesh (default: CGAL's genus-2 eight.off) open into a disk along a cut-graph built from
// the height function, prints the cut, its polygonal schema and the distortion of the unfolding,
// and writes the unfolding through CGAL's own tools: a Seam_mesh over the cut, with the UV map the
// pipeline filled, written by Surface_mesh_parameterization's OFF writer.
// Usage: compute_cut_graph_example [MESH [UNFOLDED.off]]   (default output: unfolded.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Surface_mesh_parameterization/IO/File_off.h>

#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Surface_mesh>::edge_descriptor edge_descriptor;
typedef Surface_mesh::Property_map<edge_descriptor, bool> Seam_edge_map;
typedef Surface_mesh::Property_map<vertex_descriptor, bool> Seam_vertex_map;
typedef CGAL::Seam_mesh<Surface_mesh, Seam_edge_map, Seam_vertex_map> Seam_mesh;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/eight.off");
  const std::string unfolded = argc > 2 ? argv[2] : "unfolded.off";
  Surface_mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh))
  {
    std::cerr << filename << ": cannot read the mesh\n";
    return EXIT_FAILURE;
  }

  auto height = mesh.add_property_map<vertex_descriptor, double>("v:height", 0.).first;
  Surface_mesh refined; // the input refined along the cut-graph
  Seam_edge_map seam = refined.add_property_map<edge_descriptor, bool>("e:seam", false).first;
  auto uv = refined.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  try
  {
    SMCG::height_function(mesh, height);
    const SMCG::Cut_graph_result<Surface_mesh> result = SMCG::compute_cut_graph(mesh, height, refined, seam, uv);
    std::cout << filename << ": genus " << result.input_topology.genus << ", "
              << result.input_topology.boundaries << " boundaries\n"
              << "  " << result.handle_cuts.size() << " meridians, "
              << result.cut_graph.statistics.link_paths << " link paths, cut length "
              << result.cut_graph.statistics.cut_length << "\n"
              << "  polygonal schema: " << result.schema.to_string() << "\n"
              << "  unfolding: L2 stretch " << result.unfolding.distortion.l2_stretch << ", "
              << result.unfolding.distortion.flipped_triangles << " flipped triangles\n";
    if(!result.unfolding.ok())
    {
      std::cerr << filename << ": error: the unfolding failed: " << result.unfolding.message << "\n";
      return EXIT_FAILURE;
    }
    // The disk as CGAL sees it: the refined mesh with its seam.
    Seam_vertex_map seam_vertex = refined.add_property_map<vertex_descriptor, bool>("v:seam", false).first;
    for(edge_descriptor e : edges(refined))
      if(seam[e]) seam_vertex[source(e, refined)] = seam_vertex[target(e, refined)] = true;
    Seam_mesh disk(refined, seam, seam_vertex);
    std::ofstream out(unfolded);
    CGAL::Surface_mesh_parameterization::IO::output_uvmap_to_off(
      disk, CGAL::Polygon_mesh_processing::longest_border(disk).first, uv, out);
    if(!out)
    {
      std::cerr << unfolded << ": error: cannot write the unfolding\n";
      return EXIT_FAILURE;
    }
    std::cout << "  unfolding written to " << unfolded << "\n";
    return result.disk_topology.is_disk() ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch(const std::exception& e) // a mesh the pipeline cannot take: quads, several components, ...
  {
    std::cerr << filename << ": error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
