// What a campaign directory's database accepts to resume, what a failed creation leaves, and the
// checks every open makes (one test per fault a damaged or foreign database can have).
#include "src/campaign/campaign_database.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "cartpole/campaign/campaign_file.h"
#include "src/campaign/campaign_merge.h"
#include "src/campaign/run_plan.h"
#include "src/campaign/run_verdict.h"
#include "cartpole/metrics/metric_registry.h"
#include "cartpole/core/error.h"
#include "tests/support/temp_files.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using cartpole::testing::fresh_directory;
using ::testing::HasSubstr;

std::string open_error(const Campaign& campaign, const std::string& directory) {
  try {
    CampaignDatabase::open_for(campaign, directory);
  } catch (const Error& e) {
    return e.what();
  }
  return "(opened)";
}

// grid_and_draws.yaml and its base, copied to `dir` so the base can be edited.
fs::path copy_campaign(const fs::path& dir) {
  const fs::path source = "tests/data/campaigns";
  std::string base = cartpole::testing::read_file(source / "short_lqr_scenario.yaml");
  const std::string model_line = "model: ../../../models/cartpole.urdf";
  if (base.find(model_line) == std::string::npos) throw std::runtime_error("the base's model line moved");
  base.replace(base.find(model_line), model_line.size(), "model: " + fs::absolute("models/cartpole.urdf").string());
  cartpole::testing::write_file(dir / "short_lqr_scenario.yaml", base);
  fs::copy_file(source / "grid_and_draws.yaml", dir / "campaign.yaml");
  return dir / "campaign.yaml";
}

TEST(CampaignDatabase, ResumesTheSameCampaignAndRefusesAnother) {
  const fs::path out = fresh_directory("database_resume");
  const Campaign campaign = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  { CampaignDatabase::open_for(campaign, out.string()); }
  EXPECT_EQ(CampaignDatabase::open_for(campaign, out.string()).meta("digest"), campaign.digest);
  Campaign other = campaign;
  other.resolved_text += "# another\n";
  other.digest = std::string(64, '0');
  EXPECT_THAT(open_error(other, out.string()), HasSubstr("holds another campaign ('grid_and_draws'"));
}

// The base scenario is named, not copied: editing it between two shards must not mix old and new
// runs in one database.
TEST(CampaignDatabase, AChangedBaseScenarioIsRefused) {
  const fs::path dir = fresh_directory("database_changed_base");
  const fs::path file = copy_campaign(dir / "campaign");
  const fs::path out = dir / "out";
  { CampaignDatabase::open_for(load_campaign(file.string()), out.string()); }
  std::string base = cartpole::testing::read_file(dir / "campaign" / "short_lqr_scenario.yaml");
  cartpole::testing::write_file(dir / "campaign" / "short_lqr_scenario.yaml", base + "# edited\n");
  const Campaign edited = load_campaign(file.string());
  EXPECT_THAT(open_error(edited, out.string()),
              HasSubstr("holds this campaign as it was on other input files: " +
                        fs::absolute(dir / "campaign" / "short_lqr_scenario.yaml").lexically_normal().string() +
                        " has changed (SHA-256 "));
  cartpole::testing::write_file(dir / "campaign" / "short_lqr_scenario.yaml", base);
  EXPECT_NO_THROW(CampaignDatabase::open_for(load_campaign(file.string()), out.string()));
}

// Every file a run reads identifies the campaign, not only the base's own model: a model named by
// an axis value that changed between two shards (or before a resume) is refused, by name.
TEST(CampaignDatabase, AChangedModelNamedByAnAxisValueIsRefusedNamingIt) {
  const fs::path dir = fresh_directory("database_changed_axis_model") / "campaign";
  copy_campaign(dir);
  const std::string urdf = cartpole::testing::read_file("models/cartpole.urdf");
  cartpole::testing::write_file(dir / "other.urdf", urdf);
  cartpole::testing::write_file(dir / "models.yaml", "base: short_lqr_scenario.yaml\nseed: 1\nvary:\n  - key: model\n"
                                                     "    values: [" + fs::absolute("models/cartpole.urdf").string() +
                                                     ", other.urdf]\n");
  const std::string other = fs::absolute(dir / "other.urdf").lexically_normal().string();
  const Campaign campaign = load_campaign((dir / "models.yaml").string());
  EXPECT_TRUE(std::any_of(campaign.input_files.begin(), campaign.input_files.end(),
                          [&](const InputFile& f) { return f.path == other; }));
  const fs::path out = dir.parent_path() / "out";
  { CampaignDatabase::open_for(campaign, out.string()); }
  cartpole::testing::write_file(dir / "other.urdf", urdf + "<!-- edited -->\n");
  const Campaign edited = load_campaign((dir / "models.yaml").string());
  EXPECT_NE(edited.digest, campaign.digest);
  EXPECT_THAT(open_error(edited, out.string()),
              HasSubstr("holds this campaign as it was on other input files: " + other + " has changed (SHA-256 "));
  cartpole::testing::write_file(dir / "other.urdf", urdf);
  EXPECT_NO_THROW(CampaignDatabase::open_for(load_campaign((dir / "models.yaml").string()), out.string()));
}

