// A campaign with a search axis on the closed-form plant with LQR: the boundary of each grid point
// is the one `cartpole margins` finds for that scenario, to 1 % of the bracket in at most 10 runs;
// a resume runs only the missing probes, shards merge into the same results, and a database
// whose probes are not what the plan derives is refused.
#include "src/campaign/search_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "src/campaign/campaign_merge.h"
#include "src/campaign/campaign_summary.h"
#include "cartpole/core/error.h"
#include "src/margins/margin_study.h"
#include "src/campaign/search_axis.h"
#include "tests/support/temp_files.h"
#include "src/campaign/run_evaluation.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using cartpole::testing::fresh_directory;
using ::testing::HasSubstr;

const std::vector<std::string> kClosedForm = {"plant.engine=analytic", "duration=4"};

const Campaign& campaign() {
  static const Campaign c = load_campaign("tests/data/campaigns/search_gain_lqr.yaml", kClosedForm);
  return c;
}

std::string run_into(const std::string& name, const Campaign& c = campaign(), int shard = 1, int shards = 1) {
  CampaignRunOptions options;
  options.out = fresh_directory(name).string();
  options.workers = 2;
  options.shard = shard;
  options.shards = shards;
  options.keep = KeepTelemetry::none;
  run_campaign(c, options);
  return options.out;
}

CampaignRunReport rerun(const std::string& out, const Campaign& c = campaign()) {
  CampaignRunOptions options;
  options.out = out;
  options.workers = 2;
  options.keep = KeepTelemetry::none;
  return run_campaign(c, options);
}

void sql(const std::string& directory, const std::string& statement) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((fs::path(directory) / "campaign.sqlite").c_str(), &db), SQLITE_OK);
  char* message = nullptr;
  EXPECT_EQ(sqlite3_exec(db, statement.c_str(), nullptr, nullptr, &message), SQLITE_OK) << (message ? message : "");
  sqlite3_free(message);
  sqlite3_close(db);
}

std::string open_error(const std::string& directory) {
  try {
    (void)CampaignDatabase::open_existing(directory);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const std::string& searched_directory() {
  // Per process: ctest runs each test in its own, in parallel.
  static const std::string out = run_into("search_runner_whole_" + std::to_string(::getpid()));
  return out;
}

TEST(SearchRunner, FindsTheBoundaryCartpoleMarginsFindsInAtMostTenRunsPerPoint) {
  const CampaignDatabase database = CampaignDatabase::open_existing(searched_directory());
  const std::vector<PointSearch> states = database.search_states();
  ASSERT_EQ(states.size(), 2u);
  const std::vector<std::string> angles = {"0.05", "0.1"};
  for (size_t point = 0; point < states.size(); ++point) {
    const PointSearch& s = states[point];
    ASSERT_EQ(s.outcome, SearchOutcome::found) << s.message;
    EXPECT_FALSE(s.low_passes);  // too little gain fails
    EXPECT_LE(s.upper - s.lower, 0.01);
    std::cout << "initial_state.theta = " << angles[point] << ": actuator.gain boundary " << s.boundary() << " in "
              << s.runs_used << " runs (tolerance 1 % of the bracket [0, 1])\n";
    EXPECT_LE(s.runs_used, 10);
    // `cartpole margins` on the same scenario: its gain_down margin searches the same factor.
    std::vector<std::string> overrides = kClosedForm;
    overrides.push_back("initial_state.theta=" + angles[point]);
    const MarginRuns runs("scenarios/lqr_balance.yaml", overrides, PassCriterion::status);
    MarginStudySettings settings;
    settings.only = {"gain_down"};
    const MarginStudy study = run_margin_study(runs, settings);
    ASSERT_EQ(study.rows.size(), 1u);
    ASSERT_EQ(study.rows[0].search.outcome, BoundaryOutcome::found);
    EXPECT_NEAR(s.boundary(), study.rows[0].search.boundary(), 0.01);
  }
  // The two angles' boundaries differ: each point has its own search.
  EXPECT_NE(states[0].boundary(), states[1].boundary());
  // The result per point is in the database's searches table and in summary.json.
  const auto rows = database.search_rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].second.boundary(), states[1].boundary());
  const auto summary = campaign_summary(database);
  EXPECT_EQ(summary["search"]["points"][1]["values"]["initial_state.theta"], "0.1");
  EXPECT_EQ(summary["search"]["points"][1]["boundary"].get<double>(), states[1].boundary());
  EXPECT_EQ(summary["search"]["points"][1]["direction"], "passes above");
  EXPECT_EQ(database.meta_lines("axis_kinds"), (std::vector<std::string>{"grid", "search"}));
}

