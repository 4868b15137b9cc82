// Tests of the concepts of doc/Surface_mesh_cut_graph/Concepts against minimal archetypes: property
// maps that offer only what a concept page promises (`get` on the documented key, and `put` where
// the package writes), run through the pipeline on the bundled genus-2 mesh. Each gives what the
// mesh's own property maps give; a template that asked for more (operator[], a reference, another
// key) would not compile. CutGraphTriangleMesh has its two models in the typed tests of the other
// files.

// The mesh types first: CGAL::Seam_mesh (in unfold.h) sees only the graph functions declared before.
#include <Surface_mesh_cut_graph_test/meshes.h>

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_unfolded_obj.h>
#include <CGAL/Surface_mesh_cut_graph/Polygonal_schema.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>
#include <CGAL/Surface_mesh_cut_graph/unfold.h>

#include <boost/property_map/property_map.hpp>

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <sstream>
#include <type_traits>

using namespace Surface_mesh_cut_graph_test;
namespace SMCG = CGAL::Surface_mesh_cut_graph;

namespace {

typedef boost::graph_traits<Surface_mesh> GT;
typedef GT::vertex_descriptor vertex_descriptor;
typedef GT::halfedge_descriptor halfedge_descriptor;
typedef GT::edge_descriptor edge_descriptor;

// A property map with `get` only (Writable = false), or `get` and `put`: no operator[], and `get`
// returns a value, not a reference.
template <class Key, class Value, bool Writable>
class Archetype_map
{
public:
  typedef Key key_type;
  typedef Value value_type;
  typedef Value reference;
  typedef typename std::conditional<Writable, boost::read_write_property_map_tag,
                                    boost::readable_property_map_tag>::type category;

  Archetype_map() : values_(std::make_shared<std::map<Key, Value> >()) {}

  friend Value get(const Archetype_map& map, const Key& key) { return map.values_->at(key); }
  void set(const Key& key, const Value& value) const { (*values_)[key] = value; }

private:
  std::shared_ptr<std::map<Key, Value> > values_;
};

template <class Key, class Value>
void put(const Archetype_map<Key, Value, true>& map, const Key& key, const Value& value)
{
  map.set(key, value);
}

struct Concepts : ::testing::Test
{
  Surface_mesh mesh;
  Surface_mesh::Property_map<vertex_descriptor, double> height;

  void SetUp() override
  {
    ASSERT_TRUE(read_mesh(SMCG_DEFAULT_MESH, mesh));
    height = mesh.add_property_map<vertex_descriptor, double>("v:height", 0.).first;
    SMCG::height_function(mesh, height);
  }
};

} // namespace

// VertexScalarMap, written: the scalar functions need `put` and nothing else.
TEST_F(Concepts, AWritableVertexScalarMapReceivesTheField)
{
  Archetype_map<vertex_descriptor, double, true> f;
  SMCG::height_function(mesh, f);
  for(vertex_descriptor v : vertices(mesh))
    EXPECT_EQ(get(f, v), get(height, v));
}

// VertexScalarMap, read, through the whole pipeline; the seam map is written only.
TEST_F(Concepts, AReadableVertexScalarMapServesThePipeline)
{
  Surface_mesh refined;
  auto seam = refined.add_property_map<edge_descriptor, bool>("e:seam", false).first;
  const SMCG::Cut_graph_result<Surface_mesh> expected = SMCG::compute_cut_graph(mesh, height, refined, seam);

  Archetype_map<vertex_descriptor, double, false> f;
  for(vertex_descriptor v : vertices(mesh))
    f.set(v, get(height, v));
  Surface_mesh refined_again;
  Archetype_map<edge_descriptor, bool, true> seam_again;
  const SMCG::Cut_graph_result<Surface_mesh> result = SMCG::compute_cut_graph(mesh, f, refined_again, seam_again);

  EXPECT_TRUE(result.disk_topology.is_disk());
  EXPECT_EQ(result.schema.to_string(), expected.schema.to_string());
  EXPECT_EQ(result.cut_graph.statistics.cut_length, expected.cut_graph.statistics.cut_length);
  ASSERT_EQ(num_edges(refined_again), num_edges(refined));
  std::size_t seam_edges = 0, expected_seam_edges = 0;
  for(edge_descriptor e : edges(refined_again))
    seam_edges += get(seam_again, e) ? 1 : 0;
  for(edge_descriptor e : edges(refined))
    expected_seam_edges += get(seam, e) ? 1 : 0;
  EXPECT_EQ(seam_edges, expected_seam_edges);
  EXPECT_EQ(seam_edges, result.cut_graph.seam_edges.size());
}

// CornerUVMap, read: the distortion and the OBJ writer take a map that has `get` only.
TEST_F(Concepts, AReadableCornerUvMapServesTheMeasuresAndTheWriter)
{
  Surface_mesh refined;
  auto seam = refined.add_property_map<edge_descriptor, bool>("e:seam", false).first;
  const SMCG::Cut_graph_result<Surface_mesh> result = SMCG::compute_cut_graph(mesh, height, refined, seam);
  const Surface_mesh& surface = result.cut_graph.refined_mesh;
  auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), surface);
  result.copy_uv(uv);
  Archetype_map<halfedge_descriptor, Kernel::Point_2, false> uv_archetype;
  for(halfedge_descriptor h : halfedges(surface))
    uv_archetype.set(h, get(uv, h));

  const SMCG::Distortion expected = SMCG::compute_distortion(surface, uv);
  const SMCG::Distortion distortion = SMCG::compute_distortion(surface, uv_archetype);
  EXPECT_EQ(distortion.l2_stretch, expected.l2_stretch);
  EXPECT_EQ(distortion.linf_stretch, expected.linf_stretch);
  EXPECT_EQ(distortion.flipped_triangles, expected.flipped_triangles);

  std::ostringstream expected_obj, obj;
  SMCG::IO::write_unfolded_obj(expected_obj, surface, uv);
  SMCG::IO::write_unfolded_obj(obj, surface, uv_archetype);
  EXPECT_FALSE(obj.str().empty());
  EXPECT_EQ(obj.str(), expected_obj.str());
}

// BorderLabelMap, read on the border halfedges only: the schema of the disk.
TEST_F(Concepts, ABorderLabelMapReadOnTheBorderOnlyGivesTheSchema)
{
  Surface_mesh refined;
  auto seam = refined.add_property_map<edge_descriptor, bool>("e:seam", false).first;
  const SMCG::Cut_graph_result<Surface_mesh> result = SMCG::compute_cut_graph(mesh, height, refined, seam);
  const Surface_mesh& disk = result.cut_graph.disk;
  Archetype_map<halfedge_descriptor, SMCG::Boundary_label, false> labels;
  for(halfedge_descriptor h : halfedges(disk))
    if(is_border(h, disk)) // `get` on any other halfedge would throw std::out_of_range
      labels.set(h, get(result.cut_graph.labels, h));

  const SMCG::Polygonal_schema expected = SMCG::compute_polygonal_schema(disk, result.cut_graph.labels);
  const SMCG::Polygonal_schema schema = SMCG::compute_polygonal_schema(disk, labels);
  EXPECT_EQ(schema.to_string(), expected.to_string());
  EXPECT_EQ(schema.number_of_sides(), result.schema.number_of_sides());
}
