#include "commands.hpp"

namespace ukms::cli {

std::span<const Command> commands() {
  static const std::vector<Command> kCommands{
      {"plugins", "list loaded plugins, what each provides, and rejected candidates",
       "ukms plugins [--inspect FILE] [--json]", {{"--inspect", 1, false}}, &run_plugins},
  };
  return kCommands;
}

}  // namespace ukms::cli
