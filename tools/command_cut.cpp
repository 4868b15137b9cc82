// cut_graph MESH [options]: the main job. Computes a cut-graph of MESH from a scalar field and
// unfolds the disk it opens; writes the unfolded mesh, the cut, a picture and a JSON report.

#include "Command_registry.h"
#include "Cut_outputs.h"
#include "Mesh_input.h"
#include "Output_files.h"
#include "Peak_memory.h"
#include "Progress.h"
#include "Report_json.h"
#include "Scalar_field_option.h"

#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph.h>
#include <CGAL/Surface_mesh_cut_graph/compute_cut_graph_atlas.h>
#include <CGAL/Surface_mesh_cut_graph/measure_cut.h>
#include <CGAL/Surface_mesh_cut_graph/IO/fit_uv_to_unit_square.h>
#include <CGAL/Surface_mesh_cut_graph/IO/seam_side_labels.h>
#include <CGAL/Surface_mesh_cut_graph/IO/write_reeb_graph_svg.h>
#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace cut_graph_tool {
namespace {

namespace SMCG = CGAL::Surface_mesh_cut_graph;

SMCG::Link_variant parse_join(const std::string& text, std::size_t& source)
{
  if(text == "bifurcations") return SMCG::Link_variant::bifurcations;
  if(text == "no-bifurcations") return SMCG::Link_variant::no_bifurcations;
  if(text.rfind("source:", 0) == 0)
  {
    const std::string number = text.substr(7);
    std::size_t used = 0;
    try { source = std::stoul(number, &used); } catch(...) { used = 0; }
    if(used == 0 || used != number.size())
      throw Usage_error("--join source:VERTEX needs a vertex index, not '" + number + "'");
    return SMCG::Link_variant::source_point;
  }
  throw Usage_error("--join must be bifurcations, no-bifurcations or source:VERTEX, not '" + text + "'");
}

// A number in [0, 1] given as `number` to `option` (its name and form, for the message).
double unit_interval(const std::string& number, const std::string& option)
{
  std::size_t used = 0;
  double lambda = -1.;
  try { lambda = std::stod(number, &used); } catch(const std::exception&) { used = 0; }
  if(used == 0 || used != number.size() || !(lambda >= 0. && lambda <= 1.))
    throw Usage_error(option + " needs a number in [0, 1], not '" + number + "'");
  return lambda;
}

// planar | dijkstra[:LAMBDA] | dijkstra-no-param
void parse_linker(const std::string& text, SMCG::Cut_graph_options& options)
{
  if(text == "planar") { options.linker = SMCG::Linker::planar; return; }
  if(text == "dijkstra-no-param") { options.linker = SMCG::Linker::dijkstra_without_parameterization; return; }
  if(text.rfind("dijkstra", 0) == 0 && (text.size() == 8 || text[8] == ':'))
  {
    options.linker = SMCG::Linker::dijkstra;
    if(text.size() == 8) return;
    options.dijkstra_lambda = unit_interval(text.substr(9), "--linker dijkstra:LAMBDA");
    return;
  }
  throw Usage_error("--linker must be planar, dijkstra[:LAMBDA] or dijkstra-no-param, not '" + text + "'");
}

SMCG::Embedding_weights parse_weights(const std::string& text)
{
  for(SMCG::Embedding_weights w : {SMCG::Embedding_weights::mean_value, SMCG::Embedding_weights::floater_shape_preserving,
                                   SMCG::Embedding_weights::uniform, SMCG::Embedding_weights::cotangent,
                                   SMCG::Embedding_weights::symmetric_mean_value})
    if(text == SMCG::internal::embedding_weights_name(w)) return w;
  throw Usage_error("--weights must be mean-value, floater, uniform, cotangent or symmetric-mean-value, not '" + text +
                    "'");
}

const char* weights_name(SMCG::Embedding_weights weights) { return SMCG::internal::embedding_weights_name(weights); }

// The schema's word for the summary: whole up to 160 characters, else its start (the report has it all).
std::string abbreviated(const std::string& word)
{
  const std::size_t limit = 160;
  if(word.size() <= limit) return word;
  const std::size_t cut = word.rfind(' ', limit);
  return word.substr(0, cut == std::string::npos ? limit : cut) + " ... (the report has the whole word)";
}

// Says that the cotangent embedding folded and mean-value weights replaced it.
template <class Statistics>
std::string cotangent_fallback_note(const Statistics& statistics)
{
  return "the cotangent embedding folded " + std::to_string(statistics.cotangent_fallbacks) +
         " time(s); mean-value weights were used instead";
}

Json topology_json(const SMCG::Mesh_topology& t)
{
  Json j = Json::object();
  j["vertices"] = t.vertices;
  j["faces"] = t.faces;
  j["boundaries"] = t.boundaries;
  j["components"] = t.components;
  j["genus"] = t.genus;
  j["euler_characteristic"] = t.euler_characteristic;
  return j;
}

// Everything the command line asks of one run.
struct Cut_job
{
  std::string path, function;
  long levels = 16;
  SMCG::Cut_graph_options options;
  bool select = false, quiet = false, timings = false;
  // The family (--select, --family, --vary, --search, --gallery): `select` when any of them is given.
  SMCG::Member_selection selection;
  std::size_t family_size = 0;
  SMCG::Family_variation vary;
  bool search = false;
  bool standard_members = false; // --select without --family: the standard members are listed
  std::size_t threads = 1;
  std::string gallery;
  Input_options input;
  double margin = 0.01;
  std::string output, cut, report, svg, png, seam_ply, svg_reeb, view_svg, view_png;
  bool svg_stretch = false;
  std::vector<std::string> defaults_used; // the options left at their defaults (the report's defaults_used)
  double read_ms = 0.;                   // the time the input took to read (set by run_cut)
};

double number_option(const Parsed_options& arguments, const std::string& name, double fallback, double low, double high)
{
  if(!arguments.has(name)) return fallback;
  const std::string text = arguments.value(name);
  std::size_t used = 0;
  double t = low - 1.;
  try { t = std::stod(text, &used); } catch(const std::exception&) {}
  if(used != text.size() || !(t >= low && t < high))
    throw Usage_error(name + " needs a number in [" + std::to_string(low) + ", " + std::to_string(high) + "), not '" +
                      text + "'");
  return t;
}

// length | l2 | linf | mix:LAMBDA
SMCG::Member_selection parse_selection(const std::string& name)
{
  SMCG::Member_selection selection;
  for(SMCG::Member_criterion c : {SMCG::Member_criterion::cut_length, SMCG::Member_criterion::l2_stretch,
                                  SMCG::Member_criterion::linf_stretch})
    if(name == SMCG::member_criterion_name(c)) { selection.criterion = c; return selection; }
  if(name.rfind("mix:", 0) == 0)
  {
    selection.criterion = SMCG::Member_criterion::mix;
    selection.lambda = unit_interval(name.substr(4), "--select mix:LAMBDA");
    return selection;
  }
  throw Usage_error("--select must be length, l2, linf or mix:LAMBDA, not '" + name + "'");
}

// meridian,join,weights,linker,unfold: what --family varies.
SMCG::Family_variation parse_vary(const std::string& text)
{
  SMCG::Family_variation vary;
  vary.meridian = false;
  std::stringstream list(text);
  for(std::string name; std::getline(list, name, ',');)
  {
    if(name == "meridian") vary.meridian = true;
    else if(name == "join") vary.join = true;
    else if(name == "weights") vary.weights = true;
    else if(name == "linker") vary.linker = true;
    else if(name == "unfold") vary.unfolding = true;
    else throw Usage_error("--vary takes meridian, join, weights, linker and unfold, not '" + name + "'");
  }
  return vary;
}

// --select, --family, --vary, --search, --gallery.
void parse_family_options(const Parsed_options& arguments, Cut_job& job)
{
  if(arguments.has("--select")) job.selection = parse_selection(arguments.value("--select"));
  if(arguments.has("--family"))
  {
    const long size = arguments.integer("--family", 0);
    if(size < 1) throw Usage_error("--family needs a positive number of members");
    job.family_size = static_cast<std::size_t>(size);
  }
  if(arguments.has("--vary"))
  {
    if(!arguments.has("--family")) throw Usage_error("--vary needs --family N");
    job.vary = parse_vary(arguments.value("--vary"));
  }
  job.search = arguments.has("--search");
  const long threads = arguments.integer("--threads", 1);
  if(threads < 1) throw Usage_error("--threads needs a positive number");
  job.threads = static_cast<std::size_t>(threads);
  job.gallery = arguments.value("--gallery");
  if(!job.gallery.empty() && !arguments.has("--family") && !arguments.has("--select"))
    throw Usage_error("--gallery needs --family N or --select");
  job.standard_members = arguments.has("--select") && job.family_size == 0;
  job.select = arguments.has("--select") || job.family_size > 0 || job.search;
}

// The options of the cut-graph family's member (--meridian ... --select).
void parse_member_options(const Parsed_options& arguments, Cut_job& job)
{
  SMCG::Cut_graph_options& options = job.options;
  const std::string meridian = arguments.value("--meridian", "shortest");
  if(meridian == "shortest") options.meridian = SMCG::Meridian_choice::shortest;
  else if(meridian == "sliced") options.meridian = SMCG::Meridian_choice::sliced_shortest;
  else if(meridian == "middle") options.meridian = SMCG::Meridian_choice::middle;
  else throw Usage_error("--meridian must be shortest, sliced or middle, not '" + meridian + "'");
  options.snap_tolerance = number_option(arguments, "--snap", options.snap_tolerance, 0., 0.5);
  options.vertex_move_deviation = number_option(arguments, "--move-deviation", options.vertex_move_deviation, 0., 0.5);
  const std::string link_paths = arguments.value("--link-paths", "geodesic");
  if(link_paths == "segment") options.straighten_links = false;
  else if(link_paths == "shortened") options.geodesic_links = false;
  else if(link_paths != "geodesic")
    throw Usage_error("--link-paths must be geodesic, shortened or segment, not '" + link_paths + "'");
  parse_linker(arguments.value("--linker", "planar"), options);
  options.edges_only = arguments.has("--edges-only");
  if(options.edges_only && options.linker == SMCG::Linker::planar)
  {
    if(arguments.has("--linker"))
      throw Usage_error("--edges-only needs --linker dijkstra[:LAMBDA] or dijkstra-no-param: the planar linker cuts through faces");
    options.linker = SMCG::Linker::dijkstra;
  }
  options.join = parse_join(arguments.value("--join", "bifurcations"), options.source_vertex);
  options.weights = parse_weights(arguments.value("--weights", "mean-value"));
  const std::string schedule = arguments.value("--schedule", "single");
  if(schedule == "paper") options.schedule = SMCG::Embedding_schedule::paper;
  else if(schedule == "single") options.schedule = SMCG::Embedding_schedule::single;
  else throw Usage_error("--schedule must be paper or single, not '" + schedule + "'");
  try { options.unfolding.method = SMCG::parameterization_method_from_name(arguments.value("--unfold", "mean-value")); }
  catch(const std::invalid_argument& e) { throw Usage_error(e.what()); }
  parse_family_options(arguments, job);
}

// The job of the options CLI11 parsed (the mesh and --weld are in `job` already). Each value was
// checked by its option's validator; what is left are the checks of options together.
void parse_cut_job(const Parsed_options& arguments, Cut_job& job)
{
  job.function = arguments.value("--function", "height");
  job.levels = arguments.integer("--levels", 16);
  parse_member_options(arguments, job);
  job.margin = number_option(arguments, "--margin", job.margin, 0., 0.25);
  job.input.repair = arguments.has("--repair");
  job.quiet = arguments.has("--quiet");
  job.timings = arguments.has("--timings");
  job.output = arguments.value("--output");
  job.cut = arguments.value("--cut");
  job.report = arguments.value("--report");
  job.svg = arguments.value("--svg");
  job.png = arguments.value("--png");
  job.seam_ply = arguments.value("--seam-ply");
  job.svg_reeb = arguments.value("--svg-reeb");
  job.view_svg = arguments.value("--view-svg");
  job.view_png = arguments.value("--view-png");
  job.svg_stretch = arguments.has("--svg-stretch");
  for(const char* name : {"--function", "--levels", "--meridian", "--snap", "--link-paths", "--linker", "--join",
                          "--weights", "--schedule", "--unfold"})
    if(!arguments.has(name)) job.defaults_used.push_back(name + 2);
}

Json options_json(const Cut_job& job, const SMCG::Cut_graph_options& options)
{
  Json settings = Json::object();
  settings["function"] = job.function;
  settings["levels"] = job.levels;
  settings["meridian"] = SMCG::to_string(options.meridian);
  settings["link_paths"] = !options.straighten_links ? "segment" : options.geodesic_links ? "geodesic" : "shortened";
  settings["snap_tolerance"] = options.snap_tolerance;
  settings["vertex_move_deviation"] = options.vertex_move_deviation;
  settings["linker"] = SMCG::linker_name(options.linker);
  if(options.linker == SMCG::Linker::dijkstra) settings["dijkstra_lambda"] = options.dijkstra_lambda;
  settings["edges_only"] = options.edges_only;
  settings["join"] = SMCG::link_variant_name(options.join);
  if(options.join == SMCG::Link_variant::source_point)
    settings["source_vertex"] = options.source_vertex;
  settings["weights"] = weights_name(options.weights);
  settings["schedule"] = SMCG::embedding_schedule_name(options.schedule);
  settings["unfold"] = SMCG::parameterization_method_name(options.unfolding.method);
  if(job.input.weld)
    settings["weld_tolerance"] = job.input.weld_tolerance;
  // The names of the options above that were not given (their values above are the defaults).
  settings["defaults_used"] = job.defaults_used;
  return settings;
}

// The options of a member that the family varies, for the report.
Json member_options_json(const SMCG::Cut_graph_options& options)
{
  Json j = Json::object();
  j["meridian"] = SMCG::to_string(options.meridian);
  Json& handles = j["handle_meridians"] = Json::array();
  for(std::size_t position : options.handle_meridians)
    if(position == SMCG::Handle_cutter_options::rule_meridian) handles.push_back("rule");
    else handles.push_back(position);
  j["join"] = SMCG::link_variant_name(options.join);
  if(options.join == SMCG::Link_variant::source_point) j["source_vertex"] = options.source_vertex;
  j["schedule"] = SMCG::embedding_schedule_name(options.schedule);
  j["weights"] = weights_name(options.weights);
  j["linker"] = SMCG::linker_name(options.linker);
  j["edges_only"] = options.edges_only;
  j["unfold"] = SMCG::parameterization_method_name(options.unfolding.method);
  return j;
}

// The family for the report: the criterion, every member with its options and measures ("source":
// "family" for the listed members, "search" for those the search tried), the selected one marked.
Json family_json(const SMCG::Member_selection& selection, std::size_t selected,
                 const std::vector<SMCG::Member_summary>& members, bool timings,
                 const std::vector<std::string>& sources = std::vector<std::string>())
{
  Json family = Json::object();
  family["criterion"] = SMCG::member_criterion_name(selection.criterion);
  if(selection.criterion == SMCG::Member_criterion::mix) family["lambda"] = selection.lambda;
  family["selected"] = selected;
  family["size"] = members.size();
  Json& list = family["members"] = Json::array();
  for(std::size_t k = 0; k < members.size(); ++k)
  {
    const SMCG::Member_summary& m = members[k];
    Json j = member_options_json(m.options);
    j["index"] = k;
    j["selected"] = k == selected;
    if(k < sources.size()) j["source"] = sources[k];
    j["valid"] = m.valid;
    if(!m.valid) j["error"] = m.error;
    j["length"] = m.cut_length;
    j["l2_stretch"] = m.l2_stretch;
    j["linf_stretch"] = m.linf_stretch;
    j["flipped_triangles"] = m.flipped_triangles;
    j["bifurcations"] = m.bifurcations;
    j["schema_sides"] = m.schema_sides;
    j["turning_per_diagonal"] = m.turning_per_diagonal;
    j["meridian_positions"] = m.meridian_positions;
    j["meridian_candidates"] = m.meridian_candidates;
    if(timings) j["milliseconds"] = m.milliseconds;
    list.push_back(j);
  }
  return family;
}

typedef SMCG::Cut_graph_result<Surface_mesh> Result;

// The stages of one member (one component) into `report`: Reeb graph, handle cuts, M*, cut-graph,
// cut measures, schema, disk, unfolding.
template <class ReebGraph>
void add_member_json(Json& report, const ReebGraph& reeb, const Result& result, const SMCG::Cut_measures& measures)
{
  Json& reeb_json = report["reeb_graph"] = Json::object();
  reeb_json["nodes"] = reeb.number_of_nodes();
  reeb_json["arcs"] = reeb.number_of_arcs();
  reeb_json["loops"] = reeb.number_of_loops();
  reeb_json["levels"] = reeb.levels().size();
  reeb_json["refinements"] = reeb.number_of_refinements();
  Json& cuts = report["handle_cuts"] = Json::array();
  for(const SMCG::Handle_cut& cut : result.handle_cuts)
  {
    Json c = Json::object();
    c["length"] = cut.length;
    c["closed"] = cut.is_closed;
    c["level"] = cut.level;
    c["kind"] = cut.kind == SMCG::Handle_cut::merging ? "merging" : "genus-lowering";
    c["along_edges"] = cut.along_edges;
    cuts.push_back(c);
  }
  report["genus0"] = topology_json(result.genus0_topology);
  const auto& statistics = result.cut_graph.statistics;
  Json& cut_graph = report["cut_graph"] = Json::object();
  cut_graph["length"] = statistics.cut_length;
  cut_graph["link_path_length"] = statistics.link_path_length;
  cut_graph["link_paths"] = statistics.link_paths;
  cut_graph["bifurcations"] = statistics.bifurcations;
  cut_graph["embeddings"] = statistics.number_of_embeddings;
  cut_graph["reembeddings"] = statistics.reembeddings;
  cut_graph["straightened_links"] = statistics.straightened_links;
  cut_graph["border_faces_split"] = statistics.border_faces_split;
  cut_graph["flat_edges_flipped"] = statistics.flat_edges_flipped;
  cut_graph["vertices_moved"] = statistics.vertices_moved;
  cut_graph["edge_path_fallbacks"] = statistics.edge_path_fallbacks;
  cut_graph["seam_edges"] = result.cut_graph.seam_edges.size();
  // What the refinement added to the input (0 when the whole cut runs along input edges).
  cut_graph["refined_vertices_added"] =
    long(num_vertices(result.cut_graph.refined_mesh)) - long(result.input_topology.vertices);
  cut_graph["embedding_flipped_triangles"] = statistics.flipped_triangles;
  cut_graph["cotangent_fallbacks"] = statistics.cotangent_fallbacks;
  cut_graph["cotangent_fallback"] = statistics.cotangent_fallbacks > 0 ? cotangent_fallback_note(statistics) : "";
  Json& cut_measures = report["cut_measures"] = Json::object();
  cut_measures["length"] = measures.length;
  cut_measures["turning_per_diagonal"] = measures.turning_per_diagonal;
  cut_measures["near_straight_share"] = measures.near_straight_share;
  cut_measures["smallest_angle_deg"] = measures.smallest_angle;
  cut_measures["smallest_angle_at_cut_deg"] = measures.smallest_angle_at_cut;
  cut_measures["cut_edges"] = measures.cut_edges;
  cut_measures["branch_vertices"] = measures.branch_vertices;
  Json& schema = report["polygonal_schema"] = Json::object();
  schema["word"] = result.schema.to_string();
  schema["sides"] = result.schema.number_of_sides();
  schema["redundant_edges"] = result.schema.number_of_redundant_edges();
  schema["glued_genus"] = result.glued_schema.genus;
  schema["glued_boundaries"] = result.glued_schema.boundaries;
  schema["glued_orientable"] = result.glued_schema.is_orientable;
  Json& disk = report["disk"] = Json::object();
  disk["euler_characteristic"] = result.disk_topology.euler_characteristic;
  disk["boundaries"] = result.disk_topology.boundaries;
  disk["components"] = result.disk_topology.components;
  disk["vertices"] = result.disk_topology.vertices;
  disk["faces"] = result.disk_topology.faces;
  Json& parameterization = report["parameterization"] = Json::object();
  parameterization["method"] = SMCG::parameterization_method_name(result.unfolding.method);
  parameterization["requested_method"] = SMCG::parameterization_method_name(result.unfolding.requested_method);
  parameterization["fallback"] = result.unfolding.fallback_reason;
  if(result.unfolding.has_fallen_back())
  {
    parameterization["rejected_l2_stretch"] = result.unfolding.rejected_distortion.l2_stretch;
    parameterization["rejected_flipped_triangles"] = result.unfolding.rejected_distortion.flipped_triangles;
  }
  parameterization["l2_stretch"] = result.unfolding.distortion.l2_stretch;
  parameterization["linf_stretch"] = result.unfolding.distortion.linf_stretch;
  parameterization["flipped_triangles"] = result.unfolding.distortion.flipped_triangles;
  parameterization["unfolded_is_disk"] = result.unfolding.topology.is_disk();
}

Json timings_json(const Result& result, double field_ms)
{
  Json timings = Json::object();
  timings["function"] = field_ms;
  timings["reeb_graph"] = result.timings.reeb_graph;
  timings["handle_cuts"] = result.timings.handle_cuts;
  timings["cut_graph"] = result.timings.cut_graph;
  timings["schema"] = result.timings.schema;
  timings["unfolding"] = result.timings.unfolding;
  return timings;
}

// The notes of the reading, in the report's "input".
void add_input_notes(Json& input, const Input_notes& notes, const Input_options& options)
{
  input["triangulated_faces"] = notes.triangulated_faces;
  if(options.weld)
  {
    input["welded_points"] = notes.welded_points;
    input["collapsed_faces"] = notes.collapsed_faces;
  }
  if(options.repair)
  {
    input["split_non_manifold_edges"] = notes.split_non_manifold_edges;
    input["split_non_manifold_vertices"] = notes.split_non_manifold_vertices;
    input["removed_degenerate_faces"] = notes.removed_faces;
  }
}

// Notes on standard error: triangulation, weld, fallbacks of one member.
void print_member_notes(const std::string& where, const Result& result)
{
  if(result.unfolding.has_fallen_back())
    std::cerr << "cut_graph: " << where << ": note: " << result.unfolding.fallback_reason << "\n";
  if(result.cut_graph.statistics.cotangent_fallbacks > 0)
    std::cerr << "cut_graph: " << where << ": note: " << cotangent_fallback_note(result.cut_graph.statistics) << "\n";
}

void print_input_notes(const Cut_job& job, const Input_notes& notes)
{
  if(job.quiet) return;
  if(notes.triangulated_faces > 0)
    std::cerr << "cut_graph: " << job.path << ": note: " << notes.triangulated_faces
              << " faces with more than three sides were triangulated\n";
  if(job.input.weld)
    std::cerr << "cut_graph: " << job.path << ": note: --weld merged " << notes.welded_points << " points"
              << (notes.collapsed_faces > 0 ? " and dropped " + std::to_string(notes.collapsed_faces) +
                                                " faces whose vertices merged" : std::string()) << "\n";
  if(job.input.repair)
    std::cerr << "cut_graph: " << job.path << ": note: --repair split " << notes.split_non_manifold_edges
              << " non-manifold edges and " << notes.split_non_manifold_vertices << " pinched vertices, removed "
              << notes.removed_faces << " degenerate or needle faces\n";
}

// One page of --gallery: a file of the gallery folder and its text.
struct Gallery_page
{
  std::string name, text;
};

// Writes the outputs as one set (Output_files); throws Output_error. With --timings, the report
// gets the time of the other outputs' writes and the peak memory of the run but for its own write.
template <class UVMap, class Polylines>
void write_outputs(const Cut_job& job, const Surface_mesh& refined, UVMap uv, const Polylines& polylines,
                   const Cut_views& views, Json report, std::size_t input_vertices,
                   const std::vector<Gallery_page>& gallery = std::vector<Gallery_page>())
{
  const auto write_start = std::chrono::steady_clock::now();
  Output_files files;
  if(!gallery.empty())
  {
    std::error_code error;
    std::filesystem::create_directories(job.gallery, error);
    if(error) throw Output_error("cannot create the gallery folder '" + job.gallery + "': " + error.message());
    for(const Gallery_page& page : gallery)
      files.write((std::filesystem::path(job.gallery) / page.name).string(), [&](std::ostream& out) { out << page.text; });
  }
  write_unfolded_mesh(files, job.output, refined, uv);
  if(!job.cut.empty())
    write_cut_obj(files, job.cut, refined, views, polylines);
  if(!job.svg.empty() || !job.png.empty())
  {
    const std::string svg = unfolding_svg(refined, uv, views);
    if(!job.svg.empty()) files.write(job.svg, [&](std::ostream& out) { out << svg; });
    if(!job.png.empty()) files.write(job.png, [&](std::ostream& out) { write_svg_as_png(out, svg); });
  }
  if(!job.seam_ply.empty())
    write_seam_view(files, job.seam_ply, refined, views);
  if(!job.svg_reeb.empty())
    files.write(job.svg_reeb, [&](std::ostream& out) { out << views.reeb_svg; });
  if(!job.view_svg.empty() || !job.view_png.empty())
  {
    const std::string svg = surface_view_svg(refined, views);
    if(!job.view_svg.empty()) files.write(job.view_svg, [&](std::ostream& out) { out << svg; });
    if(!job.view_png.empty()) files.write(job.view_png, [&](std::ostream& out) { write_svg_as_png(out, svg); });
  }
  if(job.timings)
  {
    report["timings_ms"]["read_input"] = job.read_ms;
    report["timings_ms"]["write_outputs"] = SMCG::internal::milliseconds_since(write_start);
    report["memory"]["peak_resident_bytes"] = peak_resident_bytes();
    report["memory"]["peak_bytes_per_input_vertex"] =
      double(peak_resident_bytes()) / double(std::max<std::size_t>(1, input_vertices));
  }
  if(!job.report.empty())
    files.write(job.report, [&](std::ostream& out) { out << dump_json(report) << "\n"; });
  files.commit();
}

// The schema's word in lines of at most `width` characters (at most three lines; the report has it all).
std::vector<std::string> wrapped_word(const std::string& word, std::size_t width)
{
  std::vector<std::string> lines(1);
  std::istringstream letters(word);
  for(std::string letter; letters >> letter;)
  {
    if(lines.back().size() + letter.size() + 1 > width)
    {
      if(lines.size() == 3) { lines.back() += " ..."; break; }
      lines.emplace_back();
    }
    lines.back() += (lines.back().empty() ? "" : " ") + letter;
  }
  return lines;
}

// The legend of the picture of one disk: the input, the cut, the schema, the unfolding.
std::vector<std::string> member_legend(const Cut_job& job, const Result& result, std::size_t refined_faces)
{
  const auto& in = result.input_topology;
  const auto& distortion = result.unfolding.distortion;
  std::ostringstream line;
  std::vector<std::string> legend;
  line << std::filesystem::path(job.path).filename().string() << ": genus " << in.genus << ", " << in.boundaries
       << (in.boundaries > 0 ? " boundaries (\u03b1, dashed), " : " boundaries, ") << in.vertices
       << " vertices; f = " << job.function;
  legend.push_back(line.str());
  line.str("");
  line << result.handle_cuts.size() << " meridians (\u03b3), " << result.cut_graph.statistics.link_paths
       << " link paths (\u0393); a side and its glued partner share a colour";
  legend.push_back(line.str());
  const std::vector<std::string> word = wrapped_word(result.schema.to_string(), 84);
  for(std::size_t i = 0; i < word.size(); ++i)
    legend.push_back((i == 0 ? "schema (" + std::to_string(result.schema.number_of_sides()) + " sides): " : "    ") +
                     word[i]);
  line.str("");
  line.precision(4);
  line << "unfolding (" << SMCG::parameterization_method_name(result.unfolding.method) << "): L2 stretch "
       << distortion.l2_stretch << ", Linf stretch " << distortion.linf_stretch << ", "
       << distortion.flipped_triangles << " flipped triangles (red)";
  if(job.svg_stretch) line << "; faces by L2 stretch, 1 light to 4+ dark";
  legend.push_back(line.str());
  if(refined_faces > SMCG::IO::Svg_options().max_drawn_faces)
    legend.push_back(std::to_string(refined_faces) + " faces, drawn merged into cells");
  return legend;
}

// The version of the program and of the report's layout, first in every report.
void add_versions(Json& report)
{
  report["version"] = SMCG_VERSION;
  report["schema_version"] = report_schema_version;
}

// A member's measures in one line, for the gallery.
std::string member_measures(const SMCG::Member_summary& m)
{
  std::ostringstream line;
  line.precision(4);
  line << "length " << m.cut_length << ", L2 " << m.l2_stretch << ", Linf " << m.linf_stretch << ", "
       << m.bifurcations << " bifurcations, " << m.schema_sides << " sides, turning " << m.turning_per_diagonal
       << " deg/diagonal";
  return line.str();
}

// The options of a member in one line, for the gallery.
std::string member_choices(const SMCG::Member_summary& m)
{
  std::string text = SMCG::to_string(m.options.meridian) + " meridians at";
  for(std::size_t position : m.meridian_positions) text += " " + std::to_string(position);
  return text + ", " + SMCG::link_variant_name(m.options.join) + " (" +
         SMCG::embedding_schedule_name(m.options.schedule) + "), " + weights_name(m.options.weights) + " weights, " +
         SMCG::linker_name(m.options.linker) + " linker" + (m.options.edges_only ? " along edges only, " : ", ") +
         SMCG::parameterization_method_name(m.options.unfolding.method);
}

// The small picture of member `k`'s unfolding: the schema's sides in their colours, two legend lines.
std::string member_svg(const Result& result, std::size_t k, const SMCG::Member_summary& summary)
{
  namespace IO = SMCG::IO;
  const auto& refined = result.cut_graph.refined_mesh;
  auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), refined);
  result.copy_uv(uv);
  std::vector<SMCG::Boundary_label> labels(refined.number_of_halfedges());
  IO::seam_side_labels(result.cut_graph, boost::make_iterator_property_map(labels.begin(), get(boost::halfedge_index, refined)));
  IO::Svg_options options;
  options.size = 360.;
  options.margin = 8.;
  options.label_size = 9.;
  options.legend_size = 9.;
  options.highlight_width = 1.5;
  options.draw_edges = refined.number_of_faces() < 20000;
  options.legend = {"member " + std::to_string(k), member_measures(summary)};
  std::ostringstream out;
  out.precision(5);
  IO::write_unfolding_svg(out, refined, uv, [&](Surface_mesh::Halfedge_index h) {
    return IO::schema_side_style(labels[std::size_t(h)]);
  }, [](Surface_mesh::Face_index) { return std::string(); }, options);
  return out.str();
}

