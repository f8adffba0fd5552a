#include "cartpole/core/run_result.h"

namespace cartpole {

std::string to_string(RunStatus status) {
  switch (status) {
    case RunStatus::completed: return "completed";
    case RunStatus::fell: return "fell";
    case RunStatus::diverged: return "diverged";
    case RunStatus::track_limit: return "track_limit";
    case RunStatus::interrupted: return "interrupted";
  }
  return "unknown";
}

}  // namespace cartpole
