/*!
\ingroup PkgSurfaceMeshCutGraphConcepts
\cgalConcept

What each border halfedge of a cut surface comes from: the `BorderLabelMap` of
`compute_polygonal_schema()` and the label map that `Cut_graph_builder` reads on M* (the one that
`Handle_cutter` makes).

A model is a readable property map whose key type is the halfedge descriptor of the mesh and whose
value type is `Boundary_label`. It is read on border halfedges only (those with no incident face), and
every border halfedge must carry a set label (`Boundary_label::is_set()`): the input boundary α_j it is
a piece of, or the side γ_i^± of a meridian or Γ_k^± of a link path.

\cgalRefines{`ReadablePropertyMap` with key `boost::graph_traits<TriangleMesh>::halfedge_descriptor`
and value `Boundary_label`}

\cgalHasModelsBegin
\cgalHasModels{`Cut_graph::Label_map`\, the labels of the disk M̄}
\cgalHasModels{the map of `get(CGAL::dynamic_halfedge_property_t<Boundary_label>()\, mesh)`}
\cgalHasModelsEnd
*/
class BorderLabelMap
{
public:
  /// The key type: the mesh's halfedge descriptor.
  typedef unspecified_type key_type;
  /// The value type: `Boundary_label`.
  typedef Boundary_label value_type;
};
