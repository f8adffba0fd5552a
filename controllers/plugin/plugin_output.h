// While any plugin code may run (dlopen, dlclose and every entry point), file descriptor 1 is a
// duplicate of 2: a plugin's own printing (printf, puts, std::cout, write(1, ...)) goes to stderr,
// never into a command's data output (`campaign show` prints a scenario that must load again).
// One object per span: the first to start points fd 1 at stderr (flushing stdout's buffer to the
// real stdout first), the last to end flushes what the plugin left in the buffer (to stderr) and
// points fd 1 back. A controller instance holds one for its whole life, so a run pays for it once,
// not once per update; worker threads share it. cartpole writes no data output while a plugin
// controller lives (a campaign prints its summary after the runs).
#pragma once

namespace cartpole {

class PluginOutputToStderr {
 public:
  PluginOutputToStderr();
  ~PluginOutputToStderr();
  PluginOutputToStderr(const PluginOutputToStderr&) = delete;
  PluginOutputToStderr& operator=(const PluginOutputToStderr&) = delete;
};

}  // namespace cartpole
