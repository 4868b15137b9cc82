// The sub-commands of the cut_graph program, as CLI11 sub-commands. Each command_*.cpp file registers
// one at start-up with a static Command_registration: a function that declares the command's options
// (with their descriptions and validators) on its CLI::App and returns what runs it once they are
// parsed. CLI11 then generates each --help from the declared options and checks every value before
// the command runs, so before any mesh is read. Adding a sub-command touches no other file.

#ifndef SMCG_TOOLS_COMMAND_REGISTRY_H
#define SMCG_TOOLS_COMMAND_REGISTRY_H

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cut_graph_tool {

/// Exit codes of the program.
enum Exit_code { success = 0, bad_input = 1, usage_error = 2, could_not_write = 3 };

/// A usage error found by a command after CLI11's parsing (two options that exclude each other, ...):
/// the program prints it on one line, ending "(run with --help)", and exits with code 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Runs a parsed command; `after_double_dash` are the arguments after `--` (empty unless the command
/// takes them, see `Command::takes_arguments_after_double_dash`). Returns the exit code.
typedef std::function<int(const std::vector<std::string>& after_double_dash)> Command_run;

struct Command
{
  std::string summary; ///< one line for the program's --help
  /// Declares the options on `app` (its description, options, footer) and returns the function that
  /// runs the command on the values they were parsed into.
  std::function<Command_run(CLI::App& app)> declare;
  bool takes_arguments_after_double_dash = false; ///< `cut_graph batch LIST -- MAIN-JOB-OPTIONS`
};

inline std::map<std::string, Command>& commands()
{
  static std::map<std::string, Command> registry;
  return registry;
}

struct Command_registration
{
  Command_registration(const std::string& name, Command command) { commands()[name] = std::move(command); }
};

/// A validator from a function that throws Usage_error (or std::invalid_argument) on a bad value: its
/// message becomes CLI11's. `description` is the form of the value shown in the help ("N", "KIND[:ARGS]").
template <class Check>
CLI::Validator checked_by(Check check, const std::string& description)
{
  return CLI::Validator(
    [check](std::string& value) -> std::string {
      try { check(value); }
      catch(const std::exception& e) { return e.what(); }
      return std::string();
    },
    description);
}

/// The values CLI11 parsed into a sub-command's options, read by name ("--levels", "-o"): for commands
/// whose options are read as text and turned into their values in one place (the main job).
class Parsed_options
{
public:
  explicit Parsed_options(const CLI::App& app) : app_(&app) {}
  bool has(const std::string& name) const { return app_->count(name) > 0; }
  std::string value(const std::string& name, const std::string& fallback = "") const
  {
    return has(name) ? app_->get_option(name)->as<std::string>() : fallback;
  }
  /// Precondition: the option's validator accepts integers only.
  long integer(const std::string& name, long fallback) const
  {
    return has(name) ? app_->get_option(name)->as<long>() : fallback;
  }

private:
  const CLI::App* app_;
};

/// A whole number of at least `low`.
inline CLI::Validator whole_number(long low)
{
  return checked_by(
    [low](const std::string& text) {
      std::size_t used = 0;
      long n = low - 1;
      try { n = std::stol(text, &used); } catch(const std::exception&) { used = 0; }
      if(used == 0 || used != text.size() || n < low)
        throw Usage_error("needs a whole number of at least " + std::to_string(low) + ", not '" + text + "'");
    },
    "");
}

/// A number in [low, high) (the help shows the interval).
inline CLI::Validator half_open_interval(double low, double high)
{
  return checked_by(
    [low, high](const std::string& text) {
      std::size_t used = 0;
      double t = low - 1.;
      try { t = std::stod(text, &used); } catch(const std::exception&) { used = 0; }
      if(used == 0 || used != text.size() || !(t >= low && t < high))
      {
        std::ostringstream message;
        message << "needs a number in [" << low << ", " << high << "), not '" << text << "'";
        throw Usage_error(message.str());
      }
    },
    "");
}

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_COMMAND_REGISTRY_H
