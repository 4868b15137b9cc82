// Tests of tools/Mesh_input.h, the input path of the cut_graph program, and its flat readers: the
// same mesh written by CGAL's writers to OFF, OBJ, PLY (ASCII, binary) and STL (ASCII, binary)
// reads back with the same topology; hand-written big endian PLY, OBJ relative indices; every
// refusal names the file, the element and the problem; the repairs (unreferenced points, pinched
// vertices, orientation).

#include "../../tools/Mesh_input.h"

#include <Surface_mesh_cut_graph_test/meshes.h>
#include <Surface_mesh_cut_graph_test/reference_io.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh_cut_graph/Mesh_topology.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace SMCG = CGAL::Surface_mesh_cut_graph;
using cut_graph_tool::read_input_mesh;

namespace {

std::string mesh_input_path(const std::string& name)
{
  const std::filesystem::path directory = std::filesystem::path(SMCG_TEST_OUTPUT_DIR) / "mesh_input";
  std::filesystem::create_directories(directory);
  return (directory / name).string();
}

std::string write_file(const std::string& name, const std::string& content)
{
  const std::string path = mesh_input_path(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Reading fails, and the message names the file and contains every one of `words`.
void expect_refusal(const std::string& path, std::initializer_list<const char*> words)
{
  cut_graph_tool::Surface_mesh mesh;
  std::string error;
  ASSERT_FALSE(read_input_mesh(path, mesh, error)) << path;
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  for(const char* word : words)
    EXPECT_NE(error.find(word), std::string::npos) << "'" << word << "' missing in: " << error;
}

void expect_same_topology(const SMCG::Mesh_topology& a, const SMCG::Mesh_topology& b)
{
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.boundaries, b.boundaries);
  EXPECT_EQ(a.components, b.components);
  EXPECT_EQ(a.genus, b.genus);
}

template <class T>
void append_big_endian(std::string& out, T value)
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t one = 1;
  if(*reinterpret_cast<const unsigned char*>(&one) == 1)
    std::reverse(bytes, bytes + sizeof(T));
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

const char* tetrahedron_off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

} // namespace

TEST(Mesh_input, EveryFormatGivesTheSameTopology)
{
  for(const char* name : {"elephant-with-holes.off", "mech-holes-shark.off", "cube_quad.off"})
  {
    SCOPED_TRACE(name);
    cut_graph_tool::Surface_mesh original;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(Surface_mesh_cut_graph_test::cgal_data_path(name), original));
    const SMCG::Mesh_topology expected = SMCG::compute_mesh_topology(original);
    struct Format { const char* file; bool binary; };
    for(const Format& format : {Format{"same.off", false}, Format{"same.obj", false}, Format{"ascii.ply", false},
                                Format{"binary.ply", true}, Format{"ascii.stl", false}, Format{"binary.stl", true}})
    {
      SCOPED_TRACE(format.file);
      const bool is_stl = std::string(format.file).find(".stl") != std::string::npos;
      cut_graph_tool::Surface_mesh written = original;
      if(is_stl) // STL holds triangles only
        CGAL::Polygon_mesh_processing::triangulate_faces(written);
      const std::string path = mesh_input_path(format.file);
      ASSERT_TRUE(CGAL::IO::write_polygon_mesh(path, written,
                                               CGAL::parameters::stream_precision(17).use_binary_mode(format.binary)));
      cut_graph_tool::Surface_mesh read;
      std::string error;
      ASSERT_TRUE(read_input_mesh(path, read, error)) << error;
      EXPECT_TRUE(read.is_valid(false));
      expect_same_topology(SMCG::compute_mesh_topology(read), SMCG::compute_mesh_topology(written));
      EXPECT_EQ(SMCG::compute_mesh_topology(read).genus, expected.genus);
      EXPECT_EQ(SMCG::compute_mesh_topology(read).boundaries, expected.boundaries);
    }
  }
}

