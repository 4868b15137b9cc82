// Parsing of sub-command arguments: positional arguments and --option VALUE / --flag.

#ifndef SMCG_TOOLS_ARGUMENTS_H
#define SMCG_TOOLS_ARGUMENTS_H

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cut_graph_tool {

/// A usage error: the program prints it with the sub-command's usage and exits with code 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

class Arguments
{
public:
  /// `options` take a value (`--levels 8` or `--levels=8`), `flags` do not (`--json`);
  /// `-o` style short names are given in `aliases` (e.g. {"-o", "--output"}).
  Arguments(const std::vector<std::string>& arguments, const std::set<std::string>& options,
            const std::set<std::string>& flags, const std::map<std::string, std::string>& aliases = {})
  {
    for(std::size_t i = 0; i < arguments.size(); ++i)
    {
      std::string argument = arguments[i];
      if(aliases.count(argument))
        argument = aliases.at(argument);
      if(argument.size() > 1 && argument[0] == '-')
      {
        std::string value;
        bool has_value = false;
        const std::size_t equal = argument.find('=');
        if(equal != std::string::npos)
        {
          value = argument.substr(equal + 1);
          argument = argument.substr(0, equal);
          has_value = true;
        }
        if(flags.count(argument))
        {
          if(has_value)
            throw Usage_error("option " + argument + " takes no value");
          flags_.insert(argument);
        }
        else if(options.count(argument))
        {
          if(!has_value)
          {
            if(i + 1 >= arguments.size())
              throw Usage_error("option " + argument + " needs a value");
            value = arguments[++i];
          }
          values_[argument] = value;
        }
        else
          throw Usage_error("unknown option " + argument);
      }
      else
        positional_.push_back(argument);
    }
  }

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return flags_.count(name) > 0 || values_.count(name) > 0; }
  std::string value(const std::string& name, const std::string& fallback = "") const
  {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  long integer(const std::string& name, long fallback) const
  {
    auto it = values_.find(name);
    if(it == values_.end())
      return fallback;
    std::size_t used = 0;
    long result = 0;
    try { result = std::stol(it->second, &used); } catch(...) { used = 0; }
    if(used == 0 || used != it->second.size())
      throw Usage_error("option " + name + " needs an integer, not '" + it->second + "'");
    return result;
  }

private:
  std::vector<std::string> positional_;
  std::set<std::string> flags_;
  std::map<std::string, std::string> values_;
};

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_ARGUMENTS_H
