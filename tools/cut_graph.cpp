// cut_graph: the command-line program of Surface_mesh_cut_graph.
//   cut_graph MESH [options]          the main job (sub-command "cut"): unfold MESH along a cut-graph
//   cut_graph SUBCOMMAND [arguments]  info, reeb, handles, ...
// Exit codes: 0 success, 1 bad input, 2 usage error, 3 an output could not be written.

#include "Arguments.h"
#include "Command_registry.h"
#include "Output_files.h"

#include "Process_tuning.h"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

void print_usage(std::ostream& out)
{
  out << "Usage: cut_graph MESH [options]        compute a cut-graph of MESH and unfold it\n"
         "       cut_graph SUBCOMMAND [arguments]\n"
         "       cut_graph SUBCOMMAND --help     help of one sub-command\n"
         "       cut_graph --version\n\n"
         "Sub-commands:\n";
  for(const auto& entry : cut_graph_tool::commands())
    out << "  " << entry.first << std::string(entry.first.size() < 10 ? 10 - entry.first.size() : 1, ' ')
        << entry.second.summary << "\n";
  out << "\nMeshes: any file CGAL reads (.off, .obj, .ply, .stl).\n"
         "Exit codes: 0 success, 1 bad input (the message names the file and the problem), 2 usage error,\n"
         "3 an output could not be written (none of the outputs is left).\n";
}

} // namespace

int main(int argc, char** argv)
{
  using namespace cut_graph_tool;
  Surface_mesh_cut_graph_tools::tune_process(argv);
  std::vector<std::string> arguments(argv + 1, argv + argc);
  if(arguments.empty())
  {
    std::cerr << "cut_graph: no mesh or sub-command given (run with --help)\n";
    return usage_error;
  }
  if(arguments[0] == "--version" || arguments[0] == "-V")
  {
    std::cout << "cut_graph (Surface_mesh_cut_graph) " << SMCG_VERSION << "\n";
    return success;
  }
  if(arguments[0] == "--help" || arguments[0] == "-h" || arguments[0] == "help")
  {
    if(arguments.size() > 1 && commands().count(arguments[1]))
      std::cout << commands()[arguments[1]].help;
    else
      print_usage(std::cout);
    return success;
  }
  std::string name = arguments[0];
  if(commands().count(name))
    arguments.erase(arguments.begin());
  else if(!name.empty() && name[0] != '-' && commands().count("cut"))
    name = "cut"; // cut_graph MESH ...: the main job
  else
  {
    std::cerr << "cut_graph: unknown sub-command or option '" << name << "' (run with --help)\n";
    return usage_error;
  }
  for(const std::string& argument : arguments)
    if(argument == "--help" || argument == "-h")
    {
      std::cout << commands()[name].help;
      return success;
    }
  try
  {
    return commands()[name].run(arguments);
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