TEST(Mesh_input, TheFlatPathBuildsWhatCgalBuildsOnTheDataSet)
{
  for(const char* name : {"elephant.off", "cheese.off", "couplingdown.off", "elephant-with-holes.off"})
  {
    SCOPED_TRACE(name);
    const std::string path = Surface_mesh_cut_graph_test::cgal_data_path(name);
    cut_graph_tool::Surface_mesh flat, cgal;
    std::string error;
    ASSERT_TRUE(read_input_mesh(path, flat, error)) << error;
    ASSERT_TRUE(Surface_mesh_cut_graph_test::read_with_cgal_soup_functions(path, cgal));
    EXPECT_TRUE(flat.is_valid(false));
    expect_same_topology(SMCG::compute_mesh_topology(flat), SMCG::compute_mesh_topology(cgal));
    ASSERT_EQ(num_vertices(flat), num_vertices(cgal));
    for(auto v : vertices(flat))
      EXPECT_EQ(flat.point(v), cgal.point(v));
  }
}

TEST(Mesh_input, BigEndianPlyAndRelativeObjIndices)
{
  std::string ply = "ply\nformat binary_big_endian 1.0\ncomment a tetrahedron\nelement vertex 4\n"
                    "property double x\nproperty double y\nproperty double z\nproperty uchar red\n"
                    "element face 4\nproperty list uchar int vertex_indices\nproperty float quality\n"
                    "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const double points[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for(const auto& p : points)
  {
    for(double x : p) append_big_endian(ply, x);
    ply += char(200);
  }
  for(const auto& f : faces)
  {
    ply += char(3);
    for(int i : f) append_big_endian(ply, std::int32_t(i));
    append_big_endian(ply, 0.5f);
  }
  append_big_endian(ply, std::int32_t(0));
  append_big_endian(ply, std::int32_t(1));
  const char* obj = "# relative indices\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\n"
                    "f -4 -2 -3\nf 1/1/1 2/2/2 4/4/4\nf 2//1 3//1 4//1\nf 1 4 3\n";
  cut_graph_tool::Surface_mesh reference, from_ply, from_obj;
  std::string error;
  ASSERT_TRUE(read_input_mesh(write_file("tetrahedron.off", tetrahedron_off), reference, error)) << error;
  ASSERT_TRUE(read_input_mesh(write_file("tetrahedron_big_endian.ply", ply), from_ply, error)) << error;
  ASSERT_TRUE(read_input_mesh(write_file("tetrahedron_relative.obj", obj), from_obj, error)) << error;
  for(const auto* mesh : {&from_ply, &from_obj})
  {
    EXPECT_TRUE(mesh->is_valid(false));
    expect_same_topology(SMCG::compute_mesh_topology(*mesh), SMCG::compute_mesh_topology(reference));
    for(auto v : vertices(reference))
      EXPECT_EQ(mesh->point(v), reference.point(v));
  }
}

