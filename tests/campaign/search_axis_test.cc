// The search axis's pure plan: the probe slots, each probe's value from the earlier outcomes, the
// refusals of the pre-scan and the row-order checks a database's probes get.
#include "src/campaign/search_axis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace cartpole {
namespace {

using ::testing::HasSubstr;

CampaignAxis search_axis(double lower, double upper, double tolerance) {
  CampaignAxis axis;
  axis.key = "actuator.gain";
  axis.kind = AxisKind::search;
  axis.lower = lower;
  axis.upper = upper;
  axis.tolerance = tolerance;
  return axis;
}

// Runs the search of `axis` with `passes` deciding each probe, as the runner does.
PointSearch searched(const CampaignAxis& axis, const std::function<bool(double)>& passes,
                     std::vector<SearchProbe>* probes_out = nullptr) {
  std::vector<SearchProbe> probes;
  PointSearch state = search_point(axis, probes);
  while (!state.concluded()) {
    const bool pass = passes(std::stod(state.next_value));
    probes.push_back({state.next_value, pass, pass ? "completed" : "fell"});
    state = search_point(axis, probes);
    if (probes.size() > 100) break;
  }
  if (probes_out != nullptr) *probes_out = probes;
  return state;
}

TEST(SearchAxis, OnePercentOfTheBracketTakesTenProbeSlots) {
  // 5 pre-scan values leave a quarter of the bracket, 5 halvings 1/128 of it (< 1 %).
  EXPECT_EQ(search_probe_slots(search_axis(0, 1, 0.01)), 10);
  EXPECT_EQ(search_bisections(search_axis(0, 1, 0.01)), 5);
  EXPECT_EQ(search_probe_slots(search_axis(0, 0.2, 0.002)), 10);
  // A tolerance wider than a pre-scan step: the pre-scan alone.
  EXPECT_EQ(search_probe_slots(search_axis(0, 1, 0.3)), 5);
}

TEST(SearchAxis, FindsAKnownBoundaryInEitherDirectionWithinTheTolerance) {
  const CampaignAxis axis = search_axis(0.0, 1.0, 0.01);
  std::vector<SearchProbe> probes;
  const PointSearch above = searched(axis, [](double v) { return v > 0.3141; }, &probes);
  ASSERT_EQ(above.outcome, SearchOutcome::found);
  EXPECT_FALSE(above.low_passes);
  EXPECT_LE(above.upper - above.lower, 0.01);
  EXPECT_LE(above.lower, 0.3141);
  EXPECT_GE(above.upper, 0.3141);
  EXPECT_LE(above.runs_used, 10);
  EXPECT_EQ(above.runs_used, static_cast<long long>(probes.size()));
  // The pre-scan first, ends included, evenly spaced.
  ASSERT_GE(probes.size(), 5u);
  EXPECT_EQ(probes[0].value, "0");
  EXPECT_EQ(probes[1].value, "0.25");
  EXPECT_EQ(probes[4].value, "1");
  EXPECT_EQ(probes[5].value, "0.375");  // the middle of [0.25, 0.5], where the change is

  const PointSearch below = searched(axis, [](double v) { return v < 0.777; });
  ASSERT_EQ(below.outcome, SearchOutcome::found);
  EXPECT_TRUE(below.low_passes);
  EXPECT_NEAR(below.boundary(), 0.777, 0.005);
}

TEST(SearchAxis, BracketsThatDoNotBracketAreRefusedWithTheTwoResults) {
  const CampaignAxis axis = search_axis(0.5, 1.0, 0.01);
  const PointSearch pass = searched(axis, [](double) { return true; });
  EXPECT_EQ(pass.outcome, SearchOutcome::both_pass);
  EXPECT_EQ(pass.runs_used, 5);
  EXPECT_EQ(pass.message, "both ends pass (0.5: completed; 1: completed): the bracket does not bracket a boundary");
  const PointSearch fail = searched(axis, [](double) { return false; });
  EXPECT_EQ(fail.outcome, SearchOutcome::both_fail);
  EXPECT_EQ(fail.message, "both ends fail (0.5: fell; 1: fell): the bracket does not bracket a boundary");
}

TEST(SearchAxis, APreScanThatIsNotMonotoneIsReportedNotBisected) {
  const CampaignAxis axis = search_axis(0.0, 1.0, 0.01);
  // pass, fail, pass, pass, fail along the key.
  const PointSearch s = searched(axis, [](double v) { return v < 0.1 || (v > 0.4 && v < 0.9); });
  EXPECT_EQ(s.outcome, SearchOutcome::not_monotone);
  EXPECT_EQ(s.runs_used, 5);
  EXPECT_EQ(s.message, "not monotone: pass and fail alternate along the pre-scan (0: pass (completed); 0.25: fail "
                       "(fell); 0.5: pass (completed); 0.75: pass (completed); 1: fail (fell))");
}

TEST(SearchAxis, ADatabasesProbesMustFollowInOrderWithTheDerivedValues) {
  const CampaignAxis axis = search_axis(0.0, 1.0, 0.01);
  SearchSequence sequence(axis);
  std::string value;
  EXPECT_EQ(sequence.expect(0, value), "");
  EXPECT_EQ(value, "0");
  sequence.add(0, {"0", false, "fell"});
  EXPECT_THAT(sequence.expect(2, value),
              HasSubstr("probe 2 of grid point 0, but the point has 1 probe rows before it"));
  // Another point starts afresh: its probe 0 is slot 10.
  EXPECT_EQ(sequence.expect(10, value), "");
  EXPECT_EQ(value, "0");
  EXPECT_THAT(sequence.expect(11, value), HasSubstr("probe 1 of grid point 1, but the point has 0 probe rows"));
  // After a conclusion (both ends fail after the pre-scan), no further probe belongs.
  SearchSequence refused(axis);
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(refused.expect(i, value), "");
    refused.add(i, {value, false, "fell"});
  }
  EXPECT_EQ(refused.expect(5, value), "a probe after grid point 0's search concluded (both ends fail after 5 runs)");
}

}  // namespace
}  // namespace cartpole