// The gallery's index.html: the members' pictures side by side with their options and measures, the
// selected one framed.
std::string gallery_index(const std::string& title, const std::vector<SMCG::Member_summary>& members,
                          const std::vector<bool>& has_picture, std::size_t selected)
{
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << title << "</title>\n"
       << "<style>body{font-family:sans-serif}figure{display:inline-block;width:380px;margin:6px;"
       << "vertical-align:top;font-size:12px}figure.selected{outline:3px solid #d62728}"
       << "figure.invalid{color:#888}</style></head><body>\n<h1>" << title << "</h1>\n";
  for(std::size_t k = 0; k < members.size(); ++k)
  {
    const SMCG::Member_summary& m = members[k];
    html << "<figure class=\"" << (k == selected ? "selected" : m.valid ? "valid" : "invalid") << "\">";
    if(k < has_picture.size() && has_picture[k])
      html << "<img src=\"member_" << k << ".svg\" width=\"360\" alt=\"member " << k << "\">";
    html << "<figcaption><b>member " << k << (k == selected ? " (selected)" : "") << "</b><br>" << member_choices(m)
         << "<br>" << (m.valid ? member_measures(m) : "not valid: " + m.error) << "</figcaption></figure>\n";
  }
  html << "</body></html>\n";
  return html.str();
}

