// Runs the `cartpole` binary (CARTPOLE_BINARY, set by the test's CMakeLists.txt) through the shell,
// from the source tree (ctest's working directory), and returns its exit code and its stdout and
// stderr together: for the catalogue tests of bad input.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace cartpole::testing {

struct CommandResult {
  int exit_code = -1;  // -1: killed by a signal (a crash)
  std::string output;
};

// `arguments` is shell text: quote what needs it.
inline CommandResult run_cartpole(const std::string& arguments) {
  const std::string command = std::string(CARTPOLE_BINARY) + " " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace cartpole::testing
