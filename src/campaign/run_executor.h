// How a campaign worker evaluates its runs: on its own thread (evaluate_run here), or by handing
// each to a child process of the cartpole executable (src/campaign/worker_process.h), which gives
// the same record bit for bit, or a `crashed` one when the process dies during the run. The
// runner's loop (campaign_runner.cc) is the same for both.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "cartpole/campaign/campaign_runner.h"
#include "src/campaign/run_evaluation.h"

namespace cartpole {

class RunExecutor {
 public:
  virtual ~RunExecutor() = default;
  // The run's record; status "interrupted" when the interrupt came during it (not to be recorded).
  // Throws cartpole::Error when the run cannot be done at all (its outputs cannot be written).
  virtual RunRecord execute(const PlannedRun& plan, bool compare, const std::string& keep_directory) = 0;
};

// One per worker thread; `isolation` is thread or process (chosen_isolation's result).
std::unique_ptr<RunExecutor> make_run_executor(const Campaign& campaign, const CampaignRunOptions& options,
                                               CampaignIsolation isolation);

// A finished run committed: its row into `database`, then the progress counted (crashed runs too)
// and reported. The campaign and the search runner call it under the lock that serializes both.
void commit_run(CampaignDatabase& database, const RunRecord& record, CampaignProgress& progress,
                std::atomic<long long>& crashed, std::chrono::steady_clock::time_point start,
                const CampaignRunOptions& options);

}  // namespace cartpole
