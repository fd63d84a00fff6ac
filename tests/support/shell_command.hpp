#pragma once
// Runs a command line as a user's shell would, for tests of the `ukms` command line.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ukms::test {

struct CommandResult {
  int code = -1;    ///< the exit code; -1 when a signal ended the command (a crash)
  std::string out;  ///< standard output (redirect stderr in the command to see it here)
};

/// `command` through /bin/sh. Returns code -1 and no output when it cannot start.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace ukms::test
