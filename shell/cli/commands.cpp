#include "commands.hpp"

namespace ukms::cli {

std::span<const Command> commands() {
  static const std::vector<Command> kCommands{
      {"plugins", "list loaded plugins, what each provides, and rejected candidates",
       "ukms plugins [--inspect FILE] [--json]", {{"--inspect", 1, false}}, &run_plugins},
      {"fk", "tool pose for given joints, in the robot base frame and the world",
       "ukms fk CELL [--robot NAME] --joints J1..Jn [--convention ID] [--controller] [--json]",
       {{"--robot", 1, false}, {"--joints", -1, false}, {"--convention", 1, false}, {"--controller", 0, false}},
       &run_fk},
      {"ik", "every joint solution for a tool pose, with configuration and flags",
       "ukms ik CELL [--robot NAME] --pose X Y Z A B C [--convention thesis] [--solver ID]\n"
       "       [--seed J1..Jn] [--nearest] [--sort] [--within-limits] [--all-turns] [--world] [--controller]\n"
       "       [--searches N] [--json]",
       {{"--robot", 1, false}, {"--pose", -1, false}, {"--convention", 1, false}, {"--solver", 1, false},
        {"--seed", -1, false}, {"--nearest", 0, false}, {"--sort", 0, false}, {"--within-limits", 0, false},
        {"--all-turns", 0, false}, {"--world", 0, false}, {"--controller", 0, false}, {"--searches", 1, false}},
       &run_ik},
      {"convert", "legacy .wld to a YAML work cell, or YAML to YAML (load and save: loses nothing)",
       "ukms convert IN -o OUT|- [--json]", {{"-o", 1, false}}, &run_convert},
      {"render", "headless picture of a work cell (OSMesa): standard views, joints, size",
       "ukms render CELL -o FILE.png [--view iso|front|side|top] [--size WxH] [--joints J1..Jn]\n"
       "       [--robot NAME] [--projection perspective|orthographic] [--[no-]link-frames] [--[no-]grid] [--json]\n"
       "       (view, projection, grid and link frames default to the cell's saved view)",
       {{"-o", 1, false}, {"--view", 1, false}, {"--size", 1, false}, {"--joints", -1, false},
        {"--robot", 1, false}, {"--projection", 1, false}, {"--link-frames", 0, false},
        {"--no-link-frames", 0, false}, {"--grid", 0, false}, {"--no-grid", 0, false}},
       &run_render},
      {"path", "solve and simulate a path: chosen solution per target, findings, cycle time",
       "ukms path CELL [--path NAME] [--json] [--trajectory DT]", {{"--path", 1, false}, {"--trajectory", 1, false}},
       &run_path},
      {"export", "write a path as a robot program (FANUC .LS, ABB RAPID, KUKA KRL, URScript)",
       "ukms export CELL --format ID [--path NAME] -o DIR [--cartesian] [--set KEY=VALUE]... [--timestamp T]",
       {{"--format", 1, false, true}, {"--path", 1, false}, {"-o", 1, false}, {"--cartesian", 0, false},
        {"--set", 1, true}, {"--timestamp", 1, false}},
       &run_export},
  };
  return kCommands;
}

}  // namespace ukms::cli
