// The pipeline of compute_cut_graph() stage by stage, as the paper's sections run: a scalar function
// f, the Reeb graph of f (section 2.1), the handle cuts along meridians that leave a genus-0
// surface M* (section 2.1), the link paths that cut M* into a disk (section 2.2), its polygonal
// schema, and the unfolding of the disk. Prints what each stage gives. The default mesh is CGAL's
// genus-2 eight.off.
// Usage: cut_graph_stages_example [MESH]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_mesh_cut_graph/Cut_graph_builder.h>
#include <CGAL/Surface_mesh_cut_graph/Handle_cutter.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>
#include <CGAL/Surface_mesh_cut_graph/Polygonal_schema.h>
#include <CGAL/Surface_mesh_cut_graph/Reeb_graph_2_manifold.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/unfold.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor halfedge_descriptor;
typedef Surface_mesh::Property_map<vertex_descriptor, double> Function_map;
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
    const SMCG::Mesh_topology input = SMCG::compute_mesh_topology(mesh);
    std::cout << filename << ": genus " << input.genus << ", " << input.boundaries << " boundaries\n";

    // 1. f: the height along the principal axis; 2. its Reeb graph, one loop per handle.
    Function_map f = mesh.add_property_map<vertex_descriptor, double>("v:f", 0.).first;
    SMCG::height_function(mesh, f);
    const SMCG::Reeb_graph_2_manifold<Surface_mesh, Function_map> reeb_graph(mesh, f);
    std::cout << "Reeb graph: " << reeb_graph.number_of_nodes() << " nodes, " << reeb_graph.number_of_arcs()
              << " arcs, " << reeb_graph.number_of_loops() << " loops\n";

    // 3. One meridian cut per handle: M*, of genus 0, with two boundaries per meridian.
    const SMCG::Handle_cutter<Surface_mesh, Function_map> cutter(reeb_graph);
    const Surface_mesh& m_star = cutter.mesh();
    std::cout << "handle cuts: " << cutter.number_of_cuts() << " -> M*: genus " << cutter.result_topology().genus
              << ", " << cutter.result_topology().boundaries << " boundaries\n";

    // 4. The link paths between the boundaries of M*. The builder takes each border halfedge's side
    //    and which vertices of M* are copies of one input vertex (the two sides of a meridian).
    auto labels = get(CGAL::dynamic_halfedge_property_t<SMCG::Boundary_label>(), m_star);
    std::vector<std::size_t> copy_of(num_vertices(m_star));
    std::iota(copy_of.begin(), copy_of.end(), 0);
    auto find = [&](std::size_t i) { while(copy_of[i] != i) i = copy_of[i] = copy_of[copy_of[i]]; return i; };
    for(halfedge_descriptor h : halfedges(m_star))
    {
      put(labels, h, is_border(h, m_star) ? cutter.label(h) : SMCG::Boundary_label());
      const halfedge_descriptor p = is_border(h, m_star) ? cutter.partner(h) : Surface_mesh::null_halfedge();
      if(p == Surface_mesh::null_halfedge()) continue;
      copy_of[find(std::size_t(target(h, m_star)))] = find(std::size_t(source(p, m_star)));
      copy_of[find(std::size_t(source(h, m_star)))] = find(std::size_t(target(p, m_star)));
    }
    auto gluing = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m_star);
    for(vertex_descriptor v : vertices(m_star)) put(gluing, v, find(std::size_t(v)));
    SMCG::Cut_graph_builder<Surface_mesh> builder(m_star, labels);
    builder.set_vertex_gluing(gluing);
    SMCG::Cut_graph<Surface_mesh> cut_graph;
    builder.build(SMCG::Cut_graph_builder_options<Surface_mesh>(), cut_graph);
    std::cout << "cut-graph: " << cut_graph.statistics.link_paths << " link paths, length "
              << cut_graph.statistics.cut_length << "; the disk has "
              << SMCG::compute_mesh_topology(cut_graph.disk).boundaries << " boundary\n";

    // 5. The polygonal schema: the sides of the disk's boundary, glued back to the input's surface.
    const SMCG::Polygonal_schema schema = SMCG::compute_polygonal_schema(cut_graph.disk, cut_graph.labels);
    std::cout << "schema (" << schema.number_of_sides() << " sides): " << schema.to_string() << "; glued genus "
              << schema.glue().genus << "\n";

    // 6. The unfolding of the refined surface over the seam of the cut-graph.
    const Surface_mesh& refined = cut_graph.refined_mesh;
    auto seam = get(CGAL::dynamic_edge_property_t<bool>(), refined);
    cut_graph.mark_seam_edges(seam);
    auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), refined);
    const SMCG::Unfolding_result unfolding = SMCG::unfold(refined, seam, uv);
    std::cout << "unfolding: L2 stretch " << unfolding.distortion.l2_stretch << ", Linf stretch "
              << unfolding.distortion.linf_stretch << ", " << unfolding.distortion.flipped_triangles
              << " flipped triangles\n";
    return unfolding.ok() && schema.glue().genus == input.genus ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch(const std::exception& e) // a mesh the pipeline cannot take: quads, several components, ...
  {
    std::cerr << filename << ": error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
