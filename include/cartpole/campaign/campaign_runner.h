// Runs a campaign in this process: N worker threads take runs from a shared counter, each run's
// scenario derived from the base compiled once (Campaign::compile_run with the run's overrides)
// and simulated by run_scenario, no process per run. Each finished run is committed to the database at once; a rerun of the same command
// skips what is there. Results do not depend on the worker count, the shard split or the order.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "cartpole/campaign/campaign_database.h"
#include "cartpole/campaign/campaign_file.h"
#include "cartpole/campaign/run_plan.h"

namespace cartpole {

enum class KeepTelemetry { none, failures, all };
KeepTelemetry keep_telemetry_from_string(const std::string& text);  // throws cartpole::Error

struct CampaignProgress {
  long long done = 0;     // this invocation's runs finished so far
  long long total = 0;    // this invocation's runs to do
  long long passed = 0;   // of `done`
  double elapsed = 0.0;   // s
};

struct CampaignRunOptions {
  std::string out;
  int workers = 0;              // 0: the machine's cores
  int shard = 1, shards = 1;    // this process runs the indices i with i % shards == shard - 1
  KeepTelemetry keep = KeepTelemetry::failures;
  std::function<void(const CampaignProgress&)> progress;  // called after every run (any thread, serialized)
  const std::atomic<bool>* interrupt = nullptr;           // set: finish the runs in flight, then stop
};

struct CampaignRunReport {
  long long ran = 0;        // runs done now
  long long skipped = 0;    // already in the database
  bool interrupted = false;
};

// Throws cartpole::Error for bad options or a database of another campaign.
CampaignRunReport run_campaign(const Campaign& campaign, const CampaignRunOptions& options);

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