// The family of --select / --family / --search: the members listed (enumerated, or the standard
// ones), then the search from the selected one (or from the given options), each recorded in
// `members` with its source; the selected member is computed into `result`, its index returned.
// `gallery` receives the pictures of the listed members and the index page when --gallery is given.
// Throws what the family throws, std::runtime_error when no member is valid.
template <class Family>
std::size_t run_family(const Cut_job& job, Family& family, Result& result, std::vector<SMCG::Member_summary>& members,
                       std::vector<std::string>& sources, std::vector<Gallery_page>& gallery)
{
  std::vector<SMCG::Cut_graph_options> listed;
  if(job.family_size > 0) listed = family.enumerate_members(job.options, job.vary, job.family_size);
  else if(job.standard_members) listed = SMCG::standard_family_members(job.options);
  Result scratch;
  std::vector<bool> has_picture;
  if(job.gallery.empty())
    members = family.evaluate_all(listed, job.threads);
  else
    for(const SMCG::Cut_graph_options& options : listed) // the picture of each result, one after the other
    {
      members.push_back(family.evaluate(options, scratch));
      has_picture.push_back(members.back().valid);
      if(has_picture.back())
        gallery.push_back({"member_" + std::to_string(members.size() - 1) + ".svg",
                           member_svg(scratch, members.size() - 1, members.back())});
    }
  sources.assign(members.size(), "family");
  std::size_t selected = SMCG::select_member(members, job.selection);
  if(!listed.empty() && selected == members.size())
  {
    std::string message = "no member of the family could be built and unfolded:";
    for(std::size_t k = 0; k < members.size(); ++k) message += " [" + std::to_string(k) + "] " + members[k].error + ";";
    throw std::runtime_error(message);
  }
  if(job.search)
  {
    std::vector<SMCG::Member_summary> visited;
    const SMCG::Cut_graph_options start = listed.empty() ? job.options : members[selected].options;
    const std::size_t found = family.search(start, job.selection, result, &visited);
    const std::size_t first = listed.empty() ? 0 : 1; // a listed start is in the list already
    selected = found == 0 && !listed.empty() ? selected : members.size() + found - first;
    for(std::size_t k = first; k < visited.size(); ++k)
    {
      members.push_back(visited[k]);
      sources.push_back("search");
    }
  }
  else
    family.compute(members[selected].options, result);
  if(!job.gallery.empty())
    gallery.push_back({"index.html", gallery_index(std::filesystem::path(job.path).filename().string() + ": " +
                                                     std::to_string(members.size()) + " members",
                                                   members, has_picture, selected)});
  return selected;
}

