#include "src/campaign/search_runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "src/campaign/search_axis.h"
#include "src/campaign/run_evaluation.h"
#include "src/campaign/run_executor.h"
#include "src/campaign/run_verdict.h"
#include "src/core/parallel_indices.h"

namespace cartpole {
namespace fs = std::filesystem;

CampaignRunReport run_search_campaign(const Campaign& campaign, CampaignDatabase& database,
                                      const CampaignRunOptions& options) {
  const CampaignAxis& axis = *campaign.search_axis();
  const long long slots = campaign.runs_per_point();
  std::vector<std::vector<SearchProbe>> probes = database.search_probes();
  CampaignRunReport report;
  std::vector<long long> points;  // this shard's points with probes left
  CampaignProgress progress;
  for (long long p = options.shard - 1; p < campaign.grid_points(); p += options.shards) {
    const auto& done = probes[static_cast<size_t>(p)];
    report.skipped += static_cast<long long>(done.size());
    if (!search_point(axis, done).concluded()) {
      points.push_back(p);
      progress.total += slots - static_cast<long long>(done.size());  // at most: a search may conclude sooner
    }
  }
  // Concluded points whose result a killed run did not record yet.
  database.record_concluded_searches();
  const int workers = options.workers > 0 ? options.workers
                                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::mutex mutex;  // the database and the progress callback
  const auto start = std::chrono::steady_clock::now();
  report.isolation = chosen_isolation(campaign, options.isolation);
  std::atomic<long long> crashed{0};
  std::atomic<bool> failed{false};  // another point's failure ends this point's probes too
  auto stopping = [&] { return failed.load() || (options.interrupt && options.interrupt->load()); };
  auto make_worker = [&] {
    // Made on its thread when it takes its first probe: a worker process is that thread's child.
    auto executor = std::make_shared<std::unique_ptr<RunExecutor>>();
    return std::function<bool(size_t)>([&, executor](size_t t) {
      const long long point = points[t];
      std::vector<SearchProbe>& done = probes[static_cast<size_t>(point)];  // this worker's alone
      try {
        PointSearch state = search_point(axis, done);
        for (; !state.concluded(); state = search_point(axis, done)) {
          if (stopping()) return false;
          const long long index = point * slots + static_cast<long long>(done.size());
          const PlannedRun plan = plan_run(campaign, index, state.next_value);
          const std::string keep_directory = (fs::path(options.out) / "runs" / std::to_string(index)).string();
          if (!*executor) *executor = make_run_executor(campaign, options, report.isolation);
          const RunRecord record = (*executor)->execute(plan, false, keep_directory);
          if (record.status == "interrupted") return false;  // not finished: a rerun does it again
          done.push_back({state.next_value, record.passed, record.status});
          const std::lock_guard<std::mutex> lock(mutex);
          commit_run(database, record, progress, crashed, start, options);
        }
        const std::lock_guard<std::mutex> lock(mutex);
        database.record_search(point, state);
        return true;
      } catch (...) {
        failed.store(true);
        throw;
      }
    });
  };
  for_each_index_on_workers(points.size(), workers, make_worker, stopping);
  report.ran = progress.done;
  report.crashed = crashed.load();
  report.interrupted = std::any_of(points.begin(), points.end(), [&](long long p) {
    return !search_point(axis, probes[static_cast<size_t>(p)]).concluded();
  });
  return report;
}

}  // namespace cartpole
