#include "src/campaign/campaign_summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "src/campaign/campaign_database.h"
#include "cartpole/core/error.h"

namespace cartpole {
namespace {

// Found by tests/fuzz/campaign_database_fuzz: a database whose campaign table lacks "runs" (a
// mutated key) made the summary's std::stoll throw std::invalid_argument, which ended the process.
// Opening the database now checks the planned count against the campaign text it keeps.
TEST(CampaignSummary, DamagedCampaignTableIsAnError) {
  const std::filesystem::path directory = std::filesystem::path(::testing::TempDir()) / "damaged_campaign_table";
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  std::filesystem::copy_file("tests/data/campaign_databases/runs_not_a_number.sqlite", directory / "campaign.sqlite");
  try {
    (void)campaign_summary(CampaignDatabase::open_existing(directory.string()));
    FAIL() << "expected cartpole::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("campaign.sqlite: campaign table, runs: '', but the campaign text it "
                                               "keeps gives '24' (a damaged or foreign campaign database)"));
  }
}

TEST(WilsonInterval, MatchesTheClosedForm) {
  // 8 of 10: the textbook 95 % Wilson interval is [0.4902, 0.9433].
  const WilsonInterval ci = wilson_interval(8, 10);
  EXPECT_NEAR(ci.low, 0.4902, 5e-5);
  EXPECT_NEAR(ci.high, 0.9433, 5e-5);
  // All pass: the upper end is 1, the lower end n / (n + z²).
  const WilsonInterval all = wilson_interval(121, 121);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 121.0 / (121.0 + 1.959963984540054 * 1.959963984540054), 1e-12);
  const WilsonInterval none = wilson_interval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(quantile(v, 0.0), 1.0);
  EXPECT_EQ(quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_EQ(quantile({7.0}, 0.9), 7.0);
}

}  // namespace
}  // namespace cartpole
