// Reference implementations of the input and output paths, made of CGAL's own calls and standard
// streams: the tests compare the package's flat readers and buffered writers against them, and the
// benchmark times both.

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_REFERENCE_IO_H
#define SURFACE_MESH_CUT_GRAPH_TEST_REFERENCE_IO_H

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace Surface_mesh_cut_graph_test {

/// Reads `path` with CGAL::IO::read_polygon_soup, checks it with
/// PMP::is_polygon_soup_a_polygon_mesh, orients it if needed and converts it with
/// PMP::polygon_soup_to_polygon_mesh. Returns false if any step fails.
template <class PolygonMesh>
bool read_with_cgal_soup_functions(const std::string& path, PolygonMesh& mesh)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)) || polygons.empty())
    return false;
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
  {
    PMP::orient_polygon_soup(points, polygons);
    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
      return false;
  }
  mesh.clear();
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return true;
}

/// The unfolded OBJ written with `std::ostream` and a `std::map` from (vertex, UV) to `vt`: the
/// format that IO::write_unfolded_obj must reproduce byte for byte.
template <class TriangleMesh, class CornerUVMap>
void write_unfolded_obj_with_streams(std::ostream& out, const TriangleMesh& tm, CornerUVMap uv)
{
  auto vertex_number = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t count = 0;
  out << "# unfolded surface: v = refined surface, vt = unfolding; the seam is where a vertex has several vt\n";
  for(auto v : vertices(tm))
  {
    const auto& p = tm.point(v);
    out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    put(vertex_number, v, ++count);
  }
  std::map<std::pair<std::size_t, std::pair<double, double> >, std::size_t> texture_number;
  auto corner_number = get(CGAL::dynamic_halfedge_property_t<std::size_t>(), tm);
  for(auto f : faces(tm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto p = get(uv, h);
      auto inserted = texture_number.emplace(
        std::make_pair(get(vertex_number, target(h, tm)), std::make_pair(p.x(), p.y())), texture_number.size() + 1);
      if(inserted.second)
        out << "vt " << p.x() << ' ' << p.y() << '\n';
      put(corner_number, h, inserted.first->second);
    }
  for(auto f : faces(tm))
  {
    out << 'f';
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      out << ' ' << get(vertex_number, target(h, tm)) << '/' << get(corner_number, h);
    out << '\n';
  }
}

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_REFERENCE_IO_H
