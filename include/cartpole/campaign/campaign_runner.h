// Runs a campaign: N workers take runs from a shared counter, each run's scenario derived from the
// base compiled once (Campaign::compile_run with the run's overrides) and simulated by
// run_scenario. A worker is a thread of this process, or (isolation process) a thread that hands
// its runs to a long-lived child process of the cartpole executable, so that a plugin or Python
// controller that crashes ends its run as `crashed` instead of ending the campaign
// (src/campaign/run_executor.h). Each finished run is committed to the database at once, by this
// process; a rerun of the same command skips what is there. Results do not depend on the worker
// count, the isolation, the shard split or the order.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "cartpole/campaign/campaign_file.h"

namespace cartpole {

enum class KeepTelemetry { none, failures, all };
KeepTelemetry keep_telemetry_from_string(const std::string& text);  // throws cartpole::Error

// automatic: process when a run's controller (the base's, an axis value's or the compare's) is a
// plugin or a python controller, thread otherwise.
enum class CampaignIsolation { automatic, thread, process };
CampaignIsolation isolation_from_string(const std::string& text);  // throws cartpole::Error
std::string to_string(CampaignIsolation isolation);
// What `requested` means for `campaign` (automatic resolved).
CampaignIsolation chosen_isolation(const Campaign& campaign, CampaignIsolation requested);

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
  CampaignIsolation isolation = CampaignIsolation::automatic;
  // For process workers: the cartpole executable (its hidden `campaign-worker` mode serves runs),
  // e.g. "/proc/self/exe" in the command. Empty: process isolation is refused.
  std::string worker_executable;
};

struct CampaignRunReport {
  long long ran = 0;        // runs done now
  long long skipped = 0;    // already in the database
  bool interrupted = false;
  CampaignIsolation isolation = CampaignIsolation::thread;  // the one used
  long long crashed = 0;    // of `ran`: runs whose worker process died
};

// Throws cartpole::Error for bad options or a database of another campaign.
CampaignRunReport run_campaign(const Campaign& campaign, const CampaignRunOptions& options);

}  // namespace cartpole