// A creation SQLite refuses (here two axes the loader would have refused, on one column) leaves
// no half-made campaign.sqlite behind to make the directory unusable.
TEST(CampaignDatabase, AFailedCreationLeavesNoDatabase) {
  const fs::path out = fresh_directory("database_failed_creation");
  Campaign campaign = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  campaign.axes.push_back(campaign.axes.front());
  EXPECT_THAT(open_error(campaign, out.string()), HasSubstr("duplicate column name"));
  EXPECT_EQ(cartpole::testing::directory_listing(out), std::vector<std::string>{});
  campaign.axes.pop_back();
  EXPECT_NO_THROW(CampaignDatabase::open_for(campaign, out.string()));
}

// A database file without tables (a creation cut short before its one transaction committed) is
// made afresh rather than refused as "not a campaign database".
TEST(CampaignDatabase, ADatabaseWithoutTablesIsMadeAfresh) {
  const fs::path out = fresh_directory("database_without_tables");
  cartpole::testing::write_file(out / "campaign.sqlite", "");
  const Campaign campaign = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  EXPECT_EQ(CampaignDatabase::open_for(campaign, out.string()).meta("digest"), campaign.digest);
}

// ---- Checks on opening: every fault a damaged or foreign database can have, one test each. ----

// grid_and_draws without its compare, its base named by absolute path, in `dir`.
std::string campaign_without_compare(const fs::path& dir) {
  std::string text = cartpole::testing::read_file("tests/data/campaigns/grid_and_draws.yaml");
  const std::string base_line = "base: short_lqr_scenario.yaml";
  text.replace(text.find(base_line), base_line.size(),
               "base: " + fs::absolute("tests/data/campaigns/short_lqr_scenario.yaml").string());
  text.erase(text.find("compare:"));
  cartpole::testing::write_file(dir / "no_compare.yaml", text);
  return (dir / "no_compare.yaml").string();
}

// A database of `campaign` in `dir` with every run recorded as the runner would (status
// completed, every metric a number; odd runs over the 0.5 rad peak bound, so they fail).
fs::path filled_database(const std::string& name, const Campaign& campaign) {
  const fs::path dir = fresh_directory(name);
  CampaignDatabase db = CampaignDatabase::open_for(campaign, dir.string());
  for (long long i = 0; i < campaign.runs(); ++i) {
    const PlannedRun plan = plan_run(campaign, i);
    for (const bool compare : {false, true}) {
      if (compare && !campaign.has_compare()) continue;
      RunRecord r;
      r.index = i;
      r.configuration = compare ? "compare" : "base";
      r.seed = plan.seed;
      r.values = plan.values;
      r.status = "completed";
      for (const std::string& metric : metric_registry().names()) {
        r.metrics.emplace_back(metric, metric == "theta_peak_abs" && i % 2 == 1 ? 0.7 : 0.1);
      }
      r.passed = meets_pass_criteria(campaign, r.status, r.metrics);
      db.insert(r);
    }
  }
  return dir;
}

const Campaign& grid_and_draws() {
  static const Campaign c = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  return c;
}

// Changes the database by hand, as a damaged file or another program would.
void tamper(const fs::path& dir, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "campaign.sqlite").string().c_str(), &db), SQLITE_OK);
  char* message = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
  const std::string text = message ? message : "";
  sqlite3_free(message);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << text;
}

std::string reading_error(const fs::path& dir) {
  try {
    (void)CampaignDatabase::open_existing(dir.string());
  } catch (const Error& e) {
    return e.what();
  }
  return "(opened)";
}

// The message names the database, the row and the fault.
std::string row_fault(const fs::path& dir, const std::string& row, const std::string& what) {
  return (dir / "campaign.sqlite").string() + ": " + row + ": " + what + " (a damaged or foreign campaign database)";
}

