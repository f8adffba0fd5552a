#include "src/campaign/run_verdict.h"

#include <algorithm>

#include "cartpole/core/tape.h"

namespace cartpole {

const std::vector<std::string>& recorded_run_statuses() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const std::string& name : run_status_names()) {
      if (name != to_string(RunStatus::interrupted)) list.push_back(name);
    }
    list.push_back(kInvalidRunStatus);
    list.push_back(kCrashedRunStatus);
    return list;
  }();
  return names;
}

bool meets_pass_criteria(const Campaign& campaign, const std::string& status,
                         const std::vector<std::pair<std::string, std::optional<double>>>& metrics) {
  if (std::find(campaign.pass_statuses.begin(), campaign.pass_statuses.end(), status) == campaign.pass_statuses.end()) {
    return false;
  }
  for (const MetricBound& bound : campaign.pass) {
    std::optional<double> value;
    for (const auto& [name, v] : metrics) {
      if (name == bound.metric) value = v;
    }
    if (!value) return false;  // no value (never settled): the criterion is not met
    if (bound.min && !(*value >= *bound.min)) return false;
    if (bound.max && !(*value <= *bound.max)) return false;
  }
  return true;
}

}  // namespace cartpole
