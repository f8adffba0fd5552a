#include "controllers/plugin/plugin_output.h"

// dup/dup2/close: the second system header of the controllers library (the include boundary
// allows it for this purpose only).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <mutex>

namespace cartpole {
namespace {

std::mutex redirect_mutex;
int holders = 0;
int saved_stdout = -1;  // the real stdout while redirected; -1 when fd 1 is itself

void flush_stdout() {
  std::cout.flush();
  std::fflush(stdout);
}

}  // namespace

PluginOutputToStderr::PluginOutputToStderr() {
  const std::lock_guard<std::mutex> lock(redirect_mutex);
  if (holders++ > 0) return;
  flush_stdout();  // what cartpole wrote so far belongs to the real stdout
  saved_stdout = ::dup(STDOUT_FILENO);
  if (saved_stdout < 0) return;  // no stdout: nothing to protect
  if (::dup2(STDERR_FILENO, STDOUT_FILENO) < 0) {
    ::close(saved_stdout);
    saved_stdout = -1;
  }
}

PluginOutputToStderr::~PluginOutputToStderr() {
  const std::lock_guard<std::mutex> lock(redirect_mutex);
  if (--holders > 0) return;
  flush_stdout();  // the plugin's buffered printing, still to stderr
  if (saved_stdout < 0) return;
  ::dup2(saved_stdout, STDOUT_FILENO);
  ::close(saved_stdout);
  saved_stdout = -1;
}

}  // namespace cartpole
