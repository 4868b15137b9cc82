/*!
\ingroup PkgSurfaceMeshCutGraphConcepts
\cgalConcept

The scalar field f of the pipeline: a value per vertex, extended linearly over each triangle. It is
the `VertexScalarMap` template parameter of `Reeb_graph_2_manifold`, `Handle_cutter`,
`Cut_graph_family` and `compute_cut_graph()`, which read it, and the `FunctionMap` parameter of the
functions of `scalar_functions.h`, which write it.

A model is a property map (Boost's property map concepts) whose key type is the vertex descriptor of
the mesh and whose value type is a number type convertible to `double`:

- `get(f, v)` returns f at vertex v (`ReadablePropertyMap`), for the classes that read the field;
- `put(f, v, x)` stores x at vertex v (`WritablePropertyMap`), for the functions that compute one.

The values must be finite; `Reeb_graph_2_manifold` throws `std::invalid_argument` naming the vertex
otherwise. Equal values are allowed: ties are broken symbolically (a vertex v is above level a when
f(v) >= a). A field whose every vertex of a handle has one value (a plateau) cannot be sliced through
that handle (`Reeb_graph_2_manifold::number_of_unresolved_strips()`).

\cgalRefines{`ReadablePropertyMap` with key `boost::graph_traits<TriangleMesh>::vertex_descriptor`
and a value type convertible to `double`; `ReadWritePropertyMap` where the package writes it}

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Surface_mesh<P>::Property_map<vertex_descriptor\, double>`}
\cgalHasModels{the map of `get(CGAL::dynamic_vertex_property_t<double>()\, mesh)`}
\cgalHasModels{`boost::associative_property_map<std::map<vertex_descriptor\, double> >`}
\cgalHasModelsEnd

\sa `CutGraphTriangleMesh`
*/
class VertexScalarMap
{
public:
  /// The key type: the mesh's vertex descriptor.
  typedef unspecified_type key_type;
  /// The value type: a number type convertible to `double`.
  typedef unspecified_type value_type;
};
