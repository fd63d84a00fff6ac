#pragma once
// `ukms export ARGS` as the export CLI tests run it: exit code and the merged output.

#include <string>

#include "shell_command.hpp"

namespace ukms::test {

struct ExportRun {
  int code = -1;
  std::string output;  // stdout and stderr
};

inline ExportRun run_export(const std::string& args) {
  const auto r = run_command(std::string(UKMS_CLI) + " export " + args + " 2>&1");
  return {r.code, r.out};
}

}  // namespace ukms::test