// The picture of the Reeb graph of f (--svg-reeb).
template <class ReebGraph>
std::string reeb_graph_svg(const Cut_job& job, const ReebGraph& reeb, long genus)
{
  std::ostringstream svg;
  svg.precision(6);
  SMCG::IO::write_reeb_graph_svg(svg, reeb, {std::filesystem::path(job.path).filename().string() + ": the Reeb graph of f = " +
                                               job.function + ", " + std::to_string(reeb.number_of_nodes()) + " nodes, " +
                                               std::to_string(reeb.number_of_arcs()) + " arcs, " +
                                               std::to_string(reeb.number_of_loops()) + " loops (blue), genus " +
                                               std::to_string(genus),
                                             "black: minima and maxima, red: branchings, white: contours; "
                                             "f grows upwards"});
  return svg.str();
}

// The summary of a connected mesh on standard output: one line per stage.
template <class ReebGraph>
void print_summary(const Cut_job& job, const ReebGraph& reeb, const Result& result, const SMCG::Cut_graph_options& options,
                   const SMCG::Cut_measures& measures, std::size_t selected, std::size_t members,
                   std::chrono::steady_clock::time_point start)
{
  const auto& in = result.input_topology;
  const auto& statistics = result.cut_graph.statistics;
  std::cout << job.path << ": " << in.vertices << " vertices, genus " << in.genus << ", " << in.boundaries
            << " boundaries\n"
            << "  f = " << job.function << "; Reeb graph: " << reeb.number_of_nodes() << " nodes, "
            << reeb.number_of_arcs() << " arcs, " << reeb.number_of_loops() << " loops\n"
            << "  " << result.handle_cuts.size() << " handle cuts -> M*: genus " << result.genus0_topology.genus
            << ", " << result.genus0_topology.boundaries << " boundaries\n"
            << "  " << statistics.link_paths << " link paths (" << SMCG::link_variant_name(options.join)
            << ", " << statistics.bifurcations << " bifurcations), cut length " << statistics.cut_length << "\n"
            << "  polygonal schema (" << result.schema.number_of_sides()
            << " sides): " << abbreviated(result.schema.to_string()) << "\n"
            << "  disk: Euler characteristic " << result.disk_topology.euler_characteristic << ", "
            << result.disk_topology.boundaries << " boundary\n"
            << "  cut measures: turning " << measures.turning_per_diagonal << " deg per diagonal, "
            << 100. * measures.near_straight_share << "% near-straight vertices, " << measures.cut_edges
            << " edges, " << measures.branch_vertices << " branch vertices, smallest angle "
            << measures.smallest_angle << " deg (" << measures.smallest_angle_at_cut << " at the cut)\n"
            << "  unfolding (" << SMCG::parameterization_method_name(result.unfolding.method) << "): L2 stretch "
            << result.unfolding.distortion.l2_stretch << ", Linf stretch " << result.unfolding.distortion.linf_stretch
            << ", " << result.unfolding.distortion.flipped_triangles << " flipped triangles\n"
            << (result.unfolding.has_fallen_back() ? "  note: " + result.unfolding.fallback_reason + "\n" : "")
            << (statistics.cotangent_fallbacks > 0 ? "  note: " + cotangent_fallback_note(statistics) + "\n" : "")
            << (job.select ? "  selected member " + std::to_string(selected) + " of " + std::to_string(members) +
                               " by " + SMCG::member_criterion_name(job.selection.criterion) + " (" +
                               SMCG::to_string(options.meridian) + " meridians, " +
                               SMCG::embedding_schedule_name(options.schedule) + " schedule)\n"
                           : std::string())
            << "  total " << SMCG::internal::milliseconds_since(start) << " ms\n";
}

