// Campaign workers as processes (--isolation process, src/campaign/worker_process.cc): the same
// rows as worker threads, bit for bit; a controller that crashes ends its run as `crashed` with
// the signal while the campaign completes; an interrupt stops the processes and leaves a database
// a rerun completes; what cannot start is a clear error.
#include "src/campaign/worker_process.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "src/campaign/campaign_summary.h"
#include "src/campaign/run_verdict.h"
#include "cartpole/core/error.h"
#include "tests/support/temp_files.h"
#include "src/campaign/run_evaluation.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using cartpole::testing::fresh_directory;

const Campaign& grid_campaign() {
  static const Campaign c = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  return c;
}

std::string crashing_plugin() { return std::string(CARTPOLE_TEST_PLUGIN_DIR) + "/libcrashes_when_told.so"; }

std::string plugin_controller(const char* crash) {
  return "{type: plugin, library: " + crashing_plugin() + ", crash: " + crash + "}";
}

// Four runs of the crashing plugin, on a base whose controller is `controller`; run 1 asks it to crash.
Campaign crashing_campaign(const std::string& name, const std::string& controller = plugin_controller("0")) {
  const fs::path dir = fresh_directory(name);
  cartpole::testing::write_file(dir / "scenario.yaml",
                                "model: " + fs::absolute("models/cartpole.urdf").string() +
                                    "\nplant: {engine: analytic, dt: 0.001}\ninitial_state: {theta: 0.05}\n"
                                    "duration: 0.2\nseed: 1\ncontroller: " + controller + "\n");
  cartpole::testing::write_file(dir / "campaign.yaml",
                                "name: crashing_plugin\nbase: scenario.yaml\nseed: 3\nvary:\n  - key: controller\n"
                                "    values:\n" +
                                    [] {
                                      std::string values;
                                      for (const char* crash : {"0", "1", "0", "0"}) {
                                        values += "      - " + plugin_controller(crash) + "\n";
                                      }
                                      return values;
                                    }() +
                                    "pass:\n  status: [completed, fell]\n");
  return load_campaign((dir / "campaign.yaml").string());
}

// Under a sanitizer preset the worker's runtime would catch the SIGSEGV and exit 1 after its
// report: the workers this test starts leave the signal to the kernel, as a plain build does.
void let_segfaults_end_the_workers_by_signal() {
  for (const char* variable : {"ASAN_OPTIONS", "TSAN_OPTIONS", "UBSAN_OPTIONS"}) {
    const char* options = std::getenv(variable);
    const std::string value = options && *options ? std::string(options) + ":handle_segv=0" : "handle_segv=0";
    ::setenv(variable, value.c_str(), 1);
  }
}

CampaignRunOptions options_in(const std::string& name, CampaignIsolation isolation, int workers) {
  CampaignRunOptions options;
  options.out = fresh_directory(name).string();
  options.workers = workers;
  options.keep = KeepTelemetry::none;
  options.isolation = isolation;
  options.worker_executable = CARTPOLE_BINARY;
  return options;
}

bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || std::memcmp(&*a, &*b, sizeof(double)) == 0);
}

TEST(WorkerProcesses, GiveTheRowsOfWorkerThreadsBitForBit) {
  CampaignRunOptions threads = options_in("process_workers_threads", CampaignIsolation::thread, 1);
  const CampaignRunReport by_thread = run_campaign(grid_campaign(), threads);
  EXPECT_EQ(by_thread.isolation, CampaignIsolation::thread);
  CampaignRunOptions processes = options_in("process_workers_processes", CampaignIsolation::process, 2);
  const CampaignRunReport by_process = run_campaign(grid_campaign(), processes);
  EXPECT_EQ(by_process.isolation, CampaignIsolation::process);
  EXPECT_EQ(by_process.ran, 48);
  EXPECT_EQ(by_process.crashed, 0);
  const std::vector<RunRecord> a = CampaignDatabase::open_existing(threads.out).records();
  const std::vector<RunRecord> b = CampaignDatabase::open_existing(processes.out).records();
  ASSERT_EQ(a.size(), 48u);
  EXPECT_EQ(a, b);
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    ASSERT_EQ(a[i].metrics.size(), b[i].metrics.size());
    for (size_t m = 0; m < a[i].metrics.size(); ++m) {
      EXPECT_TRUE(same_bits(a[i].metrics[m].second, b[i].metrics[m].second)) << i << " " << a[i].metrics[m].first;
    }
  }
}

// A search probe's value follows from the earlier outcomes of its point, so the request carries it.
TEST(WorkerProcesses, RunASearchCampaignsProbesAsWorkerThreadsDo) {
  const Campaign search = load_campaign("tests/data/campaigns/search_gain_lqr.yaml",
                                        {"plant.engine=analytic", "duration=1"});
  CampaignRunOptions threads = options_in("process_workers_search_threads", CampaignIsolation::thread, 1);
  run_campaign(search, threads);
  CampaignRunOptions processes = options_in("process_workers_search_processes", CampaignIsolation::process, 2);
  const CampaignRunReport by_process = run_campaign(search, processes);
  EXPECT_EQ(by_process.isolation, CampaignIsolation::process);
  const std::vector<RunRecord> a = CampaignDatabase::open_existing(threads.out).records();
  ASSERT_GE(a.size(), 10u);
  EXPECT_EQ(a, CampaignDatabase::open_existing(processes.out).records());
}

