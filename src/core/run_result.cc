#include "cartpole/core/tape.h"

namespace cartpole {

std::string to_string(RunStatus status) {
  switch (status) {
    case RunStatus::completed: return "completed";
    case RunStatus::fell: return "fell";
    case RunStatus::diverged: return "diverged";
    case RunStatus::track_limit: return "track_limit";
    case RunStatus::interrupted: return "interrupted";
    case RunStatus::error: return "error";
  }
  return "unknown";
}

const std::vector<std::string>& run_status_names() {
  static const std::vector<std::string> names = {to_string(RunStatus::completed), to_string(RunStatus::fell),
                                                 to_string(RunStatus::diverged), to_string(RunStatus::track_limit),
                                                 to_string(RunStatus::interrupted), to_string(RunStatus::error)};
  return names;
}

}  // namespace cartpole
