// SIGINT and SIGTERM for the whole `cartpole` process: the first one sets a flag that the long
// phases poll (the simulator each step, the video between frames, a campaign between runs), so
// every phase ends cleanly (exit 3, outputs complete for what was done, no temporary file); the
// short phases (loading, writing the outputs, plots) finish what they are doing first. A second
// signal ends the process at once with the default action: the way out of a phase that blocks.
#pragma once

#include <atomic>

namespace cartpole {

// Installs the handlers for its lifetime (one per process: main()) and restores the previous ones.
class InterruptionGuard {
 public:
  InterruptionGuard();
  ~InterruptionGuard();
  InterruptionGuard(const InterruptionGuard&) = delete;
  InterruptionGuard& operator=(const InterruptionGuard&) = delete;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

// Set by the first SIGINT or SIGTERM; what the libraries' `interrupt` parameters point to.
const std::atomic<bool>& interruption_flag();
bool interrupted();
// "SIGINT" or "SIGTERM": the signal that set the flag ("a signal" before any).
const char* interrupting_signal_name();

}  // namespace cartpole
