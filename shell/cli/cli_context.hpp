#pragma once
// What every `ukms` command gets: its arguments, the common options, and the
// registry filled from the plugin search (DESIGN.md sections 4 and 5).

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ukms/plugin/registry.hpp"

namespace ukms::cli {

/// Exit codes (DESIGN.md section 5).
enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,
  kExitInput = 2,
  kExitNoSolution = 3,
  kExitPlugin = 4,
};

/// Parsed command line: positional arguments, options with their values (repeated
/// options keep every value; an option may take several values, e.g. --joints).
class Args {
 public:
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> options;  // "--pose" -> values
  std::vector<std::string> flags;                            // "--json", "--help"

  bool flag(std::string_view name) const;
  /// True when the option was given, with or without a value.
  bool has(std::string_view name) const { return values(name) != nullptr; }
  const std::vector<std::string>* values(std::string_view name) const;
  std::optional<std::string> value(std::string_view name) const;  // last value
};

/// How a command's options are shaped: how many values each takes (-1: every
/// following argument that is a number or does not start with "--", up to a short
/// option the command declares, such as "-o").
struct OptionSpec {
  std::string name;
  int values = 1;
  bool repeatable = false;
  /// A one-value option that may also stand alone (e.g. a bare `--format` lists
  /// the choices): then it is present with no value.
  bool value_optional = false;
};

struct Context {
  Args args;
  bool json = false;
  std::ostream* out = nullptr;  ///< results (JSON with --json)
  std::ostream* err = nullptr;  ///< messages
  Registry* registry = nullptr;
  std::string program = "ukms";
  /// Loads plugins per --plugin / --plugin-path / --no-default-plugins. Returns
  /// kExitPlugin (after printing the reason) when a --plugin FILE did not load.
  int load_plugins();
};

/// Parses argv after the command name. The common options (--plugin-path,
/// --plugin, --no-default-plugins, --json, --help) are always known. Unknown
/// options and missing values give an error naming the argument.
Expected<Args> parse_args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs);

/// Parses numbers (the error names the option and the value).
Expected<std::vector<double>> parse_numbers(std::string_view option, const std::vector<std::string>& text);

}  // namespace ukms::cli
