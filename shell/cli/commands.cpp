#include "commands.hpp"

namespace ukms::cli {

std::span<const Command> commands() {
  static const std::vector<Command> kCommands{
      {"plugins", "list loaded plugins, what each provides, and rejected candidates",
       "ukms plugins [--inspect FILE] [--json]", {{"--inspect", 1, false}}, &run_plugins},
      {"export", "write a path as a robot program (FANUC .LS, ABB RAPID, KUKA KRL, URScript)",
       "ukms export CELL --format ID [--path NAME] -o DIR [--cartesian] [--set KEY=VALUE]... [--timestamp T]",
       {{"--format", 1, false}, {"--path", 1, false}, {"-o", 1, false}, {"--cartesian", 0, false},
        {"--set", 1, true}, {"--timestamp", 1, false}},
       &run_export},
  };
  return kCommands;
}

}  // namespace ukms::cli
