#pragma once

#include <span>

#include "cli_context.hpp"

namespace ukms::cli {

struct Command {
  const char* name;
  const char* summary;
  const char* usage;  ///< shown by --help
  std::vector<OptionSpec> options;
  int (*run)(Context&);
};

/// Every command, in the order `ukms --help` lists them.
std::span<const Command> commands();

// One function per command, each in cmd_<name>.cpp.
int run_plugins(Context&);
int run_fk(Context&);
int run_ik(Context&);
int run_convert(Context&);
int run_export(Context&);
int run_path(Context&);
int run_render(Context&);

}  // namespace ukms::cli