TEST(Mesh_input, EveryRefusalNamesTheFileTheElementAndTheProblem)
{
  expect_refusal(write_file("non_manifold_edge.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                                                     "3 0 1 2\n3 1 0 3\n3 0 1 4\n"),
                 {"edge (0, 1)", "non-manifold edge"});
  expect_refusal(write_file("bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
                 {"face 0", "vertex 7", "3 vertices"});
  expect_refusal(write_file("negative_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9\n"),
                 {"face 0", "refers to vertex"});
  expect_refusal(write_file("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
                 {"vertex 1", "non-finite"});
  expect_refusal(write_file("repeated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"),
                 {"face 0", "vertex 1 appears twice"});
  expect_refusal(write_file("two_sided.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n"),
                 {"face 1", "has 2 vertices"});
  expect_refusal(write_file("empty.off", ""), {"cannot parse"});
  expect_refusal(write_file("no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), {"empty (no faces)"});
  expect_refusal(write_file("empty.stl", ""), {"stl"});
  expect_refusal(write_file("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), {"vertex 2"});
  expect_refusal(write_file("garbage.ply", "this is not a mesh\n"), {"ply"});
  expect_refusal(mesh_input_path("does_not_exist.obj"), {"cannot open"});
  expect_refusal(write_file("mesh.xyz", "1 2 3\n"), {"unsupported file format 'xyz'"});

  std::string truncated = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 2\n"
                          "property list uchar int vertex_indices\nend_header\n";
  for(float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    truncated.append(reinterpret_cast<const char*>(&x), 4);
  truncated += char(3);
  for(std::int32_t i : {0, 1, 2})
    truncated.append(reinterpret_cast<const char*>(&i), 4);
  truncated += char(3); // face 1 announces three indices and ends
  expect_refusal(write_file("truncated.ply", truncated), {"truncated", "face 1 of 2"});
  // A record count that the data cannot hold is refused before anything is allocated or read.
  expect_refusal(write_file("huge_count.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4611686018427387904\n"
                                              "property double x\nproperty double y\nproperty double z\nend_header\n0000"),
                 {"4611686018427387904 'vertex' records", "4 bytes after the header"});
  expect_refusal(write_file("no_properties.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000000\nend_header\n"),
                 {"'vertex' records without any property"});
  expect_refusal(write_file("negative_count.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n"),
                 {"no name or record count", "element vertex -3"});
  expect_refusal(write_file("truncated.stl", std::string(80, ' ') + std::string("\x05\0\0\0", 4) + std::string(60, 'x')),
                 {"truncated", "facet 1 of 5"});

  // A Moebius strip of three quadrilaterals cannot be oriented.
  expect_refusal(write_file("moebius.off", "OFF\n6 3 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n"
                                           "4 0 1 4 3\n4 1 2 5 4\n4 2 3 0 5\n"),
                 {"not orientable", "faces"});
}

TEST(Mesh_input, RepairsAreReported)
{
  // The tetrahedron with an unused point, one face reversed, and a second tetrahedron touching it at
  // vertex 0 (a pinched vertex).
  const std::string text = "OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 5 5\n-1 0 0\n0 -1 0\n0 0 -1\n"
                           "3 0 2 1\n3 0 1 3\n3 3 2 1\n3 0 3 2\n"
                           "3 0 5 6\n3 0 6 7\n3 0 7 5\n3 5 7 6\n";
  cut_graph_tool::Surface_mesh mesh;
  std::string error;
  cut_graph_tool::Input_notes notes;
  ASSERT_TRUE(read_input_mesh(write_file("repairs.off", text), mesh, error, &notes)) << error;
  EXPECT_TRUE(mesh.is_valid(false));
  EXPECT_EQ(notes.unreferenced_vertices, 1u);
  EXPECT_EQ(notes.split_non_manifold_vertices, 1u);
  EXPECT_TRUE(notes.reoriented);
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
  EXPECT_EQ(topology.vertices, 8u);
  EXPECT_EQ(topology.components, 2u);
  EXPECT_EQ(topology.boundaries, 0u);
  EXPECT_EQ(topology.genus, 0);
}

TEST(Mesh_input, WeldMergesCoincidentPointsAndWithoutItTheMessageProposesIt)
{
  // Two squares of two triangles each, side by side, every patch with its own vertex records (a CAD
  // export): the shared side has two coincident pairs; point 9 lies 1e-7 from point 1.
  const std::string text = "OFF\n10 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n1 0 0\n2 0 0\n2 1 0\n1 1 0\n9 9 9\n"
                           "1.0000001 0 0\n3 0 1 2\n3 0 2 3\n3 4 5 6\n3 4 6 7\n";
  const std::string path = write_file("patches.off", text);
  cut_graph_tool::Surface_mesh mesh;
  std::string error;
  cut_graph_tool::Input_notes notes;
  ASSERT_TRUE(read_input_mesh(path, mesh, error, &notes)) << error;
  EXPECT_EQ(SMCG::compute_mesh_topology(mesh).components, 2u);
  EXPECT_NE(notes.coincident_boundaries.find("at the same point (2 such pairs)"), std::string::npos)
    << notes.coincident_boundaries;
  EXPECT_NE(notes.coincident_boundaries.find("--weld"), std::string::npos);
  EXPECT_FALSE(cut_graph_tool::read_pipeline_mesh(path, mesh, error));
  EXPECT_EQ(error.rfind(path + ": boundary vertices ", 0), 0u) << error;

  cut_graph_tool::Input_options weld;
  weld.weld = true;
  ASSERT_TRUE(cut_graph_tool::read_pipeline_mesh(path, mesh, error, weld, &notes)) << error;
  SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
  EXPECT_EQ(topology.components, 1u);
  EXPECT_EQ(topology.vertices, 6u);
  EXPECT_EQ(topology.boundaries, 1u);
  EXPECT_EQ(notes.welded_points, 2u);
  EXPECT_TRUE(notes.coincident_boundaries.empty());

  // A face whose vertices merge under a tolerance is dropped; the point 1e-7 away is merged.
  const std::string sliver = write_file("sliver.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1.0000001 0 0\n"
                                                      "3 0 1 2\n3 1 3 2\n");
  weld.weld_tolerance = 1e-6;
  ASSERT_TRUE(read_input_mesh(sliver, mesh, error, &notes, weld)) << error;
  EXPECT_EQ(notes.welded_points, 1u);
  EXPECT_EQ(notes.collapsed_faces, 1u);
  topology = SMCG::compute_mesh_topology(mesh);
  EXPECT_EQ(topology.faces, 1u);
  EXPECT_EQ(topology.vertices, 3u);
  weld.weld_tolerance = 0.;
  ASSERT_TRUE(read_input_mesh(sliver, mesh, error, &notes, weld)) << error;
  EXPECT_EQ(notes.welded_points, 0u);
  EXPECT_EQ(SMCG::compute_mesh_topology(mesh).faces, 2u);
}

TEST(Mesh_input, RepairSplitsNonManifoldEdgesAndRemovesDegenerateFaces)
{
  // Three triangles on the edge (0, 1): refused, proposing --repair; repaired, the third triangle
  // gets its own copy of the edge (and of its two ends, pinched then).
  const std::string fin = write_file("fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                                                "3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  cut_graph_tool::Surface_mesh mesh;
  std::string error;
  cut_graph_tool::Input_notes notes;
  EXPECT_FALSE(read_input_mesh(fin, mesh, error, &notes));
  EXPECT_NE(error.find("edge (0, 1) is shared by 3 faces (non-manifold edge); --repair"), std::string::npos) << error;
  cut_graph_tool::Input_options repair;
  repair.repair = true;
  ASSERT_TRUE(cut_graph_tool::read_pipeline_mesh(fin, mesh, error, repair, &notes)) << error;
  EXPECT_EQ(notes.split_non_manifold_edges, 1u);
  EXPECT_EQ(notes.split_non_manifold_vertices, 2u);
  EXPECT_TRUE(mesh.is_valid(false));
  SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
  EXPECT_EQ(topology.faces, 3u);
  EXPECT_EQ(topology.vertices, 7u);
  EXPECT_EQ(topology.components, 2u);

  // A strip of two triangles and a zero-area one on its border: refused, proposing --repair; repaired,
  // the degenerate face goes and the rest is kept.
  const std::string flat = write_file("flat.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0 0\n"
                                                 "3 0 1 2\n3 0 2 3\n3 1 0 4\n");
  EXPECT_FALSE(cut_graph_tool::read_pipeline_mesh(flat, mesh, error));
  EXPECT_NE(error.find("is degenerate (zero area); --repair removes degenerate faces"), std::string::npos) << error;
  ASSERT_TRUE(cut_graph_tool::read_pipeline_mesh(flat, mesh, error, repair, &notes)) << error;
  EXPECT_GE(notes.removed_faces, 1u);
  topology = SMCG::compute_mesh_topology(mesh);
  EXPECT_EQ(topology.faces, 3u - notes.removed_faces);
  EXPECT_EQ(topology.components, 1u);
  EXPECT_TRUE(SMCG::check_mesh(mesh, false).empty());
}

TEST(Mesh_input, ASplitThatLeavesTwoEdgesBetweenTwoPointsIsRefusedWithAMessage)
{
  // Found by fuzz/fuzz_mesh_input (fuzz/regressions/two_pillows.off): two triangles, each twice in
  // opposite orientations, on one edge. --repair splits that edge of four faces; one pillow keeps
  // two of its edges and the split-off copy of the third bounds a hole of two edges, which CGAL's
  // PMP::remove_degenerate_faces stopped on with an assertion (is_valid_polygon_mesh). The same
  // edge twice elsewhere (fuzz/regressions/split_edge_twice_in_a_component.stl) stopped the atlas's
  // polygon_soup_to_polygon_mesh on a precondition.
  const std::string path = mesh_input_path("two_pillows.off");
  std::ofstream(path) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n3 0 1 2\n3 0 2 3\n3 2 1 0\n3 3 2 0\n";
  cut_graph_tool::Input_options options;
  options.repair = true;
  cut_graph_tool::Surface_mesh mesh;
  std::string error;
  cut_graph_tool::Input_notes notes;
  EXPECT_FALSE(cut_graph_tool::read_pipeline_mesh(path, mesh, error, options, &notes));
  EXPECT_EQ(notes.split_non_manifold_edges, 1u);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("left two edges between the points"), std::string::npos) << error;
  EXPECT_EQ(error.find("CGAL ERROR"), std::string::npos) << error;
}
