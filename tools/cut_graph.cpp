// cut_graph: the command-line program of Surface_mesh_cut_graph.
//   cut_graph MESH [options]          the main job (sub-command "cut"): unfold MESH along a cut-graph
//   cut_graph SUBCOMMAND [arguments]  info, reeb, handles, ...
// Every sub-command is a CLI11 sub-command (Command_registry.h): CLI11 parses and checks its options,
// prints its --help from them, and reports a usage error on one line.
// Exit codes: 0 success, 1 bad input, 2 usage error, 3 an output could not be written.

#include "Command_registry.h"
#include "Output_files.h"

#include "Process_tuning.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cut_graph_tool;

const char* program_footer =
  "Meshes: any file CGAL reads (.off, .obj, .ply, .stl).\n"
  "Exit codes: 0 success, 1 bad input (the message names the file and the problem), 2 usage error,\n"
  "3 an output could not be written (none of the outputs is left).";

// CLI11's message in the program's words where they differ, on one line.
std::string usage_message(const CLI::ParseError& e)
{
  std::string text = e.what();
  const std::string extra = "The following argument was not expected: ";
  const std::string extras = "The following arguments were not expected: ";
  if(text.rfind(extra, 0) == 0) text = "unknown option or argument " + text.substr(extra.size());
  else if(text.rfind(extras, 0) == 0) text = "unknown options or arguments " + text.substr(extras.size());
  else if(text.find(": 1 required") != std::string::npos && text.find("missing") != std::string::npos)
    text = "option " + text.substr(0, text.find(": 1 required")) + " needs a value";
  const std::string override_text = " was given a disallowed flag override";
  if(text.size() > override_text.size() && text.compare(text.size() - override_text.size(), std::string::npos, override_text) == 0)
    text = "option --" + text.substr(0, text.size() - override_text.size()) + " takes no value";
  // "--weights: --weights must be ...": the validator's message names its option already.
  const std::size_t colon = text.find(": ");
  if(colon != std::string::npos && text.compare(colon + 2, colon + 1, text.substr(0, colon) + " ") == 0)
    text = text.substr(colon + 2);
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// The program's help lists each sub-command with its one-line summary (a sub-command's description
// is the first paragraph of its own help).
class Program_formatter : public CLI::Formatter
{
public:
  std::string make_subcommand(const CLI::App* sub) const override
  {
    std::ostringstream out;
    CLI::detail::format_help(out, sub->get_name(), commands()[sub->get_name()].summary, get_column_width());
    return out.str();
  }
};

// The program's CLI11 application: --version, and one sub-command per registered command, whose
// runner goes into `runs`.
void declare_program(CLI::App& app, std::map<std::string, Command_run>& runs)
{
  app.description("Cuts a triangle mesh open into a topological disk along a cut-graph and unfolds it.\n"
                  "'cut_graph MESH [options]' runs the main job (sub-command cut); 'cut_graph SUBCOMMAND --help'\n"
                  "gives the help of one sub-command.");
  app.footer(program_footer);
  app.set_version_flag("-V,--version", std::string("cut_graph (Surface_mesh_cut_graph) ") + SMCG_VERSION);
  app.require_subcommand(1);
    for(const auto& entry : commands())
  {
    CLI::App* sub = app.add_subcommand(entry.first, entry.second.summary);
    sub->option_defaults()->disable_flag_override(); // --quiet=1 is a usage error, not a value of the flag
    sub->get_formatter()->column_width(30);
    runs[entry.first] = entry.second.declare(*sub);
  }
  app.formatter(std::make_shared<Program_formatter>()); // after the sub-commands, which keep CLI11's
}

// The arguments CLI11 parses: `cut_graph MESH ...` is `cut_graph cut MESH ...`, `cut_graph help X` is
// `cut_graph X --help`; the arguments after `--` go to `after_double_dash`.
std::vector<std::string> program_arguments(std::vector<std::string> arguments, std::vector<std::string>& after_double_dash)
{
  if(arguments.size() >= 1 && arguments[0] == "help")
  {
    arguments.erase(arguments.begin());
    arguments.push_back("--help");
  }
  const auto double_dash = std::find(arguments.begin(), arguments.end(), "--");
  if(double_dash != arguments.end())
  {
    after_double_dash.assign(double_dash + 1, arguments.end());
    arguments.erase(double_dash, arguments.end());
  }
  if(!arguments.empty() && !arguments[0].empty() && arguments[0][0] != '-' && commands().count(arguments[0]) == 0)
    arguments.insert(arguments.begin(), "cut");
  return arguments;
}

// Runs the parsed command, turning its failures into a message and an exit code.
int run_command(const std::string& name, const Command_run& run, const std::vector<std::string>& after_double_dash)
{
  try
  {
    if(!after_double_dash.empty() && !commands()[name].takes_arguments_after_double_dash)
      throw Usage_error("takes no arguments after --");
    return run(after_double_dash);
  }
  catch(const Usage_error& e)
  {
    std::cerr << "cut_graph " << name << ": " << e.what() << " (run with --help)\n";
    return usage_error;
  }
  catch(const Output_error& e)
  {
    std::cerr << "cut_graph " << name << ": cannot write the outputs: " << e.what() << "\n";
    return could_not_write;
  }
  catch(const std::invalid_argument& e)
  {
    std::cerr << "cut_graph " << name << ": " << e.what() << "\n";
    return bad_input;
  }
  catch(const std::exception& e)
  {
    std::cerr << "cut_graph " << name << ": error: " << e.what() << "\n";
    return bad_input;
  }
}

} // namespace

int main(int argc, char** argv)
{
  Surface_mesh_cut_graph_tools::tune_process(argv);
  if(argc < 2)
  {
    std::cerr << "cut_graph: no mesh or sub-command given (run with --help)\n";
    return usage_error;
  }
  const std::string first = argv[1];
  if(first.size() > 1 && first[0] == '-' && first != "-h" && first != "--help" && first != "-V" && first != "--version")
  {
    std::cerr << "cut_graph: unknown option '" << first << "' before the mesh or sub-command (run with --help)\n";
    return usage_error;
  }
  std::vector<std::string> after_double_dash;
  std::vector<std::string> arguments = program_arguments(std::vector<std::string>(argv + 1, argv + argc), after_double_dash);
  CLI::App app("", "cut_graph");
  std::map<std::string, Command_run> runs;
  declare_program(app, runs);
  try
  {
    std::reverse(arguments.begin(), arguments.end()); // CLI11 takes the arguments last first
    app.parse(arguments);
  }
  catch(const CLI::Success& e) // --help, --version
  {
    return app.exit(e);
  }
  catch(const CLI::ParseError& e)
  {
    const std::vector<CLI::App*> selected = app.get_subcommands();
    const std::string where = selected.empty() ? "cut_graph" : "cut_graph " + selected.front()->get_name();
    std::cerr << where << ": " << usage_message(e) << " (run with --help)\n";
    return usage_error;
  }
  const std::string name = app.get_subcommands().front()->get_name();
  return run_command(name, runs[name], after_double_dash);
}