TEST(CampaignDatabaseChecks, AnUntouchedDatabaseOpensWithThePlansValues) {
  const fs::path dir = filled_database("checks_untouched", grid_and_draws());
  const std::vector<RunRecord> records = CampaignDatabase::open_existing(dir.string()).records();
  ASSERT_EQ(records.size(), 48u);
  EXPECT_EQ(records[19].values, plan_run(grid_and_draws(), 9).values);  // the YAML text, as planned
}

TEST(CampaignDatabaseChecks, RunIndexOutsideThePlan) {
  const fs::path dir = filled_database("checks_index", grid_and_draws());
  tamper(dir, "UPDATE runs SET run_index = 24 WHERE run_index = 23 AND configuration = 'base'");
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run 24 (base)", "run index outside the plan (runs 0 to 23)"));
  tamper(dir, "UPDATE runs SET run_index = -1 WHERE run_index = 24");
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run -1 (base)", "run index outside the plan (runs 0 to 23)"));
}

TEST(CampaignDatabaseChecks, UnknownConfiguration) {
  const fs::path dir = filled_database("checks_configuration", grid_and_draws());
  tamper(dir, "UPDATE runs SET configuration = 'baseline' WHERE run_index = 5 AND configuration = 'base'");
  EXPECT_EQ(reading_error(dir),
            row_fault(dir, "run 5 (baseline)", "unknown configuration 'baseline' (expected base or compare)"));
}

TEST(CampaignDatabaseChecks, CompareRowsInACampaignWithoutCompare) {
  const fs::path files = fresh_directory("checks_no_compare_files");
  const Campaign campaign = load_campaign(campaign_without_compare(files));
  const fs::path dir = filled_database("checks_no_compare", campaign);
  EXPECT_EQ(reading_error(dir), "(opened)");
  tamper(dir, "CREATE TEMP TABLE copied AS SELECT * FROM runs WHERE run_index = 2; "
              "UPDATE copied SET configuration = 'compare'; INSERT INTO runs SELECT * FROM copied");
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run 2 (compare)", "configuration compare, but the campaign has no compare"));
}

TEST(CampaignDatabaseChecks, UnknownStatus) {
  const fs::path dir = filled_database("checks_status", grid_and_draws());
  tamper(dir, "UPDATE runs SET status = 'flew' WHERE run_index = 7 AND configuration = 'compare'");
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run 7 (compare)",
                                          "unknown status 'flew' (a row holds one of: completed, fell, diverged, "
                                          "track_limit, error, invalid, crashed)"));
}

TEST(CampaignDatabaseChecks, AnInterruptedRunIsNeverRecorded) {
  const fs::path dir = filled_database("checks_interrupted", grid_and_draws());
  tamper(dir, "UPDATE runs SET status = 'interrupted', passed = 0 WHERE run_index = 0 AND configuration = 'base'");
  EXPECT_THAT(reading_error(dir), HasSubstr("run 0 (base): unknown status 'interrupted'"));
}

TEST(CampaignDatabaseChecks, MetricThatIsNotANumber) {
  const fs::path dir = filled_database("checks_metric", grid_and_draws());
  tamper(dir, "UPDATE runs SET \"metric.theta_rms\" = 'fast' WHERE run_index = 3 AND configuration = 'base'");
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run 3 (base)", "metric.theta_rms is not a number ('fast')"));
}

TEST(CampaignDatabaseChecks, PassedThatContradictsTheCriteria) {
  const fs::path dir = filled_database("checks_passed", grid_and_draws());
  // Run 1 peaks at 0.7 rad, over the campaign's 0.5 rad bound.
  tamper(dir, "UPDATE runs SET passed = 1 WHERE run_index = 1 AND configuration = 'base'");
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run 1 (base)",
                                          "passed is 1, but the campaign's criteria give 0 for its status and metrics"));
  tamper(dir, "UPDATE runs SET passed = 2 WHERE run_index = 1 AND configuration = 'base'");
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run 1 (base)", "passed is not 0 or 1 ('2')"));
}

TEST(CampaignDatabaseChecks, PlannedRunCountThatDisagreesWithTheCampaign) {
  const fs::path dir = filled_database("checks_planned", grid_and_draws());
  tamper(dir, "UPDATE campaign SET value = '6' WHERE key = 'runs'");
  EXPECT_EQ(reading_error(dir), (dir / "campaign.sqlite").string() +
                                    ": campaign table, runs: '6', but the campaign text it keeps gives '24' (a "
                                    "damaged or foreign campaign database)");
}

