#include "src/check/golden_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::ordered_json;

const Json kRun = Json::parse(R"({"status": "completed", "t_end": 20.0,
    "metrics": {"theta_rms": 0.0130, "settling_time": null,
                "windows": [{"disturbance": "phi", "theta_peak_abs": 0.0087}]},
    "controller": {"eta_hat": 2.60}})");

Golden golden(const std::string& metrics, const std::string& status = "completed") {
  return parse_golden(R"({"scenario": "case1", "status": ")" + status + R"(", "metrics": {)" + metrics + "}}",
                      "g.json");
}

const CheckRow& row(const CheckReport& report, const std::string& name) {
  for (const CheckRow& r : report.rows) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no row " + name);
}

TEST(GoldenCheckTest, FindsMetricsByPath) {
  EXPECT_DOUBLE_EQ(find_metric(kRun, "theta_rms")->get<double>(), 0.0130);
  EXPECT_DOUBLE_EQ(find_metric(kRun, "windows[0].theta_peak_abs")->get<double>(), 0.0087);
  EXPECT_DOUBLE_EQ(find_metric(kRun, "controller.eta_hat")->get<double>(), 2.60);
  EXPECT_DOUBLE_EQ(find_metric(kRun, "t_end")->get<double>(), 20.0);
  EXPECT_EQ(find_metric(kRun, "windows[1].theta_peak_abs"), nullptr);
  EXPECT_EQ(find_metric(kRun, "theta_rmss"), nullptr);
  EXPECT_THROW(find_metric(kRun, "windows[x].theta_peak_abs"), Error);
  EXPECT_THROW(find_metric(kRun, "windows[0"), Error);
}

TEST(GoldenCheckTest, PassesWithinToleranceAndFailsOutside) {
  const CheckReport report = check_against_golden(
      golden(R"("theta_rms": {"expected": 0.01293, "rel_tol": 0.03, "why": "w"},
                "controller.eta_hat": {"expected": 2.0, "rel_tol": 0.05, "why": "w"},
                "settling_time": {"expected": null, "why": "w"})"),
      kRun, "case1");
  EXPECT_TRUE(row(report, "scenario").pass);
  EXPECT_TRUE(row(report, "status").pass);
  EXPECT_TRUE(row(report, "theta_rms").pass);
  EXPECT_TRUE(row(report, "settling_time").pass);
  const CheckRow& eta = row(report, "controller.eta_hat");
  EXPECT_FALSE(eta.pass);
  EXPECT_THAT(eta.message, HasSubstr("off by 0.6"));
  EXPECT_EQ(report.failures(), 1);
  EXPECT_FALSE(report.passed());
}

TEST(GoldenCheckTest, ToleranceBoundaryIsInclusive) {
  const CheckReport report =
      check_against_golden(golden(R"("t_end": {"expected": 19.5, "abs_tol": 0.5, "why": "w"})"), kRun, "case1");
  EXPECT_TRUE(report.passed());
}

TEST(GoldenCheckTest, MissingMetricIsAFailureNeverAPass) {
  const CheckReport report =
      check_against_golden(golden(R"("windows[1].theta_peak_abs": {"expected": 0.002, "abs_tol": 1, "why": "w"})"),
                           kRun, "case1");
  const CheckRow& r = row(report, "windows[1].theta_peak_abs");
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.actual, "missing");
  EXPECT_THAT(r.message, HasSubstr("not in metrics.json"));
}

TEST(GoldenCheckTest, NullWhereANumberIsExpectedFails) {
  const CheckReport report =
      check_against_golden(golden(R"("settling_time": {"expected": 1.0, "abs_tol": 10, "why": "w"})"), kRun, "case1");
  EXPECT_FALSE(row(report, "settling_time").pass);
}

TEST(GoldenCheckTest, StatusAndScenarioMismatchesFail) {
  const CheckReport report = check_against_golden(
      golden(R"("t_end": {"expected": 20, "abs_tol": 0, "why": "w"})", "fell"), kRun, "case2");
  EXPECT_FALSE(row(report, "status").pass);
  EXPECT_THAT(row(report, "status").message, HasSubstr("is 'completed', golden expects 'fell'"));
  EXPECT_FALSE(row(report, "scenario").pass);
  const CheckReport no_run_json =
      check_against_golden(golden(R"("t_end": {"expected": 20, "abs_tol": 0, "why": "w"})"), kRun, std::nullopt);
  EXPECT_FALSE(row(no_run_json, "scenario").pass);
  EXPECT_EQ(row(no_run_json, "scenario").actual, "missing");
}

TEST(GoldenCheckTest, TableShowsActualExpectedToleranceAndVerdict) {
  CheckReport report = check_against_golden(
      golden(R"("theta_rms": {"expected": 0.01, "rel_tol": 0.03, "why": "w"})"), kRun, "case1");
  report.run_directory = "runs/c1";
  const std::string table = format_check_table(report);
  EXPECT_THAT(table, HasSubstr("metric"));
  EXPECT_THAT(table, ::testing::ContainsRegex("theta_rms +0.013 +0.01 +±3 % +FAIL  off by 0.003 \\(30"));
  EXPECT_THAT(table, ::testing::ContainsRegex("status +completed +completed +exact +PASS"));
  EXPECT_THAT(table, HasSubstr("FAILED: 1 of 3 checks"));
}

TEST(GoldenCheckTest, RunDirectoryWithoutMetricsIsAnError) {
  const Golden g = golden(R"("t_end": {"expected": 20, "abs_tol": 0, "why": "w"})");
  try {
    check_run_directory(g, "tests/golden/no_such_run");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("tests/golden/no_such_run: no such run directory"));
  }
}

}  // namespace
}  // namespace cartpole
