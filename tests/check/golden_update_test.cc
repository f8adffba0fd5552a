#include "src/check/golden_update.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "src/check/golden_check.h"
#include "cartpole/core/error.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::ordered_json;

const char* kGolden = R"({"scenario": "case1", "status": "completed", "source": "table",
  "metrics": {"theta_rms": {"expected": 0.01293, "rel_tol": 0.03, "why": "table ±3 %"},
              "controller.eta_hat": {"expected": 2.6, "rel_tol": 0.05, "why": "table ±5 %"}}})";

TEST(GoldenUpdateTest, ReplacesExpectedValuesAndKeepsTolerancesAndWhy) {
  const Json run = Json::parse(R"({"status": "completed", "metrics": {"theta_rms": 0.0125}, "controller": {"eta_hat": 2.6}})");
  const GoldenUpdate update = update_golden(parse_golden(kGolden, "g.json"), run, "case1");
  const Golden updated = parse_golden(update.text, "new.json");
  EXPECT_DOUBLE_EQ(*updated.metrics[0].expected, 0.0125);
  EXPECT_DOUBLE_EQ(*updated.metrics[0].rel_tol, 0.03);
  EXPECT_EQ(updated.metrics[0].why, "table ±3 %");
  EXPECT_EQ(updated.source, "table");
  EXPECT_EQ(update.changed, 1);
  EXPECT_THAT(update.diff, ::testing::Contains(HasSubstr("theta_rms: 0.01293 -> 0.0125 (-3.3")));
  EXPECT_THAT(update.diff, ::testing::Contains("controller.eta_hat: 2.6 -> 2.6 (unchanged)"));
  // The updated golden passes against the run it came from.
  EXPECT_TRUE(check_against_golden(updated, run, "case1").passed());
}

TEST(GoldenUpdateTest, KeepsReferenceValues) {
  const Golden golden = parse_golden(R"({"scenario": "case1", "status": "completed", "metrics": {
      "theta_rms": {"expected": 0.01293, "rel_tol": 0.03, "why": "controller.md table", "reference": true}}})",
                                     "g.json");
  const Json run = Json::parse(R"({"status": "completed", "metrics": {"theta_rms": 0.0125}})");
  const GoldenUpdate update = update_golden(golden, run, "case1");
  EXPECT_DOUBLE_EQ(*parse_golden(update.text, "new.json").metrics[0].expected, 0.01293);
  EXPECT_TRUE(parse_golden(update.text, "new.json").metrics[0].reference);
  EXPECT_EQ(update.changed, 0);
  EXPECT_THAT(update.diff, ::testing::Contains("theta_rms: 0.01293 kept (reference value; the run has 0.0125)"));
}

TEST(GoldenUpdateTest, RefusesAMissingMetricOrAnotherScenario) {
  const Golden golden = parse_golden(kGolden, "g.json");
  const Json run = Json::parse(R"({"status": "completed", "metrics": {"theta_rms": 0.0125}, "controller": {}})");
  try {
    update_golden(golden, run, "case1");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("g.json: key 'metrics.controller.eta_hat': the run has no such metric"));
  }
  EXPECT_THROW(update_golden(golden, run, "case2"), Error);
}

}  // namespace
}  // namespace cartpole
