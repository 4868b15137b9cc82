/*!
\ingroup PkgSurfaceMeshCutGraphConcepts
\cgalConcept

The UV coordinates of an unfolding, given per corner of a face: the `CornerUVMap` template parameter
of `unfold()`, `compute_distortion()`, `IO::fit_uv_to_unit_square()` and the writers of the
\ref PkgSurfaceMeshCutGraphIO module.

A corner is named by a halfedge h with a face: `get(uv, h)` is the UV of the vertex `target(h)` in the
face `face(h)`. A vertex on the seam of the cut has one UV per side of the seam, so a map per corner,
not per vertex, holds the whole unfolding on the uncut (refined) mesh; border halfedges (with no face)
are not read. This is the convention of `Cut_graph_result::uv` and of CGAL's `Seam_mesh`.

A model is a property map whose key type is the halfedge descriptor of the mesh and whose value type is
a 2D point with `x()` and `y()` (such as `Kernel::Point_2`): readable for the functions that read the
unfolding, writable for `unfold()`, which fills it.

\cgalRefines{`ReadablePropertyMap` with key `boost::graph_traits<TriangleMesh>::halfedge_descriptor`
and a 2D point as value; `WritablePropertyMap` where the package writes it}

\cgalHasModelsBegin
\cgalHasModels{the map of `get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>()\, mesh)`}
\cgalHasModels{`CGAL::Surface_mesh<P>::Property_map<halfedge_descriptor\, Kernel::Point_2>`}
\cgalHasModelsEnd

\sa `Cut_graph_result::copy_uv()`, `Cut_graph_atlas::copy_uv()`
*/
class CornerUVMap
{
public:
  /// The key type: the mesh's halfedge descriptor.
  typedef unspecified_type key_type;
  /// The value type: a 2D point.
  typedef unspecified_type value_type;
};
