// A run's verdict and the statuses a results row may hold.
#include "src/campaign/run_verdict.h"

#include <gtest/gtest.h>

namespace cartpole {
namespace {

TEST(RunVerdict, RecordedStatusesAreTheCoresButInterruptedWithInvalidAndCrashed) {
  EXPECT_EQ(recorded_run_statuses(),
            (std::vector<std::string>{"completed", "fell", "diverged", "track_limit", "error", kInvalidRunStatus,
                                      kCrashedRunStatus}));
}

TEST(RunVerdict, StatusAndEveryBoundMustHold) {
  Campaign campaign;
  campaign.pass_statuses = {"completed"};
  campaign.pass.push_back({"theta_peak_abs", std::nullopt, 0.5, ""});
  campaign.pass.push_back({"settling_time", 0.1, 3.0, ""});
  using Metrics = std::vector<std::pair<std::string, std::optional<double>>>;
  const Metrics good = {{"theta_peak_abs", 0.5}, {"settling_time", 0.1}};  // bounds are inclusive
  EXPECT_TRUE(meets_pass_criteria(campaign, "completed", good));
  EXPECT_FALSE(meets_pass_criteria(campaign, "fell", good));
  EXPECT_FALSE(meets_pass_criteria(campaign, "completed", {{"theta_peak_abs", 0.51}, {"settling_time", 1.0}}));
  EXPECT_FALSE(meets_pass_criteria(campaign, "completed", {{"theta_peak_abs", 0.2}, {"settling_time", 0.05}}));
  // No value (a run that never settled) fails the bound.
  EXPECT_FALSE(meets_pass_criteria(campaign, "completed", {{"theta_peak_abs", 0.2}, {"settling_time", std::nullopt}}));
}

}  // namespace
}  // namespace cartpole
