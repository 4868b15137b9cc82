// The --function KIND[:ARGS] option shared by the sub-commands of cut_graph: computes the scalar
// field into a vertex property map of the Surface_mesh, and turns failures into one message.

#ifndef SMCG_TOOLS_SCALAR_FIELD_OPTION_H
#define SMCG_TOOLS_SCALAR_FIELD_OPTION_H

#include "Command_registry.h"

#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/Surface_mesh.h>

#include <exception>
#include <string>

namespace cut_graph_tool {

/// Help text for the option, one line per kind, each indented by `indent`.
inline std::string scalar_field_option_help(const std::string& indent = "    ")
{
  std::string result, line;
  for(char c : CGAL::Surface_mesh_cut_graph::scalar_function_syntax())
  {
    line += c;
    if(c == '\n') { result += indent + line; line.clear(); }
  }
  return result + (line.empty() ? "" : indent + line + "\n");
}

/// Declares --function KIND[:ARGS] on `app`, into `function` (left as it is when the option is not
/// given). The kind is checked while parsing, before any mesh is read; its arguments are checked on the
/// mesh (a vertex index, a file).
inline CLI::Option* declare_function_option(CLI::App& app, std::string& function, const std::string& what = "the scalar field")
{
  std::string kinds = scalar_field_option_help("");
  while(!kinds.empty() && kinds.back() == '\n') kinds.pop_back();
  return app.add_option("--function", function, what + " (default: height), one of:\n" + kinds)
    ->type_name("KIND[:ARGS]")
    ->check(checked_by([](const std::string& text) {
      CGAL::Surface_mesh_cut_graph::parse_scalar_function_kind(text.substr(0, text.find(':')));
    }, ""));
}

/// Computes the field named by `specification` (default field of the pipeline: "height") into a
/// double-valued vertex map `name` of `mesh` (created or overwritten). Returns true on success;
/// otherwise false with `error` set to a message naming the specification and the cause.
template <class Point>
bool compute_scalar_field_option(CGAL::Surface_mesh<Point>& mesh, const std::string& specification,
                                 const std::string& name,
                                 typename CGAL::Surface_mesh<Point>::template Property_map<
                                   typename CGAL::Surface_mesh<Point>::Vertex_index, double>& field,
                                 std::string& error)
{
  typedef typename CGAL::Surface_mesh<Point>::Vertex_index Vertex_index;
  field = mesh.template add_property_map<Vertex_index, double>(name, 0.).first;
  try
  {
    CGAL::Surface_mesh_cut_graph::compute_scalar_function(mesh, specification.empty() ? "height" : specification, field);
    return true;
  }
  catch(const std::exception& e)
  {
    error = "the function '" + specification + "' cannot be computed: " + e.what();
    return false;
  }
}

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_SCALAR_FIELD_OPTION_H
