// One process, any worker count, any shard split merged, and an interrupted-then-resumed run all
// give the same rows (wall time aside, which measures the machine).
#include "cartpole/campaign/campaign_runner.h"
#include "src/campaign/run_evaluation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "src/campaign/campaign_summary.h"
#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "tests/support/temp_files.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using cartpole::testing::fresh_directory;

const Campaign& campaign() {
  static const Campaign c = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  return c;
}

std::vector<RunRecord> run_all(const std::string& name, int workers, int shard = 1, int shards = 1) {
  CampaignRunOptions options;
  options.out = fresh_directory(name).string();
  options.workers = workers;
  options.shard = shard;
  options.shards = shards;
  options.keep = KeepTelemetry::none;
  run_campaign(campaign(), options);
  return CampaignDatabase::open_existing(options.out).records();
}

TEST(CampaignRunner, RunsEveryRunAndConfigurationOnce) {
  const std::vector<RunRecord> records = run_all("campaign_one_worker", 1);
  ASSERT_EQ(records.size(), 48u);  // 24 runs x (base, compare)
  for (size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].index, static_cast<long long>(i / 2));
    EXPECT_EQ(records[i].configuration, i % 2 == 0 ? "base" : "compare");
  }
  // The big initial angle fails the 0.5 rad peak criterion with PD at least sometimes; LQR passes
  // from 0.1 rad: the verdicts are computed, not constant.
  long long passed = 0;
  for (const RunRecord& r : records) passed += r.passed ? 1 : 0;
  EXPECT_GT(passed, 0);
  EXPECT_LT(passed, 48);
}

TEST(CampaignRunner, WorkersAndShardsDoNotChangeAnyRow) {
  const std::vector<RunRecord> one = run_all("campaign_reference", 1);
  EXPECT_EQ(run_all("campaign_two_workers", 2), one);
  // Three shards in three directories, merged in a scrambled order.
  std::vector<std::string> shard_dirs;
  for (int k = 1; k <= 3; ++k) {
    run_all("campaign_shard_" + std::to_string(k), 2, k, 3);
    shard_dirs.push_back((fs::path(::testing::TempDir()) / ("campaign_shard_" + std::to_string(k))).string());
  }
  const fs::path merged = fresh_directory("campaign_merged");
  fs::copy_file(fs::path(shard_dirs[2]) / "campaign.sqlite", merged / "campaign.sqlite");
  CampaignDatabase target = CampaignDatabase::open_existing(merged.string(), CampaignDatabase::Access::write);
  EXPECT_EQ(target.merge_from(CampaignDatabase::open_existing(shard_dirs[0])), 16);
  EXPECT_EQ(target.merge_from(CampaignDatabase::open_existing(shard_dirs[1])), 16);
  EXPECT_EQ(target.merge_from(CampaignDatabase::open_existing(shard_dirs[1])), 0);  // idempotent
  EXPECT_EQ(target.records(), one);
  EXPECT_EQ(campaign_summary(target).dump(), campaign_summary(CampaignDatabase::open_existing(
                                                 (fs::path(::testing::TempDir()) / "campaign_reference").string()))
                                                 .dump());
}

TEST(CampaignRunner, AnInterruptedCampaignResumesWithoutLosingOrRepeatingARun) {
  const std::vector<RunRecord> reference = run_all("campaign_reference_2", 2);
  CampaignRunOptions options;
  options.out = fresh_directory("campaign_interrupted").string();
  options.workers = 2;
  options.keep = KeepTelemetry::none;
  std::atomic<bool> interrupt{false};
  options.interrupt = &interrupt;
  options.progress = [&](const CampaignProgress& p) {
    if (p.done >= 7) interrupt.store(true);
  };
  const CampaignRunReport first = run_campaign(campaign(), options);
  EXPECT_TRUE(first.interrupted);
  EXPECT_GE(first.ran, 7);
  EXPECT_LT(first.ran, 48);
  EXPECT_EQ(CampaignDatabase::open_existing(options.out).records().size(), static_cast<size_t>(first.ran));
  interrupt.store(false);
  options.progress = nullptr;
  const CampaignRunReport second = run_campaign(campaign(), options);
  EXPECT_FALSE(second.interrupted);
  EXPECT_EQ(second.skipped, first.ran);
  EXPECT_EQ(first.ran + second.ran, 48);
  EXPECT_EQ(CampaignDatabase::open_existing(options.out).records(), reference);
}

TEST(CampaignRunner, KeepsTheRunDirectoriesOfFailuresOnly) {
  CampaignRunOptions options;
  options.out = fresh_directory("campaign_keep").string();
  options.workers = 2;
  options.keep = KeepTelemetry::failures;
  run_campaign(campaign(), options);
  for (const RunRecord& r : CampaignDatabase::open_existing(options.out).records()) {
    const fs::path dir = fs::path(options.out) / "runs" /
                         (std::to_string(r.index) + (r.configuration == "compare" ? "_compare" : ""));
    EXPECT_EQ(fs::exists(dir / "telemetry.csv"), !r.passed) << dir;
  }
}

