// One campaign run evaluated alone, and a run's resolved scenario: what the runner, `campaign
// show` and the report's "worst run" re-run share (src/campaign/campaign_runner.cc).
#pragma once

#include <atomic>
#include <string>

#include "cartpole/campaign/campaign_file.h"
#include "cartpole/campaign/campaign_runner.h"
#include "src/campaign/run_evaluation.h"
#include "src/campaign/campaign_database.h"
#include "src/campaign/run_plan.h"

namespace cartpole {

// One run and its verdict, pure: the same (campaign, plan, configuration) gives the same record.
// A scenario the draw makes invalid (a negative mass drawn from a normal) is status "invalid".
RunRecord evaluate_run(const Campaign& campaign, const PlannedRun& plan, bool compare,
                       const std::atomic<bool>* interrupt = nullptr, const std::string& keep_directory = "",
                       KeepTelemetry keep = KeepTelemetry::none);

// `cartpole campaign show`: run `index`'s fully resolved scenario, as `cartpole run` reproduces it.
// `search_value`: a search probe's value of the searched key, as its row records it (plan_run).
std::string resolved_scenario_of_run(const Campaign& campaign, long long index, bool compare,
                                     const std::string& search_value = "");

}  // namespace cartpole