TEST(CampaignDatabaseChecks, SeedThatIsNotThePlans) {
  const fs::path dir = filled_database("checks_seed", grid_and_draws());
  tamper(dir, "UPDATE runs SET seed = seed + 1 WHERE run_index = 4 AND configuration = 'base'");
  const std::string planned = std::to_string(plan_run(grid_and_draws(), 4).seed);
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run 4 (base)", "seed " + std::to_string(std::stoull(planned) + 1) +
                                                                   ", but the plan gives " + planned));
}

TEST(CampaignDatabaseChecks, VariedValueThatIsNotThePlans) {
  const fs::path dir = filled_database("checks_value", grid_and_draws());
  tamper(dir, "UPDATE runs SET \"vary.initial_state.theta\" = 0.2 WHERE run_index = 0 AND configuration = 'base'");
  EXPECT_EQ(reading_error(dir), row_fault(dir, "run 0 (base)",
                                          "vary.initial_state.theta is 0.2 (REAL), but the plan gives 0.1 (REAL)"));
}

TEST(CampaignDatabaseChecks, NumberStoredAsText) {
  const fs::path dir = filled_database("checks_number_as_text", grid_and_draws());
  tamper(dir, "UPDATE runs SET \"vary.initial_state.x\" = CAST(\"vary.initial_state.x\" AS TEXT) "
              "WHERE run_index = 2 AND configuration = 'compare'");
  EXPECT_THAT(reading_error(dir), HasSubstr("run 2 (compare): vary.initial_state.x is '"));
  EXPECT_THAT(reading_error(dir), HasSubstr("(TEXT), but the plan gives "));
}

TEST(CampaignDatabaseChecks, CampaignTextThatDoesNotMatchItsDigest) {
  const fs::path dir = filled_database("checks_digest", grid_and_draws());
  tamper(dir, "UPDATE campaign SET value = replace(value, 'seed: 11', 'seed: 12') WHERE key = 'resolved'");
  EXPECT_EQ(reading_error(dir), (dir / "campaign.sqlite").string() +
                                    ": campaign table: the digest does not match the campaign text and input files' digest it "
                                    "keeps (a damaged or foreign campaign database)");
}

TEST(CampaignDatabaseChecks, ADatabaseOfAnEarlierCartpoleIsRefusedWithTheReason) {
  const fs::path dir = filled_database("checks_earlier", grid_and_draws());
  tamper(dir, "DELETE FROM campaign WHERE key = 'format'");
  EXPECT_EQ(reading_error(dir), (dir / "campaign.sqlite").string() +
                                    ": made by an earlier cartpole, which stored varied values as text and did not "
                                    "check its rows against the plan; rerun the campaign into a new --out directory");
}

TEST(CampaignDatabaseChecks, ResumeAndMergeCheckToo) {
  const fs::path dir = filled_database("checks_resume_merge", grid_and_draws());
  tamper(dir, "UPDATE runs SET status = 'flew' WHERE run_index = 7 AND configuration = 'base'");
  const std::string fault = (dir / "campaign.sqlite").string() + ": run 7 (base): unknown status 'flew'";
  EXPECT_THAT(open_error(grid_and_draws(), dir.string()), HasSubstr(fault));
  const fs::path out = fresh_directory("checks_resume_merge_out");
  try {
    merge_campaign_shards({dir.string()}, out.string());
    FAIL() << "merged";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(fault));
  }
  EXPECT_EQ(cartpole::testing::directory_listing(out), std::vector<std::string>{});
}

// Class 6: numbers are numbers in SQL, lists and mappings JSON.
TEST(CampaignDatabaseChecks, VariedNumbersSortAsNumbersInSql) {
  const fs::path dir = filled_database("values_as_numbers", grid_and_draws());
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "campaign.sqlite").string().c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT typeof(\"vary.sensors.theta.noise_std\"), \"vary.sensors.theta.noise_std\", "
                                   "typeof(\"vary.initial_state.x\") FROM runs WHERE configuration = 'base' "
                                   "ORDER BY \"vary.sensors.theta.noise_std\"", -1, &s, nullptr), SQLITE_OK);
  std::vector<double> sorted;
  while (sqlite3_step(s) == SQLITE_ROW) {
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, 0))), "real");
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, 2))), "real");
    sorted.push_back(sqlite3_column_double(s, 1));
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  ASSERT_EQ(sorted.size(), 24u);
  EXPECT_TRUE(std::is_sorted(sorted.begin(), sorted.end()));
  EXPECT_LT(sorted.front(), 1e-4);  // draws spanning decades: as text '0.0005' would sort after '0.00012'
}

}  // namespace
}  // namespace cartpole
