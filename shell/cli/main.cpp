// ukms: the command line of the Unified Kinematic Modeler and Solver.
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace {

void print_overview(std::ostream& out) {
  out << "usage: ukms <command> [options]\n\ncommands:\n";
  for (const auto& c : ukms::cli::commands()) out << "  " << c.name << "\t" << c.summary << "\n";
  out << "\ncommon options:\n"
         "  --plugin-path DIR      also load plugins from DIR (repeatable)\n"
         "  --plugin FILE          load this plugin file; failure exits 4 (repeatable)\n"
         "  --no-default-plugins   skip UKMS_PLUGIN_PATH, the user and install folders\n"
         "  --json                 machine-readable output on stdout\n"
         "  --help                 help for a command\n"
         "\nexit codes: 0 success, 1 usage error, 2 input error, 3 no solution, 4 plugin error\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ukms::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_overview(args.empty() ? std::cerr : std::cout);
    return args.empty() ? kExitUsage : kExitOk;
  }
  const Command* command = nullptr;
  for (const auto& c : commands())
    if (args[0] == c.name) command = &c;
  if (!command) {
    std::cerr << "ukms: unknown command '" << args[0] << "' (see ukms --help)\n";
    return kExitUsage;
  }
  auto parsed = parse_args({args.begin() + 1, args.end()}, command->options);
  if (!parsed) {
    std::cerr << "ukms " << command->name << ": " << parsed.error().message << "\nusage: "
              << command->usage << "\n";
    return kExitUsage;
  }
  if (parsed->flag("--help")) {
    std::cout << "usage: " << command->usage << "\n" << command->summary << "\n";
    return kExitOk;
  }
  // The registry outlives everything a command makes from plugins.
  ukms::Registry registry;
  Context ctx;
  ctx.args = std::move(*parsed);
  ctx.json = ctx.args.flag("--json");
  ctx.out = &std::cout;
  ctx.err = &std::cerr;
  ctx.registry = &registry;
  ctx.program = std::string("ukms ") + command->name;
  try {
    return command->run(ctx);
  } catch (const std::exception& e) {
    std::cerr << ctx.program << ": internal error: " << e.what() << "\n";
    return kExitInput;
  }
}
