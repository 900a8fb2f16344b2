// Subcommand argument parsing (app/arguments.h).
#include "app/arguments.h"

#include <cstdio>

#include <algorithm>

namespace isolux {

std::optional<std::string> Arguments::value(std::string_view name) const {
  const auto it = values.find(name);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

Arguments parseArguments(std::span<const std::string> args, std::span<const OptionSpec> options,
                         std::string_view command) {
  const std::string prefix = std::string(command) + ": ";
  const std::string seeHelp = " (see 'isolux " + std::string(command) + " --help')";
  Arguments out;
  bool optionsEnded = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (optionsEnded || arg.size() < 2 || arg[0] != '-') {
      out.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      optionsEnded = true;
      continue;
    }
    if (arg == "-h" || arg == "--help") {
      out.help = true;
      continue;
    }

    // --name, --name=value or --name value.
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(2, equals == std::string::npos ? arg.npos : equals - 2);
    const auto spec = std::find_if(options.begin(), options.end(),
                                   [&](const OptionSpec& o) { return o.name == name; });
    if (arg.rfind("--", 0) != 0 || spec == options.end())
      throw UsageError(prefix + "unknown option '" + arg + "'" + seeHelp);
    if (out.values.contains(name) || out.flags.contains(name))
      throw UsageError(prefix + "option '--" + name + "' given twice");
    if (!spec->takesValue) {
      if (equals != std::string::npos)
        throw UsageError(prefix + "option '--" + name + "' takes no value");
      out.flags.insert(name);
      continue;
    }
    std::string value;
    if (equals != std::string::npos) {
      value = arg.substr(equals + 1);
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      throw UsageError(prefix + "option '--" + name + "' needs a value" + seeHelp);
    }
    if (value.empty()) throw UsageError(prefix + "option '--" + name + "' needs a non-empty value");
    out.values.emplace(name, std::move(value));
  }
  return out;
}

bool printedHelp(const Arguments& arguments, const char* help) {
  if (!arguments.help) return false;
  std::fputs(help, stdout);
  return true;
}

const std::string& onePositional(const Arguments& arguments, std::string_view command,
                                 std::string_view what) {
  if (arguments.positional.size() != 1) {
    throw UsageError(std::string(command) + ": expected one " + std::string(what) + ", got " +
                     std::to_string(arguments.positional.size()) + " arguments (see 'isolux " +
                     std::string(command) + " --help')");
  }
  return arguments.positional[0];
}

}  // namespace isolux