TEST(SearchRunner, AResumeRunsOnlyTheMissingProbesAndGetsTheSameResult) {
  const std::string out = fresh_directory("search_runner_resume").string();
  fs::copy_file(fs::path(searched_directory()) / "campaign.sqlite", fs::path(out) / "campaign.sqlite");
  // As if killed: point 0 after 7 probes, point 1's result not yet written.
  sql(out, "DELETE FROM runs WHERE run_index BETWEEN 7 AND 9; DELETE FROM searches;");
  const CampaignRunReport report = rerun(out);
  EXPECT_EQ(report.ran, 3);
  EXPECT_EQ(report.skipped, 17);
  EXPECT_FALSE(report.interrupted);
  const CampaignDatabase resumed = CampaignDatabase::open_existing(out);
  const CampaignDatabase whole = CampaignDatabase::open_existing(searched_directory());
  EXPECT_EQ(resumed.records(), whole.records());
  ASSERT_EQ(resumed.search_rows().size(), 2u);
  EXPECT_EQ(resumed.search_rows()[0].second.boundary(), whole.search_rows()[0].second.boundary());
  EXPECT_EQ(rerun(out).ran, 0);
}

TEST(SearchRunner, ShardsSplitByPointAndMergeIntoTheSameResults) {
  const std::string first = run_into("search_runner_shard1", campaign(), 1, 2);
  const std::string second = run_into("search_runner_shard2", campaign(), 2, 2);
  // Every probe of point 0 in shard 1, of point 1 in shard 2.
  for (const RunRecord& r : CampaignDatabase::open_existing(first).records()) EXPECT_LT(r.index, 10);
  for (const RunRecord& r : CampaignDatabase::open_existing(second).records()) EXPECT_GE(r.index, 10);
  const std::string partial = fresh_directory("search_runner_partial").string();
  const MergeOutcome half = merge_campaign_shards({first}, partial);
  EXPECT_EQ(half.missing, 1);  // point 1 has not started
  EXPECT_EQ(half.first_missing, std::make_pair(10LL, std::string("base")));
  const std::string merged = fresh_directory("search_runner_merged").string();
  const MergeOutcome all = merge_campaign_shards({first, second}, merged);
  EXPECT_EQ(all.missing, 0);
  EXPECT_EQ(all.expected, 20);
  const CampaignDatabase database = CampaignDatabase::open_existing(merged);
  EXPECT_EQ(database.records(), CampaignDatabase::open_existing(searched_directory()).records());
  EXPECT_EQ(database.search_rows().size(), 2u);
}

TEST(SearchRunner, ADatabaseWhoseProbesAreNotWhatThePlanDerivesIsRefused) {
  const auto damaged = [](const std::string& name, const std::string& statement) {
    const std::string out = fresh_directory(name).string();
    fs::copy_file(fs::path(searched_directory()) / "campaign.sqlite", fs::path(out) / "campaign.sqlite");
    sql(out, statement);
    return open_error(out);
  };
  // Probe 5 of point 0 bisects [0.25, 0.5]: its value is 0.375, whatever the row says.
  EXPECT_THAT(damaged("search_damaged_value", "UPDATE runs SET \"vary.actuator.gain\" = 0.3 WHERE run_index = 5"),
              HasSubstr("run 5 (base): vary.actuator.gain is 0.3 (REAL), but the plan gives 0.375 (REAL) (a damaged "
                        "or foreign campaign database)"));
  EXPECT_THAT(damaged("search_damaged_gap", "DELETE FROM runs WHERE run_index = 3"),
              HasSubstr("run 4 (base): probe 4 of grid point 0, but the point has 3 probe rows before it"));
  EXPECT_THAT(damaged("search_damaged_result", "UPDATE searches SET boundary = 0.5 WHERE point = 1"),
              HasSubstr("searches, point 1: 'found' after 10 runs, but the point's probe rows give found after 10 "
                        "runs (boundary 0.28515625) (a damaged or foreign campaign database)"));
  EXPECT_THAT(damaged("search_damaged_kinds", "UPDATE campaign SET value = 'grid\ngrid' WHERE key = 'axis_kinds'"),
              HasSubstr("campaign table, axis_kinds: 'grid\ngrid', but the campaign text it keeps gives "
                        "'grid\nsearch'"));
}

TEST(SearchRunner, ABracketThatDoesNotBracketIsRecordedAsThePointsResult) {
  const fs::path directory = fresh_directory("search_runner_both_pass_campaign");
  const fs::path file = directory / "both_pass.yaml";
  std::ofstream(file) << "base: " << fs::absolute("scenarios/lqr_balance.yaml").string() << "\nseed: 1\nvary:\n"
                      << "  - key: actuator.gain\n    search: {lower: 0.5, upper: 1, tolerance: 0.01}\n";
  const Campaign c = load_campaign(file.string(), kClosedForm);
  const std::string out = run_into("search_runner_both_pass", c);
  const CampaignDatabase database = CampaignDatabase::open_existing(out);
  const std::vector<PointSearch> states = database.search_states();
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].outcome, SearchOutcome::both_pass);
  EXPECT_EQ(states[0].message,
            "both ends pass (0.5: completed; 1: completed): the bracket does not bracket a boundary");
  // The pre-scan alone ran; the slots it did not need are not missing.
  EXPECT_EQ(database.records().size(), 5u);
  EXPECT_EQ(rerun(out, c).ran, 0);
  EXPECT_EQ(merge_campaign_shards({out}, fresh_directory("search_runner_both_pass_merged").string()).missing, 0);
  EXPECT_EQ(campaign_summary(database)["search"]["points"][0]["message"], states[0].message);
}

}  // namespace
}  // namespace cartpole