// One connected component: the cut-graph family of the whole mesh, one disk.
int run_single(const Cut_job& job, Surface_mesh& mesh, const Input_notes& notes,
               std::chrono::steady_clock::time_point start, const Progress& progress)
{
  SMCG::Cut_graph_options options = job.options;
  const std::string& path = job.path;
  auto field_start = std::chrono::steady_clock::now();
  progress.stage(2, "scalar field " + job.function);
  auto f = mesh.add_property_map<Surface_mesh::Vertex_index, double>("v:cut_graph_function", 0.).first;
  try { SMCG::compute_scalar_function(mesh, job.function, f); }
  catch(const std::exception& e)
  {
    std::cerr << "cut_graph: " << path << ": the function " << job.function << " cannot be computed: " << e.what() << "\n";
    return bad_input;
  }
  const double field_ms = SMCG::internal::milliseconds_since(field_start);
  SMCG::Reeb_graph_options reeb_options;
  reeb_options.number_of_levels = static_cast<std::size_t>(job.levels);
  typedef decltype(f) Function_map;
  std::unique_ptr<SMCG::Cut_graph_family<Surface_mesh, Function_map> > family;
  Result result;
  std::vector<SMCG::Member_summary> members;
  std::vector<std::string> sources;
  std::vector<Gallery_page> gallery;
  std::size_t selected = 0;
  progress.stage(3, job.select ? "Reeb graph, handle cuts, cut-graphs and unfoldings of the family"
                                : "Reeb graph, handle cuts, cut-graph, unfolding");
  try
  {
    family.reset(new SMCG::Cut_graph_family<Surface_mesh, Function_map>(mesh, f, reeb_options));
    if(job.select)
    {
      selected = run_family(job, *family, result, members, sources, gallery);
      options = members[selected].options;
    }
    else
      family->compute(options, result);
  }
  catch(const std::exception& e)
  {
    std::cerr << "cut_graph: " << path << ": " << e.what() << "\n";
    return bad_input;
  }
  if(result.unfolding.status != SMCG::Unfolding_status::ok)
  {
    std::cerr << "cut_graph: " << path << ": the unfolding failed: " << result.unfolding.message << "\n";
    return bad_input;
  }
  print_member_notes(path, result);
  const auto& refined = result.cut_graph.refined_mesh;
  auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), refined);
  result.copy_uv(uv);
  SMCG::IO::fit_uv_to_unit_square(refined, uv, uv); // [-1, 1]^2 from the unfolding; tools expect [0, 1]^2
  const SMCG::Cut_measures measures = SMCG::measure_cut(refined, result.cut_graph.seam_edges);
  progress.stage(4, "outputs");
  Cut_views views;
  views.side_labels.resize(refined.number_of_halfedges());
  SMCG::IO::seam_side_labels(result.cut_graph,
                             boost::make_iterator_property_map(views.side_labels.begin(),
                                                               get(boost::halfedge_index, refined)));
  views.legend = member_legend(job, result, refined.number_of_faces());
  if(job.svg_stretch) views.face_stretch = face_stretches(refined, uv);
  if(!job.seam_ply.empty()) views.vertex_field = field_on_refined_mesh(mesh, f, refined);
  if(!job.svg_reeb.empty()) views.reeb_svg = reeb_graph_svg(job, family->reeb_graph(), result.input_topology.genus);

  Json report = Json::object();
  add_versions(report);
  report["file"] = path;
  report["input"] = topology_json(result.input_topology);
  add_input_notes(report["input"], notes, job.input);
  report["options"] = options_json(job, options);
  if(job.select)
    report["family"] = family_json(job.selection, selected, members, job.timings, sources);
  add_member_json(report, family->reeb_graph(), result, measures);
  if(job.timings)
  {
    report["timings_ms"] = timings_json(result, field_ms);
    report["timings_ms"]["total"] = SMCG::internal::milliseconds_since(start);
  }
  write_outputs(job, refined, uv, result.cut_graph.polylines, views, report, result.input_topology.vertices, gallery);

  if(!job.quiet) print_summary(job, family->reeb_graph(), result, options, measures, selected, members.size(), start);
  return success;
}

