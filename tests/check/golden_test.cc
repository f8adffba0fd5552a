#include "src/check/golden.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    parse_golden(text, "bad.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GoldenTest, ParsesMetricsInFileOrderWithTolerances) {
  const Golden g = parse_golden(R"({"scenario": "s", "status": "completed", "metrics": {
      "theta_rms": {"expected": 0.01293, "rel_tol": 0.03, "why": "table"},
      "windows[0].theta_peak_abs": {"expected": 0.0086, "abs_tol": 3e-4, "why": "table"},
      "settling_time": {"expected": null, "why": "never settles"}}})", "g.json");
  ASSERT_EQ(g.metrics.size(), 3u);
  EXPECT_EQ(g.scenario, "s");
  EXPECT_EQ(g.metrics[0].key, "theta_rms");
  EXPECT_DOUBLE_EQ(g.metrics[0].allowed_deviation(), 0.03 * 0.01293);
  EXPECT_EQ(g.metrics[0].tolerance_text(), "±3 %");
  EXPECT_EQ(g.metrics[1].key, "windows[0].theta_peak_abs");
  EXPECT_DOUBLE_EQ(g.metrics[1].allowed_deviation(), 3e-4);
  EXPECT_FALSE(g.metrics[2].expected.has_value());
  EXPECT_EQ(g.metrics[2].tolerance_text(), "null");
}

TEST(GoldenTest, BothTolerancesGiveTheLooserBound) {
  const Golden g = parse_golden(R"({"scenario": "s", "status": "completed", "metrics": {
      "force_max_abs": {"expected": 100, "abs_tol": 0.5, "rel_tol": 0.01, "why": "w"},
      "theta_rms": {"expected": 1, "abs_tol": 0.5, "rel_tol": 0.01, "why": "w"}}})", "g.json");
  EXPECT_DOUBLE_EQ(g.metrics[0].allowed_deviation(), 1.0);
  EXPECT_DOUBLE_EQ(g.metrics[1].allowed_deviation(), 0.5);
}

TEST(GoldenTest, MalformedGoldensNameFileAndKey) {
  EXPECT_THAT(error_of("{"), HasSubstr("bad.json: not valid JSON"));
  EXPECT_THAT(error_of("[]"), HasSubstr("bad.json: expected a JSON object at the top, got array"));
  EXPECT_THAT(error_of(R"({"status": "completed", "metrics": {}})"), HasSubstr("bad.json: key 'scenario': missing"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": 3, "metrics": {}})"),
              HasSubstr("bad.json: key 'status': expected a non-empty string, got number 3"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metric": {}})"),
              HasSubstr("bad.json: key 'metric': unknown"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {}})"),
              HasSubstr("bad.json: key 'metrics': expected a non-empty object"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": 1}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms': expected an object"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": 1, "why": "w"}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms': a numeric expectation needs abs_tol and/or rel_tol"));
  EXPECT_THAT(
      error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": 1, "rel_tol": -1, "why": "w"}}})"),
      HasSubstr("bad.json: key 'metrics.theta_rms.rel_tol': expected a finite number >= 0, got number -1"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": "1", "abs_tol": 1, "why": "w"}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms.expected': expected a number or null, got string \"1\""));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": 1, "abs_tol": 1}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms.why': missing or empty"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": 1, "abs_tol": 1, "why": "w", "tol": 2}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms.tol': unknown field"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": 1, "abs_tol": 1, "why": "w", "reference": 1}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms.reference': expected true or false, got number 1"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": null, "abs_tol": 1, "why": "w"}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms': a null expectation takes no tolerance"));
  // Mistakes in the golden itself, not a run that fails it (exit 1, not 2).
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "complete", "metrics": {"theta_rms": {"expected": 1, "abs_tol": 1, "why": "w"}}})"),
              HasSubstr("bad.json: key 'status': unknown run status 'complete' (did you mean 'completed'?)"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rsm": {"expected": 1, "abs_tol": 1, "why": "w"}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rsm': no run reports such a metric (did you mean 'theta_rms'?)"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"windows[0].peak": {"expected": 1, "abs_tol": 1, "why": "w"}}})"),
              HasSubstr("bad.json: key 'metrics.windows[0].peak': no window metric 'peak'"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"windows[x].end": {"expected": 1, "abs_tol": 1, "why": "w"}}})"),
              HasSubstr("bad.json: key 'metrics.windows[x].end': expected windows[<index>].<field>"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": 1, "rel_tol": 1e308, "why": "w"}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms.rel_tol': 1e+308 is more than 100 %"));
  EXPECT_THAT(error_of(R"({"scenario": "s", "status": "completed", "metrics": {"theta_rms": {"expected": 1, "abs_tol": 1, "why": "w"}, "theta_rms": {"expected": 2, "abs_tol": 1, "why": "w"}}})"),
              HasSubstr("bad.json: key 'metrics.theta_rms' appears twice in its object"));
  EXPECT_EQ(error_of(R"({"scenario": "s", "status": "fell", "metrics": {"controller.eta_hat": {"expected": 1, "abs_tol": 1, "why": "w"}, "t_end": {"expected": 2, "abs_tol": 1, "why": "w"}, "windows[12].recovery_time": {"expected": null, "why": "w"}}})"),
            "(no error)");
}

// Found by tests/fuzz/golden_reader_fuzz: a number beyond a double's range is valid JSON that
// nlohmann rejects with out_of_range, which escaped load_golden() uncaught.
TEST(GoldenTest, NumberBeyondDoubleRangeIsAnError) {
  try {
    load_golden("tests/data/goldens/number_beyond_double_range.json");
    FAIL() << "expected cartpole::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("tests/data/goldens/number_beyond_double_range.json: a number does not fit a "
                                    "double (|x| < 1.8e308)"));
    EXPECT_THAT(e.what(), HasSubstr("number overflow parsing '1e400'"));
  }
}

// Found by a hostile try: 60 000 nested arrays ran the parser and the tree's walks out of stack.
TEST(GoldenTest, NestingPastTheDepthBoundIsAnError) {
  try {
    load_golden("tests/data/goldens/nested_too_deep.json");
    FAIL() << "expected cartpole::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("tests/data/goldens/nested_too_deep.json: nested more than 64 levels deep"));
  }
}

TEST(GoldenTest, MissingFileIsAnError) {
  EXPECT_THROW(load_golden("tests/golden/no_such_golden.json"), Error);
}

// The shipped goldens all load, and every entry carries its justification.
TEST(GoldenTest, ShippedGoldensAreValid) {
  for (const char* name : {"paper_case1_analytic", "paper_case1_bullet", "paper_case2_analytic", "paper_case2_bullet",
                           "lqr_balance", "lab"}) {
    const Golden g = load_golden(std::string("tests/golden/") + name + ".json");
    EXPECT_EQ(g.status, "completed") << name;
    for (const GoldenMetric& m : g.metrics) EXPECT_FALSE(m.why.empty()) << name << " " << m.key;
  }
  // The paper goldens follow controller.md's table: every value is a reference, never regenerated.
  for (const GoldenMetric& m : load_golden("tests/golden/paper_case2_analytic.json").metrics) {
    EXPECT_TRUE(m.reference) << m.key;
  }
}

}  // namespace
}  // namespace cartpole
