/*!
\ingroup PkgSurfaceMeshCutGraphConcepts
\cgalConcept

The mesh type of the package: the `TriangleMesh` template parameter of `Reeb_graph_2_manifold`,
`Handle_cutter`, `Cut_graph_builder`, `Cut_graph_family`, `compute_cut_graph()` and
`compute_cut_graph_atlas()`.

A model is a halfedge data structure whose faces are triangles, that the package can copy, refine
(split edges and faces along the inserted curves) and cut (duplicate the vertices along a curve):

- it is a model of `MutableFaceGraph`, `FaceListGraph`, `EdgeListGraph` and `VertexListGraph`, so that
  `CGAL::copy_face_graph()`, `CGAL::Euler::split_edge()` and `CGAL::Euler::split_face()` apply and
  every vertex, edge and face can be listed;
- it has an internal vertex point map (`boost::property_map<TriangleMesh, CGAL::vertex_point_t>`) that
  is readable and writable, whose value type is the point type of a CGAL kernel: the refined surfaces
  and the disks that the package makes are meshes of the same type, and their new vertices are placed
  through that map;
- dynamic property maps (`CGAL::dynamic_vertex_property_t`, `CGAL::dynamic_halfedge_property_t`,
  `CGAL::dynamic_edge_property_t`, `CGAL::dynamic_face_property_t`) can be attached to it, as for every
  CGAL face graph;
- it is default constructible: the package returns its refined surfaces and disks as new meshes of
  the same type.

Input meshes must also be valid surfaces for the pipeline, which `check_mesh()` lists and every entry
point checks: connected (except for `compute_cut_graph_atlas()`), triangle faces, manifold vertices, no
zero-area face and finite coordinates.

\cgalRefines{`MutableFaceGraph`\, `FaceListGraph`}

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Surface_mesh<Point_3>`}
\cgalHasModels{`CGAL::Polyhedron_3<Kernel>` (with `CGAL/boost/graph/graph_traits_Polyhedron_3.h`)}
\cgalHasModelsEnd

\sa `VertexScalarMap`, `CornerUVMap`
*/
class CutGraphTriangleMesh {};
