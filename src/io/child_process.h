// Running another program (sbatch) with an argument vector, never through a shell: each argument
// reaches it as one word whatever it holds, and its stdout and stderr come back apart (a job id
// is read from stdout alone; warnings on stderr go into messages, never into the id).
#pragma once

#include <string>
#include <vector>

namespace cartpole {

struct ChildProcessResult {
  bool started = false;   // false: the program was not found or could not be executed
  int exit_code = -1;     // when it exited; -1 when a signal ended it
  int signal = 0;         // the signal that ended it, or 0
  std::string out;        // everything it wrote to stdout
  std::string err;        // everything it wrote to stderr (or why it could not start)
};

// Runs argv[0] (searched on PATH when it has no '/') with argv, stdin from /dev/null, and waits
// for it. Never throws for the program's own failure: the caller says what failed and why.
ChildProcessResult run_child_process(const std::vector<std::string>& argv);

}  // namespace cartpole
