// The sub-commands of the cut_graph program. Each command_*.cpp file registers one at start-up
// with a static Command_registration, so adding a sub-command touches no other file.

#ifndef SMCG_TOOLS_COMMAND_REGISTRY_H
#define SMCG_TOOLS_COMMAND_REGISTRY_H

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cut_graph_tool {

/// Exit codes of the program.
enum Exit_code { success = 0, bad_input = 1, usage_error = 2, could_not_write = 3 };

struct Command
{
  std::string summary;  // one line for the program's --help
  std::string help;     // the full --help text of the sub-command
  std::function<int(const std::vector<std::string>& arguments)> run; // arguments after the name
};

inline std::map<std::string, Command>& commands()
{
  static std::map<std::string, Command> registry;
  return registry;
}

struct Command_registration
{
  Command_registration(const std::string& name, Command command)
  {
    commands()[name] = std::move(command);
  }
};

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_COMMAND_REGISTRY_H