TEST(WorkerProcesses, ACrashingControllerEndsItsRunAsCrashedAndTheCampaignCompletes) {
  let_segfaults_end_the_workers_by_signal();
  const Campaign campaign = crashing_campaign("process_workers_crash");
  EXPECT_EQ(chosen_isolation(campaign, CampaignIsolation::automatic), CampaignIsolation::process);
  CampaignRunOptions options = options_in("process_workers_crash_out", CampaignIsolation::automatic, 2);
  const CampaignRunReport report = run_campaign(campaign, options);
  EXPECT_EQ(report.isolation, CampaignIsolation::process);
  EXPECT_EQ(report.ran, 4);
  EXPECT_EQ(report.crashed, 1);
  EXPECT_FALSE(report.interrupted);
  const CampaignDatabase database = CampaignDatabase::open_existing(options.out);  // verified, crashed row and all
  const std::vector<RunRecord> records = database.records();
  ASSERT_EQ(records.size(), 4u);
  for (const RunRecord& r : records) {
    if (r.index == 1) {
      EXPECT_EQ(r.status, kCrashedRunStatus);
      EXPECT_FALSE(r.passed);
      EXPECT_THAT(r.message, HasSubstr("controller crashed: SIGSEGV (signal 11, Segmentation fault)"));
      for (const auto& [name, value] : r.metrics) EXPECT_FALSE(value.has_value()) << name;
    } else {
      EXPECT_EQ(r.status, "completed") << r.index;  // F = 0 from 0.05 rad: 0.2 s is too short to fall
      EXPECT_TRUE(r.passed);
    }
  }
  const nlohmann::ordered_json summary = campaign_summary(database);
  EXPECT_EQ(summary["base"]["statuses"]["crashed"], 1);
  EXPECT_EQ(summary["base"]["passed"], 3);
  // The crashed row is finished: a rerun has nothing to do.
  const CampaignRunReport again = run_campaign(campaign, options);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped, 4);
}

TEST(WorkerProcesses, AnInterruptStopsThemAndARerunCompletesTheSameRows) {
  CampaignRunOptions reference = options_in("process_workers_reference", CampaignIsolation::thread, 2);
  run_campaign(grid_campaign(), reference);
  CampaignRunOptions options = options_in("process_workers_interrupted", CampaignIsolation::process, 2);
  std::atomic<bool> interrupt{false};
  options.interrupt = &interrupt;
  options.progress = [&](const CampaignProgress& p) {
    if (p.done >= 5) interrupt.store(true);
  };
  const CampaignRunReport first = run_campaign(grid_campaign(), options);
  EXPECT_TRUE(first.interrupted);
  EXPECT_GE(first.ran, 5);
  EXPECT_LT(first.ran, 48);
  EXPECT_EQ(CampaignDatabase::open_existing(options.out).records().size(), static_cast<size_t>(first.ran));
  // Every worker process was waited for (none is left a child of this one).
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
  interrupt.store(false);
  options.progress = nullptr;
  const CampaignRunReport second = run_campaign(grid_campaign(), options);
  EXPECT_EQ(first.ran + second.ran, 48);
  EXPECT_EQ(CampaignDatabase::open_existing(options.out).records(),
            CampaignDatabase::open_existing(reference.out).records());
}

TEST(WorkerProcesses, TheAutomaticChoiceIsThreadsForBuiltInControllers) {
  EXPECT_EQ(chosen_isolation(grid_campaign(), CampaignIsolation::automatic), CampaignIsolation::thread);
  EXPECT_EQ(chosen_isolation(grid_campaign(), CampaignIsolation::process), CampaignIsolation::process);
  // A plugin only as an axis value (the base's controller is the built-in LQR) counts too.
  const Campaign mixed = crashing_campaign("process_workers_mixed", "{type: lqr}");
  EXPECT_EQ(chosen_isolation(mixed, CampaignIsolation::automatic), CampaignIsolation::process);
  EXPECT_EQ(chosen_isolation(mixed, CampaignIsolation::thread), CampaignIsolation::thread);
}

TEST(WorkerProcesses, WhatCannotStartIsAClearError) {
  auto error_of = [](CampaignRunOptions options) {
    try {
      run_campaign(grid_campaign(), options);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("ran");
  };
  CampaignRunOptions options = options_in("process_workers_no_executable", CampaignIsolation::process, 1);
  options.worker_executable.clear();
  EXPECT_THAT(error_of(options), HasSubstr("--isolation process: no cartpole executable to run the worker processes"));
  options.worker_executable = "/nonexistent/cartpole";
  EXPECT_THAT(error_of(options), HasSubstr("campaign worker process: cannot start /nonexistent/cartpole: No such file"));
  options.worker_executable = "/bin/true";  // not cartpole: it ends before it answers
  EXPECT_THAT(error_of(options), HasSubstr("(/bin/true) ended before it had loaded the campaign: exit status 0"));
  EXPECT_TRUE(CampaignDatabase::open_existing(options.out).records().empty());
  EXPECT_THROW(isolation_from_string("fork"), Error);
  EXPECT_EQ(to_string(isolation_from_string("process")), "process");
}

TEST(WorkerProcesses, TheEndOfAProcessIsNamed) {
  EXPECT_EQ(process_end_text(SIGABRT), "SIGABRT (signal 6, Aborted)");  // a wait status of death by signal 6
  EXPECT_EQ(process_end_text(3 << 8), "exit status 3");
}

}  // namespace
}  // namespace cartpole
