// Command-line arguments of a subcommand: `--name VALUE`, `--name=VALUE`,
// `--flag`, `-h`/`--help`, positional arguments, and `--` to end options.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace isolux {

struct OptionSpec {
  std::string_view name;  // without the leading "--"
  bool takesValue = false;
};

struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::string, std::less<>> values;  // options given with a value
  std::set<std::string, std::less<>> flags;                // options given without one
  bool help = false;

  std::optional<std::string> value(std::string_view name) const;
  bool flag(std::string_view name) const { return flags.contains(name); }
};

// The preamble every command shares. printedHelp: with -h or --help,
// prints `help` and returns true (the command then returns 0).
// onePositional: the command's one positional argument; otherwise a
// UsageError "COMMAND: expected one WHAT, got N arguments (see 'isolux
// COMMAND --help')".
bool printedHelp(const Arguments& arguments, const char* help);
const std::string& onePositional(const Arguments& arguments, std::string_view command,
                                 std::string_view what);

// Throws UsageError for an unknown option, a missing or unexpected value,
// or an option given twice.
Arguments parseArguments(std::span<const std::string> args, std::span<const OptionSpec> options,
                         std::string_view command);

}  // namespace isolux
