#include "cartpole/campaign/campaign_runner.h"
#include "src/campaign/run_evaluation.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "src/campaign/campaign_merge.h"
#include "src/campaign/run_verdict.h"
#include "cartpole/core/error.h"
#include "src/io/atomic_file.h"
#include "src/io/directory_lock.h"
#include "cartpole/run/scenario_run.h"
#include "src/scenario/scenario.h"
#include "src/campaign/run_executor.h"
#include "src/core/parallel_indices.h"
#include "src/campaign/search_runner.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

constexpr const char* kBase = "base";
constexpr const char* kCompare = "compare";

}  // namespace

KeepTelemetry keep_telemetry_from_string(const std::string& text) {
  if (text == "none") return KeepTelemetry::none;
  if (text == "failures") return KeepTelemetry::failures;
  if (text == "all") return KeepTelemetry::all;
  throw Error("--keep-telemetry: expected none, failures or all, got '" + text + "'");
}

RunRecord evaluate_run(const Campaign& campaign, const PlannedRun& plan, bool compare,
                       const std::atomic<bool>* interrupt, const std::string& keep_directory, KeepTelemetry keep) {
  RunRecord record;
  record.index = plan.index;
  record.configuration = compare ? kCompare : kBase;
  record.seed = plan.seed;
  record.values = plan.values;
  const auto start = std::chrono::steady_clock::now();
  std::optional<CompiledScenario> scenario;
  try {
    // Derived from the base compiled once: no file is read again. (A campaign renders nothing;
    // `campaign show` + `run --video` does.)
    scenario = campaign.compile_run(plan.overrides(campaign, compare));
  } catch (const Error& e) {
    record.status = kInvalidRunStatus;
    record.message = e.what();
    return record;
  }
  // The seed the run uses, which a seed axis or the compare configuration may have set.
  record.seed = (*scenario)->seed;
  const ScenarioRun run = run_scenario(*scenario, nullptr, RunStateOptions{}, interrupt);
  record.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  record.status = to_string(run.result.status);
  record.message = run.result.message;
  record.metrics = run.metrics.values;
  record.passed = meets_pass_criteria(campaign, record.status, record.metrics);
  const bool kept = keep == KeepTelemetry::all || (keep == KeepTelemetry::failures && !record.passed);
  if (kept && !keep_directory.empty() && run.result.status != RunStatus::interrupted) {
    write_run_outputs(run, keep_directory);
  }
  return record;
}

std::string resolved_scenario_of_run(const Campaign& campaign, long long index, bool compare,
                                     const std::string& search_value) {
  if (compare && !campaign.has_compare()) {
    throw Error(campaign.file + ": campaign '" + campaign.name + "' has no compare configuration, so run " +
                std::to_string(index) + " has no compare run to show (leave out --compare for its base run)");
  }
  const CompiledScenario scenario = campaign.compile_run(plan_run(campaign, index, search_value).overrides(campaign, compare));
  return "# Run " + std::to_string(index) + (compare ? " (compare)" : "") + " of campaign '" + campaign.name +
         "' (" + campaign.file + "), fully resolved.\n# Reproduce it with: cartpole run THIS_FILE --out DIR\n" +
         scenario.resolved_yaml() + "\n";
}

CampaignRunReport run_campaign(const Campaign& campaign, const CampaignRunOptions& options) {
  if (options.shards < 1 || options.shard < 1 || options.shard > options.shards) {
    throw Error("--shard: expected K/N with 1 <= K <= N, got " + std::to_string(options.shard) + "/" +
                std::to_string(options.shards));
  }
  if (options.workers < 0) throw Error("--workers: expected a positive number, got " + std::to_string(options.workers));
  require_not_a_run_directory("--out", options.out);
  const DirectoryLock directory_lock(options.out, "cartpole campaign " + campaign.file);
  // A process killed before (SIGKILL, a node lost) may have left the temporaries of its last
  // files; holding the lock, the ones whose writer is gone are removed.
  remove_stale_temporaries(options.out);
  std::error_code listing_error;
  for (const auto& entry : fs::directory_iterator(fs::path(options.out) / "runs", listing_error)) {
    if (entry.is_directory(listing_error)) remove_stale_temporaries(entry.path().string());
  }
  CampaignDatabase database = CampaignDatabase::open_for(campaign, options.out);
  // A search axis: points in parallel, each point's probes in order (search_runner.h).
  if (campaign.search_axis() != nullptr) return run_search_campaign(campaign, database, options);
  const auto finished = database.finished();
  struct Task {
    long long index;
    bool compare;
  };
  std::vector<Task> tasks;
  CampaignRunReport report;
  for (long long i = options.shard - 1; i < campaign.runs(); i += options.shards) {
    for (const bool compare : {false, true}) {
      if (compare && !campaign.has_compare()) continue;
      if (finished.count({i, compare ? kCompare : kBase}) != 0) {
        ++report.skipped;
      } else {
        tasks.push_back({i, compare});
      }
    }
  }
  const int workers = options.workers > 0 ? options.workers
                                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::mutex mutex;  // the database and the progress callback
  CampaignProgress progress;
  progress.total = static_cast<long long>(tasks.size());
  const auto start = std::chrono::steady_clock::now();
  report.isolation = chosen_isolation(campaign, options.isolation);
  std::atomic<long long> crashed{0};
  auto make_worker = [&] {
    // Made on its thread when it takes its first run: a worker process is that thread's child.
    auto executor = std::make_shared<std::unique_ptr<RunExecutor>>();
    return std::function<bool(size_t)>([&, executor](size_t t) {
      const Task task = tasks[t];
      const PlannedRun plan = plan_run(campaign, task.index);
      const std::string keep_directory =
          (fs::path(options.out) / "runs" / (std::to_string(task.index) + (task.compare ? "_compare" : ""))).string();
      if (!*executor) *executor = make_run_executor(campaign, options, report.isolation);
      const RunRecord record = (*executor)->execute(plan, task.compare, keep_directory);
      if (record.status == "interrupted") return false;  // not finished: a rerun does it again
      const std::lock_guard<std::mutex> lock(mutex);
      commit_run(database, record, progress, crashed, start, options);
      return true;
    });
  };
  for_each_index_on_workers(tasks.size(), workers, make_worker,
                            [&] { return options.interrupt != nullptr && options.interrupt->load(); });
  report.ran = progress.done;
  report.crashed = crashed.load();
  report.interrupted = progress.done < progress.total;
  return report;
}

}  // namespace cartpole