// A field specification that names vertices of the whole mesh (geodesic:I..., harmonic:MAX,MIN).
bool names_vertices(const std::string& function)
{
  for(const char* kind : {"geodesic:", "harmonic:"})
  {
    const std::size_t n = std::strlen(kind);
    if(function.compare(0, n, kind) == 0 && function.size() > n && std::isdigit(static_cast<unsigned char>(function[n])))
      return true;
  }
  return false;
}

Json chart_json(const SMCG::Cut_graph_chart<Surface_mesh>& chart, const Cut_job& job)
{
  Json j = Json::object();
  j["input"] = topology_json(chart.result.input_topology);
  if(job.select)
    j["family"] = family_json(job.selection, chart.selected_member, chart.members, job.timings);
  const SMCG::Cut_measures measures =
    SMCG::measure_cut(chart.result.cut_graph.refined_mesh, chart.result.cut_graph.seam_edges);
  add_member_json(j, chart.family->reeb_graph(), chart.result, measures);
  Json& packing = j["chart"] = Json::object();
  packing["area"] = chart.area;
  packing["unfolded_area"] = chart.uv_area;
  packing["scale"] = chart.scale;
  packing["rotated"] = chart.rotated;
  packing["translation"] = Json::array();
  packing["translation"].push_back(chart.translation.x());
  packing["translation"].push_back(chart.translation.y());
  if(job.timings)
    j["timings_ms"] = timings_json(chart.result, 0.);
  return j;
}

// Why the options do not apply to a mesh of several components (each cut on its own), or "".
std::string atlas_refusal(const Cut_job& job, const std::string& components)
{
  if(!job.svg_reeb.empty())
    return "--svg-reeb draws the Reeb graph of a connected mesh, and this one has " + components +
           " (cut_graph reeb draws the graph of them all)";
  if(job.family_size > 0 || job.search || !job.gallery.empty() || job.selection.criterion == SMCG::Member_criterion::mix)
    return "the mesh has " + components + ", each cut on its own: --family, --search, --gallery and --select "
           "mix:LAMBDA apply to a connected mesh (--select length, l2 or linf picks the best standard member of each "
           "component)";
  if(names_vertices(job.function) || job.options.join == SMCG::Link_variant::source_point)
    return "the mesh has " + components + ", each cut on its own: vertex indices in --function or --join source: "
           "would name a vertex of one component only (use the defaults, or --function file:PATH with one value per "
           "vertex)";
  return std::string();
}

