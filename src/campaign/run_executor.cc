#include "src/campaign/run_executor.h"

#include "cartpole/core/error.h"
#include "src/campaign/campaign_database.h"
#include "src/campaign/run_verdict.h"
#include "src/campaign/worker_process.h"

namespace cartpole {
namespace {

class InThreadExecutor : public RunExecutor {
 public:
  InThreadExecutor(const Campaign& campaign, const CampaignRunOptions& options)
      : campaign_(campaign), options_(options) {}
  RunRecord execute(const PlannedRun& plan, bool compare, const std::string& keep_directory) override {
    return evaluate_run(campaign_, plan, compare, options_.interrupt, keep_directory, options_.keep);
  }

 private:
  const Campaign& campaign_;
  const CampaignRunOptions& options_;
};

}  // namespace

CampaignIsolation isolation_from_string(const std::string& text) {
  if (text == "thread") return CampaignIsolation::thread;
  if (text == "process") return CampaignIsolation::process;
  if (text == "automatic") return CampaignIsolation::automatic;
  throw Error("--isolation: expected thread or process, got '" + text + "'");
}

std::string to_string(CampaignIsolation isolation) {
  switch (isolation) {
    case CampaignIsolation::thread: return "thread";
    case CampaignIsolation::process: return "process";
    case CampaignIsolation::automatic: break;
  }
  return "automatic";
}

CampaignIsolation chosen_isolation(const Campaign& campaign, CampaignIsolation requested) {
  if (requested != CampaignIsolation::automatic) return requested;
  // Code from outside cartpole: a crash of it must not end the campaign, and Python's GIL would
  // make threads take turns.
  const bool foreign = campaign.controller_types.count("plugin") > 0 || campaign.controller_types.count("python") > 0;
  return foreign ? CampaignIsolation::process : CampaignIsolation::thread;
}

std::unique_ptr<RunExecutor> make_run_executor(const Campaign& campaign, const CampaignRunOptions& options,
                                               CampaignIsolation isolation) {
  if (isolation == CampaignIsolation::process) return std::make_unique<WorkerProcessExecutor>(campaign, options);
  return std::make_unique<InThreadExecutor>(campaign, options);
}

void commit_run(CampaignDatabase& database, const RunRecord& record, CampaignProgress& progress,
                std::atomic<long long>& crashed, std::chrono::steady_clock::time_point start,
                const CampaignRunOptions& options) {
  database.insert(record);
  if (record.status == kCrashedRunStatus) ++crashed;
  ++progress.done;
  if (record.passed) ++progress.passed;
  progress.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress) options.progress(progress);
}

}  // namespace cartpole
