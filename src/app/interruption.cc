#include "src/app/interruption.h"

#include <csignal>

namespace cartpole {
namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler may only touch lock-free atomics");

extern "C" void on_interrupting_signal(int signal_number) {
  if (g_interrupted.exchange(true)) {
    // The second one: the user insists, so the default action (termination) it is.
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  g_signal.store(signal_number);
}

}  // namespace

InterruptionGuard::InterruptionGuard()
    : previous_int_(std::signal(SIGINT, on_interrupting_signal)),
      previous_term_(std::signal(SIGTERM, on_interrupting_signal)) {}

InterruptionGuard::~InterruptionGuard() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

const std::atomic<bool>& interruption_flag() { return g_interrupted; }

bool interrupted() { return g_interrupted.load(); }

const char* interrupting_signal_name() {
  switch (g_signal.load()) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

}  // namespace cartpole