// The summary of an atlas on standard output: one line per chart.
void print_atlas_summary(const Cut_job& job, const SMCG::Cut_graph_atlas<Surface_mesh>& atlas, std::size_t vertices,
                         const std::string& components, std::chrono::steady_clock::time_point start)
{
  std::cout << job.path << ": " << vertices << " vertices, " << components << ": an atlas of " << atlas.charts.size()
            << " charts in the unit square (margin " << job.margin << ")\n";
  for(std::size_t c = 0; c < atlas.charts.size(); ++c)
  {
    const Result& r = atlas.charts[c]->result;
    std::cout << "  component " << c << ": " << r.input_topology.faces << " faces, genus " << r.input_topology.genus
              << ", " << r.input_topology.boundaries << " boundaries; " << r.handle_cuts.size()
              << " handle cuts, cut length " << r.cut_graph.statistics.cut_length << ", schema ("
              << r.schema.number_of_sides() << " sides) " << abbreviated(r.schema.to_string()) << "; L2 stretch "
              << r.unfolding.distortion.l2_stretch << ", " << r.unfolding.distortion.flipped_triangles
              << " flipped triangles\n";
  }
  std::cout << "  total " << SMCG::internal::milliseconds_since(start) << " ms\n";
}

// Several connected components: each cut and unfolded on its own, the charts packed (the atlas).
int run_atlas(const Cut_job& job, const Surface_mesh& mesh, const SMCG::Mesh_topology& topology,
              const Input_notes& notes, std::chrono::steady_clock::time_point start, const Progress& progress)
{
  const std::string& path = job.path;
  const std::string components = std::to_string(topology.components) + " connected components";
  const std::string refusal = atlas_refusal(job, components);
  if(!refusal.empty())
  {
    std::cerr << "cut_graph: " << path << ": " << refusal << "\n";
    return bad_input;
  }
  // file:PATH gives one value per vertex of the whole mesh: read once, each component takes its own.
  std::vector<double> whole_field;
  if(job.function.rfind("file:", 0) == 0)
  {
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
    try { SMCG::compute_scalar_function(mesh, job.function, f); }
    catch(const std::exception& e)
    {
      std::cerr << "cut_graph: " << path << ": the function " << job.function << " cannot be computed: " << e.what() << "\n";
      return bad_input;
    }
    for(auto v : vertices(mesh)) whole_field.push_back(get(f, v));
  }
  auto field = [&](const Surface_mesh& component, auto f, const std::vector<std::size_t>& input_vertices) {
    if(whole_field.empty())
      SMCG::compute_scalar_function(component, job.function, f);
    else
    {
      std::size_t k = 0;
      for(auto v : vertices(component)) put(f, v, whole_field[input_vertices[k++]]);
    }
  };
  SMCG::Cut_graph_atlas_options options;
  options.cut = job.options;
  options.reeb.number_of_levels = static_cast<std::size_t>(job.levels);
  if(job.select)
  {
    options.members = SMCG::standard_family_members(job.options);
    options.criterion = job.selection.criterion;
  }
  options.margin = job.margin;
  SMCG::Cut_graph_atlas<Surface_mesh> atlas;
  progress.stage(2, "cut and unfold " + std::to_string(topology.components) + " components");
  try { SMCG::compute_cut_graph_atlas(mesh, field, atlas, options); }
  catch(const std::exception& e)
  {
    std::cerr << "cut_graph: " << path << " (" << components << "): " << e.what() << "\n";
    return bad_input;
  }
  for(std::size_t c = 0; c < atlas.charts.size(); ++c)
    print_member_notes(path + " component " + std::to_string(c), atlas.charts[c]->result);

  Json report = Json::object();
  add_versions(report);
  report["file"] = path;
  report["input"] = topology_json(topology);
  add_input_notes(report["input"], notes, job.input);
  report["options"] = options_json(job, job.options);
  Json& atlas_json = report["atlas"] = Json::object();
  atlas_json["charts"] = atlas.charts.size();
  atlas_json["margin"] = job.margin;
  Json& list = report["components"] = Json::array();
  for(const auto& chart : atlas.charts)
    list.push_back(chart_json(*chart, job));
  if(job.timings)
    report["timings_ms"]["total"] = SMCG::internal::milliseconds_since(start);
  auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), atlas.refined_mesh);
  atlas.copy_uv(uv); // the charts are packed into [0, 1]^2 already
  progress.stage(4, "outputs");
  Cut_views views;
  views.legend.push_back(std::filesystem::path(path).filename().string() + ": " + components + ", an atlas of " +
                         std::to_string(atlas.charts.size()) + " charts; the seam red, input boundaries blue (dashed)");
  if(job.svg_stretch) views.face_stretch = face_stretches(atlas.refined_mesh, uv);
  write_outputs(job, atlas.refined_mesh, uv, atlas.polylines, views, report, topology.vertices);

  if(!job.quiet) print_atlas_summary(job, atlas, topology.vertices, components, start);
  return success;
}

int run_cut(Cut_job& job)
{
  const auto start = std::chrono::steady_clock::now();
  const Progress progress(job.quiet, 4);
  progress.stage(1, "read " + job.path);
  Surface_mesh mesh;
  std::string error;
  Input_notes notes;
  if(!read_pipeline_mesh(job.path, mesh, error, job.input, &notes))
  {
    std::cerr << "cut_graph: " << error << "\n";
    return bad_input;
  }
  job.read_ms = SMCG::internal::milliseconds_since(start);
  print_input_notes(job, notes);
  const SMCG::Mesh_topology topology = SMCG::compute_mesh_topology(mesh);
  if(topology.components > 1)
    return run_atlas(job, mesh, topology, notes, start, progress);
  return run_single(job, mesh, notes, start, progress);
}

// A validator that runs `parse` on the value (a parse_* function above, which throws Usage_error).
template <class Parse>
CLI::Validator parsed_by(Parse parse, const std::string& form)
{
  return checked_by([parse](const std::string& text) { parse(text); }, form);
}

// The options of the stages: field, Reeb graph, handle cuts, link paths, embedding, unfolding.
void declare_stage_options(CLI::App& app, Cut_job& job)
{
  declare_function_option(app, job.function, "scalar field f");
  app.add_option("--levels", "number of levels of the Reeb graph (default 16; refined where needed)")
    ->type_name("N")->check(whole_number(1));
  app.add_option("--meridian", "which iso-contour of a handle becomes its meridian: the shortest,\n"
                 "its level searched between the sliced levels (default), the shortest of the\n"
                 "sliced levels (the paper's rule), or the middle one of its handle")
    ->type_name("CHOICE")->check(CLI::IsMember({"shortest", "sliced", "middle"}));
  app.add_option("--snap", "crossings closer than T (relative, along an edge) to a vertex snap to it\n"
                 "(default 0.05)")->type_name("T")->check(half_open_interval(0., 0.5));
  app.add_option("--move-deviation", "vertices moved onto the cut where the mesh is curved may move the\n"
                 "surface by D times the shortest edge at the vertex (default 0: only vertices\n"
                 "of flat parts move, the surface stays as it was)")->type_name("D")->check(half_open_interval(0., 0.5));
  app.add_option("--link-paths", "link paths shortened to geodesics of the surface (default), shortened\n"
                 "within the faces they cross, or the pre-images of straight segments of the\n"
                 "embedding (the paper's)")
    ->type_name("CHOICE")->check(CLI::IsMember({"geodesic", "shortened", "segment"}));
  app.add_option("--linker", "how link paths are found: straight segments of a planar embedding through\n"
                 "faces (default); shortest edge paths weighted by LAMBDA x length + (1 - LAMBDA) x\n"
                 "inverse stretch (default 0.5), along the edges of the mesh; or shortest edge paths\n"
                 "with no embedding at all")
    ->type_name("planar|dijkstra[:LAMBDA]|dijkstra-no-param")
    ->check(parsed_by([](const std::string& text) { SMCG::Cut_graph_options o; parse_linker(text, o); }, ""));
  app.add_flag("--edges-only", "the whole cut along input edges, the mesh not refined: each handle cut\n"
               "beside its meridian, link paths by --linker dijkstra (the default then)");
  app.add_option("--join", "how the boundaries are linked (default bifurcations); source:V makes every\n"
                 "link path start at vertex V")
    ->type_name("bifurcations|no-bifurcations|source:VERTEX")
    ->check(parsed_by([](const std::string& text) { std::size_t v = 0; parse_join(text, v); }, ""));
  app.add_option("--weights", "weights of the planar embedding (default mean-value; symmetric-mean-value\n"
                 "is solved by Cholesky, about 2x faster on large meshes)")
    ->type_name("mean-value|floater|uniform|cotangent|symmetric-mean-value")
    ->check(parsed_by(parse_weights, ""));
  app.add_option("--schedule", "re-embed after each link (paper) or embed once (single, default)")
    ->type_name("CHOICE")->check(CLI::IsMember({"paper", "single"}));
  app.add_option("--unfold", "parameterization of the disk: mean-value (default), symmetric-mean-value\n"
                 "(Cholesky, about 2-4x faster on large meshes), tutte-barycentric,\n"
                 "discrete-conformal, discrete-authalic, lscm, arap (from the mean-value map, its\n"
                 "last iterate without folds); a method whose map folds is replaced by mean-value,\n"
                 "which standard error, the summary and the report say")
    ->type_name("METHOD")->check(parsed_by(SMCG::parameterization_method_from_name, ""));
}

