// A run's verdict against its campaign's criteria, and the statuses a results row can hold: one
// definition for the runner that records them and for the database that checks rows read back.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/campaign/campaign_file.h"

namespace cartpole {

// The status of a run whose drawn scenario does not load (a negative mass drawn from a normal).
inline constexpr const char* kInvalidRunStatus = "invalid";

// The status of a run whose worker process died (--isolation process: a plugin or Python
// controller that crashed); the message names the signal. Never a pass status.
inline constexpr const char* kCrashedRunStatus = "crashed";

// Every status a results row can hold: the core's run statuses except `interrupted` (an
// interrupted run is not recorded; a rerun does it again), `invalid` and `crashed`.
const std::vector<std::string>& recorded_run_statuses();

// The run passes when its status is one of the campaign's pass statuses and every bounded metric
// has a value within its bounds (a missing value, a run that never settled, fails).
bool meets_pass_criteria(const Campaign& campaign, const std::string& status,
                         const std::vector<std::pair<std::string, std::optional<double>>>& metrics);

}  // namespace cartpole