TEST(CampaignRunner, ShowReproducesARunBitForBit) {
  const std::vector<RunRecord> records = run_all("campaign_show", 2);
  const fs::path file = fresh_directory("campaign_show_run") / "run.yaml";
  cartpole::testing::write_file(file, resolved_scenario_of_run(campaign(), 9, true));
  const ScenarioRun again = run_scenario(load_scenario(file.string()));
  const RunRecord& recorded = records[19];  // run 9, compare
  ASSERT_EQ(recorded.index, 9);
  ASSERT_EQ(recorded.configuration, "compare");
  EXPECT_EQ(to_string(again.result.status), recorded.status);
  EXPECT_EQ(again.metrics.values, recorded.metrics);
}

// After SIGKILL a run's temporary telemetry file stays in runs/: the resume removes the
// temporaries whose writer is gone, and keeps those of a live process and other files.
TEST(CampaignRunner, AResumeRemovesTheTemporariesOfAKilledProcess) {
  CampaignRunOptions options;
  options.out = fresh_directory("campaign_stale_temporaries").string();
  options.workers = 2;
  options.keep = KeepTelemetry::none;
  run_campaign(campaign(), options);
  const pid_t child = fork();  // a pid that was a process and is one no more
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);
  const fs::path run = fs::path(options.out) / "runs" / "3";
  const std::string dead = std::to_string(child), alive = std::to_string(getppid());
  for (const std::string& name : {".telemetry.csv.tmp." + dead, ".metrics.json.tmp." + alive, "notes.tmp." + dead}) {
    cartpole::testing::write_file(run / name, "partial");
  }
  cartpole::testing::write_file(fs::path(options.out) / (".summary.json.tmp." + dead), "partial");
  run_campaign(campaign(), options);  // everything done already: only the cleaning
  EXPECT_FALSE(fs::exists(run / (".telemetry.csv.tmp." + dead)));
  EXPECT_FALSE(fs::exists(fs::path(options.out) / (".summary.json.tmp." + dead)));
  EXPECT_TRUE(fs::exists(run / (".metrics.json.tmp." + alive)));
  EXPECT_TRUE(fs::exists(run / ("notes.tmp." + dead)));  // not a name this program gives its temporaries
}

// A campaign into the directory of a `cartpole run` would mix their files.
TEST(CampaignRunner, RefusesARunDirectory) {
  CampaignRunOptions options;
  options.out = fresh_directory("campaign_into_run_directory").string();
  cartpole::testing::write_file(fs::path(options.out) / "run.json", "{}");
  try {
    run_campaign(campaign(), options);
    FAIL() << "ran";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "--out " + options.out + ": holds the outputs of a cartpole run (run.json); a "
                                     "campaign's files would mix with them: use another directory");
  }
  EXPECT_FALSE(fs::exists(fs::path(options.out) / "campaign.sqlite"));
}

// A campaign file in a fresh directory, on the tests' base scenario.
Campaign campaign_in(const std::string& name, const std::string& rest) {
  const fs::path file = fresh_directory(name) / "campaign.yaml";
  cartpole::testing::write_file(file, "base: " + fs::absolute("tests/data/campaigns/short_lqr_scenario.yaml").string() +
                                          "\nseed: 3\n" + rest);
  return load_campaign(file.string());
}

// The recorded seed is the one the run used: a seed axis's value, or the compare configuration's.
TEST(CampaignRunner, TheRecordedSeedIsTheSeedTheRunUsed) {
  const Campaign by_axis = campaign_in("campaign_seed_axis", "vary:\n  - key: seed\n    values: [5, 7]\n");
  const Scenario five = load_scenario(by_axis.base, {"seed=5"});
  const RunRecord first = evaluate_run(by_axis, plan_run(by_axis, 0), false);
  EXPECT_EQ(plan_run(by_axis, 0).seed, 5u);
  EXPECT_EQ(first.seed, 5u);
  EXPECT_EQ(first.metrics, run_scenario(five).metrics.values);  // the noise of seed 5, bit for bit
  EXPECT_EQ(evaluate_run(by_axis, plan_run(by_axis, 1), false).seed, 7u);

  const Campaign by_compare = campaign_in("campaign_seed_compare",
                                          "vary:\n  - key: initial_state.theta\n    values: [0.1]\ncompare:\n"
                                          "  seed: 9\n");
  EXPECT_NE(evaluate_run(by_compare, plan_run(by_compare, 0), false).seed, 9u);
  EXPECT_EQ(evaluate_run(by_compare, plan_run(by_compare, 0), true).seed, 9u);
}

TEST(CampaignRunner, ShowRefusesACompareRunOfACampaignWithoutCompare) {
  const Campaign plain = campaign_in("campaign_show_no_compare", "vary:\n  - key: initial_state.theta\n"
                                                                 "    values: [0.1]\n");
  try {
    resolved_scenario_of_run(plain, 0, true);
    ADD_FAILURE() << "showed a compare run";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("campaign 'campaign' has no compare configuration, so run 0 has no "
                                               "compare run to show (leave out --compare for its base run)"));
  }
  EXPECT_THAT(resolved_scenario_of_run(plain, 0, false), ::testing::StartsWith("# Run 0 of campaign 'campaign'"));
}

}  // namespace
}  // namespace cartpole