// The files the main job writes.
void declare_output_options(CLI::App& app)
{
  app.add_option("-o,--output", "the refined surface and its unfolding, UVs in [0, 1]^2 with the\n"
                 "aspect kept, the format by the extension: .obj (v, vt, f v/vt, mtllib OUT.mtl),\n"
                 ".ply (vertices split along the seam with s t, and per-corner texcoord), .gltf / .glb\n"
                 "(glTF 2.0); each with the texture OUT_checker.png beside")
    ->type_name("OUT")->required()->check(parsed_by(mesh_format_of, ""));
  app.add_option("--cut", "the cut-graph as OBJ polylines, one group per meridian and link path\n"
                 "(g meridian_1, g link_3), coloured by CUT.mtl as in the picture")->type_name("CUT.obj");
  app.add_option("--report", "JSON report of every stage (with version and schema_version)")->type_name("REPORT.json");
  app.add_option("--svg", "picture of the unfolding: each side of the polygonal schema named (gamma_1,\n"
                 "gamma_1^-1, Gamma_1, alpha_1) in the colour of its glued partner, input\n"
                 "boundaries dashed, flipped triangles red, a legend; past 60000 faces, the\n"
                 "faces are merged into cells")->type_name("PICTURE.svg");
  app.add_option("--png", "the same picture rasterised (librsvg, cairo)")->type_name("PICTURE.png");
  app.add_flag("--svg-stretch", "colour the faces of the picture by their L2 stretch (1 light, 4+ dark)");
  app.add_option("--svg-reeb", "the Reeb graph of f: nodes at their level of f, by type (a connected mesh)")
    ->type_name("REEB.svg");
  app.add_option("--view-svg", "the surface in 3D from three sides with the cut drawn on it, by side colour")
    ->type_name("VIEW.svg");
  app.add_option("--view-png", "the same view rasterised")->type_name("VIEW.png");
  app.add_option("--seam-ply", "3D view: the surface with f as vertex colour and the cut's edges in the\n"
                 "colours of their sides (PLY edge element)")->type_name("VIEW.ply");
  app.add_flag("--timings", "put the stage times and the peak memory in the report (without it, the\n"
               "same input and options give the same bytes in every output)");
  app.add_flag("--quiet", "no summary on standard output, no progress on standard error (progress\n"
               "lines are written only when standard error is a terminal)");
}

// The family of cut-graphs, the input repairs and the atlas of several components.
void declare_family_and_input_options(CLI::App& app, Cut_job& job)
{
  app.add_option("--select", "compute a family of members and keep the one with the shortest cut, the\n"
                 "least L2 / Linf stretch, or the least LAMBDA x length + (1 - LAMBDA) x L2, both\n"
                 "min-max normalised over the valid members (LAMBDA in [0, 1]); alone: the standard\n"
                 "members (both meridian rules x bifurcations with the single and paper schedules,\n"
                 "no bifurcations, the Dijkstra linker; and the source point if given)")
    ->type_name("length|l2|linf|mix:LAMBDA")->check(parsed_by(parse_selection, ""));
  app.add_option("--family", "the family is N members around the given options (first: the given\n"
                 "options): the cross product of the --vary choices when it has at most N members,\n"
                 "else N drawn from it with a fixed seed (default --select length)")
    ->type_name("N")->check(whole_number(1));
  app.add_option("--vary", "what --family varies, comma-separated (default meridian): meridian (each\n"
                 "handle's meridian on its own, every contour of its path), join, weights, linker\n"
                 "(planar, dijkstra, dijkstra-no-param, edges-only), unfold (every method)")
    ->type_name("LIST")->check(parsed_by(parse_vary, ""));
  app.add_flag("--search", "improve the selected member (or the given options) handle by handle: change\n"
               "one handle's meridian at a time, keep the best change that lowers the criterion\n"
               "(mix: normalised by the starting member), stop when no single change helps");
  app.add_option("--gallery", "one small SVG of the unfolding per member of --family / --select\n"
                 "(DIR/member_K.svg) and DIR/index.html showing them side by side with their measures")
    ->type_name("DIR");
  app.add_option("--threads", "compute the members of --family / --select on N threads (default 1; the\n"
                 "same members and selection on any number; with --gallery, one thread)")
    ->type_name("N")->check(whole_number(1));
  declare_weld_option(app, job.input, "merge the points at the same position (closer than TOLERANCE times the\n"
                      "bounding-box diagonal when given: --weld=TOLERANCE) before the topology is read:\n"
                      "CAD exports with every patch apart; faces whose vertices merge are dropped");
  app.add_flag("--repair", "split the non-manifold edges (each face beyond two gets its own copy of the\n"
               "edge), remove the degenerate and needle faces (PMP::remove_degenerate_faces,\n"
               "remove_almost_degenerate_faces); the report says what was changed");
  app.add_option("--margin", "several components: each is cut and unfolded on its own, and the charts\n"
                 "are packed into the unit square scaled to their 3D areas, M apart and from the\n"
                 "sides (default 0.01); the report lists each under \"components\"")
    ->type_name("M")->check(half_open_interval(0., 0.25));
}

Command_run declare_cut(CLI::App& app)
{
  auto job = std::make_shared<Cut_job>();
  app.description("Cuts MESH open into a topological disk along a cut-graph built from the iso-contours of a scalar\n"
                  "field (Patane, Spagnuolo, Falcidieno 2007) and unfolds the disk onto the plane.\n"
                  "'cut_graph MESH [options]' is 'cut_graph cut MESH [options]'.");
  app.footer("Exit codes: 0 success, 1 bad input or a stage that cannot be done (the message says why),\n"
             "2 usage error, 3 an output could not be written. The outputs are one set, written only when\n"
             "every stage succeeded: all of them, or none.");
  app.add_option("MESH", job->path, "the mesh: any file CGAL reads (.off, .obj, .ply, .stl)")->required();
  declare_stage_options(app, *job);
  declare_output_options(app);
  declare_family_and_input_options(app, *job);
  const CLI::App* parsed = &app;
  return [job, parsed](const std::vector<std::string>&) {
    parse_cut_job(Parsed_options(*parsed), *job);
    return run_cut(*job);
  };
}

Command_registration cut_registration("cut", {"cut MESH open along a cut-graph and unfold it (the main job; "
                                          "'cut_graph MESH ...' runs it)", declare_cut});

} // namespace
} // namespace cut_graph_tool
